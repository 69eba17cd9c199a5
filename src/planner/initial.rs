//! Initial trajectories: straight flight, the double circle (Section III-D; docs/planner.md,
//! correction 8) and the flight towards the ground nodes (the second start where the double
//! circle has no secrecy), made kinematically feasible by projection onto the motion
//! constraints.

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
    let dir = direction(q0, qf);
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
        on_circle(centre, (dir, normal), radius, phi)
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

/// The unit vector from `a` to `b`, or +x when they coincide.
fn direction(a: Vector2<f64>, b: Vector2<f64>) -> Vector2<f64> {
    let length = (b - a).norm();
    if length > 1e-9 {
        (b - a) / length
    } else {
        Vector2::new(1.0, 0.0)
    }
}

/// The point at angle `phi` of the circle of `radius_m` about `centre` that is entered along
/// `dir` at phi = 0, at `centre - normal * radius_m` (`normal`: `dir` turned left).
fn on_circle(
    centre: Vector2<f64>,
    (dir, normal): (Vector2<f64>, Vector2<f64>),
    radius_m: f64,
    phi: f64,
) -> Vector2<f64> {
    centre + (dir * phi.sin() - normal * phi.cos()) * radius_m
}

/// Waypoints of a start that flies over the ground nodes: q0 -> S -> D -> qF at the
/// minimum-power speed (faster if the horizon needs it, up to 0.95 V_max), the time to spare
/// spent in whole laps of a circle through S and one through D, each of at least the turn
/// radius v^2 / a_max. A loiter too short for that is one lap flown slower, as tight as a_max
/// allows, down to half the speed; shorter still, its slots lengthen the legs in proportion
/// to their lengths (a fixed wing cannot hover). A horizon too short to fly over both pulls
/// the two turning points from S and D towards their closest points on the segment q0 -> qF,
/// as little as it can. `None` when not even the route through those closest points can be
/// flown.
///
/// The double circle stays near q0 and qF. Where S and D are far from both, no slot of it
/// has a secure rate on either link; a secure rate is clipped at zero ([.]^+), so the SCA
/// steps see nothing to gain by moving and Algorithm 1 stays at zero secrecy.
pub fn visit_waypoints(ctx: &Context) -> Option<Vec<Vector2<f64>>> {
    let s = ctx.scenario;
    let n = ctx.n();
    let dt = s.slot_s;
    let q0 = ctx.mission.start_xy_m;
    let fastest_mps = s.v_max_mps * 0.95;
    // A slot of rounding per leg.
    let legs = visit_legs(ctx, fastest_mps * n.saturating_sub(3) as f64 * dt)?;
    let leg_m: Vec<f64> = legs.iter().map(|(a, b)| (b - a).norm()).collect();
    let total_m: f64 = leg_m.iter().sum();
    let needed_mps = total_m / (n.saturating_sub(3).max(1) as f64 * dt);
    let speed_mps = min_power_speed_mps(s).max(needed_mps).min(fastest_mps);
    let mut leg_slots: Vec<usize> = leg_m
        .iter()
        .map(|l| (l / (speed_mps * dt)).ceil() as usize)
        .collect();
    let flying: usize = leg_slots.iter().sum();
    if flying > n {
        return None;
    }
    let spare = n - flying;
    let lap_min_m = 2.0 * PI * speed_mps * speed_mps / s.a_max_mps2;
    let mut loiter = [spare / 2, spare - spare / 2];
    let mut laps = [0usize; 2];
    let mut lap_speed_mps = [speed_mps; 2];
    let mut unused = 0;
    for node in 0..2 {
        let m = loiter[node];
        // At least four slots a lap: a coarser polygon is no circle.
        let whole = ((speed_mps * m as f64 * dt / lap_min_m).floor() as usize).min(m / 4);
        // One lap of m slots at v turns at v^2 / r = 2 pi v / (m dt): a_max bounds v.
        let tight_mps = (s.a_max_mps2 * m as f64 * dt / (2.0 * PI)).min(speed_mps);
        if whole > 0 {
            laps[node] = whole;
        } else if m >= 4 && tight_mps >= 0.5 * speed_mps {
            laps[node] = 1;
            lap_speed_mps[node] = tight_mps;
        } else {
            unused += m;
            loiter[node] = 0;
        }
    }
    if unused > 0 && total_m > 0.0 {
        let mut given = 0;
        for (slots, l) in leg_slots.iter_mut().zip(&leg_m) {
            let extra = (unused as f64 * l / total_m).floor() as usize;
            *slots += extra;
            given += extra;
        }
        let longest = (0..3).fold(0, |k, i| if leg_m[i] > leg_m[k] { i } else { k });
        leg_slots[longest] += unused - given;
    } else if unused > 0 {
        // Nowhere to fly (q0, S, D and qF at one point): one lap over S, however tight.
        loiter[0] += unused;
        laps[0] = laps[0].max(1);
    }
    let mut p = Vec::with_capacity(n + 1);
    p.push(q0);
    for (leg, &(a, b)) in legs.iter().enumerate() {
        let m = leg_slots[leg];
        p.extend((1..=m).map(|j| a + (b - a) * (j as f64 / m as f64)));
        if leg < 2 && laps[leg] > 0 {
            let (m, laps) = (loiter[leg], laps[leg] as f64);
            let radius_m = lap_speed_mps[leg] * m as f64 * dt / (2.0 * PI * laps);
            // Entered along the leg, through the node at phi = 0 and once every lap.
            let dir = direction(a, b);
            let normal = Vector2::new(-dir.y, dir.x);
            let centre = b + normal * radius_m;
            p.extend((1..=m).map(|j| {
                let phi = 2.0 * PI * laps * j as f64 / m as f64;
                on_circle(centre, (dir, normal), radius_m, phi)
            }));
        }
    }
    // Always n + 1 (legs and loiters share out the n slots); `project` indexes every one.
    (p.len() == n + 1).then_some(p)
}

/// The legs q0 -> S -> D -> qF of [`visit_waypoints`], their turning points pulled from S and
/// D towards their closest points on q0 -> qF as little as keeps the route within
/// `flyable_m`; `None` when even the fully pulled route is longer.
fn visit_legs(ctx: &Context, flyable_m: f64) -> Option<[(Vector2<f64>, Vector2<f64>); 3]> {
    let s = ctx.scenario;
    let (q0, qf) = (ctx.mission.start_xy_m, ctx.mission.final_xy_m);
    let towards = |node: Vector2<f64>, alpha: f64| {
        if alpha >= 1.0 {
            return node;
        }
        let d = qf - q0;
        let t = if d.norm_squared() > 0.0 {
            ((node - q0).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let foot = q0 + d * t;
        foot + (node - foot) * alpha
    };
    let legs_at = |alpha: f64| {
        let (a, b) = (
            towards(s.source_xy_m, alpha),
            towards(s.destination_xy_m, alpha),
        );
        [(q0, a), (a, b), (b, qf)]
    };
    let length_m = |alpha: f64| -> f64 { legs_at(alpha).iter().map(|(a, b)| (b - a).norm()).sum() };
    if length_m(0.0) > flyable_m {
        return None;
    }
    if length_m(1.0) <= flyable_m {
        return Some(legs_at(1.0));
    }
    // The turning points are affine in alpha, so the length is convex in it, and within
    // reach at 0: bisect for the largest alpha in reach.
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if length_m(mid) <= flyable_m {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(legs_at(lo))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Scenario;
    use crate::planner::mission::Mission;

    fn far_nodes() -> Scenario {
        let mut s = Scenario::paper();
        s.horizon_s = 300.0;
        s.start_xy_m = Vector2::new(0.0, -900.0);
        s.final_xy_m = Vector2::new(200.0, -900.0);
        s.source_xy_m = Vector2::new(-600.0, 600.0);
        s.destination_xy_m = Vector2::new(600.0, 600.0);
        s
    }

    #[test]
    fn the_visit_flies_over_both_nodes_and_loiters_in_whole_laps() {
        let s = far_nodes();
        let ctx = Context::new(&s, Mission::from_scenario(&s));
        // 4.4 km at 30 m/s: about 147 s of flight, 76-77 s over each node, two laps of 180-185 m.
        let p = visit_waypoints(&ctx).expect("4.4 km in 300 s");
        assert_eq!(p.len(), ctx.n() + 1);
        assert_eq!(p[0], s.start_xy_m);
        assert!((p[ctx.n()] - s.final_xy_m).norm() < 1e-9);
        for w in p.windows(2) {
            assert!((w[1] - w[0]).norm() / s.slot_s <= s.v_max_mps, "{w:?}");
        }
        let turn_m = min_power_speed_mps(&s).powi(2) / s.a_max_mps2;
        for node in [s.source_xy_m, s.destination_xy_m] {
            // Over the node on arrival and after the last lap (after the first too, when a
            // lap is a whole number of slots).
            let over: Vec<usize> = (0..p.len())
                .filter(|&i| (p[i] - node).norm() < 1e-6)
                .collect();
            assert!((2..=3).contains(&over.len()), "over {node:?} at {over:?}");
            let diameter = p[over[0]..=over[over.len() - 1]]
                .iter()
                .map(|q| (q - node).norm())
                .fold(0.0, f64::max);
            assert!(diameter >= 2.0 * turn_m, "loiter diameter {diameter} m");
            assert!(
                diameter < 2.0 * turn_m * 1.1,
                "loiter diameter {diameter} m"
            );
        }
    }

    #[test]
    fn a_horizon_too_short_to_fly_over_both_pulls_the_visit_towards_the_segment() {
        let mut s = far_nodes();
        let fastest = 0.95 * s.v_max_mps;
        let closest = |p: &[Vector2<f64>], node: Vector2<f64>| {
            p.iter()
                .map(|q| (q - node).norm())
                .fold(f64::INFINITY, f64::min)
        };
        // 4.4 km at 0.95 V_max = 38 m/s takes 115 s: over both in 130 s, faster than the
        // minimum-power speed.
        s.horizon_s = 130.0;
        let ctx = Context::new(&s, Mission::from_scenario(&s));
        let p = visit_waypoints(&ctx).expect("over both");
        assert!(closest(&p, s.source_xy_m) < 1e-6);
        for w in p.windows(2) {
            assert!((w[1] - w[0]).norm() / s.slot_s <= fastest + 1e-9);
        }
        // In 100 s only part of the way (the segment q0 -> qF is 1.5 km from S).
        s.horizon_s = 100.0;
        let ctx = Context::new(&s, Mission::from_scenario(&s));
        let p = visit_waypoints(&ctx).expect("towards both");
        let (near_s, near_d) = (closest(&p, s.source_xy_m), closest(&p, s.destination_xy_m));
        assert!(near_s > 1.0 && near_s < 1000.0, "{near_s} m from S");
        assert!(near_d > 1.0 && near_d < 1000.0, "{near_d} m from D");
        assert_eq!(p.len(), ctx.n() + 1);
        assert!((p[ctx.n()] - s.final_xy_m).norm() < 1e-9);
        for w in p.windows(2) {
            assert!((w[1] - w[0]).norm() / s.slot_s <= fastest + 1e-9);
        }
        // Not even q0 -> qF (200 m) in 5 s.
        s.horizon_s = 5.0;
        let ctx = Context::new(&s, Mission::from_scenario(&s));
        assert!(visit_waypoints(&ctx).is_none());
    }

    #[test]
    fn degenerate_visits_are_flyable_and_never_hover() {
        let base = far_nodes();
        let at = |x: f64, y: f64| Vector2::new(x, y);
        let mut cases: Vec<(&str, Scenario)> = Vec::new();
        let mut case = |name, f: &dyn Fn(&mut Scenario)| {
            let mut s = base.clone();
            f(&mut s);
            cases.push((name, s));
        };
        case("q0 = qF", &|s| s.final_xy_m = s.start_xy_m);
        case("S = D", &|s| s.destination_xy_m = s.source_xy_m);
        case("S 50 m from D", &|s| {
            s.destination_xy_m = s.source_xy_m + at(50.0, 0.0)
        });
        case("S = q0", &|s| s.source_xy_m = s.start_xy_m);
        case("D = qF", &|s| s.destination_xy_m = s.final_xy_m);
        case("3 slots", &|s| s.horizon_s = 3.0);
        case("a_max 0.1", &|s| s.a_max_mps2 = 0.1);
        case("a_max 100", &|s| s.a_max_mps2 = 100.0);
        case("10 s slots, a_max 20", &|s| {
            s.slot_s = 10.0;
            s.a_max_mps2 = 20.0;
        });
        case("all at one point", &|s| {
            s.final_xy_m = s.start_xy_m;
            s.source_xy_m = s.start_xy_m;
            s.destination_xy_m = s.start_xy_m;
        });
        for (name, s) in &cases {
            let ctx = Context::new(s, Mission::from_scenario(s));
            let Some(p) = visit_waypoints(&ctx) else {
                assert_eq!(*name, "3 slots", "no visit");
                continue;
            };
            assert_eq!(p.len(), ctx.n() + 1, "{name}");
            assert_eq!(p[0], s.start_xy_m, "{name}");
            assert!((p[ctx.n()] - s.final_xy_m).norm() < 1e-9, "{name}");
            for w in p.windows(2) {
                assert!(w[0].x.is_finite() && w[0].y.is_finite(), "{name}");
                let v = (w[1] - w[0]).norm() / s.slot_s;
                assert!(v <= 0.95 * s.v_max_mps + 1e-9, "{name}: {v} m/s");
                assert!(v > 1.0, "{name}: {v} m/s, a hover");
            }
        }
    }
}
