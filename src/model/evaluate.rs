//! `evaluate`: the figures of a plan, computed from the paper's equations alone.

use serde::Serialize;

use super::channel::link_rates;
use super::energy::propulsion_power_w;
use super::{Plan, Scenario};

/// Per-slot figures (slot n = index + 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SlotFigures {
    /// lambda r_SR, bit/s/Hz (eq. sr_rate).
    pub rate_sr: f64,
    /// lambda r_SE, bit/s/Hz (eq. se_rate).
    pub rate_se: f64,
    /// (1 - lambda) r_RD, bit/s/Hz (eq. rd_rate).
    pub rate_rd: f64,
    /// (1 - lambda) r_RE, bit/s/Hz (eq. re_rate).
    pub rate_re: f64,
    /// Secure bits received, B dt [r_SR - r_SE]^+, bit.
    pub received_bits: f64,
    /// Bits forwarded to D, B dt r_RD, bit.
    pub forwarded_bits: f64,
    /// Secrecy bits delivered, B dt (r_RD - r_RE), bit.
    pub secrecy_bits: f64,
    /// Relay buffer at the end of the slot (received minus forwarded, cumulative), bit.
    pub buffer_bits: f64,
    /// Propulsion power during the slot, W.
    pub propulsion_w: f64,
}

/// Figures of a whole plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// Secrecy bits delivered to D: B dt sum (r_RD - r_RE) (objective of (P1)), bit.
    pub secrecy_bits: f64,
    /// Propulsion energy dt sum P_prop (eq. UAV_propulsion, Delta_k = 0), J.
    pub energy_j: f64,
    /// Secrecy energy efficiency, bit/J.
    pub see_bits_per_joule: f64,
    /// Cumulative secure bits received by the relay (Fig. 5), bit.
    pub received_bits: f64,
    /// Cumulative bits forwarded to D, bit.
    pub forwarded_bits: f64,
    /// One entry per slot.
    pub slots: Vec<SlotFigures>,
}

/// Evaluate a plan. Slots must be consistent (`validate` reports mismatched lengths); a
/// malformed plan gives NaN-free figures over the slots that are present.
pub fn evaluate(s: &Scenario, plan: &Plan) -> Evaluation {
    let n_slots = plan
        .receive_fraction
        .len()
        .min(plan.source_power_w.len())
        .min(plan.relay_power_w.len())
        .min(plan.position_m.len().saturating_sub(1))
        .min(plan.acceleration_mps2.len())
        .min(plan.velocity_mps.len());
    let bits_per_rate = s.bandwidth_hz * s.slot_s;
    let mut slots = Vec::with_capacity(n_slots);
    let mut buffer = plan.initial_buffer_bits;
    let (mut secrecy, mut energy, mut received, mut forwarded) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..n_slots {
        let lambda = plan.receive_fraction[i];
        let r = link_rates(
            s,
            &plan.position_m[i + 1],
            plan.source_power_w[i],
            plan.relay_power_w[i],
        );
        let (rate_sr, rate_se) = (lambda * r.sr, lambda * r.se);
        let (rate_rd, rate_re) = ((1.0 - lambda) * r.rd, (1.0 - lambda) * r.re);
        let received_bits = bits_per_rate * (rate_sr - rate_se).max(0.0);
        let forwarded_bits = bits_per_rate * rate_rd;
        let secrecy_bits = bits_per_rate * (rate_rd - rate_re);
        buffer += received_bits - forwarded_bits;
        let propulsion_w = propulsion_power_w(s, &plan.velocity_mps[i], &plan.acceleration_mps2[i]);
        secrecy += secrecy_bits;
        energy += propulsion_w * s.slot_s;
        received += received_bits;
        forwarded += forwarded_bits;
        slots.push(SlotFigures {
            rate_sr,
            rate_se,
            rate_rd,
            rate_re,
            received_bits,
            forwarded_bits,
            secrecy_bits,
            buffer_bits: buffer,
            propulsion_w,
        });
    }
    let see = if energy.is_finite() && energy > 0.0 {
        secrecy / energy
    } else {
        0.0
    };
    Evaluation {
        secrecy_bits: secrecy,
        energy_j: energy,
        see_bits_per_joule: see,
        received_bits: received,
        forwarded_bits: forwarded,
        slots,
    }
}
