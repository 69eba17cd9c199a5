//! (P1.2.2): source and relay powers for a fixed schedule and trajectory, by SCA on the
//! eavesdropper terms (eqs. re_ub, se_ub); rates as exponential cones, causality banded.

use super::causality;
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

/// One SCA step of (P1.2.2); returns the new scaled (ps, pr) and the surrogate objective.
pub fn step(
    solver: &mut Solver,
    ctx: &Context,
    inp: &PowerInput,
) -> Result<(Vec<f64>, Vec<f64>, f64), ConicError> {
    let n = ctx.n();
    let k_eve = ctx.k();
    let nf = n as f64;
    let mut m = Model::new();
    let (cap_s, cap_r) = (ctx.source_cap(), ctx.relay_cap());
    let mut reward = Affine::zero();
    let mut sum_s = Affine::zero();
    let mut sum_r = Affine::zero();
    let mut buffer = causality::Buffer::start(ctx);
    let mut ps = Vec::with_capacity(n);
    let mut pr = Vec::with_capacity(n);
    for i in 0..n {
        let l = inp.lambda[i];
        // Only the links the schedule uses enter the problem: an idle link's power would
        // have no objective pressure and leave its cones without interior.
        let mut forwarded = Affine::zero();
        let mut received = Affine::zero();
        let (mut ps_i, mut pr_i) = (None, None);
        if l < 1.0 {
            let (p, r_rd, e_re) = (m.var(), m.var(), m.var());
            pr_i = Some(p);
            m.nonneg(p);
            m.le(p, cap_r);
            sum_r.add_term(p, 1.0);
            // r_rd <= log2(1 + h_rd p_r) (eq. slack_r_c): (r ln2, 1, 1 + h p) in K_exp.
            m.nonneg(r_rd);
            m.le_ln(r_rd * LN2, Affine::constant(1.0).plus(p, inp.h_rd[i]));
            // Worst eavesdropper: e >= linearised log2(1 + h p) for every k (eq. re_ub).
            for k in 0..k_eve {
                let (h, p0) = (inp.h_re[i][k], inp.pr[i]);
                let c0 = (h * p0).ln_1p() / LN2;
                let g = h / ((1.0 + h * p0) * LN2);
                m.ge(e_re, Affine::constant(c0 - g * p0).plus(p, g));
            }
            reward.add_term(r_rd, (1.0 - l) / nf);
            reward.add_term(e_re, -(1.0 - l) / nf);
            // Causality (eq. casual_c_r_p), banded.
            forwarded = Affine::term(r_rd, 1.0 - l);
        }
        if l > 0.0 {
            let p = m.var();
            ps_i = Some(p);
            m.nonneg(p);
            m.le(p, cap_s);
            sum_s.add_term(p, 1.0);
            // Secure bits received, [r_SR - r_SE]^+: where the bound is not positive at the
            // current point the slot receives nothing, keeping the chain feasible (an
            // eavesdropper next to the source).
            let gain0 = (inp.h_sr[i] * inp.ps[i]).ln_1p() / LN2 - ctx.se_rate(inp.ps[i]);
            if gain0 > 0.0 {
                let (t_sr, e_se, r) = (m.var(), m.var(), m.var());
                m.nonneg(t_sr);
                m.le_ln(t_sr * LN2, Affine::constant(1.0).plus(p, inp.h_sr[i]));
                for k in 0..k_eve {
                    let (h, p0) = (ctx.h_se[k], inp.ps[i]);
                    let c0 = (h * p0).ln_1p() / LN2;
                    let g = h / ((1.0 + h * p0) * LN2);
                    m.ge(e_se, Affine::constant(c0 - g * p0).plus(p, g));
                }
                m.le(r, Affine::sum([(t_sr, 1.0), (e_se, -1.0)]));
                reward.add_term(r, 1e-9);
                reward.add_term(e_se, -1e-9);
                received = Affine::term(r, l);
            } else {
                reward.add_term(p, -1e-9);
            }
        }
        ps.push(ps_i);
        pr.push(pr_i);
        buffer.add_slot(&mut m, received, forwarded);
    }
    // Average budgets (eqs. s_power, r_power), in units of the budget.
    m.le(sum_s, nf);
    m.le(sum_r, nf);
    m.maximize(reward);
    let sol = solver.solve(&m)?;
    let read = |v: &[Option<crate::conic::Var>], cap: f64| -> Vec<f64> {
        v.iter()
            .map(|x| x.map_or(0.0, |x| sol.value(x).clamp(0.0, cap)))
            .collect()
    };
    Ok((read(&ps, cap_s), read(&pr, cap_r), sol.objective))
}
