//! The multilevel plan's climbs: each coarse model climbs from every start on the coarse
//! grid on its own thread, is carried to the mission's grid and finished there, and the
//! best ranked is finished to the end (modules `multilevel`, `ranking`, `cores`).

use super::algorithm::{self, Step5};
use super::context::{Context, Iterate, Propulsion};
use super::cores::{Cores, Held};
use super::mission::Mission;
use super::observe::Observer;
use super::starts::{
    fine_options, run_starts, run_starts_on, starts_with_step, Finished, Start, StartSet,
    COARSE_TOLERANCE_FACTOR,
};
use super::{multilevel, ranking, Design, PlanError};
use crate::model::Scenario;

/// Outer iterations of the paper's trajectory step (P1.3.2) before the joint step takes over,
/// in the coarse model that starts with it: long enough to settle in the basin the paper's
/// step leads to (`docs/planner.md`, multilevel start).
const PAPER_FIRST_ITERATIONS: u32 = 40;

/// The coarse models a multilevel plan explores, each climbing on its own thread while a
/// core is free, finished on the mission's grid and ranked there (module `ranking`). The
/// default's three: two pay propulsion at each coarse slot's first velocity, which misjudges
/// the speed dips of turns yet often finds the better basin; one of them climbs with the
/// joint step from the start, the other with the paper's step first (powers held while the
/// trajectory moves, which often leads to another basin), then the joint step. The third
/// climbs as the paper-step-first one does, with propulsion by the two-point rule over each
/// coarse slot's fine slots, which charges the dips nearly as the mission's grid does and
/// finds basins the first velocity misses (the random scenario r43: 22.47 kbit/J against
/// 21.58). It is second in the list so that on two cores it climbs beside the first, not
/// after both. With `multi_start`, the option that trades time for quality, a fourth sums
/// propulsion over the fine slots (exact energy, lossless transfer; its coarse iterations
/// cost about twice the others'). `docs/planner.md`, multilevel start.
const COARSE_MODELS: [CoarseModel; 4] = [
    (
        "coarse energy",
        |_| Propulsion::first_velocity(),
        Step5::Joint,
    ),
    (
        "two-point energy, paper step first",
        Propulsion::gauss_two_point,
        Step5::PaperThenJoint(PAPER_FIRST_ITERATIONS),
    ),
    (
        "coarse energy, paper step first",
        |_| Propulsion::first_velocity(),
        Step5::PaperThenJoint(PAPER_FIRST_ITERATIONS),
    ),
    ("fine energy", Propulsion::fine_slots, Step5::Joint),
];

/// A coarse model: its name, its propulsion rule on a coarse grid of `f` fine slots per slot,
/// and the step it climbs with.
type CoarseModel = (&'static str, fn(usize) -> Propulsion, Step5);

/// How many of [`COARSE_MODELS`] a multilevel plan explores.
pub(super) fn coarse_models(multi_start: bool) -> usize {
    if multi_start {
        COARSE_MODELS.len()
    } else {
        3
    }
}

/// The multilevel start (module `multilevel`): for each coarse model, every start runs on the
/// grid with `f` fine slots per slot; each model's best is carried to the mission's grid and
/// finished there, the best of those to the end.
pub(super) fn multilevel_plan(
    ctx: &Context,
    f: usize,
    design: Design,
    set: StartSet,
    base: &algorithm::RunOptions,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    // The fine grid finishes the job: the coarse runs stop at a looser gain.
    let cbase = algorithm::RunOptions {
        tolerance: base.tolerance * COARSE_TOLERANCE_FACTOR,
        ..base.clone()
    };
    // A converged plan's fine runs keep the joint step's momentum across the schedule LP's
    // changes on the fine grid (T = 450 s: 166 outer iterations instead of 185). Warm
    // replans, the anytime legs and the coarse runs drop it (`docs/planner.md`, momentum).
    let fbase = algorithm::RunOptions {
        momentum_across_schedules: base.step == Step5::Joint,
        ..fine_options(base)
    };
    let n_models = coarse_models(ctx.scenario.multi_start);
    multilevel_runs(
        ctx,
        f,
        (design, set),
        (&cbase, &fbase),
        (n_models, RESTART_ITERATIONS),
        obs,
    )
}

/// The multilevel plan with the first `n_models` coarse models, each climbing on its own
/// thread as `cbase` says and then finished on the mission's grid as `fbase` says, on one of
/// as many cores as the caller's thread pool has threads (module `cores`). Only the best
/// climb is sure to be finished to the end: the one whose fine run ranks highest after a few
/// iterations, or at its end if it ends sooner (module `ranking`; ties to the earlier
/// model); the next one is finished should it fail. A finish that is only the transfer
/// (`fbase` with no iterations, the anytime quick plan) is ranked at its start.
pub(super) fn multilevel_runs(
    ctx: &Context,
    f: usize,
    (design, start_set): (Design, StartSet),
    (cbase, fbase): (&algorithm::RunOptions, &algorithm::RunOptions),
    (n_models, restart_iterations): (usize, u32),
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    let (cs, cm) = multilevel::coarsen(ctx.scenario, &ctx.mission, f);
    let coarse = Coarse {
        scenario: &cs,
        mission: &cm,
        factor: f,
        design,
        start_set,
        options: cbase,
        restart_iterations,
    };
    let models = &COARSE_MODELS[..n_models];
    // Each climb is finished on the mission's grid as soon as it has climbed, on its own
    // thread and on one of the plan's cores (as many as the caller's thread pool has
    // threads), until one of them outranks it. Once ranked, a fine run hands its core to a
    // climb yet to begin, and the best paused run goes on as soon as a core is free.
    let ranking = ranking::Ranking::new(n_models);
    let cores = Cores::new(rayon::current_num_threads(), n_models);
    let chain = |i: usize, model: CoarseModel| {
        let core = Held::begin(&cores, i);
        let chain = climb(&coarse, model, obs).map(|climbed| {
            let speculative = ranking::Speculative {
                inner: obs,
                ranking: &ranking,
                index: i,
                core: &core,
            };
            let fine = finish_on_mission_grid(ctx, f, &climbed, fbase, &speculative);
            ranking::Chain {
                climbed,
                fine,
                fine_slots: ctx.n(),
            }
        });
        // Ranked at its end, if not before (a failed climb or fine run last).
        let end = chain
            .as_ref()
            .ok()
            .and_then(|c| c.fine.as_ref().ok())
            .map_or(f64::NEG_INFINITY, |d| d.run.see_bits_per_joule);
        ranking.record(i, end);
        core.ranks_changed();
        (model.0, chain)
    };
    // (The climbs' threads inherit the calling thread's priority: the node lowers its
    // solve's thread, `docs/DESIGN.md`, anytime planning.)
    let chains: Vec<(&str, Result<ranking::Chain, PlanError>)> = std::thread::scope(|s| {
        let threads: Vec<_> = models
            .iter()
            .enumerate()
            .map(|(i, &model)| {
                // Named for `top -H` and debuggers (Linux keeps 15 bytes).
                let thread = std::thread::Builder::new()
                    .name(format!("climb {i}"))
                    .spawn_scoped(s, move || chain(i, model));
                if thread.is_err() {
                    // The climbs after it, and the ranks, do not wait for it.
                    ranking.record(i, f64::NEG_INFINITY);
                    cores.skip(i);
                }
                (model.0, thread)
            })
            .collect();
        threads
            .into_iter()
            .map(|(model, thread)| match thread {
                Ok(t) => t
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
                Err(e) => (
                    model,
                    Err(PlanError::NoValidPlan(format!(
                        "the climb's thread could not be started ({e})"
                    ))),
                ),
            })
            .collect()
    });
    ranking::best_finished(chains, &ranking, |climbed| {
        finish_on_mission_grid(ctx, f, climbed, fbase, obs)
    })
}

/// The coarse grid of a multilevel plan and how its runs go.
struct Coarse<'a> {
    scenario: &'a Scenario,
    mission: &'a Mission,
    factor: usize,
    design: Design,
    /// The starts every climb runs from.
    start_set: StartSet,
    options: &'a algorithm::RunOptions,
    /// Outer iterations of the restart of a converged climb; 0: no restart.
    restart_iterations: u32,
}

/// Outer iterations of a coarse restart, at most: a converged coarse climb is run again
/// once from its trajectory with even powers, and the better kept. It gains most in its first
/// few (T = 300 s: 16.48 kbit/J after 8, 16.51 after 15), and the mission's grid finishes the
/// job: with 8 instead of 15 the paper's scenario planned within 0.15 %, 10-27 % faster at
/// T = 100 and 300 s (`docs/planner.md`, multilevel start). The anytime coarse leg's restart
/// takes the same cap.
pub const RESTART_ITERATIONS: u32 = 8;

/// One coarse model's climb of a multilevel plan: every start on the coarse grid with
/// `model`, the best restarted once (if it converged) and the better of the two returned.
///
/// The restart keeps the converged trajectory and begins its powers and schedule afresh, as
/// a start does. A climb can end with slots whose powers are near zero: there the power step,
/// linearised at that point, and the trajectory, whose rates do not depend on its position
/// without power, both stand still. From even powers the same trajectory climbs past it
/// (T = 300 s, measured with 15 restart iterations: 15.95 to 16.52 kbit/J on the coarse grid,
/// 15.40 to 15.94 finished).
fn climb(
    coarse: &Coarse,
    (model, rule, step): CoarseModel,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    let f = coarse.factor;
    let cctx = Context::new(coarse.scenario, coarse.mission.clone()).with_propulsion(rule(f));
    let starts = starts_with_step(&cctx, coarse.design, coarse.start_set, step, obs)?;
    let level = format!("{} s slots, {model}", coarse.scenario.slot_s);
    // In turn: a climb's thread holds one of its plan's cores (module `cores`), and the
    // pool's threads are not its own.
    let climbed = run_starts_on(&cctx, starts, coarse.options, &level, obs, false)?;
    if !climbed.run.converged || coarse.restart_iterations == 0 {
        return Ok(climbed);
    }
    // The joint step from the first iteration: the paper's step, which holds the powers
    // while the trajectory moves, would leave the even powers where they are.
    let restart = Start {
        name: format!("restart of {}", climbed.name),
        iterate: Iterate::start(cctx.scenario, climbed.run.iterate.traj.clone()),
        step: Step5::Joint,
    };
    let capped = algorithm::RunOptions {
        max_iterations: coarse.options.max_iterations.min(coarse.restart_iterations),
        ..coarse.options.clone()
    };
    // (Named after the climb, which carries the level already.)
    Ok(match run_starts(&cctx, vec![restart], &capped, "", obs) {
        Ok(restarted) => {
            let slot_iterations = climbed.slot_iterations + restarted.slot_iterations;
            let better = if restarted.run.see_bits_per_joule > climbed.run.see_bits_per_joule {
                restarted
            } else {
                climbed
            };
            Finished {
                slot_iterations,
                ..better
            }
        }
        // A failed restart leaves the climb as it was (its iterations, unknown, are not
        // counted in the work).
        Err(_) => climbed,
    })
}

/// A climb on the grid with `f` fine slots per slot carried to the mission's grid (`ctx`) and
/// finished there with `fine`.
pub(super) fn finish_on_mission_grid(
    ctx: &Context,
    f: usize,
    climbed: &Finished,
    fine: &algorithm::RunOptions,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    let st = Start {
        name: format!("fine, from {}", climbed.name),
        iterate: multilevel::transfer(ctx, &climbed.run.iterate, f),
        step: fine.step,
    };
    run_starts(ctx, vec![st], fine, "", obs)
}
