//! (P1.2.2): source and relay powers for a fixed schedule and trajectory, by SCA on the
//! eavesdropper terms (eqs. re_ub, se_ub); rates as exponential cones, causality banded.

use super::context::Context;
use crate::conic::{Affine, ConicError, Model, Solver};

/// Inputs in scaled units (powers in their average budgets).
#[derive(Debug, Clone)]
pub struct PowerInput<'a> {
    pub lambda: &'a [f64],
    /// SNR per scaled power S -> UAV, per slot.
    pub h_sr: Vec<f64>,
    /// SNR per scaled power UAV -> D, per slot.
    pub h_rd: Vec<f64>,
    /// SNR per scaled power UAV -> E_k, per slot then eavesdropper.
    pub h_re: Vec<Vec<f64>>,
    /// Linearisation point, scaled.
    pub ps: Vec<f64>,
    pub pr: Vec<f64>,
}

impl<'a> PowerInput<'a> {
    /// Gains at the iterate's trajectory, linearised at its powers.
    pub fn at(ctx: &Context, it: &'a super::context::Iterate) -> Self {
        let s = ctx.scenario;
        let u = ctx.units;
        let n = ctx.n();
        let q = &it.traj.q;
        PowerInput {
            lambda: &it.lambda,
            h_sr: (0..n)
                .map(|i| ctx.g_source / ctx.sq(&q[i + 1], &s.source_xy_m))
                .collect(),
            h_rd: (0..n)
                .map(|i| ctx.g_relay / ctx.sq(&q[i + 1], &s.destination_xy_m))
                .collect(),
            h_re: (0..n)
                .map(|i| {
                    s.eavesdroppers_xy_m
                        .iter()
                        .map(|e| ctx.g_relay / ctx.sq(&q[i + 1], e))
                        .collect()
                })
                .collect(),
            ps: it.ps_w.iter().map(|p| p / u.source_w).collect(),
            pr: it.pr_w.iter().map(|p| p / u.relay_w).collect(),
        }
    }
}

const LN2: f64 = std::f64::consts::LN_2;
/// A bound that never binds, for constraints switched off by the data (same pattern).
const LOOSE: f64 = 1e3;

/// One SCA step of (P1.2.2); returns the new scaled (ps, pr) and the surrogate objective.
pub fn step(
    solver: &mut Solver,
    ctx: &Context,
    inp: &PowerInput,
) -> Result<(Vec<f64>, Vec<f64>, f64), ConicError> {
    let n = ctx.n();
    let k_eve = ctx.k();
    let mut m = Model::new();
    let ps = m.vars(n);
    let pr = m.vars(n);
    let r_rd = m.vars(n);
    let t_sr = m.vars(n);
    let e_re = m.vars(n);
    let e_se = m.vars(n);
    let buffer = m.vars(n);
    let (cap_s, cap_r) = (ctx.source_cap(), ctx.relay_cap());
    let mut reward = Affine::zero();
    let mut sum_s = Affine::zero();
    let mut sum_r = Affine::zero();
    let mut prev = Affine::constant(ctx.buffer0);
    for i in 0..n {
        let l = inp.lambda[i];
        // Pin the power of a link the schedule does not use: it would have no objective
        // pressure (NOTES, Clarabel pitfalls) and only waste budget.
        let cs = if l > 0.0 { cap_s } else { 0.0 };
        let cr = if l < 1.0 { cap_r } else { 0.0 };
        m.nonneg(ps[i]);
        m.le(ps[i], cs);
        m.nonneg(pr[i]);
        m.le(pr[i], cr);
        sum_s.add_term(ps[i], 1.0);
        sum_r.add_term(pr[i], 1.0);
        // r_rd <= log2(1 + h_rd p_r) (eq. slack_r_c): (r ln2, 1, 1 + h p) in K_exp.
        m.nonneg(r_rd[i]);
        m.le_ln(
            r_rd[i] * LN2,
            Affine::constant(1.0).plus(pr[i], inp.h_rd[i]),
        );
        m.nonneg(t_sr[i]);
        m.le_ln(
            t_sr[i] * LN2,
            Affine::constant(1.0).plus(ps[i], inp.h_sr[i]),
        );
        // Worst eavesdropper: e >= linearised log2(1 + h p) for every k (eqs. re_ub, se_ub).
        for k in 0..k_eve {
            let (h, p0) = (inp.h_re[i][k], inp.pr[i]);
            let c0 = (h * p0).ln_1p() / LN2;
            let g = h / ((1.0 + h * p0) * LN2);
            m.ge(e_re[i], Affine::constant(c0 - g * p0).plus(pr[i], g));
            let (h, p0) = (ctx.h_se[k], inp.ps[i]);
            let c0 = (h * p0).ln_1p() / LN2;
            let g = h / ((1.0 + h * p0) * LN2);
            m.ge(e_se[i], Affine::constant(c0 - g * p0).plus(ps[i], g));
        }
        reward.add_term(r_rd[i], (1.0 - l) / n as f64);
        reward.add_term(e_re[i], -(1.0 - l) / n as f64);
        // Tiny pressure on e_se so it stays tight where lambda = 0.
        reward.add_term(e_se[i], -1e-9);
        // Causality (eq. casual_c_r_p), banded.
        let forwarded = Affine::term(r_rd[i], 1.0 - l);
        m.le(forwarded.clone(), prev.clone());
        // Secure bits received, [r_SR - r_SE]^+: where the bound is not positive at the
        // current point the slot counts as receiving nothing (r <= 0), keeping the chain
        // feasible (an eavesdropper next to the source).
        let gain0 = (inp.h_sr[i] * inp.ps[i]).ln_1p() / LN2
            - (0..k_eve)
                .map(|k| (ctx.h_se[k] * inp.ps[i]).ln_1p() / LN2)
                .fold(0.0, f64::max);
        let clip = gain0 <= 0.0;
        let r = m.var();
        m.le(
            r,
            Affine::sum([(t_sr[i], 1.0), (e_se[i], -1.0)]).plus_const(if clip {
                LOOSE
            } else {
                0.0
            }),
        );
        m.le(r, if clip { 0.0 } else { LOOSE });
        reward.add_term(r, 1e-9);
        let received = Affine::term(r, l);
        let next = prev + received - forwarded;
        m.eq(Affine::from(buffer[i]) - next);
        prev = buffer[i].into();
    }
    // Average budgets (eqs. s_power, r_power), in units of the budget.
    m.le(sum_s, n as f64);
    m.le(sum_r, n as f64);
    m.maximize(reward);
    let sol = solver.solve(&m)?;
    let read = |v: &[crate::conic::Var], cap: f64| -> Vec<f64> {
        v.iter().map(|&x| sol.value(x).clamp(0.0, cap)).collect()
    };
    Ok((read(&ps, cap_s), read(&pr, cap_r), sol.objective))
}
