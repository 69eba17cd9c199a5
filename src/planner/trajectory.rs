//! (P1.3.2): the trajectory for a fixed schedule and powers, one Dinkelbach step of the SCA
//! surrogate. Every non-convex term is replaced by the paper's bound (eqs. re_lb, v_lb,
//! rd_lb, sr_lb); the rest is exact in conic form (docs/planner.md, conic forms):
//! - u >= ||q - w||^2 + H^2 as rotated second-order cones,
//! - w >= log2(1 + c / u_re) by three exponential cones,
//! - c1 ||v||^3 by a second-order and a power cone, c2 / tau and ||a||^2 / tau by rotated
//!   cones.

use super::causality;
use super::cones::Cones;
use super::context::{Context, Iterate, Trajectory};
use super::kinematics::Kinematics;
use crate::conic::{Affine, ConicError, Model, Solver};

const LN2: f64 = std::f64::consts::LN_2;
/// Pressure that keeps slack variables without objective weight bounded and tight.
const SLACK_PRESSURE: f64 = 1e-7;
/// Smallest scaled SNR constant in the eavesdropper cone (ln c must be finite).
const MIN_SNR: f64 = 1e-9;
/// A bound that never binds, for constraints switched off by the data (same pattern).
const LOOSE: f64 = 100.0;

/// The result of one trajectory step.
#[derive(Debug, Clone)]
pub struct TrajectoryStep {
    pub traj: Trajectory,
    /// Lower bound s[n] on the UAV -> D rate used by causality, bit/s/Hz, per slot.
    pub rd_floor: Vec<f64>,
}

/// Solves (P1.3.2) around `cur` with Dinkelbach parameter `mu` (scaled: SEE E0 / B).
pub fn step(
    solver: &mut Solver,
    ctx: &Context,
    cur: &Iterate,
    se_rate: &[f64],
    mu: f64,
) -> Result<TrajectoryStep, ConicError> {
    let u = ctx.units;
    let n = ctx.n();
    let k_eve = ctx.k();
    let nf = n as f64;
    let g = ctx.scaled();
    let (h2, wd, ws, we) = (g.h2, g.destination, g.source, &g.eavesdroppers);
    let mut m = Model::new();
    let kin = Kinematics::add(&mut m, ctx);
    let mut reward = Affine::zero();
    let mut buffer = causality::Buffer::start(ctx);
    let mut s_vars = Vec::with_capacity(n);
    for i in 0..n {
        let j = i + 1; // slot n = i + 1 communicates at q[n]
        let l = cur.lambda[i];
        let qm = cur.traj.q[j] / u.length_m;
        let (qx, qy) = (kin.qx[j], kin.qy[j]);
        let pr = cur.pr_w[i] / u.relay_w;
        let ps = cur.ps_w[i] / u.source_w;
        // u_rd >= ||q - w_D||^2 + H^2 (eq. u_rd), u_sr likewise (eq. u_sr).
        let u_rd = m.var();
        let u_sr = m.var();
        for (uv, w) in [(u_rd, wd), (u_sr, ws)] {
            kin.sq_dist_epigraph(&mut m, uv, j, &w, h2);
        }
        // s <= A - B (u_rd - u_m) (eq. rd_lb), s >= 0 (eq. s_0).
        let c_rd = ctx.g_relay * pr;
        let um = (qm - wd).norm_squared() + h2;
        let a_rd = (c_rd / um).ln_1p() / LN2;
        let b_rd = c_rd / (um * (um + c_rd) * LN2);
        let sv = m.var();
        s_vars.push(sv);
        m.nonneg(sv);
        m.le(sv, Affine::constant(a_rd + b_rd * um).plus(u_rd, -b_rd));
        // w >= log2(1 + c / u_re,k) for every k, u_re,k <= phi_re^lb (eqs. u_re, re_lb).
        let w = m.var();
        let y1 = m.var();
        let c_re = (ctx.g_relay * pr).max(MIN_SNR);
        m.exp_cone(Affine::term(w, -LN2), 1.0, y1);
        for wk in we {
            let u_re = m.var();
            let (y2, z1, z2) = (m.var(), m.var(), m.var());
            let d = qm - wk;
            // phi = ||q_m - w||^2 + H^2 + 2 (q_m - w)'(q - q_m)
            let phi = Affine::constant(d.norm_squared() + h2 - 2.0 * d.dot(&qm))
                .plus(qx, 2.0 * d.x)
                .plus(qy, 2.0 * d.y);
            m.le(u_re, phi);
            m.exp_cone(z2, 1.0, y2);
            m.exp_cone(z1, 1.0, u_re);
            m.le(Affine::term(y1, 1.0).plus(y2, 1.0), 1.0);
            m.le(
                Affine::constant(c_re.ln()).plus(w, -LN2),
                Affine::sum([(z1, 1.0), (z2, 1.0)]),
            );
            reward.add_term(u_re, SLACK_PRESSURE);
        }
        let _ = k_eve;
        reward.add_term(sv, (1.0 - l) / nf);
        reward.add_term(w, -(1.0 - l) / nf - SLACK_PRESSURE);
        reward.add_term(u_rd, -SLACK_PRESSURE);
        reward.add_term(u_sr, -SLACK_PRESSURE);
        // Causality, banded: forwarded (1 - lambda) s <= buffer; received lower bound
        // lambda (phi_sr^lb - r_se) (eqs. sr_lb, casual_1.3.1).
        let c_sr = ctx.g_source * ps;
        let um = (qm - ws).norm_squared() + h2;
        let a_sr = (c_sr / um).ln_1p() / LN2;
        let b_sr = c_sr / (um * (um + c_sr) * LN2);
        let forwarded = Affine::term(sv, 1.0 - l);
        // [.]^+ as in (P1.2.2): a slot whose bound is not positive receives nothing.
        let clip = a_sr - se_rate[i] <= 0.0;
        let r = m.var();
        m.le(
            r,
            Affine::constant(a_sr + b_sr * um - se_rate[i] + if clip { LOOSE } else { 0.0 })
                .plus(u_sr, -b_sr),
        );
        m.le(r, if clip { 0.0 } else { LOOSE });
        reward.add_term(r, SLACK_PRESSURE);
        let received = Affine::term(r, l);
        buffer.add_slot(&mut m, received, forwarded);
    }
    add_propulsion(&mut m, ctx, &kin, cur, mu, &mut reward, Cones::Exact);
    m.maximize(reward);
    let sol = solver.solve(&m)?;
    Ok(TrajectoryStep {
        traj: kin.read(&sol, ctx),
        rd_floor: s_vars.iter().map(|&v| sol.value(v).max(0.0)).collect(),
    })
}

/// Adds the propulsion denominator of (P1.3.2) times `-mu` to `reward`: intervals j = 0..N-1
/// with v[j], a[j] (eq. UAV_propulsion), with tau <= ||v|| through eq. v_lb. The power is
/// averaged over the context's propulsion samples, at the velocities v[j] + a[j] t the held
/// acceleration gives them: on a coarse grid a turn dips in speed between the slot
/// boundaries, and c2 / |v| charges for it.
pub(super) fn add_propulsion(
    m: &mut Model,
    ctx: &Context,
    kin: &Kinematics,
    cur: &Iterate,
    mu: f64,
    reward: &mut Affine,
    cones: Cones,
) {
    let s = ctx.scenario;
    let u = ctx.units;
    let n = ctx.n();
    let offsets = ctx.propulsion.offsets();
    let weight = 1.0 / (n * offsets.len()) as f64;
    let k1 = s.c1 * u.velocity_mps.powi(3) / u.power_w;
    let k2 = s.c2 / u.velocity_mps / u.power_w;
    let k3 = s.c2 * u.accel_mps2.powi(2) / (s.gravity_mps2.powi(2) * u.velocity_mps) / u.power_w;
    // Velocity units gained per acceleration unit over one slot.
    let dv = s.slot_s * u.accel_mps2 / u.velocity_mps;
    for jv in 0..n {
        for &offset in offsets {
            let t = offset * dv;
            let vm = cur.traj.v[jv] / u.velocity_mps + cur.traj.a[jv] / u.accel_mps2 * t;
            // A sample at the slot's start is v[j] itself (no zero coefficients in the pattern).
            let (vx, vy) = if offset == 0.0 {
                (Affine::from(kin.vx[jv]), Affine::from(kin.vy[jv]))
            } else {
                (
                    Affine::from(kin.vx[jv]).plus(kin.ax[jv], t),
                    Affine::from(kin.vy[jv]).plus(kin.ay[jv], t),
                )
            };
            let (r, e, tau, yv, za) = (m.var(), m.var(), m.var(), m.var(), m.var());
            m.soc(r, vec![vx.clone(), vy.clone()]);
            cones.ge_cube(m, e, r);
            // tau^2 <= ||v_m||^2 + 2 v_m'(v - v_m) (eqs. tao, v_lb).
            let phi_v =
                Affine::constant(-vm.norm_squared()) + vx * (2.0 * vm.x) + vy * (2.0 * vm.y);
            m.rsoc(phi_v * 0.5, 1.0, vec![tau.into()]);
            m.rsoc(tau, Affine::term(yv, 0.5), vec![Affine::constant(1.0)]);
            m.rsoc(
                Affine::term(za, 0.5),
                tau,
                vec![kin.ax[jv].into(), kin.ay[jv].into()],
            );
            reward.add_term(e, -mu * k1 * weight);
            reward.add_term(yv, -mu * k2 * weight);
            reward.add_term(za, -mu * k3 * weight);
            reward.add_term(tau, SLACK_PRESSURE);
        }
    }
}
