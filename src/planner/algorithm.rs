//! Algorithm 1: scheduling (P1.1), power (P1.2.2) and trajectory (P1.3.2) in turn, each
//! step accepted only if the model's SEE of the repaired, valid plan does not drop.

use super::context::{Context, Iterate, Links};
use super::repair::{cap_to_floor, repair};
use super::{joint, power, schedule, trajectory, PlanError};
use crate::conic::{Solver, SolverSettings};
use crate::model::{evaluate, validate::validate_with};

/// Power SCA steps per outer iteration (the tail of plain Algorithm 1 is power-bound).
const POWER_STEPS: usize = 4;

/// What to optimise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Blocks {
    pub schedule: bool,
    pub power: bool,
    pub trajectory: bool,
}

/// Result of one run of the alternating algorithm.
#[derive(Debug, Clone)]
pub struct RunResult {
    pub iterate: Iterate,
    pub see_bits_per_joule: f64,
    /// SEE after each outer iteration (entry 0: the initial point).
    pub history: Vec<f64>,
    /// Outer iterations run.
    pub iterations: u32,
}

/// The three persistent solvers, one sparsity pattern each.
pub struct Solvers {
    pub schedule: Solver,
    pub power: Solver,
    pub trajectory: Solver,
    pub joint: Solver,
}

impl Solvers {
    pub fn new() -> Self {
        let lp = SolverSettings::default();
        let tol: f64 = std::env::var("RP_TOL").ok().and_then(|x| x.parse().ok()).unwrap_or(1e-7);
        let conic = SolverSettings { tol_gap_abs: tol, tol_gap_rel: tol, tol_feas: 1e-8, verbose: std::env::var_os("RP_VERBOSE").is_some(), ..SolverSettings::default() };
        Solvers {
            schedule: Solver::new(lp),
            power: Solver::new(conic.clone()),
            trajectory: Solver::new(conic.clone()),
            joint: Solver::new(conic),
        }
    }
}

impl Default for Solvers {
    fn default() -> Self {
        Self::new()
    }
}

/// SEE of an iterate if its plan passes validation, else `None`.
pub fn score(ctx: &Context, it: &Iterate) -> Option<f64> {
    let plan = it.to_plan(ctx);
    let final_v = ctx.mission.final_velocity_mps;
    if !validate_with(ctx.scenario, &plan, final_v).is_empty() {
        return None;
    }
    let see = evaluate(ctx.scenario, &plan).see_bits_per_joule;
    see.is_finite().then_some(see)
}

/// Relay (and source) powers offered to the scheduling LP: a slot whose link is idle is
/// priced at the mean power of the slots that use it, so the LP can switch it.
fn offered(p: &[f64], budget_w: f64) -> Vec<f64> {
    let used: Vec<f64> = p.iter().copied().filter(|&x| x > 1e-12).collect();
    let typical = if used.is_empty() { budget_w } else { used.iter().sum::<f64>() / used.len() as f64 };
    p.iter().map(|&x| if x > 1e-12 { x } else { typical }).collect()
}

pub(super) fn se_rates(ctx: &Context, ps_w: &[f64]) -> Vec<f64> {
    ps_w.iter()
        .map(|&p| {
            (0..ctx.k())
                .map(|k| crate::model::channel::log2_1p(ctx.scenario.source_eavesdropper_snr_per_w(k) * p))
                .fold(0.0, f64::max)
        })
        .collect()
}

/// Schedule then power for a fixed trajectory; returns the candidate (repaired).
fn schedule_and_power(
    ctx: &Context,
    sol: &mut Solvers,
    cur: &Iterate,
    blocks: Blocks,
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
        let relaxed = schedule::solve(&mut sol.schedule, ctx, &links)
            .map_err(|e| PlanError::Solver { step: "schedule (P1.1)", source: e })?;
        cand.lambda = schedule::round(&relaxed, s.subslots);
    }
    if blocks.power {
        let lambda = cand.lambda.clone();
        let mut inp = power::PowerInput::at(ctx, cur);
        inp.lambda = &lambda;
        let mut last = f64::NEG_INFINITY;
        for _ in 0..POWER_STEPS {
            let (ps, pr, obj) = power::step(&mut sol.power, ctx, &inp)
                .map_err(|e| PlanError::Solver { step: "power (P1.2.2)", source: e })?;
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
    repair(ctx, &mut cand);
    Ok(cand)
}

/// Runs Algorithm 1 (or the blocks asked for) from `start` until the relative SEE gain of an
/// outer iteration is below `tolerance` or `max_iterations` is reached.
pub fn run(ctx: &Context, start: Iterate, blocks: Blocks) -> Result<RunResult, PlanError> {
    let s = ctx.scenario;
    let mut sol = Solvers::new();
    let mut cur = start;
    repair(ctx, &mut cur);
    let mut see = score(ctx, &cur).unwrap_or(f64::NEG_INFINITY);
    let mut history = vec![see];
    let mut iterations = 0;
    while iterations < s.max_iterations {
        iterations += 1;
        let before = see;
        // Steps 3-4: scheduling and power.
        let t0 = std::time::Instant::now();
        let mode = std::env::var("RP_MODE").unwrap_or_else(|_| "both".into());
        let blocks_sp = if mode == "joint" && blocks.trajectory { Blocks { power: false, ..blocks } } else { blocks };
        if blocks_sp.schedule || blocks_sp.power {
            let cand = schedule_and_power(ctx, &mut sol, &cur, blocks_sp)?;
            match score(ctx, &cand) {
                Some(v) if v > see => {
                    cur = cand;
                    see = v;
                }
                _ if blocks_sp.schedule && blocks_sp.power => {
                    // The new schedule did not pay: improve the powers for the old one.
                    let only_power = Blocks { schedule: false, ..blocks };
                    let cand = schedule_and_power(ctx, &mut sol, &cur, only_power)?;
                    if let Some(v) = score(ctx, &cand) {
                        if v > see {
                            cur = cand;
                            see = v;
                        }
                    }
                }
                _ => {}
            }
        }
        let t1 = std::time::Instant::now();
        // Step 5: trajectory, one Dinkelbach step at mu = current SEE.
        if blocks.trajectory && see.is_finite() && mode != "joint" && mode != "jp" {
            let mu = see * ctx.units.power_w / s.bandwidth_hz;
            let se = se_rates(ctx, &cur.ps_w);
            match trajectory::step(&mut sol.trajectory, ctx, &cur, &se, mu) {
                Ok(step) => {
                    let mut capped = Iterate { traj: step.traj.clone(), ..cur.clone() };
                    cap_to_floor(ctx, &mut capped, &step.rd_floor);
                    repair(ctx, &mut capped);
                    let mut kept = Iterate { traj: step.traj, ..cur.clone() };
                    repair(ctx, &mut kept);
                    for cand in [capped, kept] {
                        if let Some(v) = score(ctx, &cand) {
                            if v > see {
                                cur = cand;
                                see = v;
                            }
                        }
                    }
                }
                // A failed trajectory solve keeps the current iterate (the others still run).
                Err(e) if iterations > 1 => {
                    let _ = e;
                }
                Err(e) => return Err(PlanError::Solver { step: "trajectory (P1.3.2)", source: e }),
            }
        }
        if blocks.trajectory && see.is_finite() && mode != "paper" {
            let mu = see * ctx.units.power_w / s.bandwidth_hz;
            if let Ok(step) = joint::step(&mut sol.joint, ctx, &cur, mu) {
                let mut capped = Iterate { traj: step.traj.clone(), ps_w: step.ps_w.clone(), pr_w: step.pr_w.clone(), lambda: cur.lambda.clone() };
                cap_to_floor(ctx, &mut capped, &step.rd_floor);
                repair(ctx, &mut capped);
                let mut kept = Iterate { traj: step.traj, ps_w: step.ps_w, pr_w: step.pr_w, lambda: cur.lambda.clone() };
                repair(ctx, &mut kept);
                for cand in [capped, kept] {
                    if let Some(v) = score(ctx, &cand) {
                        if v > see {
                            cur = cand;
                            see = v;
                        }
                    }
                }
            }
        }
        if std::env::var_os("RP_DEBUG").is_some() { eprintln!("it {iterations} sp {:.3}s traj {:.3}s see {:.2}", (t1-t0).as_secs_f64(), t1.elapsed().as_secs_f64(), see/1e3); }
        history.push(see);
        let gain = (see - before) / before.abs().max(1e-300);
        if before.is_finite() && gain < s.tolerance {
            break;
        }
    }
    Ok(RunResult { iterate: cur, see_bits_per_joule: see, history, iterations })
}
