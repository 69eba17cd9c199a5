//! Propulsion power of a fixed-wing UAV (eq. UAV_propulsion).

use nalgebra::Vector2;

use super::Scenario;

/// Propulsion power c1 |v|^3 + c2 / |v| (1 + |a|^2 / g^2), W. Infinite at |v| = 0: a
/// fixed-wing UAV cannot hover.
pub fn propulsion_power_w(s: &Scenario, v_mps: &Vector2<f64>, a_mps2: &Vector2<f64>) -> f64 {
    let speed = v_mps.norm();
    if speed <= 0.0 {
        return f64::INFINITY;
    }
    let g2 = s.gravity_mps2 * s.gravity_mps2;
    s.c1 * speed.powi(3) + s.c2 / speed * (1.0 + a_mps2.norm_squared() / g2)
}

/// The constant speed minimising c1 v^3 + c2 / v, (c2 / (3 c1))^(1/4) (docs/planner.md,
/// correction 8), m/s.
pub fn min_power_speed_mps(s: &Scenario) -> f64 {
    (s.c2 / (3.0 * s.c1)).powf(0.25)
}
