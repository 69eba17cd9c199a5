//! Channel gains and rates (eqs. sr_gain to re_rate), all in bit/s/Hz.

use nalgebra::Vector2;

use super::Scenario;

/// Squared UAV-to-ground distance ||q - w||^2 + H^2 (eq. distance_s2x; docs/planner.md,
/// correction 1), m^2.
pub fn squared_distance_m2(q: &Vector2<f64>, w: &Vector2<f64>, altitude_m: f64) -> f64 {
    (q - w).norm_squared() + altitude_m * altitude_m
}

/// log2(1 + snr), clamped at 0 for snr <= 0.
pub fn log2_1p(snr: f64) -> f64 {
    if snr > 0.0 {
        snr.ln_1p() / std::f64::consts::LN_2
    } else {
        0.0
    }
}

/// Spectral efficiency of an air-ground link: log2(1 + gamma0 p / d^2), bit/s/Hz.
pub fn air_rate(s: &Scenario, power_w: f64, q: &Vector2<f64>, w: &Vector2<f64>) -> f64 {
    log2_1p(s.gamma0_per_w() * power_w / squared_distance_m2(q, w, s.altitude_m))
}

/// Full-slot rates at one position and power pair, bit/s/Hz (before the lambda split).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkRates {
    /// S -> UAV.
    pub sr: f64,
    /// S -> E, worst eavesdropper.
    pub se: f64,
    /// UAV -> D.
    pub rd: f64,
    /// UAV -> E, worst eavesdropper.
    pub re: f64,
}

/// The four link rates at position `q` with powers `ps`, `pr`; several eavesdroppers are
/// taken by the worst case (docs/planner.md, "Several eavesdroppers").
pub fn link_rates(s: &Scenario, q: &Vector2<f64>, ps_w: f64, pr_w: f64) -> LinkRates {
    let sr = air_rate(s, ps_w, q, &s.source_xy_m);
    let rd = air_rate(s, pr_w, q, &s.destination_xy_m);
    let mut se: f64 = 0.0;
    let mut re: f64 = 0.0;
    for (k, e) in s.eavesdroppers_xy_m.iter().enumerate() {
        se = se.max(log2_1p(s.source_eavesdropper_snr_per_w(k) * ps_w));
        re = re.max(air_rate(s, pr_w, q, e));
    }
    LinkRates { sr, se, rd, re }
}
