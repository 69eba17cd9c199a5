//! The planner's entry points: a cold plan (on the coarse grid first where one divides the
//! mission), a warm replan, a plan with capped effort for anytime planning and a plan on the
//! mission's grid only; a cold plan with no secrecy tried again from a second start, and a
//! finished run's plan validated and evaluated into the outcome.

use super::algorithm;
use super::climbs::{coarse_models, multilevel_plan, multilevel_runs, RESTART_ITERATIONS};
use super::context::Context;
use super::mission::Mission;
use super::observe::{Observer, Silent};
use super::starts::{
    fine_options, near_optimum, run_options, run_starts, starts_with_step, Finished, StartSet,
    COARSE_TOLERANCE_FACTOR,
};
use super::{multilevel, warm, Design, PlanError, PlanOutcome};
use crate::model::{evaluate, validate::validate_with, Plan, Scenario};

/// Plans the scenario's own mission (P1).
pub fn plan(s: &Scenario, design: Design) -> Result<PlanOutcome, PlanError> {
    plan_mission(s, &Mission::from_scenario(s), design)
}

/// Plans an explicit mission (a replan from the current state).
pub fn plan_mission(
    s: &Scenario,
    mission: &Mission,
    design: Design,
) -> Result<PlanOutcome, PlanError> {
    plan_mission_warm(s, mission, design, None)
}

/// As [`plan_mission`], starting Algorithm 1 from `warm` (e.g. the rest of the plan being
/// flown) when it fits the mission and passes validation; otherwise from the usual starts.
pub fn plan_mission_warm(
    s: &Scenario,
    mission: &Mission,
    design: Design,
    warm: Option<&Plan>,
) -> Result<PlanOutcome, PlanError> {
    plan_mission_observed(s, mission, design, warm, &Silent)
}

/// As [`plan_mission_warm`], reporting progress and work to `obs`.
///
/// A cold plan of the default design (`joint_step: true`) runs every start on a coarse slot
/// grid when one divides the mission (`multilevel`), in parallel, carries each coarse
/// model's best to the mission's grid and finishes the best ranked there; a warm replan of
/// it also climbs through the coarse grid, beside the warm run (module `warm`). Plain
/// Algorithm 1 (`joint_step: false`) and the benchmarks run on the mission's grid only.
/// A cold plan of the proposed design with no secrecy at all tries a second start
/// (`with_secrecy`); a warm replan keeps to the plan it starts from (the engine's cold legs
/// try it).
pub fn plan_mission_observed(
    s: &Scenario,
    mission: &Mission,
    design: Design,
    warm: Option<&Plan>,
    obs: &dyn Observer,
) -> Result<PlanOutcome, PlanError> {
    let ctx = Context::new(s, mission.clone());
    let warm_start = warm.filter(|p| {
        design == Design::Proposed
            && p.slots() == mission.slots
            && validate_with(s, p, mission.final_velocity_mps).is_empty()
    });
    let base = run_options(s, design);
    if let Some(p) = warm_start {
        let start_see = evaluate(s, p).see_bits_per_joule;
        let warm = warm::plan(&ctx, p, start_see, &base, obs)?;
        return Ok(PlanOutcome {
            start_see_bits_per_joule: start_see,
            ..finish(s, &ctx, mission, design, warm)?
        });
    }
    let cold = |set| {
        finish(
            s,
            &ctx,
            mission,
            design,
            cold_plan(&ctx, design, set, &base, obs)?,
        )
    };
    Ok(with_secrecy(cold(StartSet::Usual)?, obs, || {
        cold(StartSet::Visit)
    }))
}

/// A cold plan from the starts of `set`: on a coarse grid first when the design is the
/// default (`joint_step: true`) and one divides the mission; plain Algorithm 1
/// (`joint_step: false`) stays the paper's, one grid and one step. A mission too tight for
/// controls held over coarse slots (or a failed coarse chain) falls back to its own grid.
fn cold_plan(
    ctx: &Context,
    design: Design,
    set: StartSet,
    base: &algorithm::RunOptions,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    let s = ctx.scenario;
    let single = || {
        let starts = starts_with_step(ctx, design, set, base.step, obs)?;
        run_starts(ctx, starts, base, "", obs)
    };
    let coarse = (design == Design::Proposed && s.joint_step)
        .then(|| multilevel::factor(s, &ctx.mission))
        .flatten();
    match coarse {
        Some(f) => multilevel_plan(ctx, f, design, set, base, obs).or_else(|_| single()),
        None => single(),
    }
}

/// A cold plan of the proposed design that ends with no secrecy at all is planned again by
/// `retry` (from the flight towards S and D, `StartSet::Visit`), and the better plan kept;
/// its work adds the retry's (a failed retry's, unknown, is not counted). The usual starts
/// circle near q0 and qF, and where S and D are far from both, Algorithm 1 cannot leave zero
/// secrecy from them (`initial::visit_waypoints`). A plan with any secrecy, the
/// fixed-trajectory designs and a stopped plan (its result is not wanted) are left as they
/// are.
fn with_secrecy(
    first: PlanOutcome,
    obs: &dyn Observer,
    retry: impl FnOnce() -> Result<PlanOutcome, PlanError>,
) -> PlanOutcome {
    if first.design != Design::Proposed
        || first.evaluation.see_bits_per_joule > 0.0
        || obs.stop_requested()
    {
        return first;
    }
    match retry() {
        Ok(again) => {
            let equivalent_iterations = first.equivalent_iterations + again.equivalent_iterations;
            let better =
                if again.evaluation.see_bits_per_joule > first.evaluation.see_bits_per_joule {
                    again
                } else {
                    first
                };
            PlanOutcome {
                equivalent_iterations,
                ..better
            }
        }
        Err(_) => first,
    }
}

/// A cold plan of the proposed design with capped effort, for anytime planning: the
/// multilevel plan with at most `coarse_iterations` outer iterations on the coarse grid (a
/// converged climb restarted only when `coarse_iterations` allows the whole climb,
/// `max_iterations`) and `fine_iterations` on the mission's grid after it (0: the coarse plan
/// carried over and repaired). With no coarse grid (or `joint_step: false`, which keeps to
/// one grid), at most `fine_iterations` (at least one) on the mission's grid. A plan with no
/// secrecy at all tries the second start with the same caps (`with_secrecy`).
pub fn plan_mission_capped(
    s: &Scenario,
    mission: &Mission,
    coarse_iterations: u32,
    fine_iterations: u32,
    obs: &dyn Observer,
) -> Result<PlanOutcome, PlanError> {
    let ctx = Context::new(s, mission.clone());
    let design = Design::Proposed;
    let base = run_options(s, design);
    let coarse = s
        .joint_step
        .then(|| multilevel::factor(s, mission))
        .flatten();
    let capped_plan = |set: StartSet| -> Result<Finished, PlanError> {
        let multilevel = coarse.and_then(|f| {
            let cbase = algorithm::RunOptions {
                max_iterations: coarse_iterations.min(s.max_iterations),
                tolerance: base.tolerance * COARSE_TOLERANCE_FACTOR,
                ..base.clone()
            };
            // Its fine run drops the momentum at a new schedule, as the warm legs after it do
            // (`docs/planner.md`, momentum).
            let fbase = algorithm::RunOptions {
                max_iterations: fine_iterations.min(s.max_iterations),
                ..fine_options(&base)
            };
            let n_models = coarse_models(s.multi_start);
            // A capped climb (the quick plan's) is carried over as it is, even one that
            // converged under its cap, so the leg stays within its slot; the coarse leg's
            // whole climb restarts.
            let restart = if coarse_iterations < s.max_iterations {
                0
            } else {
                RESTART_ITERATIONS
            };
            let options = (&cbase, &fbase);
            multilevel_runs(&ctx, f, (design, set), options, (n_models, restart), obs).ok()
        });
        match multilevel {
            Some(done) => Ok(done),
            None => {
                let capped = algorithm::RunOptions {
                    max_iterations: fine_iterations.clamp(1, s.max_iterations.max(1)),
                    ..base.clone()
                };
                let starts = starts_with_step(&ctx, design, set, base.step, obs)?;
                run_starts(&ctx, starts.into_iter().take(1).collect(), &capped, "", obs)
            }
        }
    };
    let first = finish(s, &ctx, mission, design, capped_plan(StartSet::Usual)?)?;
    Ok(with_secrecy(first, obs, || {
        finish(s, &ctx, mission, design, capped_plan(StartSet::Visit)?)
    }))
}

/// The number of slots per coarse slot a cold plan of `slots` slots would use, if any.
pub fn coarse_factor(s: &Scenario, slots: usize) -> Option<usize> {
    let mission = Mission {
        slots,
        ..Mission::from_scenario(s)
    };
    multilevel::factor(s, &mission)
}

/// The proposed design on the mission's own grid only, from the usual starts (no coarse
/// grid): what `bench` times per outer iteration. With the joint step its iterations are
/// the fine run's (one power step until a stall, second-order cones); plain Algorithm 1's
/// are its own.
pub fn plan_single_grid(s: &Scenario, obs: &dyn Observer) -> Result<PlanOutcome, PlanError> {
    let mission = Mission::from_scenario(s);
    let ctx = Context::new(s, mission.clone());
    let base = near_optimum(&run_options(s, Design::Proposed));
    let first = starts_with_step(&ctx, Design::Proposed, StartSet::Usual, base.step, obs)?
        .into_iter()
        .take(1)
        .collect();
    let finished = run_starts(&ctx, first, &base, "", obs)?;
    finish(s, &ctx, &mission, Design::Proposed, finished)
}

/// Validates and evaluates the plan of a finished run.
fn finish(
    s: &Scenario,
    ctx: &Context,
    mission: &Mission,
    design: Design,
    finished: Finished,
) -> Result<PlanOutcome, PlanError> {
    let Finished {
        name: start,
        run,
        slot_iterations,
    } = finished;
    let plan = run
        .iterate
        .to_plan(ctx)
        .without_negative_zeros()
        .with_limits_rounded(s, mission.final_velocity_mps);
    let violations = validate_with(s, &plan, mission.final_velocity_mps);
    if !violations.is_empty() {
        return Err(PlanError::NoValidPlan(
            violations
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join("; "),
        ));
    }
    let evaluation = evaluate(s, &plan);
    Ok(PlanOutcome {
        design,
        plan,
        evaluation,
        iterations: run.iterations,
        equivalent_iterations: slot_iterations / ctx.n().max(1) as f64,
        start_see_bits_per_joule: run.history.first().copied().unwrap_or(f64::NAN),
        converged: run.converged,
        history: run.history,
        start,
    })
}
