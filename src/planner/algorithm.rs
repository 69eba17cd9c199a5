//! Algorithm 1: scheduling (P1.1), power (P1.2.2) and trajectory (P1.3.2) in turn, each
//! step accepted only if the model's SEE of the repaired, valid plan does not drop.

use super::cones::Cones;
use super::context::{Context, Iterate, Links};
use super::observe::{Observer, Progress, Subproblem, Work};
use super::repair::{cap_to_floor, repair};
use super::{joint, power, schedule, trajectory, PlanError};
use crate::conic::{Solver, SolverSettings};
use crate::model::{evaluate, validate::validate_with};

/// Power SCA steps per outer iteration (the tail of plain Algorithm 1 is power-bound).
pub const POWER_STEPS: usize = 2;

/// What to optimise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Blocks {
    pub schedule: bool,
    pub power: bool,
    pub trajectory: bool,
}

/// Which trajectory step ends an outer iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step5 {
    /// The paper's (P1.3.2), powers held.
    Paper,
    /// The joint power-trajectory step.
    Joint,
    /// The paper's step for the first this many outer iterations, then the joint step.
    PaperThenJoint(u32),
}

impl Step5 {
    /// The step outer iteration `iteration` (from 1) takes: `Paper` or `Joint`.
    fn at(self, iteration: u32) -> Step5 {
        match self {
            Step5::PaperThenJoint(k) if iteration <= k => Step5::Paper,
            Step5::PaperThenJoint(_) => Step5::Joint,
            other => other,
        }
    }
}

/// How one run proceeds.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    pub blocks: Blocks,
    pub step: Step5,
    pub max_iterations: u32,
    /// Stop when an outer iteration gains less than this (relative), at the tightest gap and
    /// with `power_steps_to_converge` power steps.
    pub tolerance: f64,
    /// Gap tolerance of the first conic solves.
    pub gap_start: f64,
    /// Power SCA steps (P1.2.2) per outer iteration, at most, until the run first stalls.
    pub power_steps: usize,
    /// Power SCA steps per outer iteration once the run has stalled (gained less than
    /// `tolerance`), if more than `power_steps`: the run converges only on a stall with these.
    pub power_steps_to_converge: usize,
    /// Cones of the joint step (module `cones`).
    pub cones: Cones,
    /// Whether the joint step's momentum survives a change of schedule (see
    /// [`MOMENTUM_START`]).
    pub momentum_across_schedules: bool,
    /// Whether the power, trajectory and joint solves refine each KKT solve iteratively
    /// (see [`REFINEMENT_TOL`]); the schedule LP always does.
    pub kkt_refinement: bool,
    /// Whether the power, trajectory and joint solves stop at primal and dual residuals of
    /// their gap tolerance instead of [`FEAS_TOL`] (runs that start near an optimum; the
    /// schedule LP never does).
    pub residuals_at_gap: bool,
    /// Name of the run in progress reports.
    pub name: String,
}

/// After this many consecutive rejected schedules the LP is tried only every
/// [`SCHEDULE_RETRY`] iterations: a rejected schedule leaves the iterate exactly as the
/// power step for the old schedule does, so skipping it changes nothing but the time.
const SCHEDULE_REJECTIONS: u32 = 3;
const SCHEDULE_RETRY: u32 = 5;

/// Momentum of the joint step: after an accepted plain step the next one is linearised at
/// `cur + beta (cur - previous)` with beta = MOMENTUM_START, doubled after each accepted
/// step up to MOMENTUM_MAX. The SCA tail converges linearly (each gain about 0.87 of the
/// last at T = 100 s), along a steady direction; linearising ahead of it takes longer
/// steps. Every bound of the joint step is valid at any linearisation point, so the step
/// stays a safe candidate, judged like any other.
///
/// A new schedule drops the momentum on the coarse grid, where it changes whole 5 s slots
/// and the last move says little about the next; there, keeping it moved the paper's
/// scenario to other basins (T = 300 s 1.3 % higher, T = 450 s 1.1 % lower). Near an
/// optimum (`momentum_across_schedules`) the schedule LP's changes are small and the
/// momentum is kept across them.
const MOMENTUM_START: f64 = 1.0;
const MOMENTUM_MAX: f64 = 4.0;

/// Result of one run of the alternating algorithm.
#[derive(Debug, Clone)]
pub struct RunResult {
    pub iterate: Iterate,
    pub see_bits_per_joule: f64,
    /// SEE after each outer iteration (entry 0: the initial point).
    pub history: Vec<f64>,
    /// Outer iterations run.
    pub iterations: u32,
    /// Whether the run stopped at the tolerance (not at its cap or on request).
    pub converged: bool,
}

/// The three persistent solvers, one sparsity pattern each.
pub struct Solvers {
    pub schedule: Solver,
    pub power: Solver,
    pub trajectory: Solver,
    pub joint: Solver,
    accuracy: Accuracy,
}

/// Duality-gap tolerance of the first conic solves; every step is judged by the model
/// afterwards, so early steps need little accuracy.
pub const GAP_TOL_START: f64 = 1e-4;
/// Tightest gap tolerance: reached before convergence is declared.
pub(super) const GAP_TOL_END: f64 = 1e-8;

/// Iterative-refinement tolerances of the solves that refine (`RunOptions::kkt_refinement`,
/// the schedule LP always): Clarabel's defaults (1e-13, 1e-12) spend more time refining than
/// factorising, and every step is validated afterwards.
const REFINEMENT_TOL: f64 = 1e-9;

/// Primal and dual residual tolerance of the solves (Clarabel's default), and the floor of
/// [`RunOptions::residuals_at_gap`]'s.
const FEAS_TOL: f64 = 1e-8;

/// How accurately the power, trajectory and joint subproblems are solved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accuracy {
    /// Clarabel's iterative refinement of each KKT solve ([`RunOptions::kkt_refinement`]).
    pub refinement: bool,
    /// Residuals of the gap tolerance, not [`FEAS_TOL`] ([`RunOptions::residuals_at_gap`]).
    pub residuals_at_gap: bool,
}

fn conic_settings(gap: f64, acc: Accuracy) -> SolverSettings {
    SolverSettings {
        refinement: acc.refinement,
        tol_gap_abs: gap,
        tol_gap_rel: gap,
        tol_feas: if acc.residuals_at_gap {
            gap.max(FEAS_TOL)
        } else {
            FEAS_TOL
        },
        refinement_reltol: REFINEMENT_TOL,
        refinement_abstol: REFINEMENT_TOL,
        ..SolverSettings::default()
    }
}

impl Solvers {
    /// Solvers whose conic subproblems start at gap tolerance `gap`, as accurate as
    /// `accuracy` says (the schedule LP always refines, to residuals of 1e-8).
    pub fn new(gap: f64, accuracy: Accuracy) -> Self {
        Solvers {
            schedule: Solver::new(SolverSettings {
                refinement_reltol: REFINEMENT_TOL,
                refinement_abstol: REFINEMENT_TOL,
                ..SolverSettings::default()
            }),
            power: Solver::new(conic_settings(gap, accuracy)),
            trajectory: Solver::new(conic_settings(gap, accuracy)),
            joint: Solver::new(conic_settings(gap, accuracy)),
            accuracy,
        }
    }

    /// Sets the gap tolerance of the three conic subproblems (their accuracy as it was).
    fn set_gap(&mut self, gap: f64) {
        for s in [&mut self.power, &mut self.trajectory, &mut self.joint] {
            s.set_settings(conic_settings(gap, self.accuracy));
        }
    }
}

/// [`score`], timed as evaluation work.
fn score_obs(ctx: &Context, it: &Iterate, obs: &dyn Observer) -> Option<f64> {
    obs.begin(Work::Evaluation);
    let v = score(ctx, it);
    obs.end(Work::Evaluation, None);
    v
}

/// Runs one subproblem step between the observer's begin and end, with its solve's cost.
fn observed<R>(
    obs: &dyn Observer,
    sp: Subproblem,
    solver: &mut Solver,
    f: impl FnOnce(&mut Solver) -> R,
) -> R {
    obs.begin(Work::Step(sp));
    let r = f(solver);
    obs.end(Work::Step(sp), solver.take_stats());
    r
}

/// SEE of an iterate if its plan passes validation, else `None`.
pub fn score(ctx: &Context, it: &Iterate) -> Option<f64> {
    let plan = it.to_plan(ctx);
    let final_v = ctx.mission.final_velocity_mps;
    if !validate_with(ctx.scenario, &plan, final_v).is_empty() {
        return None;
    }
    let see = if !ctx.propulsion.is_first_velocity() {
        // A stall between the coarse boundaries (infinite power) is no valid plan.
        let energy = super::multilevel::held_energy_j(ctx, it);
        if !(energy.is_finite() && energy > 0.0) {
            return None;
        }
        evaluate(ctx.scenario, &plan).secrecy_bits / energy
    } else {
        evaluate(ctx.scenario, &plan).see_bits_per_joule
    };
    see.is_finite().then_some(see)
}

/// Relay (and source) powers offered to the scheduling LP: a slot whose link is idle is
/// priced at the mean power of the slots that use it, so the LP can switch it.
fn offered(p: &[f64], budget_w: f64) -> Vec<f64> {
    let used: Vec<f64> = p.iter().copied().filter(|&x| x > 1e-12).collect();
    let typical = if used.is_empty() {
        budget_w
    } else {
        used.iter().sum::<f64>() / used.len() as f64
    };
    p.iter()
        .map(|&x| if x > 1e-12 { x } else { typical })
        .collect()
}

/// Worst-case S -> E rate per slot at powers `ps_w`, bit/s/Hz.
pub(super) fn se_rates(ctx: &Context, ps_w: &[f64]) -> Vec<f64> {
    ps_w.iter()
        .map(|&p| ctx.se_rate(p / ctx.units.source_w))
        .collect()
}

/// Schedule then power for a fixed trajectory; returns the candidate (repaired).
fn schedule_and_power(
    ctx: &Context,
    sol: &mut Solvers,
    cur: &Iterate,
    (blocks, power_steps): (Blocks, usize),
    obs: &dyn Observer,
) -> Result<Iterate, PlanError> {
    let s = ctx.scenario;
    let u = ctx.units;
    let mut cand = cur.clone();
    if blocks.schedule {
        let links = Links::at(
            ctx,
            &cur.traj.q,
            &offered(&cur.ps_w, s.source_power_avg_w()),
            &offered(&cur.pr_w, s.relay_power_avg_w()),
        );
        let relaxed = observed(obs, Subproblem::Schedule, &mut sol.schedule, |sv| {
            schedule::solve(sv, ctx, &links)
        })
        .map_err(|e| PlanError::Solver {
            step: "schedule (P1.1)",
            source: e,
        })?;
        cand.lambda = schedule::round(&relaxed, s.subslots);
    }
    if blocks.power {
        let lambda = cand.lambda.clone();
        let mut inp = power::PowerInput::at(ctx, cur);
        inp.lambda = &lambda;
        let mut last = f64::NEG_INFINITY;
        for _ in 0..power_steps {
            let (ps, pr, obj) = observed(obs, Subproblem::Power, &mut sol.power, |sv| {
                power::step(sv, ctx, &inp)
            })
            .map_err(|e| PlanError::Solver {
                step: "power (P1.2.2)",
                source: e,
            })?;
            inp.ps = ps;
            inp.pr = pr;
            if (obj - last).abs() <= 1e-7 * obj.abs().max(1e-9) {
                break;
            }
            last = obj;
        }
        cand.ps_w = inp.ps.iter().map(|p| p * u.source_w).collect();
        cand.pr_w = inp.pr.iter().map(|p| p * u.relay_w).collect();
    }
    obs.begin(Work::Evaluation);
    repair(ctx, &mut cand);
    obs.end(Work::Evaluation, None);
    Ok(cand)
}

/// Replaces `cur` by the best candidate whose validated SEE beats `see`; true if one did.
fn accept_best(
    ctx: &Context,
    cur: &mut Iterate,
    see: &mut f64,
    candidates: Vec<Iterate>,
    obs: &dyn Observer,
) -> bool {
    let mut accepted = false;
    for cand in candidates {
        if let Some(v) = score_obs(ctx, &cand, obs) {
            if v > *see {
                *cur = cand;
                *see = v;
                accepted = true;
            }
        }
    }
    accepted
}

/// The two ways to attach a new trajectory's powers, both repaired: relay powers lowered so
/// the true UAV -> D rate equals the rate the step reserved (causality-safe by construction),
/// and the step's powers kept where causality allows (docs/planner.md, pitfalls).
fn reattach(ctx: &Context, moved: Iterate, rd_floor: &[f64], obs: &dyn Observer) -> Vec<Iterate> {
    obs.begin(Work::Evaluation);
    let mut capped = moved.clone();
    cap_to_floor(ctx, &mut capped, rd_floor);
    repair(ctx, &mut capped);
    let mut kept = moved;
    repair(ctx, &mut kept);
    obs.end(Work::Evaluation, None);
    vec![capped, kept]
}

/// The momentum's linearisation point after a move from `prev` to `cur`: none without
/// momentum (`beta` 0), nor across a change of schedule unless `across_schedules`.
fn ahead_of(cur: &Iterate, prev: &Iterate, beta: f64, across_schedules: bool) -> Option<Iterate> {
    (beta > 0.0 && (across_schedules || prev.lambda == cur.lambda))
        .then(|| extrapolated(cur, prev, beta))
}

/// `cur + beta (cur - prev)`, powers clamped at zero: a linearisation point ahead of the
/// iterate along its last move (the surrogates are valid bounds at any point).
fn extrapolated(cur: &Iterate, prev: &Iterate, beta: f64) -> Iterate {
    let v2 = |a: &[nalgebra::Vector2<f64>], b: &[nalgebra::Vector2<f64>]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| x + (x - y) * beta)
            .collect::<Vec<_>>()
    };
    let p = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x + (x - y) * beta).max(0.0))
            .collect::<Vec<_>>()
    };
    Iterate {
        traj: super::context::Trajectory {
            q: v2(&cur.traj.q, &prev.traj.q),
            v: v2(&cur.traj.v, &prev.traj.v),
            a: v2(&cur.traj.a, &prev.traj.a),
        },
        ps_w: p(&cur.ps_w, &prev.ps_w),
        pr_w: p(&cur.pr_w, &prev.pr_w),
        lambda: cur.lambda.clone(),
    }
}

/// Runs Algorithm 1 (or the blocks asked for) from `start` until the relative SEE gain of an
/// outer iteration is below the tolerance at the tightest solver accuracy and with every
/// power step, or the iteration cap is reached. The SEE never drops: every step is accepted
/// only if the model's SEE of the repaired, valid candidate is higher.
pub fn run(
    ctx: &Context,
    start: Iterate,
    opts: &RunOptions,
    obs: &dyn Observer,
) -> Result<RunResult, PlanError> {
    let s = ctx.scenario;
    let blocks = opts.blocks;
    let accuracy = Accuracy {
        refinement: opts.kkt_refinement,
        residuals_at_gap: opts.residuals_at_gap,
    };
    let mut sol = Solvers::new(opts.gap_start, accuracy);
    let mut cur = start;
    repair(ctx, &mut cur);
    let mut see = score_obs(ctx, &cur, obs).unwrap_or(f64::NEG_INFINITY);
    let mut history = vec![see];
    let report = |iteration: u32, see: f64| {
        obs.progress(&Progress {
            run: &opts.name,
            slots: ctx.n(),
            iteration,
            see_bits_per_joule: see,
        })
    };
    report(0, see);
    let mut iterations = 0;
    let mut gap = opts.gap_start.max(GAP_TOL_END);
    let mut power_steps = opts.power_steps;
    let mut rejected_schedules = 0u32;
    let mut beta = 0.0;
    let mut momentum_base: Option<Iterate> = None;
    let mut converged = false;
    while iterations < opts.max_iterations && !obs.stop_requested() {
        iterations += 1;
        let before = see;
        // Steps 3-4: scheduling (P1.1) and power (P1.2.2).
        if blocks.schedule || blocks.power {
            let try_schedule = blocks.schedule
                && (rejected_schedules < SCHEDULE_REJECTIONS || iterations % SCHEDULE_RETRY == 0);
            let first = Blocks {
                schedule: try_schedule,
                ..blocks
            };
            let cand = schedule_and_power(ctx, &mut sol, &cur, (first, power_steps), obs)?;
            let new_schedule = cand.lambda != cur.lambda;
            let improved = accept_best(ctx, &mut cur, &mut see, vec![cand], obs);
            if try_schedule {
                // Counted as rejected too: an LP that keeps the schedule changed nothing.
                if improved && new_schedule {
                    rejected_schedules = 0;
                } else {
                    rejected_schedules += 1;
                }
            }
            if !improved && new_schedule && blocks.power {
                // The new schedule did not pay: improve the powers for the old one.
                let only_power = Blocks {
                    schedule: false,
                    ..blocks
                };
                let cand = schedule_and_power(ctx, &mut sol, &cur, (only_power, power_steps), obs)?;
                accept_best(ctx, &mut cur, &mut see, vec![cand], obs);
            }
        }
        // Step 5: one Dinkelbach step at mu = current SEE, of (P1.3.2) or of the joint
        // power-trajectory problem that replaces it. A failed solve keeps the iterate.
        if blocks.trajectory && see.is_finite() {
            let mu = see * ctx.units.power_w / s.bandwidth_hz;
            match opts.step.at(iterations) {
                Step5::Joint => {
                    let base = cur.clone();
                    // Momentum: linearise ahead of the iterate along its last move while
                    // that pays; a rejected step drops it until a plain step is accepted.
                    let ahead = momentum_base.as_ref().and_then(|prev| {
                        ahead_of(&cur, prev, beta, opts.momentum_across_schedules)
                    });
                    let at = ahead.as_ref().unwrap_or(&base);
                    let r = observed(obs, Subproblem::Joint, &mut sol.joint, |sv| {
                        joint::step(sv, ctx, at, mu, opts.cones)
                    });
                    let accepted = r.is_ok_and(|step| {
                        let moved = Iterate {
                            traj: step.traj,
                            ps_w: step.ps_w,
                            pr_w: step.pr_w,
                            lambda: cur.lambda.clone(),
                        };
                        let cands = reattach(ctx, moved, &step.rd_floor, obs);
                        accept_best(ctx, &mut cur, &mut see, cands, obs)
                    });
                    beta = match (ahead.is_some(), accepted) {
                        (true, true) => (beta * 2.0).min(MOMENTUM_MAX),
                        (false, true) => MOMENTUM_START,
                        (_, false) => 0.0,
                    };
                    momentum_base = Some(base);
                }
                // (`at` never returns `PaperThenJoint`.)
                Step5::Paper | Step5::PaperThenJoint(_) => {
                    let se = se_rates(ctx, &cur.ps_w);
                    let r = observed(obs, Subproblem::Trajectory, &mut sol.trajectory, |sv| {
                        trajectory::step(sv, ctx, &cur, &se, mu)
                    });
                    if let Ok(step) = r {
                        let moved = Iterate {
                            traj: step.traj,
                            ..cur.clone()
                        };
                        let cands = reattach(ctx, moved, &step.rd_floor, obs);
                        accept_best(ctx, &mut cur, &mut see, cands, obs);
                    }
                }
            }
        }
        history.push(see);
        report(iterations, see);
        let gain = (see - before) / before.abs().max(1e-300);
        // The parameter's rule: an outer iteration gaining less than `tolerance`, whatever its
        // steps were (a skipped LP, a rejected extrapolation). Confirming every such stall
        // with a whole iteration was measured: about twice the time for at most 0.2 % more SEE.
        if before.is_finite() && gain < opts.tolerance {
            let more_power = power_steps < opts.power_steps_to_converge;
            if gap <= GAP_TOL_END && !more_power {
                converged = true;
                break;
            }
            // A stalled step may only be an inexact solve, or one power step per iteration
            // may have moved the powers too little: converge only at the tightest solver
            // accuracy with every power step.
            power_steps = power_steps.max(opts.power_steps_to_converge);
            if gap > GAP_TOL_END {
                gap = (gap * 1e-2).max(GAP_TOL_END);
                sol.set_gap(gap);
            }
        }
    }
    Ok(RunResult {
        iterate: cur,
        see_bits_per_joule: see,
        history,
        iterations,
        converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::context::Trajectory;
    use nalgebra::Vector2;

    fn iterate(x: f64, lambda: f64) -> Iterate {
        let p = Vector2::new(x, 0.0);
        Iterate {
            traj: Trajectory {
                q: vec![p; 3],
                v: vec![p; 3],
                a: vec![p; 2],
            },
            ps_w: vec![x; 2],
            pr_w: vec![x; 2],
            lambda: vec![lambda; 2],
        }
    }

    #[test]
    fn residuals_at_gap_follow_the_gap_down_to_1e_8_and_the_lp_keeps_1e_8() {
        let at_gap_accuracy = Accuracy {
            refinement: false,
            residuals_at_gap: true,
        };
        let fixed_accuracy = Accuracy {
            refinement: true,
            residuals_at_gap: false,
        };
        let mut at_gap = Solvers::new(GAP_TOL_START, at_gap_accuracy);
        let mut fixed = Solvers::new(GAP_TOL_START, fixed_accuracy);
        let joint = |sv: &Solvers| {
            let st = sv.joint.settings();
            (st.refinement, st.tol_gap_rel, st.tol_feas)
        };
        assert_eq!(joint(&at_gap), (false, GAP_TOL_START, GAP_TOL_START));
        assert_eq!(joint(&fixed), (true, GAP_TOL_START, FEAS_TOL));
        // Tightening the gap tightens the residuals with it, down to 1e-8, and keeps the
        // refinement as it was.
        at_gap.set_gap(1e-6);
        fixed.set_gap(1e-6);
        for sv in [&at_gap.power, &at_gap.trajectory, &at_gap.joint] {
            assert_eq!(
                (sv.settings().refinement, sv.settings().tol_feas),
                (false, 1e-6)
            );
        }
        assert_eq!(joint(&fixed), (true, 1e-6, FEAS_TOL));
        at_gap.set_gap(1e-10);
        assert_eq!(joint(&at_gap), (false, 1e-10, FEAS_TOL));
        let lp = at_gap.schedule.settings();
        assert_eq!((lp.refinement, lp.tol_feas), (true, FEAS_TOL));
    }

    #[test]
    fn momentum_crosses_a_schedule_change_only_when_asked() {
        let (prev, cur) = (iterate(1.0, 0.5), iterate(2.0, 0.5));
        let ahead = ahead_of(&cur, &prev, 2.0, false).expect("same schedule: momentum");
        assert_eq!(ahead.traj.q[0].x, 4.0);
        assert_eq!(ahead.ps_w, vec![4.0; 2]);
        assert_eq!(ahead.lambda, cur.lambda);
        assert!(
            ahead_of(&cur, &prev, 0.0, true).is_none(),
            "beta 0: no momentum"
        );
        let rescheduled = iterate(2.0, 0.25);
        assert!(ahead_of(&rescheduled, &prev, 2.0, false).is_none());
        let across = ahead_of(&rescheduled, &prev, 2.0, true).expect("kept across");
        assert_eq!(across.traj.q[0].x, 4.0);
        assert_eq!(
            across.lambda, rescheduled.lambda,
            "the new schedule is kept"
        );
    }
}
