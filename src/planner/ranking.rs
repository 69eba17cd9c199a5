//! The ranking of a multilevel plan's coarse climbs while they run, so that a climb that
//! finishes early can be finished on the mission's grid at once, on its own thread, and be
//! stopped as soon as another climb outranks it.
//!
//! Only the best climb's fine run is kept, and no climb outranks the best, so that run is
//! never stopped by the ranking: the plan is the one a fine run started after all climbs
//! would give, whichever thread finishes first. A stopped run is discarded.

use std::sync::Mutex;

use super::observe::{Observer, Progress, SolveStats, Work};

/// Each climb's SEE once it has climbed (`NEG_INFINITY` for a failed climb), by model index.
pub struct Ranking {
    see: Mutex<Vec<Option<f64>>>,
}

impl Ranking {
    /// A ranking of `climbs` climbs, none finished.
    pub fn new(climbs: usize) -> Self {
        Ranking {
            see: Mutex::new(vec![None; climbs]),
        }
    }

    fn with<R>(&self, f: impl FnOnce(&mut Vec<Option<f64>>) -> R) -> R {
        // A panic elsewhere cannot leave the SEE values half written: keep going.
        let mut see = self.see.lock().unwrap_or_else(|e| e.into_inner());
        f(&mut see)
    }

    /// Climb `i` has climbed to `see_bits_per_joule`.
    pub fn record(&self, i: usize, see_bits_per_joule: f64) {
        self.with(|see| see[i] = Some(see_bits_per_joule));
    }

    /// Whether a climb other than `i` has finished higher than climb `i` (or as high, and is
    /// the earlier model): then `i` cannot be the best. False while `i` is unfinished.
    pub fn outranked(&self, i: usize) -> bool {
        self.with(|see| {
            let Some(mine) = see[i] else {
                return false;
            };
            // `total_cmp`, as the final ranking sorts (+0 above -0).
            see.iter().enumerate().any(|(j, s)| {
                j != i && s.is_some_and(|s| s.total_cmp(&mine).then(i.cmp(&j)).is_gt())
            })
        })
    }
}

/// The observer of climb `index`'s fine run while the others may still climb: `inner` sees
/// everything, and a stop is asked for when `inner` asks or another climb outranks this one.
pub struct Speculative<'a> {
    pub inner: &'a dyn Observer,
    pub ranking: &'a Ranking,
    pub index: usize,
}

impl Observer for Speculative<'_> {
    fn begin(&self, work: Work) {
        self.inner.begin(work);
    }
    fn end(&self, work: Work, solve: Option<SolveStats>) {
        self.inner.end(work, solve);
    }
    fn progress(&self, p: &Progress<'_>) {
        self.inner.progress(p);
    }
    fn stop_requested(&self) -> bool {
        self.inner.stop_requested() || self.ranking.outranked(self.index)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::observe::Silent;

    #[test]
    fn a_climb_is_outranked_only_by_a_finished_higher_or_earlier_equal_one() {
        let r = Ranking::new(3);
        assert!(!r.outranked(1), "unfinished");
        r.record(1, 10.0);
        assert!(!r.outranked(1), "the others still climb");
        r.record(2, 10.0);
        assert!(r.outranked(2), "a tie goes to the earlier model");
        assert!(!r.outranked(1));
        r.record(0, f64::NEG_INFINITY);
        assert!(!r.outranked(1), "a failed climb outranks nothing");
        assert!(r.outranked(0));
        let higher_later = Ranking::new(2);
        higher_later.record(0, 10.0);
        higher_later.record(1, 11.0);
        assert!(higher_later.outranked(0) && !higher_later.outranked(1));
        let signed_zeros = Ranking::new(2);
        signed_zeros.record(0, -0.0);
        signed_zeros.record(1, 0.0);
        assert!(
            signed_zeros.outranked(0) && !signed_zeros.outranked(1),
            "as total_cmp"
        );
    }

    #[test]
    fn a_speculative_run_stops_once_outranked_or_when_its_caller_asks() {
        struct Stop;
        impl Observer for Stop {
            fn stop_requested(&self) -> bool {
                true
            }
        }
        let r = Ranking::new(2);
        r.record(1, 5.0);
        let spec = |inner: &'static dyn Observer| Speculative {
            inner,
            ranking: &r,
            index: 1,
        };
        assert!(!spec(&Silent).stop_requested());
        assert!(spec(&Stop).stop_requested());
        r.record(0, 6.0);
        assert!(spec(&Silent).stop_requested());
    }
}
