//! The motion constraints of (P1) as conic rows, shared by every trajectory problem.

use nalgebra::Vector2;

use super::context::{Context, Trajectory};
use crate::conic::{Affine, Model, Solution, Var};

/// Scaled state variables: q in length units, v in velocity units, a in accel units.
#[derive(Debug, Clone)]
pub struct Kinematics {
    pub qx: Vec<Var>,
    pub qy: Vec<Var>,
    pub vx: Vec<Var>,
    pub vy: Vec<Var>,
    pub ax: Vec<Var>,
    pub ay: Vec<Var>,
}

impl Kinematics {
    /// Adds q, v on 0..=N and a on 0..N-1 with eqs. location_va_relationship,
    /// l_velocity_a_relationship, initial/final location, va_constraints, and the speed and
    /// acceleration limits.
    pub fn add(m: &mut Model, ctx: &Context) -> Self {
        let n = ctx.n();
        let s = ctx.scenario;
        let u = ctx.units;
        let dt = s.slot_s;
        let k = Kinematics {
            qx: m.vars(n + 1),
            qy: m.vars(n + 1),
            vx: m.vars(n + 1),
            vy: m.vars(n + 1),
            ax: m.vars(n),
            ay: m.vars(n),
        };
        let cq_v = u.velocity_mps * dt / u.length_m;
        let cq_a = 0.5 * u.accel_mps2 * dt * dt / u.length_m;
        let cv_a = u.accel_mps2 * dt / u.velocity_mps;
        for i in 0..n {
            for (q, v, a) in [(&k.qx, &k.vx, &k.ax), (&k.qy, &k.vy, &k.ay)] {
                m.eq(Affine::sum([
                    (q[i + 1], 1.0),
                    (q[i], -1.0),
                    (v[i], -cq_v),
                    (a[i], -cq_a),
                ]));
                m.eq(Affine::sum([(v[i + 1], 1.0), (v[i], -1.0), (a[i], -cv_a)]));
            }
        }
        let (q0, qf) = (
            ctx.mission.start_xy_m / u.length_m,
            ctx.mission.final_xy_m / u.length_m,
        );
        m.eq(Affine::from(k.qx[0]) - q0.x);
        m.eq(Affine::from(k.qy[0]) - q0.y);
        m.eq(Affine::from(k.qx[n]) - qf.x);
        m.eq(Affine::from(k.qy[n]) - qf.y);
        if let Some(v0) = ctx.mission.start_velocity_mps {
            let v0 = v0 / u.velocity_mps;
            m.eq(Affine::from(k.vx[0]) - v0.x);
            m.eq(Affine::from(k.vy[0]) - v0.y);
        }
        match ctx.mission.final_velocity_mps {
            Some(vf) => {
                let vf = vf / u.velocity_mps;
                m.eq(Affine::from(k.vx[n]) - vf.x);
                m.eq(Affine::from(k.vy[n]) - vf.y);
            }
            None => {
                m.eq(Affine::from(k.vx[n]) - k.vx[0]);
                m.eq(Affine::from(k.vy[n]) - k.vy[0]);
            }
        }
        let vmax = s.v_max_mps / u.velocity_mps;
        let amax = s.a_max_mps2 / u.accel_mps2;
        // A fixed start or final velocity (a replan's boundary state) is given, not decided:
        // it may exceed a v_max lowered since (the speed limit binds on the rest).
        for i in 0..=n {
            let given = (i == 0 && ctx.mission.start_velocity_mps.is_some())
                || (i == n && ctx.mission.final_velocity_mps.is_some());
            if !given {
                m.soc(vmax, vec![k.vx[i].into(), k.vy[i].into()]);
            }
        }
        for i in 0..n {
            m.soc(amax, vec![k.ax[i].into(), k.ay[i].into()]);
        }
        k
    }

    /// `u >= ||q[j] - w||^2 + H^2` (eqs. u_rd, u_sr) as a rotated second-order cone; `w` and
    /// `h2` in length units.
    pub fn sq_dist_epigraph(&self, m: &mut Model, u: Var, j: usize, w: &Vector2<f64>, h2: f64) {
        m.rsoc(
            (Affine::from(u) - h2) * 0.5,
            1.0,
            vec![
                Affine::from(self.qx[j]) - w.x,
                Affine::from(self.qy[j]) - w.y,
            ],
        );
    }

    /// The trajectory in SI units.
    pub fn read(&self, sol: &Solution, ctx: &Context) -> Trajectory {
        let u = ctx.units;
        let vec = |x: &[Var], y: &[Var], scale: f64| -> Vec<Vector2<f64>> {
            x.iter()
                .zip(y)
                .map(|(a, b)| Vector2::new(sol.value(*a), sol.value(*b)) * scale)
                .collect()
        };
        Trajectory {
            q: vec(&self.qx, &self.qy, u.length_m),
            v: vec(&self.vx, &self.vy, u.velocity_mps),
            a: vec(&self.ax, &self.ay, u.accel_mps2),
        }
    }
}
