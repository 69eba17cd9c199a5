//! A plan: trajectory, powers and schedule for every slot.
//!
//! Index convention (docs/planner.md, correction 7): the state q\[n\], v\[n\] is kept for
//! n = 0..=N, the acceleration a\[n\] for n = 0..N-1. Slot n (1..=N) is the interval from
//! (n-1) dt to n dt: the UAV goes
//! from (q[n-1], v[n-1]) to (q\[n\], v\[n\]) under a[n-1], communicates at q\[n\] (eqs. sr_rate to
//! re_rate) and spends propulsion power c1 |v[n-1]|^3 + c2 / |v[n-1]| (1 + |a[n-1]|^2 / g^2)
//! (eq. UAV_propulsion; with v\[0\] = v\[N\] the speed terms sum as in the paper).

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::tolerance::{velocity_given, within_limit};
use super::Scenario;

/// Trajectory and radio resources for N slots.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// q[0..=N], m.
    pub position_m: Vec<Vector2<f64>>,
    /// v[0..=N], m/s.
    pub velocity_mps: Vec<Vector2<f64>>,
    /// a[0..N], m/s^2; a[n-1] drives slot n.
    pub acceleration_mps2: Vec<Vector2<f64>>,
    /// p_s for slots 1..=N (index n-1), W.
    pub source_power_w: Vec<f64>,
    /// p_r for slots 1..=N (index n-1), W.
    pub relay_power_w: Vec<f64>,
    /// lambda for slots 1..=N (index n-1): share of the slot spent receiving from S.
    pub receive_fraction: Vec<f64>,
    /// Secure bits held by the relay before slot 1 (0 for a new mission), bit.
    pub initial_buffer_bits: f64,
}

impl Plan {
    /// The plan with `-0.0` written as `0.0` in its powers and receive fractions (the
    /// solver can return either zero): a reader printing `-0.0` sees a negative value.
    pub fn without_negative_zeros(mut self) -> Self {
        for x in self
            .source_power_w
            .iter_mut()
            .chain(&mut self.relay_power_w)
            .chain(&mut self.receive_fraction)
        {
            if *x == 0.0 {
                *x = 0.0;
            }
        }
        self
    }

    /// The plan with speeds and accelerations that exceed `v_max_mps` and `a_max_mps2` only by
    /// the solver's rounding (within validation's tolerance) scaled down to the limit, so no
    /// published value reads above a limit. Larger excesses are kept for validation to refuse,
    /// and so are a replan's given boundary velocities (`velocity_final` set, as in
    /// `validate_with`). The kinematics change by far less than their tolerance.
    pub fn with_limits_rounded(
        mut self,
        s: &Scenario,
        velocity_final: Option<Vector2<f64>>,
    ) -> Self {
        let n = self.slots();
        let clamp = |x: &mut Vector2<f64>, limit: f64| {
            let norm = x.norm();
            if norm > limit && within_limit(norm, limit) {
                *x *= limit / norm;
                // The scaled norm can round one ulp over the limit.
                while x.norm() > limit {
                    *x *= 1.0 - f64::EPSILON;
                }
            }
        };
        for a in &mut self.acceleration_mps2 {
            clamp(a, s.a_max_mps2);
        }
        for (i, v) in self.velocity_mps.iter_mut().enumerate() {
            if !velocity_given(velocity_final, i, n) {
                clamp(v, s.v_max_mps);
            }
        }
        self
    }

    /// Number of slots N.
    pub fn slots(&self) -> usize {
        self.receive_fraction.len()
    }

    /// The plan from state `i` on (slots i+1..=N), holding `initial_buffer_bits` before its
    /// first slot: what a replan from that state starts from. `i` must be below N.
    pub fn tail(&self, i: usize, initial_buffer_bits: f64) -> Plan {
        Plan {
            position_m: self.position_m[i..].to_vec(),
            velocity_mps: self.velocity_mps[i..].to_vec(),
            acceleration_mps2: self.acceleration_mps2[i..].to_vec(),
            source_power_w: self.source_power_w[i..].to_vec(),
            relay_power_w: self.relay_power_w[i..].to_vec(),
            receive_fraction: self.receive_fraction[i..].to_vec(),
            initial_buffer_bits,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zeros_become_zeros() {
        let plan = Plan {
            position_m: vec![Vector2::zeros(); 2],
            velocity_mps: vec![Vector2::zeros(); 2],
            acceleration_mps2: vec![Vector2::zeros()],
            source_power_w: vec![-0.0],
            relay_power_w: vec![-0.0],
            receive_fraction: vec![-0.0],
            initial_buffer_bits: 0.0,
        }
        .without_negative_zeros();
        for x in [
            plan.source_power_w[0],
            plan.relay_power_w[0],
            plan.receive_fraction[0],
        ] {
            assert!(x.is_sign_positive(), "{x}");
        }
    }
}
