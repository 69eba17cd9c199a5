//! How the joint step writes its logarithms and its cubic propulsion term.
//!
//! Exponential and power cones are nonsymmetric: Clarabel's step to the boundary of the
//! many small cones of a subproblem backtracks (steps of 0.99 * 0.8^k), and the iteration
//! count grows with N. The symmetric form uses second-order cones only, whose Nesterov-Todd
//! steps do not backtrack:
//! - `w <= ln x` by the minorant `w <= ln x_m + 1 - x_m / x` (from ln y >= 1 - 1/y), and
//!   `w >= -ln u` by the majorant `w >= -ln u_m - 1 + u_m / u`. Both are tight at the
//!   linearisation point with the same slope, so the step stays a valid SCA step with the
//!   same fixed points; they curve twice as hard as the logarithm, so steps are shorter.
//! - `e >= r^3` (r >= 0) exactly, as `r^2 <= w` and `w^2 <= e r`.

use crate::conic::{Affine, Model, Var};

/// Which cones carry the nonlinear terms of a joint step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cones {
    /// Exponential and power cones: the exact logarithms.
    Exact,
    /// Second-order cones only: the logarithms by minorants tight at the current point.
    Symmetric,
}

impl Cones {
    /// `w <= ln x`, or its minorant tight at `x_m > 0`.
    pub fn le_ln(self, m: &mut Model, w: Affine, x: Affine, x_m: f64) {
        match self {
            Cones::Exact => m.le_ln(w, x),
            Cones::Symmetric => {
                // (ln x_m + 1 - w) x >= x_m.
                let slack = Affine::constant(x_m.ln() + 1.0) - w;
                m.rsoc(slack, x * 0.5, vec![Affine::constant(x_m.sqrt())]);
            }
        }
    }

    /// `w >= -ln u`, or its majorant tight at `u_m > 0`.
    pub fn ge_neg_ln(self, m: &mut Model, w: Affine, u: Var, u_m: f64) {
        match self {
            Cones::Exact => m.exp_cone(-w, 1.0, u),
            Cones::Symmetric => {
                // (w + ln u_m + 1) u >= u_m.
                let slack = w + Affine::constant(u_m.ln() + 1.0);
                m.rsoc(
                    slack,
                    Affine::term(u, 0.5),
                    vec![Affine::constant(u_m.sqrt())],
                );
            }
        }
    }

    /// `e >= r^3` for `r >= 0` (exact in both forms).
    pub fn ge_cube(self, m: &mut Model, e: Var, r: Var) {
        match self {
            Cones::Exact => m.pow_cone(e, 1.0, r, 1.0 / 3.0),
            Cones::Symmetric => {
                let w = m.var();
                m.rsoc(Affine::term(w, 0.5), 1.0, vec![r.into()]);
                m.rsoc(Affine::term(e, 0.5), r, vec![w.into()]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::conic::{Solver, SolverSettings};

    /// Maximises `w` under `w <= ln x` (form `c`) with `x` fixed.
    fn max_le_ln(c: Cones, x: f64, x_m: f64) -> f64 {
        let mut m = Model::new();
        let (w, xv) = (m.var(), m.var());
        m.eq(Affine::from(xv) - x);
        c.le_ln(&mut m, w.into(), xv.into(), x_m);
        m.maximize(w.into());
        Solver::new(SolverSettings::default())
            .solve(&m)
            .expect("solves")
            .value(w)
    }

    /// Minimises `w` under `w >= -ln u` (form `c`) with `u` fixed.
    fn min_ge_neg_ln(c: Cones, u: f64, u_m: f64) -> f64 {
        let mut m = Model::new();
        let (w, uv) = (m.var(), m.var());
        m.eq(Affine::from(uv) - u);
        c.ge_neg_ln(&mut m, w.into(), uv, u_m);
        m.minimize(w.into());
        Solver::new(SolverSettings::default())
            .solve(&m)
            .expect("solves")
            .value(w)
    }

    /// Equal to the solver's accuracy.
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-5 * (1.0 + b.abs())
    }

    #[test]
    fn symmetric_log_bounds_are_tight_at_the_point_and_valid_away_from_it() {
        let x_m = 3.0;
        for x in [0.5, 1.0, 3.0, 10.0, 100.0] {
            let exact = max_le_ln(Cones::Exact, x, x_m);
            let sym = max_le_ln(Cones::Symmetric, x, x_m);
            assert!(close(exact, x.ln()), "exact ln {x}: {exact}");
            let want = x_m.ln() + 1.0 - x_m / x;
            assert!(close(sym, want), "minorant at {x}: {sym}, want {want}");
            assert!(
                sym <= exact + 1e-5,
                "minorant above ln at {x}: {sym} > {exact}"
            );
            let upper = min_ge_neg_ln(Cones::Symmetric, x, x_m);
            let want = -x_m.ln() - 1.0 + x_m / x;
            assert!(close(upper, want), "majorant at {x}: {upper}, want {want}");
            assert!(
                upper >= -x.ln() - 1e-5,
                "majorant below -ln at {x}: {upper}"
            );
        }
        assert!(close(max_le_ln(Cones::Symmetric, x_m, x_m), x_m.ln()));
        assert!(close(min_ge_neg_ln(Cones::Symmetric, x_m, x_m), -x_m.ln()));
        assert!(close(min_ge_neg_ln(Cones::Exact, 7.0, x_m), -7f64.ln()));
    }

    #[test]
    fn cube_is_exact_in_both_forms() {
        for c in [Cones::Exact, Cones::Symmetric] {
            for r in [0.0, 0.3, 1.0, 2.5] {
                let mut m = Model::new();
                let (e, rv) = (m.var(), m.var());
                m.eq(Affine::from(rv) - r);
                c.ge_cube(&mut m, e, rv);
                m.minimize(e.into());
                let sol = Solver::new(SolverSettings::default())
                    .solve(&m)
                    .expect("solves");
                let want = f64::powi(r, 3);
                assert!(
                    close(sol.value(e), want),
                    "{c:?}: r = {r}, e = {}, want {want}",
                    sol.value(e)
                );
            }
        }
    }
}
