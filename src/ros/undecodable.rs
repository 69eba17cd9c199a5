//! Input samples that do not decode, reported at WARN at most once a second per topic with
//! how many were dropped meanwhile: a publisher of garbage at 1 kHz costs one line a
//! second on `/rosout`, not a thousand.

use std::collections::HashMap;
use std::time::{Duration, Instant};

/// Shortest time between two lines about the same topic.
const PERIOD: Duration = Duration::from_secs(1);

/// When each topic's last line went out, and how many samples were dropped since.
#[derive(Default)]
pub(super) struct Undecodable {
    topics: HashMap<&'static str, (Instant, u32)>,
}

impl Undecodable {
    /// The line to log for a sample of `topic` that failed with `error` at `now`, if one
    /// is due.
    pub fn line(
        &mut self,
        topic: &'static str,
        error: &dyn std::fmt::Display,
        now: Instant,
    ) -> Option<String> {
        let first = format!("{topic}: a sample that does not decode was dropped: {error}");
        match self.topics.get_mut(topic) {
            None => {
                self.topics.insert(topic, (now, 0));
                Some(first)
            }
            Some((last, quiet)) if now.duration_since(*last) >= PERIOD => {
                let since = std::mem::take(quiet);
                *last = now;
                Some(if since > 0 {
                    format!("{first} ({since} more dropped since the last line)")
                } else {
                    first
                })
            }
            Some((_, quiet)) => {
                *quiet = quiet.saturating_add(1);
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_a_second_per_topic_with_the_count_dropped_since() {
        let mut u = Undecodable::default();
        let t0 = Instant::now();
        let at = |ms| t0 + Duration::from_millis(ms);
        assert!(u.line("a", &"bad", at(0)).is_some());
        assert!(
            u.line("b", &"bad", at(10)).is_some(),
            "another topic has its own"
        );
        assert!(u.line("a", &"bad", at(300)).is_none());
        assert!(u.line("a", &"bad", at(600)).is_none());
        let line = u.line("a", &"bad", at(1000)).expect("a second on");
        assert!(
            line.contains("(2 more dropped since the last line)"),
            "{line}"
        );
        assert!(
            line.starts_with("a: a sample that does not decode"),
            "{line}"
        );
    }
}
