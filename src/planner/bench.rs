//! Timing of the individual subproblem solves, for `relay_planner bench` (not used while
//! planning: the planner itself never reads a clock).

use std::time::Instant;

use super::algorithm::Solvers;
use super::context::{Context, Iterate, Links};
use super::mission::Mission;
use super::{initial, joint, power, schedule, trajectory, PlanError};
use crate::model::Scenario;

/// Wall times, s, of one cold solve each of (P1.1), (P1.2.2), (P1.3.2) and the joint step at
/// the double-circular start.
pub fn subproblem_times(s: &Scenario) -> Result<[f64; 4], PlanError> {
    let ctx = Context::new(s, Mission::from_scenario(s));
    let n = ctx.n();
    let traj = match initial::double_circular_waypoints(&ctx, 1) {
        Some(w) => initial::project(&ctx, &w, &super::Silent)?,
        None => initial::straight(&ctx),
    };
    let mut it = Iterate {
        traj,
        ps_w: vec![s.source_power_avg_w(); n],
        pr_w: vec![s.relay_power_avg_w(); n],
        lambda: vec![0.5; n],
    };
    let mut sol = Solvers::new();
    let err = |step| move |source| PlanError::Solver { step, source };
    let t0 = Instant::now();
    let links = Links::at(&ctx, &it.traj.q, &it.ps_w, &it.pr_w);
    it.lambda = schedule::round(
        &schedule::solve(&mut sol.schedule, &ctx, &links).map_err(err("schedule"))?,
        s.subslots,
    );
    let t1 = Instant::now();
    let inp = power::PowerInput::at(&ctx, &it);
    let (ps, pr, _) = power::step(&mut sol.power, &ctx, &inp).map_err(err("power"))?;
    it.ps_w = ps.iter().map(|p| p * ctx.units.source_w).collect();
    it.pr_w = pr.iter().map(|p| p * ctx.units.relay_w).collect();
    super::repair::repair(&ctx, &mut it);
    let t2 = Instant::now();
    let see = super::algorithm::score(&ctx, &it).unwrap_or(0.0);
    let mu = see * ctx.units.power_w / s.bandwidth_hz;
    let se = super::algorithm::se_rates(&ctx, &it.ps_w);
    trajectory::step(&mut sol.trajectory, &ctx, &it, &se, mu).map_err(err("trajectory"))?;
    let t3 = Instant::now();
    joint::step(&mut sol.joint, &ctx, &it, mu).map_err(err("joint"))?;
    let t4 = Instant::now();
    Ok([
        (t1 - t0).as_secs_f64(),
        (t2 - t1).as_secs_f64(),
        (t3 - t2).as_secs_f64(),
        (t4 - t3).as_secs_f64(),
    ])
}
