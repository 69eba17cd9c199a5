//! Log lines of a repeated event at most every [`PERIOD_S`] of the mission clock, with how
//! many went unreported meanwhile: a 100 Hz odometry stream out of the envelope, or a
//! simulated clock that misses slots at every message, gives one WARN a second, not 100.

/// Shortest time between two log lines of the same event, s.
pub(super) const PERIOD_S: f64 = 1.0;

/// When an event was last reported and how many occurrences came since without a line.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Throttle {
    last_s: Option<f64>,
    quiet: u32,
}

impl Throttle {
    /// `count` occurrences at `now_s`: `Some(unreported before them)` when a line is due (the
    /// first, a period after the last, or a clock gone back), else `None`, counted for the
    /// next line.
    pub(super) fn report(&mut self, now_s: f64, count: u32) -> Option<u32> {
        let due = self
            .last_s
            .is_none_or(|t| now_s - t >= PERIOD_S || now_s < t);
        if due {
            let quiet = self.quiet;
            *self = Throttle {
                last_s: Some(now_s),
                quiet: 0,
            };
            Some(quiet)
        } else {
            self.quiet = self.quiet.saturating_add(count);
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_a_period_with_the_count_since_the_last() {
        let mut t = Throttle::default();
        assert_eq!(t.report(0.0, 1), Some(0));
        assert_eq!(t.report(0.5, 2), None);
        assert_eq!(t.report(0.9, 1), None);
        assert_eq!(t.report(1.0, 1), Some(3));
        assert_eq!(
            t.report(0.2, 1),
            Some(0),
            "a clock gone back reports at once"
        );
    }
}
