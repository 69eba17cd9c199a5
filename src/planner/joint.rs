//! A joint power-and-trajectory step: the larger safe step that speeds Algorithm 1 up.
//!
//! (P1.2.2) and (P1.3.2) each hold the other block fixed, and alternating between them
//! crawls where powers and path are coupled. Here both move in one conic solve, using the
//! concave minorant, exact in the power and tight at the current point,
//!   log2(1 + c p / u) >= log2(u + c p) - log2(u_m) - (u - u_m) / (u_m ln 2),
//! (first-order bound on -log2 u), and for the eavesdropper the convex majorant
//!   log2(1 + c p / u) <= log2(u_m + c p_m) + ((u - u_m) + c (p - p_m)) / ((u_m + c p_m) ln 2)
//!                       - log2 u,
//! with u_re <= phi_re^lb (eq. re_lb) and the propulsion terms as in (P1.3.2). One Dinkelbach
//! step at mu = current SEE: any solution with a nonnegative objective has SEE >= mu.
//! The logarithms and the cubic propulsion term go into exponential and power cones, or
//! (`Cones::Symmetric`, the fine grid's and warm replans' form) into second-order cones
//! only, the logarithms then by minorants tight at the current point (module `cones`).

use super::causality;
use super::cones::Cones;
use super::context::{Context, Iterate, Trajectory};
use super::kinematics::Kinematics;
use super::trajectory::add_propulsion;
use crate::conic::{Affine, ConicError, Model, Solver};

const LN2: f64 = std::f64::consts::LN_2;
const SLACK_PRESSURE: f64 = 1e-7;

/// Trajectory and scaled powers from one joint step.
#[derive(Debug, Clone)]
pub struct JointStep {
    pub traj: Trajectory,
    pub ps_w: Vec<f64>,
    pub pr_w: Vec<f64>,
    pub rd_floor: Vec<f64>,
}

pub fn step(
    solver: &mut Solver,
    ctx: &Context,
    cur: &Iterate,
    mu: f64,
    cones: Cones,
) -> Result<JointStep, ConicError> {
    let u = ctx.units;
    let n = ctx.n();
    let nf = n as f64;
    let g = ctx.scaled();
    let (h2, wd, ws, we) = (g.h2, g.destination, g.source, &g.eavesdroppers);
    let (cap_s, cap_r) = (ctx.source_cap(), ctx.relay_cap());
    let mut m = Model::new();
    let kin = Kinematics::add(&mut m, ctx);
    let mut reward = Affine::zero();
    let mut buffer = causality::Buffer::start(ctx);
    let mut sum_s = Affine::zero();
    let mut sum_r = Affine::zero();
    let mut s_vars = Vec::with_capacity(n);
    let mut ps_vars = Vec::with_capacity(n);
    let mut pr_vars = Vec::with_capacity(n);
    for i in 0..n {
        let j = i + 1;
        let l = cur.lambda[i];
        let qm = cur.traj.q[j] / u.length_m;
        let (qx, qy) = (kin.qx[j], kin.qy[j]);
        let (psm, prm) = (cur.ps_w[i] / u.source_w, cur.pr_w[i] / u.relay_w);
        // Only the links the schedule uses enter the problem: an idle link's variables would
        // have no objective pressure and leave cones without interior (docs/planner.md,
        // pitfalls). The pattern changes only when the schedule does.
        let mut forwarded = Affine::zero();
        let mut received = Affine::zero();
        let mut sv_out = None;
        let mut pr_out = None;
        let mut ps_out = None;
        if l < 1.0 {
            let pr = m.var();
            pr_out = Some(pr);
            m.nonneg(pr);
            m.le(pr, cap_r);
            sum_r.add_term(pr, 1.0);
            let u_rd = m.var();
            kin.sq_dist_epigraph(&mut m, u_rd, j, &wd, h2);
            // UAV -> D: s <= log2(u + c p) - log2(u_m) - (u - u_m) / (u_m ln 2).
            let um = (qm - wd).norm_squared() + h2;
            let t_rd = m.var();
            let x_rd = Affine::term(u_rd, 1.0).plus(pr, ctx.g_relay);
            cones.le_ln(&mut m, t_rd * LN2, x_rd, um + ctx.g_relay * prm);
            let sv = m.var();
            sv_out = Some(sv);
            m.nonneg(sv);
            m.le(
                sv,
                Affine::term(t_rd, 1.0)
                    .plus(u_rd, -1.0 / (um * LN2))
                    .plus_const(-um.log2() + 1.0 / LN2),
            );
            // UAV -> E_k: w >= tangent of log2(u + c p) at (u_m, p_m) - log2 u_re,k.
            let w = m.var();
            for wk in we {
                let d = qm - wk;
                let um = d.norm_squared() + h2;
                let u_re = m.var();
                let phi = Affine::constant(d.norm_squared() + h2 - 2.0 * d.dot(&qm))
                    .plus(qx, 2.0 * d.x)
                    .plus(qy, 2.0 * d.y);
                m.le(u_re, phi);
                let nlog = m.var(); // >= -log2 u_re
                cones.ge_neg_ln(&mut m, Affine::term(nlog, LN2), u_re, um);
                let base = um + ctx.g_relay * prm;
                let g = 1.0 / (base * LN2);
                let tangent = Affine::constant(base.log2() - g * (um + ctx.g_relay * prm))
                    .plus(u_re, g)
                    .plus(pr, g * ctx.g_relay)
                    .plus(nlog, 1.0);
                m.ge(w, tangent);
                reward.add_term(u_re, SLACK_PRESSURE);
            }
            reward.add_term(sv, (1.0 - l) / nf);
            reward.add_term(w, -(1.0 - l) / nf - SLACK_PRESSURE);
            reward.add_term(u_rd, -SLACK_PRESSURE);
            forwarded = Affine::term(sv, 1.0 - l);
        }
        if l > 0.0 {
            let ps = m.var();
            ps_out = Some(ps);
            m.nonneg(ps);
            m.le(ps, cap_s);
            sum_s.add_term(ps, 1.0);
            let u_sr = m.var();
            kin.sq_dist_epigraph(&mut m, u_sr, j, &ws, h2);
            reward.add_term(u_sr, -SLACK_PRESSURE);
            // S -> UAV, secure bits: lower bound as for UAV -> D, minus the tangent of the
            // (concave) S -> E rate at p_m (eq. se_ub), worst eavesdropper; [.]^+ by
            // receiving nothing where the bound is not positive at the current point.
            let um = (qm - ws).norm_squared() + h2;
            let gain0 = (ctx.g_source * psm / um).ln_1p() / LN2 - ctx.se_rate(psm);
            let r = m.var();
            reward.add_term(r, SLACK_PRESSURE);
            if gain0 > 0.0 {
                let t_sr = m.var();
                let x_sr = Affine::term(u_sr, 1.0).plus(ps, ctx.g_source);
                cones.le_ln(&mut m, t_sr * LN2, x_sr, um + ctx.g_source * psm);
                let e_se = m.var();
                for k in 0..ctx.k() {
                    let h = ctx.h_se[k];
                    let c0 = (h * psm).ln_1p() / LN2;
                    let g = h / ((1.0 + h * psm) * LN2);
                    m.ge(e_se, Affine::constant(c0 - g * psm).plus(ps, g));
                }
                reward.add_term(e_se, -SLACK_PRESSURE);
                m.le(
                    r,
                    Affine::term(t_sr, 1.0)
                        .plus(u_sr, -1.0 / (um * LN2))
                        .plus(e_se, -1.0)
                        .plus_const(-um.log2() + 1.0 / LN2),
                );
            } else {
                m.le(r, 0.0);
                reward.add_term(ps, -SLACK_PRESSURE);
            }
            received = Affine::term(r, l);
        }
        s_vars.push(sv_out);
        ps_vars.push(ps_out);
        pr_vars.push(pr_out);
        buffer.add_slot(&mut m, received, forwarded);
    }
    m.le(sum_s, nf);
    m.le(sum_r, nf);
    add_propulsion(&mut m, ctx, &kin, cur, mu, &mut reward, cones);
    m.maximize(reward);
    let sol = solver.solve(&m)?;
    Ok(JointStep {
        traj: kin.read(&sol, ctx),
        ps_w: ps_vars
            .iter()
            .map(|v| v.map_or(0.0, |v| sol.value(v).clamp(0.0, cap_s) * u.source_w))
            .collect(),
        pr_w: pr_vars
            .iter()
            .map(|v| v.map_or(0.0, |v| sol.value(v).clamp(0.0, cap_r) * u.relay_w))
            .collect(),
        rd_floor: s_vars
            .iter()
            .map(|v| v.map_or(0.0, |v| sol.value(v).max(0.0)))
            .collect(),
    })
}
