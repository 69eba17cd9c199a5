//! The runs of a plan: their starts (the start sets, each start's iterate), the options a run
//! proceeds with (on the mission's grid, near an optimum, after a coarse start), and a set of
//! starts run to the best finite result.

use super::algorithm::{self, Blocks, Step5};
use super::cones::Cones;
use super::context::{Context, Iterate, Trajectory};
use super::initial;
use super::observe::Observer;
use super::{Design, PlanError};
use crate::error_chain::Chain;
use crate::model::Scenario;

/// A start of one run: its name, the iterate and the trajectory step it uses.
pub(super) struct Start {
    pub(super) name: String,
    pub(super) iterate: Iterate,
    pub(super) step: Step5,
}

/// A finished run.
pub(super) struct Finished {
    pub(super) name: String,
    pub(super) run: algorithm::RunResult,
    /// Outer iterations times slots along the longest chain of runs that led here.
    pub(super) slot_iterations: f64,
}

/// Runs every start (in parallel on the caller's thread pool; a single one on the calling
/// thread), keeping the best finite result; ties go to the earlier start, so the choice
/// never depends on which thread finished first.
pub(super) fn run_starts(
    ctx: &Context,
    starts: Vec<Start>,
    base: &algorithm::RunOptions,
    level: &str,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    run_starts_on(ctx, starts, base, level, obs, true)
}

/// As [`run_starts`], one start after the other on the calling thread unless `in_parallel`.
pub(super) fn run_starts_on(
    ctx: &Context,
    starts: Vec<Start>,
    base: &algorithm::RunOptions,
    level: &str,
    obs: &dyn Observer,
    in_parallel: bool,
) -> Result<Finished, PlanError> {
    use rayon::prelude::*;
    let run_one = |st: Start| {
        let name = if level.is_empty() {
            st.name
        } else {
            format!("{} ({level})", st.name)
        };
        let opts = algorithm::RunOptions {
            step: st.step,
            name: name.clone(),
            ..base.clone()
        };
        let r = algorithm::run(ctx, st.iterate, &opts, obs);
        (name, r)
    };
    let results: Vec<(String, Result<algorithm::RunResult, PlanError>)> =
        if in_parallel && starts.len() > 1 {
            starts.into_par_iter().map(run_one).collect()
        } else {
            starts.into_iter().map(run_one).collect()
        };
    let n = ctx.n() as f64;
    best_of(
        results
            .into_iter()
            .map(|(name, r)| {
                let r = r.and_then(|run| {
                    if run.see_bits_per_joule.is_finite() {
                        Ok(Finished {
                            name: name.clone(),
                            slot_iterations: f64::from(run.iterations) * n,
                            run,
                        })
                    } else {
                        Err(PlanError::NoValidPlan("no valid iterate".into()))
                    }
                });
                (name, r)
            })
            .collect(),
    )
}

/// The best of finished runs that went in parallel: highest SEE, ties to the earlier one, so
/// the choice never depends on which thread finished first. Its work is the longest chain's.
pub(super) fn best_of(
    results: Vec<(String, Result<Finished, PlanError>)>,
) -> Result<Finished, PlanError> {
    let slot_iterations = results
        .iter()
        .filter_map(|(_, r)| r.as_ref().ok())
        .map(|r| r.slot_iterations)
        .fold(0.0, f64::max);
    let mut best: Option<Finished> = None;
    let mut errors = Vec::new();
    for (name, r) in results {
        match r {
            Ok(r) => {
                if best
                    .as_ref()
                    .is_none_or(|b| r.run.see_bits_per_joule > b.run.see_bits_per_joule)
                {
                    best = Some(r);
                }
            }
            Err(e) => errors.push(format!("{name}: {}", Chain(&e))),
        }
    }
    best.map(|b| Finished {
        slot_iterations,
        ..b
    })
    .ok_or_else(|| PlanError::NoValidPlan(errors.join("; ")))
}

/// Coarse runs stop when an outer iteration gains less than this times `tolerance`.
pub(super) const COARSE_TOLERANCE_FACTOR: f64 = 10.0;
/// Gap tolerance of the fine grid's first solves after a coarse start.
const FINE_GAP_START: f64 = 1e-6;
/// Power steps per outer iteration on the fine grid after a coarse start, until the run
/// first stalls (where its solves tighten to the final gap). Its joint step moves the powers
/// too, exactly in the D link, so a second power step gained little while the run climbs and
/// cost 9-20 % of the time. But one power step can leave a run at a stall where it still
/// climbs with two (T = 450 s: at 16.05 kbit/J, then on to 16.20), so from its first stall
/// the run takes [`algorithm::POWER_STEPS`] and converges only on a stall with them
/// (`docs/planner.md`, multilevel start).
const FINE_POWER_STEPS: usize = 1;

/// Cones of the fine run's joint step. Near an optimum the second-order form's shorter
/// steps cost little and its solves take about 40 % fewer interior-point iterations (cold
/// plans at T = 100, 300, 450 s 8-19 % faster at equal or higher SEE). The coarse runs keep
/// the exact cones: they decide the basin, and the symmetric form there moved some to worse
/// ones (T = 450 s: 15.00 instead of 15.14 kbit/J).
const FINE_CONES: Cones = Cones::Symmetric;

/// The outer iteration of a run that starts near an optimum (a multilevel fine run, a warm
/// replan) with the joint step: one power step until the run first stalls, then two, the
/// joint step in second-order cones, and solves that stop at residuals of their gap
/// tolerance (`docs/planner.md`, solver accuracy). Plain Algorithm 1 keeps its own.
pub(super) fn near_optimum(base: &algorithm::RunOptions) -> algorithm::RunOptions {
    if base.step != Step5::Joint {
        return base.clone();
    }
    algorithm::RunOptions {
        power_steps: FINE_POWER_STEPS,
        power_steps_to_converge: algorithm::POWER_STEPS,
        cones: FINE_CONES,
        residuals_at_gap: true,
        ..base.clone()
    }
}

/// How the fine run of a multilevel plan proceeds: it starts near an optimum, so its
/// solves start tighter and its outer iteration is [`near_optimum`]'s.
pub(super) fn fine_options(base: &algorithm::RunOptions) -> algorithm::RunOptions {
    algorithm::RunOptions {
        gap_start: FINE_GAP_START,
        ..near_optimum(base)
    }
}

/// Which starts a plan runs from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum StartSet {
    /// The design's own: the double circle (with `multi_start`, also two laps and straight).
    Usual,
    /// The flight over the ground nodes (`initial::visit_waypoints`): the second try of a
    /// plan of the proposed design whose usual starts end with no secrecy at all.
    Visit,
}

/// The starts of `set` on `ctx`'s grid, each with `step`.
pub(super) fn starts_with_step(
    ctx: &Context,
    design: Design,
    set: StartSet,
    step: Step5,
    obs: &dyn Observer,
) -> Result<Vec<Start>, PlanError> {
    let starts = match set {
        StartSet::Usual => starts(ctx, design, obs)?,
        StartSet::Visit => visit_start(ctx, obs)?.into_iter().collect(),
    };
    Ok(starts
        .into_iter()
        .map(|(name, iterate)| Start {
            name,
            iterate,
            step,
        })
        .collect())
}

/// How a run of `design` proceeds on the mission's grid: the blocks it optimises, the step
/// the scenario asks for (`joint_step`), its tolerance and cap.
pub(super) fn run_options(s: &Scenario, design: Design) -> algorithm::RunOptions {
    let trajectory = design == Design::Proposed;
    algorithm::RunOptions {
        blocks: Blocks {
            schedule: true,
            power: true,
            trajectory,
        },
        step: if s.joint_step {
            Step5::Joint
        } else {
            Step5::Paper
        },
        max_iterations: s.max_iterations,
        tolerance: s.tolerance,
        gap_start: algorithm::GAP_TOL_START,
        power_steps: algorithm::POWER_STEPS,
        power_steps_to_converge: algorithm::POWER_STEPS,
        cones: Cones::Exact,
        momentum_across_schedules: false,
        // The default design's solves skip Clarabel's iterative refinement (`docs/planner.md`,
        // solver accuracy); plain Algorithm 1 and the fixed-trajectory designs, the baselines
        // it is measured against, keep it.
        kkt_refinement: !(design == Design::Proposed && s.joint_step),
        // Only runs that start near an optimum loosen the residuals with the gap
        // ([`near_optimum`]); the coarse climbs decide the basin and keep 1e-8.
        residuals_at_gap: false,
        name: String::new(),
    }
}

/// The start towards S and D (`initial::visit_waypoints`), if any such route can be flown.
fn visit_start(ctx: &Context, obs: &dyn Observer) -> Result<Option<(String, Iterate)>, PlanError> {
    let Some(w) = initial::visit_waypoints(ctx) else {
        return Ok(None);
    };
    let t = initial::project(ctx, &w, obs)?;
    Ok(Some((
        "towards source and destination".to_string(),
        Iterate::start(ctx.scenario, t),
    )))
}

/// Initial iterates: trajectory plus uniform powers at the budgets, all slots receiving and
/// forwarding (the first schedule LP picks lambda).
fn starts(
    ctx: &Context,
    design: Design,
    obs: &dyn Observer,
) -> Result<Vec<(String, Iterate)>, PlanError> {
    let s = ctx.scenario;
    let straight = || -> Result<Trajectory, PlanError> {
        let t = initial::straight(ctx);
        let free =
            ctx.mission.start_velocity_mps.is_none() && ctx.mission.final_velocity_mps.is_none();
        if free && t.v[0].norm() <= s.v_max_mps && t.v[0].norm() > 0.0 {
            Ok(t)
        } else {
            initial::project(ctx, &t.q, obs)
        }
    };
    let circle = |laps: u32| -> Result<Option<Trajectory>, PlanError> {
        match initial::double_circular_waypoints(ctx, laps) {
            Some(w) => initial::project(ctx, &w, obs).map(Some),
            None => Ok(None),
        }
    };
    let mut out = Vec::new();
    match design {
        Design::Sf => out.push(("straight".to_string(), Iterate::start(s, straight()?))),
        Design::Dcf => {
            let t = match circle(1)? {
                Some(t) => t,
                None => straight()?,
            };
            out.push(("double circle, 1 lap".to_string(), Iterate::start(s, t)));
        }
        Design::Proposed => {
            if let Some(t) = circle(1)? {
                out.push(("double circle, 1 lap".to_string(), Iterate::start(s, t)));
            }
            if s.multi_start || out.is_empty() {
                if s.multi_start {
                    if let Some(t) = circle(2)? {
                        out.push(("double circle, 2 laps".to_string(), Iterate::start(s, t)));
                    }
                }
                out.push(("straight".to_string(), Iterate::start(s, straight()?)));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::algorithm::{run, RunOptions, GAP_TOL_END, POWER_STEPS};
    use crate::planner::observe::{Progress, Silent, Subproblem, Work};
    use nalgebra::Vector2;

    /// Counts the power solves of each outer iteration.
    struct PowerSolves(std::sync::Mutex<(usize, Vec<usize>)>);

    impl Observer for PowerSolves {
        fn begin(&self, work: Work) {
            if work == Work::Step(Subproblem::Power) {
                self.0.lock().unwrap().0 += 1;
            }
        }
        fn progress(&self, p: &Progress<'_>) {
            let mut counts = self.0.lock().unwrap();
            if p.iteration > 0 {
                let n = std::mem::take(&mut counts.0);
                counts.1.push(n);
            }
        }
    }

    // The fine run's power steps ([`FINE_POWER_STEPS`] until the first stall, then
    // [`algorithm::POWER_STEPS`]), from a start taken as a plan takes it.
    #[test]
    fn a_run_of_one_power_step_converges_only_on_a_stall_with_two() {
        use crate::model::Scenario;
        use crate::planner::{mission::Mission, Design};
        // A short mission (60 slots, 1.2 km apart), as in the planner's integration tests.
        let mut s = Scenario::paper();
        s.horizon_s = 60.0;
        s.start_xy_m = Vector2::new(-600.0, -200.0);
        s.final_xy_m = Vector2::new(600.0, -200.0);
        s.source_xy_m = Vector2::new(-500.0, 0.0);
        s.destination_xy_m = Vector2::new(500.0, 0.0);
        s.eavesdroppers_xy_m = vec![Vector2::new(200.0, -200.0)];
        let ctx = Context::new(&s, Mission::from_scenario(&s));
        let start = starts_with_step(
            &ctx,
            Design::Proposed,
            StartSet::Usual,
            Step5::Joint,
            &Silent,
        )
        .expect("a start")
        .remove(0)
        .iterate;
        let opts = RunOptions {
            blocks: Blocks {
                schedule: true,
                power: true,
                trajectory: true,
            },
            step: Step5::Joint,
            max_iterations: 500,
            tolerance: 1e-5,
            // At the tightest gap from the start: the first stall would end the run, were it
            // not for the power steps.
            gap_start: GAP_TOL_END,
            power_steps: 1,
            power_steps_to_converge: POWER_STEPS,
            cones: Cones::Symmetric,
            momentum_across_schedules: true,
            kkt_refinement: false,
            residuals_at_gap: true,
            name: "test".into(),
        };
        let counter = PowerSolves(std::sync::Mutex::new((0, Vec::new())));
        let r = run(&ctx, start, &opts, &counter).expect("a run");
        assert!(r.converged, "{:?}", r.history);
        let solves = counter.0.into_inner().unwrap().1;
        // One power step per power block (two blocks when a new schedule is rejected) up to
        // the first stall, two after it: the run does not end there.
        let h = &r.history;
        let first_stall = (1..h.len())
            .find(|&k| (h[k] - h[k - 1]) / h[k - 1].abs() < opts.tolerance)
            .expect("a stall");
        assert!(first_stall < h.len() - 1, "the first stall ended the run");
        assert!(solves[..first_stall].iter().all(|&n| n <= 2), "{solves:?}");
        assert!(solves[..first_stall].contains(&1), "{solves:?}");
        assert!(
            solves[first_stall..].iter().all(|&n| n == 2 || n == 4),
            "{solves:?}, first stall {first_stall}"
        );
    }
}
