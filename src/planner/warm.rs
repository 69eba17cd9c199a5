//! Warm replans: from the plan being flown, on the mission's grid and, beside it, through
//! the coarse grid (`docs/planner.md`, warm replans).
//!
//! On the mission's grid the plan moves slowly away from where it was optimal, the SCA
//! bounds being tight only near it; on the coarse grid the same climb moves whole turns in a
//! few iterations, as in a cold plan.

use super::algorithm::{self, Step5};
use super::climbs::finish_on_mission_grid;
use super::context::{Context, Iterate};
use super::observe::Observer;
use super::starts::{
    best_of, fine_options, near_optimum, run_starts, Finished, Start, COARSE_TOLERANCE_FACTOR,
};
use super::{multilevel, PlanError};
use crate::model::Plan;

/// Coarse-grid outer iterations of the run through the coarse grid. After a 100 m
/// eavesdropper move at T = 300 s, from slot 10 with a cap of 5, 10 of them and 3 on the
/// mission's grid reached 15.05 kbit/J, where the warm run alone stays at 14.93 (and the
/// cold plan of the remaining slots reaches 15.03).
const COARSE_ITERATIONS: u32 = 10;

/// The name of the warm run (the coarse one adds its grid to it).
const NAME: &str = "warm (current plan)";

/// A warm replan from `p` (of SEE `p_see_bits_per_joule`), within `base.max_iterations` on
/// the mission's grid: the warm run there and, beside it on another thread, the same plan
/// carried to the coarse grid ([`multilevel::restrict`]) for [`COARSE_ITERATIONS`], brought
/// back and finished with what is left of the cap (coarse iterations counted by their share of slots). The better is
/// kept (ties to the warm run), and the coarse run only if it ends at or above `p`: it
/// starts below it, and a plan worse than the one in force is no replan. Only with the joint
/// step, a coarse grid that divides the mission and a cap that leaves the coarse run at
/// least one iteration on the mission's grid; plain Algorithm 1 keeps to its own grid.
pub(super) fn plan(
    ctx: &Context,
    p: &Plan,
    p_see_bits_per_joule: f64,
    base: &algorithm::RunOptions,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    let on_mission_grid = || {
        let st = Start {
            name: NAME.to_string(),
            iterate: Iterate::from_plan(p),
            step: base.step,
        };
        // A warm start is near an optimum, as a multilevel fine run is.
        run_starts(ctx, vec![st], &near_optimum(base), "", obs)
    };
    let coarse = (base.step == Step5::Joint)
        .then(|| multilevel::factor(ctx.scenario, &ctx.mission))
        .flatten()
        .and_then(|f| {
            let share = COARSE_ITERATIONS.div_ceil(f as u32);
            let fine = base.max_iterations.checked_sub(share).filter(|&k| k >= 1)?;
            Some((f, fine))
        });
    let Some((f, fine_iterations)) = coarse else {
        return on_mission_grid();
    };
    let (plain, coarse) = rayon::join(on_mission_grid, || {
        via_coarse_grid(ctx, p, f, fine_iterations, base, obs)
    });
    let start_see = p_see_bits_per_joule;
    let coarse = coarse.and_then(|c| {
        if c.run.see_bits_per_joule >= start_see {
            Ok(c)
        } else {
            Err(PlanError::NoValidPlan(format!(
                "the run through the coarse grid ended at {:.1} bit/J, below the plan it \
                 started from ({start_see:.1} bit/J)",
                c.run.see_bits_per_joule
            )))
        }
    });
    best_of(vec![
        (NAME.to_string(), plain),
        (format!("{NAME} on the coarse grid"), coarse),
    ])
}

/// The coarse run of [`plan`]: `p` on the grid of `f` slots per slot for
/// [`COARSE_ITERATIONS`], then `fine_iterations` on the mission's grid. Its work is both
/// runs'.
fn via_coarse_grid(
    ctx: &Context,
    p: &Plan,
    f: usize,
    fine_iterations: u32,
    base: &algorithm::RunOptions,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    let (cs, cm) = multilevel::coarsen(ctx.scenario, &ctx.mission, f);
    let cctx = Context::new(&cs, cm);
    let st = Start {
        name: NAME.to_string(),
        iterate: multilevel::restrict(&cctx, &Iterate::from_plan(p), f, obs)?,
        step: Step5::Joint,
    };
    // As a cold plan's coarse climb: exact cones and the coarse runs' looser tolerance.
    let cbase = algorithm::RunOptions {
        max_iterations: COARSE_ITERATIONS,
        tolerance: base.tolerance * COARSE_TOLERANCE_FACTOR,
        ..base.clone()
    };
    let level = format!("{} s slots", cs.slot_s);
    let climbed = run_starts(&cctx, vec![st], &cbase, &level, obs)?;
    let fbase = algorithm::RunOptions {
        max_iterations: fine_iterations,
        ..fine_options(base)
    };
    let done = finish_on_mission_grid(ctx, f, &climbed, &fbase, obs)?;
    Ok(Finished {
        slot_iterations: climbed.slot_iterations + done.slot_iterations,
        ..done
    })
}
