//! Makes a candidate exactly feasible for the model's own arithmetic: solver tolerances
//! must never turn into a violated budget or causality constraint.

use super::context::{Context, Iterate};
use crate::model::channel;

/// Relative margin kept below each budget and buffer.
const MARGIN: f64 = 1e-9;

/// Scales powers into their average budgets, then lowers relay powers, slot by slot, wherever
/// forwarding would exceed the secure bits already buffered (eq. casual_constraint).
pub fn repair(ctx: &Context, it: &mut Iterate) {
    let s = ctx.scenario;
    let n = ctx.n();
    for (p, budget) in [
        (&mut it.ps_w, s.source_power_avg_w()),
        (&mut it.pr_w, s.relay_power_avg_w()),
    ] {
        for x in p.iter_mut() {
            if !x.is_finite() || *x < 0.0 {
                *x = 0.0;
            }
        }
        let avg = p.iter().sum::<f64>() / n as f64;
        if avg > budget * (1.0 - MARGIN) && avg > 0.0 {
            let k = budget * (1.0 - 2.0 * MARGIN) / avg;
            p.iter_mut().for_each(|x| *x *= k);
        }
    }
    let mut buffer = ctx.buffer0;
    for i in 0..n {
        let q = &it.traj.q[i + 1];
        let l = it.lambda[i];
        let r = channel::link_rates(s, q, it.ps_w[i], it.pr_w[i]);
        let share = 1.0 - l;
        let mut forwarded = share * r.rd;
        let allowed = (buffer * (1.0 - MARGIN)).max(0.0);
        if forwarded > allowed {
            // Power giving share * log2(1 + gamma p / d^2) = allowed.
            if share > 0.0 {
                let d2 = channel::squared_distance_m2(q, &s.destination_xy_m, s.altitude_m);
                let snr = (allowed / share * std::f64::consts::LN_2).exp_m1();
                it.pr_w[i] = (snr * d2 / s.gamma0_per_w()).min(it.pr_w[i]).max(0.0);
            } else {
                it.pr_w[i] = 0.0;
            }
            forwarded = share * channel::link_rates(s, q, it.ps_w[i], it.pr_w[i]).rd;
        }
        buffer += (l * r.sr - l * r.se).max(0.0) - forwarded;
    }
}

/// Lowers each forwarding slot's relay power so its true UAV -> D rate equals `rd_floor`, the
/// rate the trajectory step reserved for it (never raises a power).
pub fn cap_to_floor(ctx: &Context, it: &mut Iterate, rd_floor: &[f64]) {
    let s = ctx.scenario;
    for i in 0..ctx.n() {
        if it.lambda[i] >= 1.0 {
            continue;
        }
        let q = &it.traj.q[i + 1];
        let d2 = channel::squared_distance_m2(q, &s.destination_xy_m, s.altitude_m);
        let snr = (rd_floor[i] * std::f64::consts::LN_2).exp_m1();
        let p = snr * d2 / s.gamma0_per_w();
        if p < it.pr_w[i] {
            it.pr_w[i] = p.max(0.0);
        }
    }
}
