//! What one planning run must achieve, and the scaling that keeps Clarabel's data near one.

use nalgebra::Vector2;

use crate::model::Scenario;

/// Boundary conditions of one planning run. A new mission is (P1): start and final points
/// from the scenario, free start velocity with v\[0\] = v\[N\], empty relay buffer. A replan
/// starts from the UAV's current state with the relay buffer it carries and must end at the
/// same final point with the mission's final velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    /// Number of slots N.
    pub slots: usize,
    /// q\[0\], m.
    pub start_xy_m: Vector2<f64>,
    /// v\[0\], m/s; `None` leaves it free (then v\[N\] = v\[0\], eq. va_constraints).
    pub start_velocity_mps: Option<Vector2<f64>>,
    /// q\[N\], m.
    pub final_xy_m: Vector2<f64>,
    /// v\[N\], m/s; `None` means v\[N\] = v\[0\].
    pub final_velocity_mps: Option<Vector2<f64>>,
    /// Secure bits in the relay buffer before slot 1, bit.
    pub initial_buffer_bits: f64,
}

impl Mission {
    /// The paper's mission (P1) for a scenario.
    pub fn from_scenario(s: &Scenario) -> Self {
        Mission {
            slots: s.slots(),
            start_xy_m: s.start_xy_m,
            start_velocity_mps: None,
            final_xy_m: s.final_xy_m,
            final_velocity_mps: None,
            initial_buffer_bits: 0.0,
        }
    }
}

/// Units the subproblems are written in (docs/planner.md, "Numerics").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    /// Length unit, m (squared distances in LENGTH^2).
    pub length_m: f64,
    /// Velocity unit, m/s.
    pub velocity_mps: f64,
    /// Acceleration unit, m/s^2.
    pub accel_mps2: f64,
    /// Propulsion power unit, W.
    pub power_w: f64,
    /// Source power unit (its average budget), W.
    pub source_w: f64,
    /// Relay power unit (its average budget), W.
    pub relay_w: f64,
}

impl Units {
    /// Units for a scenario: 100 m, 10 m/s, 1 m/s^2, 100 W, powers in their budgets.
    pub fn for_scenario(s: &Scenario) -> Self {
        let unit = |w: f64| if w > 0.0 { w } else { 1e-3 };
        Units {
            length_m: 100.0,
            velocity_mps: 10.0,
            accel_mps2: 1.0,
            power_w: 100.0,
            source_w: unit(s.source_power_avg_w()),
            relay_w: unit(s.relay_power_avg_w()),
        }
    }

    /// SNR per scaled source power at scaled squared distance 1: gamma0 P_s / L^2.
    pub fn source_snr(&self, s: &Scenario) -> f64 {
        s.gamma0_per_w() * self.source_w / (self.length_m * self.length_m)
    }

    /// SNR per scaled relay power at scaled squared distance 1: gamma0 P_r / L^2.
    pub fn relay_snr(&self, s: &Scenario) -> f64 {
        s.gamma0_per_w() * self.relay_w / (self.length_m * self.length_m)
    }

    /// Scaled squared distance ||q - w||^2 + H^2.
    pub fn sq_dist(&self, s: &Scenario, q: &Vector2<f64>, w: &Vector2<f64>) -> f64 {
        crate::model::channel::squared_distance_m2(q, w, s.altitude_m)
            / (self.length_m * self.length_m)
    }
}
