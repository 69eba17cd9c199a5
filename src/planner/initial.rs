//! Initial trajectories: straight flight and the double circle (Section III-D, NOTES 8),
//! made kinematically feasible by projection onto the motion constraints.

use std::f64::consts::PI;

use nalgebra::Vector2;

use super::context::{Context, Trajectory};
use super::kinematics::Kinematics;
use super::observe::{Observer, Subproblem, Work};
use super::PlanError;
use crate::conic::{Affine, Model, Solver, SolverSettings};
use crate::model::energy::min_power_speed_mps;

/// Straight flight q0 -> qF at constant speed (exactly feasible when the speed is within
/// V_max and the mission leaves the velocities free).
pub fn straight(ctx: &Context) -> Trajectory {
    let n = ctx.n();
    let (q0, qf) = (ctx.mission.start_xy_m, ctx.mission.final_xy_m);
    let dt = ctx.scenario.slot_s;
    let v = (qf - q0) / (n as f64 * dt);
    Trajectory {
        q: (0..=n)
            .map(|i| q0 + (qf - q0) * (i as f64 / n as f64))
            .collect(),
        v: vec![v; n + 1],
        a: vec![Vector2::zeros(); n],
    }
}

/// Waypoints of the double-circular trajectory with `laps` laps per circle, flown at the
/// minimum-power speed (clamped to V_max): a circle through q0, the segment q0 -> qF, a
/// circle through qF. `None` when the horizon leaves too few slots for the circles.
pub fn double_circular_waypoints(ctx: &Context, laps: u32) -> Option<Vec<Vector2<f64>>> {
    let s = ctx.scenario;
    let n = ctx.n();
    let dt = s.slot_s;
    let (q0, qf) = (ctx.mission.start_xy_m, ctx.mission.final_xy_m);
    let speed = min_power_speed_mps(s).min(s.v_max_mps * 0.95);
    let length = (qf - q0).norm();
    let dir = if length > 1e-9 {
        (qf - q0) / length
    } else {
        Vector2::new(1.0, 0.0)
    };
    let normal = Vector2::new(-dir.y, dir.x);
    // N_s: the segment's slots, rounded to the parity of N so both circles get N_c slots.
    let mut ns = (length / (speed * dt)).round() as usize;
    if (n - ns.min(n)) % 2 == 1 {
        ns += 1;
    }
    if ns > n {
        return None;
    }
    let nc = (n - ns) / 2;
    if nc < 4 * laps as usize {
        return None;
    }
    let radius = speed * nc as f64 * dt / (2.0 * PI * laps as f64);
    let circle = |centre: Vector2<f64>, k: usize| {
        let phi = 2.0 * PI * laps as f64 * k as f64 / nc as f64;
        centre + (dir * phi.sin() - normal * phi.cos()) * radius
    };
    let (c1, c2) = (q0 + normal * radius, qf + normal * radius);
    let mut p = Vec::with_capacity(n + 1);
    for k in 0..=n {
        p.push(if k <= nc {
            circle(c1, k)
        } else if k <= nc + ns {
            q0 + (qf - q0) * ((k - nc) as f64 / ns.max(1) as f64)
        } else {
            circle(c2, k - nc - ns)
        });
    }
    Some(p)
}

/// The feasible trajectory closest to `waypoints` (sum of distances), subject to the
/// kinematics, limits and boundary conditions of (P1): a small SOCP.
pub fn project(
    ctx: &Context,
    waypoints: &[Vector2<f64>],
    obs: &dyn Observer,
) -> Result<Trajectory, PlanError> {
    let n = ctx.n();
    let u = ctx.units;
    let mut m = Model::new();
    let kin = Kinematics::add(&mut m, ctx);
    let mut cost = Affine::zero();
    for i in 0..=n {
        let t = m.var();
        let w = waypoints[i] / u.length_m;
        m.soc(
            t,
            vec![Affine::from(kin.qx[i]) - w.x, Affine::from(kin.qy[i]) - w.y],
        );
        cost.add_term(t, 1.0 / n as f64);
    }
    m.minimize(cost);
    let mut solver = Solver::new(SolverSettings::default());
    obs.begin(Work::Step(Subproblem::Initial));
    let sol = solver.solve(&m);
    obs.end(Work::Step(Subproblem::Initial), solver.take_stats());
    let sol = sol.map_err(|e| PlanError::Solver {
        step: "initial trajectory",
        source: e,
    })?;
    Ok(kin.read(&sol, ctx))
}
