//! The paper's Algorithm 1 and its two benchmarks.
//!
//! - [`Design::Proposed`]: scheduling (P1.1), power (P1.2.2) and trajectory (P1.3.2) in
//!   turn from the double-circular start (and, with `multi_start`, a 2-lap double circle and
//!   straight flight), the best converged plan kept; a cold plan with no secrecy from them
//!   is planned again from a flight towards S and D.
//! - [`Design::Dcf`] ("DCF/wo"): the double-circular trajectory (1 lap per circle, made
//!   kinematically feasible) kept fixed; scheduling and powers optimised.
//! - [`Design::Sf`] ("SF/w"): straight flight q0 -> qF at constant speed; scheduling and
//!   powers optimised.
//!
//! The planner is pure and deterministic: no clock, no I/O. Independent runs (starts, grid
//! levels) may proceed on several threads; the result never depends on their order.

mod algorithm;
mod causality;
mod cones;
mod context;
mod cores;
mod initial;
mod joint;
mod kinematics;
mod mission;
mod multilevel;
pub mod observe;
mod power;
mod ranking;
mod repair;
mod schedule;
mod trajectory;
mod warm;

use std::fmt;
use std::str::FromStr;

use thiserror::Error;

pub use algorithm::{Blocks, Step5};
use cones::Cones;
pub use context::{Iterate, Trajectory};
pub use mission::{Mission, Units};
pub use observe::{Observer, Silent};
pub use ranking::RANKED_AFTER_ITERATIONS;

use crate::conic::ConicError;
use crate::model::{evaluate, validate::validate_with, Evaluation, Plan, Scenario};
use context::{Context, Propulsion};
use cores::{Cores, Held};

/// Which design to plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Design {
    /// Joint scheduling, power and trajectory (Algorithm 1).
    Proposed,
    /// Double-circular flight, fixed ("DCF/wo").
    Dcf,
    /// Straight flight with optimised resources ("SF/w").
    Sf,
}

impl Design {
    /// Name as used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Design::Proposed => "proposed",
            Design::Dcf => "dcf",
            Design::Sf => "sf",
        }
    }
}

impl fmt::Display for Design {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Design {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "proposed" => Ok(Design::Proposed),
            "dcf" => Ok(Design::Dcf),
            "sf" => Ok(Design::Sf),
            other => Err(format!(
                "unknown design '{other}': expected proposed, dcf or sf"
            )),
        }
    }
}

/// Why no plan could be made.
#[derive(Debug, Error)]
pub enum PlanError {
    /// A subproblem solve failed where no fallback exists.
    #[error("{step}: {source}")]
    Solver {
        step: &'static str,
        #[source]
        source: ConicError,
    },
    /// No start produced a plan that passes validation.
    #[error("no valid plan: {0}")]
    NoValidPlan(String),
}

/// A finished plan with its figures.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOutcome {
    pub design: Design,
    pub plan: Plan,
    pub evaluation: Evaluation,
    /// Outer iterations of the run that produced the plan (on the mission's grid; for a warm
    /// replan through the coarse grid, those after it).
    pub iterations: u32,
    /// The work behind the plan in outer iterations on the mission's grid: iterations times
    /// slots over N, summed along the longest path of runs one after the other (of the
    /// climbs that ran side by side, each with its fine run, an outranked one's up to its
    /// rank, the longest). A coarse iteration costs about its share of slots, so solve time
    /// over this estimates one iteration on the mission's grid, which is what a warm replan's
    /// cap counts (an under-estimate where a warm replan's run through the coarse grid ends
    /// later than its warm run: its ten exact-cone coarse iterations cost more than their
    /// share). It does not depend on the threads' timing.
    pub equivalent_iterations: f64,
    /// SEE (bit/J) after each outer iteration of that run.
    pub history: Vec<f64>,
    /// Whether that run stopped at the tolerance (not at its cap or on request).
    pub converged: bool,
    /// SEE (bit/J) of what the plan improved on: the warm plan for a warm replan (a run
    /// through the coarse grid starts lower than it), else the start of that run.
    pub start_see_bits_per_joule: f64,
    /// Which start the plan came from.
    pub start: String,
}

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

/// A start of one run: its name, the iterate and the trajectory step it uses.
struct Start {
    name: String,
    iterate: Iterate,
    step: Step5,
}

/// A finished run.
struct Finished {
    name: String,
    run: algorithm::RunResult,
    /// Outer iterations times slots along the longest chain of runs that led here.
    slot_iterations: f64,
}

/// Runs every start (in parallel on the caller's thread pool; a single one on the calling
/// thread), keeping the best finite result; ties go to the earlier start, so the choice
/// never depends on which thread finished first.
fn run_starts(
    ctx: &Context,
    starts: Vec<Start>,
    base: &algorithm::RunOptions,
    level: &str,
    obs: &dyn Observer,
) -> Result<Finished, PlanError> {
    run_starts_on(ctx, starts, base, level, obs, true)
}

/// As [`run_starts`], one start after the other on the calling thread unless `in_parallel`.
fn run_starts_on(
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
fn best_of(results: Vec<(String, Result<Finished, PlanError>)>) -> Result<Finished, PlanError> {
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
            Err(e) => errors.push(format!("{name}: {e}")),
        }
    }
    best.map(|b| Finished {
        slot_iterations,
        ..b
    })
    .ok_or_else(|| PlanError::NoValidPlan(errors.join("; ")))
}

/// Coarse runs stop when an outer iteration gains less than this times `tolerance`.
const COARSE_TOLERANCE_FACTOR: f64 = 10.0;
/// Gap tolerance of the fine grid's first solves after a coarse start.
const FINE_GAP_START: f64 = 1e-6;
/// Power steps per outer iteration on the fine grid after a coarse start, until the run
/// first stalls (where its solves tighten to the final gap). Its joint step moves the powers
/// too, exactly in the D link, so a second power step gained little while the run climbs and
/// cost 9-20 % of the time. But one power step can leave a run at a stall where it still
/// climbs with two (T = 450 s: at 16.05 kbit/J, then on to 16.20), so from its first stall
/// the run takes [`algorithm::POWER_STEPS`] and converges only on a stall with them
/// (`docs/DESIGN.md`, multilevel start).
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
/// tolerance (`docs/DESIGN.md`, solver accuracy). Plain Algorithm 1 keeps its own.
fn near_optimum(base: &algorithm::RunOptions) -> algorithm::RunOptions {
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
fn fine_options(base: &algorithm::RunOptions) -> algorithm::RunOptions {
    algorithm::RunOptions {
        gap_start: FINE_GAP_START,
        ..near_optimum(base)
    }
}

/// Outer iterations of the paper's trajectory step (P1.3.2) before the joint step takes over,
/// in the coarse model that starts with it: long enough to settle in the basin the paper's
/// step leads to (`docs/DESIGN.md`, multilevel start).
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
/// cost about twice the others'). `docs/DESIGN.md`, multilevel start.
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
fn coarse_models(multi_start: bool) -> usize {
    if multi_start {
        COARSE_MODELS.len()
    } else {
        3
    }
}

/// The multilevel start (module `multilevel`): for each coarse model, every start runs on the
/// grid with `f` fine slots per slot; each model's best is carried to the mission's grid and
/// finished there, the best of those to the end.
fn multilevel_plan(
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
    // replans, the anytime legs and the coarse runs drop it (`docs/DESIGN.md`, momentum).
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
fn multilevel_runs(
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
/// T = 100 and 300 s (`docs/DESIGN.md`, multilevel start). The anytime coarse leg's restart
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
fn finish_on_mission_grid(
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
            // (`docs/DESIGN.md`, momentum).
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

/// Which starts a plan runs from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum StartSet {
    /// The design's own: the double circle (with `multi_start`, also two laps and straight).
    Usual,
    /// The flight over the ground nodes (`initial::visit_waypoints`): the second try of a
    /// plan of the proposed design whose usual starts end with no secrecy at all.
    Visit,
}

/// The starts of `set` on `ctx`'s grid, each with `step`.
fn starts_with_step(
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

/// How a run of `design` proceeds on the mission's grid: the blocks it optimises, the step
/// the scenario asks for (`joint_step`), its tolerance and cap.
fn run_options(s: &Scenario, design: Design) -> algorithm::RunOptions {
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
        // The default design's solves skip Clarabel's iterative refinement (`docs/DESIGN.md`,
        // solver accuracy); plain Algorithm 1 and the fixed-trajectory designs, the baselines
        // it is measured against, keep it.
        kkt_refinement: !(design == Design::Proposed && s.joint_step),
        // Only runs that start near an optimum loosen the residuals with the gap
        // ([`near_optimum`]); the coarse climbs decide the basin and keep 1e-8.
        residuals_at_gap: false,
        name: String::new(),
    }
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
