//! The safe fallback: what the UAV flies when the plan in force breaks a limit that was just
//! lowered (a parameter set) and no replan meets it yet.
//!
//! It needs no solver, so it is ready at the next slot boundary: from the state there it
//! steers, at most `a_max_mps2`, toward the final point at the speed of least propulsion
//! power (capped below `v_max_mps`), then circles the final point at that speed. Both radios
//! are silent (zero power: nothing can leak and every budget holds). The speed falls to the
//! limit as fast as `a_max_mps2` allows and never rises above it afterwards: the update moves
//! v\[n\] straight toward a wanted velocity within the limit, and |v| is convex along that line.

use nalgebra::Vector2;

use crate::model::energy::min_power_speed_mps;
use crate::model::validate::{within_limit, Violation};
use crate::model::{Plan, Scenario};

/// The per-slot limits of `s` (speed, acceleration, peak powers) that `plan` breaks from its
/// slot `from` (0-based) on. Its state before that slot is given, not planned: speeds are
/// checked from the end of slot `from + 1`, and the final one, a boundary condition of a
/// replan, too (it must be within the limit as well).
pub fn limit_breaches_from(s: &Scenario, plan: &Plan, from: usize) -> Vec<Violation> {
    let mut out = Vec::new();
    // The tolerance `validate` allows.
    let over = |x: f64, limit: f64| !within_limit(x, limit);
    for (n, v) in plan.velocity_mps.iter().enumerate().skip(from + 1) {
        if over(v.norm(), s.v_max_mps) {
            out.push(Violation::Speed {
                n,
                speed_mps: v.norm(),
            });
        }
    }
    for (n, a) in plan.acceleration_mps2.iter().enumerate().skip(from) {
        if over(a.norm(), s.a_max_mps2) {
            out.push(Violation::Acceleration {
                n,
                accel_mps2: a.norm(),
            });
        }
    }
    let peaks = [
        ("source", &plan.source_power_w, s.source_power_peak_w()),
        ("relay", &plan.relay_power_w, s.relay_power_peak_w()),
    ];
    for (what, powers, peak) in peaks {
        for (n, &power_w) in powers.iter().enumerate().skip(from) {
            if over(power_w, peak) {
                out.push(Violation::Power { n, what, power_w });
            }
        }
    }
    out
}

/// [`limit_breaches_from`] the plan's first slot.
pub fn limit_breaches(s: &Scenario, plan: &Plan) -> Vec<Violation> {
    limit_breaches_from(s, plan, 0)
}

/// Share of `v_max_mps` the fallback flies at most (a margin below the limit).
const SPEED_SHARE: f64 = 0.95;
/// The loiter circle's radius over the smallest the acceleration limit allows.
const RADIUS_MARGIN: f64 = 1.5;
/// Smallest loiter radius, m.
const MIN_RADIUS_M: f64 = 30.0;
/// Smallest speed the fallback lets the UAV reach, m/s (the fixed-wing model needs |v| > 0).
const MIN_SPEED_MPS: f64 = 1.0;

/// The fallback over `slots` slots from position `q0` and velocity `v0`, holding
/// `initial_buffer_bits`, under `s`'s limits.
pub fn fallback_plan(
    s: &Scenario,
    q0: Vector2<f64>,
    v0: Vector2<f64>,
    slots: usize,
    initial_buffer_bits: f64,
) -> Plan {
    let dt = s.slot_s;
    let speed = min_power_speed_mps(s)
        .min(SPEED_SHARE * s.v_max_mps)
        .max(MIN_SPEED_MPS.min(SPEED_SHARE * s.v_max_mps));
    let radius = (RADIUS_MARGIN * speed * speed / s.a_max_mps2).max(MIN_RADIUS_M);
    let (mut q, mut v) = (q0, v0);
    let mut plan = Plan {
        position_m: vec![q],
        velocity_mps: vec![v],
        acceleration_mps2: Vec::with_capacity(slots),
        source_power_w: vec![0.0; slots],
        relay_power_w: vec![0.0; slots],
        receive_fraction: vec![1.0; slots],
        initial_buffer_bits,
    };
    for _ in 0..slots {
        let wanted = wanted_velocity(s.final_xy_m - q, speed, radius);
        let mut a = (wanted - v) / dt;
        let norm = a.norm();
        if norm > s.a_max_mps2 {
            a *= s.a_max_mps2 / norm;
        }
        q += v * dt + a * (0.5 * dt * dt);
        v += a * dt;
        plan.position_m.push(q);
        plan.velocity_mps.push(v);
        plan.acceleration_mps2.push(a);
    }
    plan
}

/// Straight at the final point from afar; on a circle of `radius` around it when near,
/// counter-clockwise, pulled back onto the circle in proportion to the radial error.
fn wanted_velocity(to_final: Vector2<f64>, speed: f64, radius: f64) -> Vector2<f64> {
    let dist = to_final.norm();
    if dist < 1e-9 {
        return Vector2::new(speed, 0.0);
    }
    let inward = to_final / dist;
    if dist > 2.0 * radius {
        return inward * speed;
    }
    let tangent = Vector2::new(-inward.y, inward.x);
    let pull = ((dist - radius) / radius).clamp(-1.0, 1.0);
    let dir = tangent + inward * pull;
    dir / dir.norm() * speed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slows_to_the_limit_and_stays_below_it() {
        let mut s = Scenario::paper();
        s.v_max_mps = 20.0;
        let v0 = Vector2::new(39.0, 0.0);
        let p = fallback_plan(&s, Vector2::new(-500.0, 0.0), v0, 200, 7.0);
        assert_eq!(p.slots(), 200);
        assert_eq!(p.position_m.len(), 201);
        assert_eq!(p.initial_buffer_bits, 7.0);
        // 19 m/s over the limit at 5 m/s^2: four slots of 1 s.
        let over: Vec<usize> = (0..=200)
            .filter(|&n| p.velocity_mps[n].norm() > s.v_max_mps + 1e-9)
            .collect();
        assert_eq!(over, vec![0, 1, 2, 3], "speeds {:?}", &p.velocity_mps[..6]);
        for n in 0..200 {
            assert!(p.acceleration_mps2[n].norm() <= s.a_max_mps2 + 1e-9);
            assert!(p.velocity_mps[n + 1].norm() > 0.5);
            let dq = p.position_m[n + 1]
                - (p.position_m[n] + p.velocity_mps[n] + p.acceleration_mps2[n] * 0.5);
            assert!(dq.norm() < 1e-9);
        }
        assert!(p
            .source_power_w
            .iter()
            .chain(&p.relay_power_w)
            .all(|&w| w == 0.0));
        // It ends circling the final point.
        let d = (p.position_m[200] - s.final_xy_m).norm();
        assert!(d < 200.0, "{d} m from the final point");
    }
}
