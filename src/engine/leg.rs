//! Anytime planning in legs: a quick plan first, then better ones, each a solve of its own
//! from the slot boundary it will take over at.
//!
//! A plan can only take over at the slot its first state belongs to, so improvement comes in
//! legs, each planned from the state the plan in force will have at its anchor slot and
//! warm-started from that plan. The legs' caps grow (from as many outer iterations as fit
//! before the next slot boundary at the pace of first legs, at least one, doubling up to
//! `replan_max_iterations`) so the first is ready within a slot and later ones climb further;
//! the sequence ends with the first leg that gains less than [`LEG_MIN_GAIN_PER_ITERATION`]
//! per outer iteration over the plan it started from at that cap (below it, only if it also
//! converged), or a coarse leg whose fine run converges.
//! At start-up (and after the fallback) the first leg is a quick cold plan (a few coarse-grid
//! iterations carried to the mission's grid, [`crate::planner::plan_mission_capped`]) and
//! the second the coarse grid's whole climb with [`COARSE_LEG_FINE_ITERATIONS`] on the
//! mission's grid; warm legs finish the job.

/// How a leg's solve runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegKind {
    /// A quick cold plan: [`QUICK_COARSE_ITERATIONS`] on the coarse grid, none after.
    Quick,
    /// The coarse grid's climb, then [`COARSE_LEG_FINE_ITERATIONS`] on the mission's grid.
    Coarse,
    /// A full cold plan (without `anytime`).
    Cold,
    /// A warm start from the plan in force, capped at this many outer iterations.
    Warm { cap: u32 },
}

/// One leg of an anytime sequence.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Leg {
    pub kind: LegKind,
    /// 1 for the sequence's first plan.
    pub number: u32,
    /// Why the sequence runs (`startup`, `eavesdroppers moved 212.4 m`, ...).
    pub reason: String,
}

/// Outer iterations a full cold plan is expected to cost, on the mission's grid (coarse
/// iterations counted by their share of slots): the longest of the three climbs, each with
/// its restart and its fine run (an outranked one's up to its rank). On the paper's
/// scenario: T = 100 s about 21 (the first climb's 24 and 8 coarse iterations at a fifth of
/// the slots, then 15 fine), T = 300 s about 33 (the two-point climb's 66 and 8, then 18),
/// T = 450 s about 54 (its 106 and 8, then 31). With the lead's margin of 1.5 this covers
/// all three.
pub const COLD_EXPECTED_ITERATIONS: f64 = 40.0;
/// Coarse-grid outer iterations of the quick plan.
pub const QUICK_COARSE_ITERATIONS: u32 = 3;
/// Mission-grid outer iterations after the coarse climb of the second start-up leg.
pub const COARSE_LEG_FINE_ITERATIONS: u32 = 5;
/// What the coarse leg is expected to cost, in outer iterations on the mission's grid: the
/// longest of the coarse climbs with its restart and its fine iterations, the two-point
/// climb's on the paper's scenario (T = 300 s: 66 and 8 iterations of a fifth of the slots,
/// then 5, about 20; T = 450 s about 28), with the lead's margin of 1.5 on top.
pub const COARSE_EXPECTED_ITERATIONS: f64 = 24.0;
/// A warm leg gaining less SEE than this per outer iteration (relative, over the plan it
/// started from) ends the sequence, at the cap or having converged: ten times the planner's
/// default tolerance, since each leg is a replan.
pub const LEG_MIN_GAIN_PER_ITERATION: f64 = 1e-4;

impl Leg {
    /// The first leg for `reason`: quick and cold when `cold`, else warm with `fits` outer
    /// iterations (`anytime`: as many as fit before the next slot boundary, at least one) or
    /// `replan_max_iterations` (a single replan).
    pub fn first(
        reason: String,
        cold: bool,
        anytime: bool,
        replan_max_iterations: u32,
        fits: u32,
    ) -> Self {
        let kind = match (cold, anytime) {
            (true, true) => LegKind::Quick,
            (true, false) => LegKind::Cold,
            (false, true) => LegKind::Warm {
                cap: fits.clamp(1, replan_max_iterations.max(1)),
            },
            (false, false) => LegKind::Warm {
                cap: replan_max_iterations,
            },
        };
        Leg {
            kind,
            number: 1,
            reason,
        }
    }

    /// Whether this is a sequence's first warm leg: the answer to a trigger, planned from a
    /// plan made for the old positions.
    pub fn is_first_warm(&self) -> bool {
        self.number <= 1 && matches!(self.kind, LegKind::Warm { .. })
    }

    /// The text a plan carries as its `trigger`.
    pub fn label(&self) -> String {
        if self.number <= 1 {
            self.reason.clone()
        } else {
            format!("{}, leg {}", self.reason, self.number)
        }
    }

    /// Outer iterations the leg is expected to cost on the mission's grid, for its lead.
    pub fn expected_iterations(&self) -> f64 {
        match self.kind {
            LegKind::Quick => 1.0,
            LegKind::Coarse => COARSE_EXPECTED_ITERATIONS,
            LegKind::Cold => COLD_EXPECTED_ITERATIONS,
            LegKind::Warm { cap } => f64::from(cap),
        }
    }

    /// The leg after this one, whose plan took over: `converged` (its run stopped at the
    /// tolerance), after `work` outer iterations on the mission's grid (coarse ones counted by
    /// their share of slots), with `gain` relative SEE gain over the plan it started from;
    /// `None` when this one gained too little for its work at the cap (or, below it, also
    /// converged), or was a coarse leg whose fine run converged.
    pub fn next(
        &self,
        converged: bool,
        work: f64,
        gain: f64,
        replan_max_iterations: u32,
    ) -> Option<Leg> {
        let grow = |cap: u32| LegKind::Warm {
            cap: (cap * 2).min(replan_max_iterations.max(1)),
        };
        let kind = match self.kind {
            LegKind::Quick => LegKind::Coarse,
            LegKind::Cold => return None,
            // The coarse climb's gain is over its own cold start: only convergence ends it.
            LegKind::Coarse if converged => return None,
            LegKind::Coarse => grow(COARSE_LEG_FINE_ITERATIONS.max(1)),
            // Too little gain ends the sequence at the cap, or below it when the run also
            // converged. A shorter leg that stopped at its cap was sized to fit its lead, and
            // may have left the planner's run through the coarse grid no room, which gains
            // where the warm run stalls (`planner::plan_mission_observed`).
            LegKind::Warm { cap }
                if gain < LEG_MIN_GAIN_PER_ITERATION * work
                    && (converged || cap >= replan_max_iterations) =>
            {
                return None
            }
            LegKind::Warm { cap } => grow(cap),
        };
        Some(Leg {
            kind,
            number: self.number + 1,
            reason: self.reason.clone(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn caps_grow_to_the_replan_cap_and_stop_on_too_little_gain_at_it() {
        let mut leg = Leg::first("x".into(), false, true, 5, 1);
        let mut caps = vec![];
        while let LegKind::Warm { cap } = leg.kind {
            caps.push(cap);
            if caps.len() == 5 {
                break;
            }
            leg = leg.next(false, f64::from(cap), 1e-2, 5).unwrap();
        }
        assert_eq!(caps, vec![1, 2, 4, 5, 5]);
        assert_eq!(leg.label(), "x, leg 5");
        // Too little gain for the work at the cap ends the sequence, converged or not; a
        // negative one too.
        let little = |k: f64| k * LEG_MIN_GAIN_PER_ITERATION;
        assert_eq!(leg.next(false, 5.0, little(4.0), 5), None);
        assert_eq!(leg.next(true, 3.0, little(2.0), 5), None);
        assert_eq!(leg.next(false, 5.0, -1e-3, 5), None);
        assert!(leg.next(false, 5.0, little(6.0), 5).is_some());
        assert!(leg.next(true, 3.0, 1e-2, 5).is_some());
        // A shorter leg stopped by its cap goes on whatever it gained; one that converged
        // with too little gain ends the sequence.
        let short = Leg::first("x".into(), false, true, 5, 2);
        let next = short.next(false, 2.0, 0.0, 5).map(|l| l.kind);
        assert_eq!(next, Some(LegKind::Warm { cap: 4 }));
        assert_eq!(short.next(true, 2.0, 0.0, 5), None);
        assert!(short.next(true, 2.0, 1e-2, 5).is_some());
        // Start-up: quick, then the coarse climb, then warm legs.
        let q = Leg::first("startup".into(), true, true, 5, 1);
        assert_eq!(q.kind, LegKind::Quick);
        let c = q.next(false, 0.2, 0.0, 5).unwrap();
        assert_eq!(
            (c.kind, c.label().as_str()),
            (LegKind::Coarse, "startup, leg 2")
        );
        let full = COARSE_LEG_FINE_ITERATIONS;
        assert_eq!(
            c.next(false, 20.0, 0.0, 5).unwrap().kind,
            LegKind::Warm {
                cap: (2 * full).min(5)
            }
        );
        assert_eq!(c.next(true, 20.0, 0.5, 5), None);
        // Without anytime: one replan.
        assert_eq!(
            Leg::first("y".into(), false, false, 5, 1).kind,
            LegKind::Warm { cap: 5 }
        );
        assert_eq!(
            Leg::first("y".into(), true, false, 5, 1).kind,
            LegKind::Cold
        );
        // As many iterations as fit in a slot, within the replan cap.
        assert_eq!(
            Leg::first("z".into(), false, true, 5, 3).kind,
            LegKind::Warm { cap: 3 }
        );
        assert_eq!(
            Leg::first("z".into(), false, true, 5, 99).kind,
            LegKind::Warm { cap: 5 }
        );
    }
}
