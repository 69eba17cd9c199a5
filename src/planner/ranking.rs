//! The ranking of a multilevel plan's climbs while they are finished side by side, so that
//! each climb's fine run can begin as soon as it has climbed, on its own thread, and be
//! stopped as soon as another climb outranks it.
//!
//! A climb is ranked by its fine run's SEE after [`RANKED_AFTER_ITERATIONS`] outer iterations
//! on the mission's grid (or at the end of that run, if it ends sooner): the coarse SEE misjudges
//! the speed dips of turns, and a few fine iterations judge them exactly. Only the best
//! climb's fine run is kept, and no climb outranks the best, so that run is never stopped by
//! the ranking: the plan is the one the best climb's fine run gives, whichever thread
//! finishes first. A stopped run is discarded.

use std::sync::Mutex;

use super::cores::Held;
use super::observe::{Observer, Progress, SolveStats, Work};
use super::starts::Finished;
use super::PlanError;

/// Fine iterations after which a climb is ranked. Over the 38 random scenarios of the first
/// 50 that had secrecy from the double circle (`bench/scenarios`, each climb finished to the
/// end), the SEE after 7 to 12 iterations ordered their finished plans as their final SEE
/// does; after 5, 6 or 15 and more it missed one or two, and the coarse SEE two
/// (`docs/planner.md`, multilevel start).
pub const RANKED_AFTER_ITERATIONS: u32 = 10;

/// Each climb's rank (`NEG_INFINITY` for a failed climb or fine run), by model index.
pub struct Ranking {
    ranks: Mutex<Vec<Option<Rank>>>,
}

#[derive(Debug, Clone, Copy)]
struct Rank {
    see: f64,
    /// Recorded at the fine run's [`RANKED_AFTER_ITERATIONS`]-th iteration, not at its end.
    at_rank_iteration: bool,
}

impl Ranking {
    /// A ranking of `climbs` climbs, none ranked.
    pub fn new(climbs: usize) -> Self {
        Ranking {
            ranks: Mutex::new(vec![None; climbs]),
        }
    }

    fn with<R>(&self, f: impl FnOnce(&mut Vec<Option<Rank>>) -> R) -> R {
        // A panic elsewhere cannot leave the ranks half written: keep going.
        let mut ranks = self.ranks.lock().unwrap_or_else(|e| e.into_inner());
        f(&mut ranks)
    }

    /// Climb `i` ranks at `see_bits_per_joule`, unless it is ranked already (a fine run that
    /// went on past [`RANKED_AFTER_ITERATIONS`] keeps the rank it had there).
    pub fn record(&self, i: usize, see_bits_per_joule: f64) {
        self.record_as(i, see_bits_per_joule, false);
    }

    /// As [`Ranking::record`], at climb `i`'s fine run's [`RANKED_AFTER_ITERATIONS`]-th
    /// iteration.
    pub fn record_at_rank_iteration(&self, i: usize, see_bits_per_joule: f64) {
        self.record_as(i, see_bits_per_joule, true);
    }

    fn record_as(&self, i: usize, see_bits_per_joule: f64, at_rank_iteration: bool) {
        // NaN would sort above every SEE (`total_cmp`) and stop every other fine run.
        let see = if see_bits_per_joule.is_nan() {
            f64::NEG_INFINITY
        } else {
            see_bits_per_joule
        };
        self.with(|ranks| {
            ranks[i].get_or_insert(Rank {
                see,
                at_rank_iteration,
            });
        });
    }

    /// Climb `i`'s rank, if it has one.
    pub fn rank(&self, i: usize) -> Option<f64> {
        self.with(|ranks| ranks[i].map(|r| r.see))
    }

    /// Whether climb `i` was ranked at its fine run's [`RANKED_AFTER_ITERATIONS`]-th iteration.
    pub fn ranked_at_rank_iteration(&self, i: usize) -> bool {
        self.with(|ranks| ranks[i].is_some_and(|r| r.at_rank_iteration))
    }

    /// Whether a climb other than `i` ranks higher than climb `i` (or as high, and is the
    /// earlier model): then `i` cannot be the best. False while `i` is unranked.
    pub fn outranked(&self, i: usize) -> bool {
        self.with(|ranks| {
            let Some(mine) = ranks[i] else {
                return false;
            };
            // `total_cmp`, as the final ranking sorts (+0 above -0).
            ranks.iter().enumerate().any(|(j, r)| {
                j != i && r.is_some_and(|r| r.see.total_cmp(&mine.see).then(i.cmp(&j)).is_gt())
            })
        })
    }
}

/// The observer of climb `index`'s fine run while the others may still run: `inner` sees
/// everything; the climb is ranked at its [`RANKED_AFTER_ITERATIONS`]-th outer iteration, and
/// there hands its `core` over to a climb yet to begin (module `cores`); a stop is asked for
/// when `inner` asks or another climb outranks this one.
pub struct Speculative<'a> {
    pub inner: &'a dyn Observer,
    pub ranking: &'a Ranking,
    pub index: usize,
    pub core: &'a Held<'a>,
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
        if p.iteration == RANKED_AFTER_ITERATIONS {
            self.ranking
                .record_at_rank_iteration(self.index, p.see_bits_per_joule);
            self.core.ranks_changed();
            let rank = self.ranking.rank(self.index).unwrap_or(f64::NEG_INFINITY);
            self.core.hand_over(rank, || self.stop_requested());
        }
    }
    fn stop_requested(&self) -> bool {
        self.inner.stop_requested() || self.ranking.outranked(self.index)
    }
}

/// One climb and its fine run on the mission's grid (perhaps stopped once outranked).
pub struct Chain {
    pub climbed: Finished,
    pub fine: Result<Finished, PlanError>,
    /// Slots of the fine run's grid.
    pub fine_slots: usize,
}

impl Chain {
    /// The work of the climb and the fine run, one after the other. A fine run outranked
    /// after its [`RANKED_AFTER_ITERATIONS`]-th iteration counts only those iterations: how
    /// far it went on, and whether it failed on the way, depends on when the best was ranked,
    /// and the work must not depend on the threads' timing.
    fn slot_iterations(&self, outranked_after_rank_iteration: bool) -> f64 {
        let fine = if outranked_after_rank_iteration {
            f64::from(RANKED_AFTER_ITERATIONS) * self.fine_slots as f64
        } else {
            self.fine.as_ref().map_or(0.0, |d| d.slot_iterations)
        };
        self.climbed.slot_iterations + fine
    }
}

/// The plan of the chains (by model name) that ran side by side, ranked by `ranking`: the
/// best climb's fine run or, should it have failed, the next climb finished afresh by
/// `refinish` (its own fine run may have been stopped). The work is the longest path of the
/// runs side by side (see [`Chain::slot_iterations`]), and a fresh finish after them.
pub fn best_finished(
    chains: Vec<(&str, Result<Chain, PlanError>)>,
    ranking: &Ranking,
    refinish: impl Fn(&Finished) -> Result<Finished, PlanError>,
) -> Result<Finished, PlanError> {
    let work = chains
        .iter()
        .enumerate()
        .filter_map(|(i, (_, c))| {
            let cut = ranking.outranked(i) && ranking.ranked_at_rank_iteration(i);
            Some(c.as_ref().ok()?.slot_iterations(cut))
        })
        .fold(0.0, f64::max);
    let mut errors = Vec::new();
    let mut order = Vec::new();
    for (i, (model, chain)) in chains.into_iter().enumerate() {
        match chain {
            Ok(chain) => order.push((i, model, chain)),
            Err(e) => errors.push(format!("{model}: {}", crate::error_chain::Chain(&e))),
        }
    }
    // Best first, ties to the earlier model (a stable sort, in `outranked`'s order).
    let rank = |i: usize| ranking.rank(i).unwrap_or(f64::NEG_INFINITY);
    order.sort_by(|a, b| rank(b.0).total_cmp(&rank(a.0)));
    for (i, model, chain) in order {
        let (fine, before) = if ranking.outranked(i) {
            (refinish(&chain.climbed), work)
        } else {
            // No climb outranks it: its fine run was never stopped by the ranking, and its
            // path is among those `work` spans.
            (chain.fine, 0.0)
        };
        match fine {
            Ok(done) => {
                return Ok(Finished {
                    slot_iterations: work.max(before + done.slot_iterations),
                    ..done
                })
            }
            Err(e) => errors.push(format!(
                "fine, from {model}: {}",
                crate::error_chain::Chain(&e)
            )),
        }
    }
    Err(PlanError::NoValidPlan(errors.join("; ")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::cores::Cores;
    use crate::planner::observe::Silent;

    #[test]
    fn a_climb_is_outranked_only_by_a_higher_or_earlier_equal_rank() {
        let r = Ranking::new(3);
        assert!(!r.outranked(1), "unranked");
        r.record(1, 10.0);
        r.record(1, 1.0);
        assert_eq!(r.rank(1), Some(10.0), "the first rank stays");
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
        let cores = Cores::new(1, 1);
        let core = Held::begin(&cores, 0);
        let spec = |inner: &'static dyn Observer| Speculative {
            inner,
            ranking: &r,
            index: 1,
            core: &core,
        };
        assert!(!spec(&Silent).stop_requested());
        assert!(spec(&Stop).stop_requested());
        r.record(0, 6.0);
        assert!(spec(&Silent).stop_requested());
    }

    #[test]
    fn a_fine_run_is_ranked_at_its_ranked_iteration() {
        let r = Ranking::new(2);
        let cores = Cores::new(1, 1);
        let core = Held::begin(&cores, 0);
        let spec = Speculative {
            inner: &Silent,
            ranking: &r,
            index: 1,
            core: &core,
        };
        let at = |iteration, see| Progress {
            run: "fine",
            slots: 10,
            iteration,
            see_bits_per_joule: see,
        };
        spec.progress(&at(RANKED_AFTER_ITERATIONS - 1, 1.0));
        assert_eq!(r.rank(1), None);
        spec.progress(&at(RANKED_AFTER_ITERATIONS, 2.0));
        spec.progress(&at(RANKED_AFTER_ITERATIONS + 1, 3.0));
        assert_eq!(r.rank(1), Some(2.0));
    }

    fn finished(name: &str, see: f64, slot_iterations: f64) -> Finished {
        ran(name, see, slot_iterations, 1)
    }

    fn ran(name: &str, see: f64, slot_iterations: f64, iterations: u32) -> Finished {
        use crate::planner::{algorithm::RunResult, Iterate, Trajectory};
        let empty = Iterate {
            traj: Trajectory {
                q: vec![],
                v: vec![],
                a: vec![],
            },
            ps_w: vec![],
            pr_w: vec![],
            lambda: vec![],
        };
        Finished {
            name: name.into(),
            run: RunResult {
                iterate: empty,
                see_bits_per_joule: see,
                history: vec![see],
                iterations,
                converged: true,
            },
            slot_iterations,
        }
    }

    fn chain(model: &str, fine: Result<Finished, PlanError>) -> Result<Chain, PlanError> {
        Ok(Chain {
            climbed: finished(model, 20.0, 100.0),
            fine,
            fine_slots: 100,
        })
    }

    fn failed() -> PlanError {
        PlanError::NoValidPlan("failed".into())
    }

    #[test]
    fn the_best_ranked_fine_run_is_the_plan_and_the_next_climb_is_finished_if_it_failed() {
        // Ranked best, and finished: its own fine run, not run again. The work is the
        // longest path: the outranked chain's climb (100) and the ten of its 30 fine
        // iterations (of 100 slot-iterations each) that ranked it, whatever it ran after.
        let r = Ranking::new(3);
        r.record_at_rank_iteration(0, 5.0);
        r.record(1, 7.0);
        r.record(2, f64::NEG_INFINITY);
        assert!(r.ranked_at_rank_iteration(0) && !r.ranked_at_rank_iteration(1));
        let ranked_after = f64::from(RANKED_AFTER_ITERATIONS);
        let chains = |a_ran: u32| {
            vec![
                (
                    "a",
                    chain("a", Ok(ran("fine a", 5.5, 100.0 * f64::from(a_ran), a_ran))),
                ),
                ("b", chain("b", Ok(finished("fine b", 7.5, 200.0)))),
                ("c", Err(failed())),
            ]
        };
        let refinish = |_: &Finished| -> Result<Finished, PlanError> { panic!("not needed") };
        for a_ran in [RANKED_AFTER_ITERATIONS + 5, 3 * RANKED_AFTER_ITERATIONS] {
            let plan = best_finished(chains(a_ran), &r, refinish).expect("a plan");
            assert_eq!(plan.name, "fine b");
            assert_eq!(plan.slot_iterations, 100.0 + 100.0 * ranked_after);
        }
        // Had the outranked fine run failed after its rank (as it might, had the best been
        // ranked later), the work is the same.
        let mut failed_after = chains(RANKED_AFTER_ITERATIONS + 5);
        failed_after[0].1.as_mut().expect("a chain").fine = Err(failed());
        let plan = best_finished(failed_after, &r, refinish).expect("a plan");
        assert_eq!(plan.slot_iterations, 100.0 + 100.0 * ranked_after);
        // The best climb's fine run failed after it was ranked: the next climb, whose own
        // fine run was stopped after its rank, is finished afresh after the others: its
        // climb (100) and the ten fine iterations to its rank (1000), then the finish (50).
        let stopped_at = RANKED_AFTER_ITERATIONS + 3;
        let stopped = ran("stopped a", 5.1, 100.0 * f64::from(stopped_at), stopped_at);
        let chains = vec![
            ("a", chain("a", Ok(stopped))),
            ("b", chain("b", Err(failed()))),
        ];
        let refinish = |c: &Finished| Ok(finished(&format!("afresh {}", c.name), 5.5, 50.0));
        let plan = best_finished(chains, &r, refinish).expect("a plan");
        assert_eq!(plan.name, "afresh a");
        assert_eq!(plan.slot_iterations, 100.0 + 100.0 * ranked_after + 50.0);
        // A NaN ranks last, not first.
        let nan = Ranking::new(2);
        nan.record(0, f64::NAN);
        nan.record(1, 1.0);
        assert!(nan.outranked(0) && !nan.outranked(1));
        // Nothing finishes: every failure is named.
        let chains = vec![
            ("a", chain("a", Err(failed()))),
            ("b", chain("b", Err(failed()))),
            ("c", Err(failed())),
        ];
        let Err(PlanError::NoValidPlan(why)) = best_finished(chains, &r, |_| Err(failed())) else {
            panic!("no plan expected");
        };
        for part in ["fine, from b", "fine, from a", "c: "] {
            assert!(why.contains(part), "{why}");
        }
    }
}
