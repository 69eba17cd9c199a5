//! The mission scenario: geometry, radio and airframe parameters, and algorithm settings.
//!
//! Field names are the ROS 2 parameter names (see `config/paper.yaml`); values are kept in
//! the units the names carry, and the methods below give the SI quantities the model uses.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Standard gravity used by the propulsion model (P1), m/s^2.
pub const DEFAULT_GRAVITY_MPS2: f64 = 9.8;

/// A validated planning scenario. Build it with [`Scenario::paper`] or from a ROS 2
/// parameter file with [`crate::params::load_scenario`]; both run
/// [`crate::params::validate_scenario`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// Mission duration T, s.
    pub horizon_s: f64,
    /// Slot length delta_t, s.
    pub slot_s: f64,
    /// Flight altitude H, m.
    pub altitude_m: f64,
    /// Channel bandwidth B, Hz.
    pub bandwidth_hz: f64,
    /// Receiver noise power sigma^2, dBm.
    pub noise_power_dbm: f64,
    /// Channel power gain at 1 m, beta0, dB.
    pub reference_gain_db: f64,
    /// Ground S -> E path-loss constant K (linear).
    pub ground_path_loss_constant: f64,
    /// Ground S -> E path-loss exponent alpha.
    pub ground_path_loss_exponent: f64,
    /// Source average power budget P_bar_s, dBm.
    pub source_power_avg_dbm: f64,
    /// Relay average power budget P_bar_r, dBm.
    pub relay_power_avg_dbm: f64,
    /// Speed limit V_max, m/s.
    pub v_max_mps: f64,
    /// Acceleration limit a_max, m/s^2.
    pub a_max_mps2: f64,
    /// Propulsion coefficient c1 (parasitic), W s^3/m^3.
    pub c1: f64,
    /// Propulsion coefficient c2 (induced), W m/s.
    pub c2: f64,
    /// Gravity g in the propulsion model, m/s^2.
    pub gravity_mps2: f64,
    /// UAV start point q0, m.
    pub start_xy_m: Vector2<f64>,
    /// UAV final point qF, m.
    pub final_xy_m: Vector2<f64>,
    /// Source S, m.
    pub source_xy_m: Vector2<f64>,
    /// Destination D, m.
    pub destination_xy_m: Vector2<f64>,
    /// Eavesdroppers E_k, m (at least one).
    pub eavesdroppers_xy_m: Vec<Vector2<f64>>,
    /// Relative SEE gain below which Algorithm 1 stops (epsilon).
    pub tolerance: f64,
    /// Outer-iteration cap of Algorithm 1.
    pub max_iterations: u32,
    /// Sub-slots per slot (eta) for rounding the relaxed schedule.
    pub subslots: u32,
    /// Peak source power, dBm (a per-slot cap; `None` means only the average budget binds).
    pub source_power_peak_dbm: Option<f64>,
    /// Peak relay power, dBm (a per-slot cap; `None` means only the average budget binds).
    pub relay_power_peak_dbm: Option<f64>,
    /// Try several initial trajectories (1 and 2 laps per circle, straight) and keep the best.
    pub multi_start: bool,
    /// After (P1.1) and (P1.2.2), move powers and trajectory together in one SCA step
    /// instead of the paper's (P1.3.2) alone (same optimum, far fewer iterations).
    pub joint_step: bool,
    /// Node: smallest move of a ground node or eavesdropper that triggers a replan, m.
    pub replan_threshold_m: f64,
    /// Node: shortest time between two replans, s.
    pub min_replan_interval_s: f64,
    /// Node: frame of every published position (header.frame_id).
    pub frame_id: String,
    /// Node: outer-iteration cap of a replan (warm-started from the plan being flown), which
    /// bounds the replan latency.
    pub replan_max_iterations: u32,
    /// Node: plan anytime: a quick plan within a slot of start-up and of each replan
    /// trigger, then improved plans in legs of growing iteration caps while they gain.
    pub anytime: bool,
}

/// dBm to W.
pub fn dbm_to_w(dbm: f64) -> f64 {
    10f64.powf(dbm / 10.0) * 1e-3
}

/// W to dBm (the inverse of [`dbm_to_w`]).
pub fn w_to_dbm(w: f64) -> f64 {
    10.0 * (w * 1e3).log10()
}

/// dB to linear.
pub fn db_to_linear(db: f64) -> f64 {
    10f64.powf(db / 10.0)
}

impl Scenario {
    /// The paper's Section IV scenario (docs/planner.md, "The paper's scenario"), T = 300 s.
    pub fn paper() -> Self {
        Scenario {
            horizon_s: 300.0,
            slot_s: 1.0,
            altitude_m: 100.0,
            bandwidth_hz: 1e6,
            noise_power_dbm: -110.0,
            reference_gain_db: -50.0,
            ground_path_loss_constant: 1e-3,
            ground_path_loss_exponent: 3.0,
            source_power_avg_dbm: 10.0,
            relay_power_avg_dbm: 10.0,
            v_max_mps: 40.0,
            a_max_mps2: 5.0,
            c1: 9.26e-4,
            c2: 2250.0,
            gravity_mps2: DEFAULT_GRAVITY_MPS2,
            start_xy_m: Vector2::new(-900.0, -200.0),
            final_xy_m: Vector2::new(900.0, -200.0),
            source_xy_m: Vector2::new(-750.0, 0.0),
            destination_xy_m: Vector2::new(750.0, 0.0),
            eavesdroppers_xy_m: vec![Vector2::new(300.0, -300.0)],
            tolerance: 1e-5,
            max_iterations: 200,
            subslots: 100,
            source_power_peak_dbm: None,
            relay_power_peak_dbm: None,
            multi_start: false,
            joint_step: true,
            replan_threshold_m: 10.0,
            min_replan_interval_s: 5.0,
            frame_id: "map".to_string(),
            replan_max_iterations: 5,
            anytime: true,
        }
    }

    /// Number of slots N = T / delta_t (validation guarantees a whole number).
    pub fn slots(&self) -> usize {
        (self.horizon_s / self.slot_s).round() as usize
    }

    /// Noise power sigma^2, W.
    pub fn noise_power_w(&self) -> f64 {
        dbm_to_w(self.noise_power_dbm)
    }

    /// Reference SNR gamma0 = beta0 / sigma^2, per W at 1 m (eq. sr_rate).
    pub fn gamma0_per_w(&self) -> f64 {
        db_to_linear(self.reference_gain_db) / self.noise_power_w()
    }

    /// Source average budget, W.
    pub fn source_power_avg_w(&self) -> f64 {
        dbm_to_w(self.source_power_avg_dbm)
    }

    /// Relay average budget, W.
    pub fn relay_power_avg_w(&self) -> f64 {
        dbm_to_w(self.relay_power_avg_dbm)
    }

    /// Source per-slot cap, W (infinite when unset).
    pub fn source_power_peak_w(&self) -> f64 {
        self.source_power_peak_dbm.map_or(f64::INFINITY, dbm_to_w)
    }

    /// Relay per-slot cap, W (infinite when unset).
    pub fn relay_power_peak_w(&self) -> f64 {
        self.relay_power_peak_dbm.map_or(f64::INFINITY, dbm_to_w)
    }

    /// h_SE / sigma^2 for eavesdropper `k` with zeta = 1 (eq. se_gain; docs/planner.md,
    /// correction 6), per W.
    pub fn source_eavesdropper_snr_per_w(&self, k: usize) -> f64 {
        let d = (self.source_xy_m - self.eavesdroppers_xy_m[k]).norm();
        // An eavesdropper on top of the source: clamp to 1 m, the reference distance, so the
        // gain stays finite (the ground model is not meant for d < d0).
        let d = d.max(1.0);
        self.ground_path_loss_constant
            * db_to_linear(self.reference_gain_db)
            * d.powf(-self.ground_path_loss_exponent)
            / self.noise_power_w()
    }
}
