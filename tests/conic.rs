//! Each cone kind of the modelling layer against a closed-form optimum.

use relay_planner::conic::{Affine, ConicError, Model, Solver, SolverSettings};

fn solver() -> Solver {
    Solver::new(SolverSettings::default())
}

fn close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} != {b} (tol {tol})");
}

#[test]
fn linear_program_zero_and_nonnegative_cones() {
    // max x + y s.t. x + 2y <= 4, 3x + y <= 6, x, y >= 0: vertex (1.6, 1.2), value 2.8.
    let mut m = Model::new();
    let (x, y) = (m.var(), m.var());
    m.le(Affine::sum([(x, 1.0), (y, 2.0)]), 4.0);
    m.le(Affine::sum([(x, 3.0), (y, 1.0)]), 6.0);
    m.nonneg(x);
    m.nonneg(y);
    m.maximize(x + y);
    let sol = solver().solve(&m).expect("solves");
    close(sol.value(x), 1.6, 1e-6);
    close(sol.value(y), 1.2, 1e-6);
    close(sol.objective, 2.8, 1e-6);
    // min x s.t. x + y = 1, y <= 0.25: x = 0.75.
    let mut m = Model::new();
    let (x, y) = (m.var(), m.var());
    m.eq(x + y - 1.0);
    m.le(y, 0.25);
    m.minimize(x.into());
    close(solver().solve(&m).expect("solves").value(x), 0.75, 1e-7);
}

#[test]
fn second_order_cone() {
    // min x + y s.t. ||(x, y)|| <= 1: -sqrt(2) at (-1/sqrt2, -1/sqrt2).
    let mut m = Model::new();
    let (x, y) = (m.var(), m.var());
    m.soc(1.0, vec![x.into(), y.into()]);
    m.minimize(x + y);
    let sol = solver().solve(&m).expect("solves");
    close(sol.objective, -2f64.sqrt(), 1e-7);
    close(sol.value(x), -0.5f64.sqrt(), 1e-6);
}

#[test]
fn rotated_second_order_cone() {
    // min y s.t. 2 x y >= z^2, x = 1, z = 2: y = 2.
    let mut m = Model::new();
    let (x, y, z) = (m.var(), m.var(), m.var());
    m.rsoc(x, y, vec![z.into()]);
    m.eq(x - 1.0);
    m.eq(z - 2.0);
    m.minimize(y.into());
    close(solver().solve(&m).expect("solves").value(y), 2.0, 1e-6);
}

#[test]
fn exponential_cone_logarithm() {
    // max w s.t. w <= ln(1 + 3x), x <= 1: ln 4.
    let mut m = Model::new();
    let (w, x) = (m.var(), m.var());
    m.le_ln(w, Affine::constant(1.0).plus(x, 3.0));
    m.le(x, 1.0);
    m.maximize(w.into());
    close(
        solver().solve(&m).expect("solves").value(w),
        4f64.ln(),
        1e-6,
    );
}

#[test]
fn three_exponential_cones_give_log_one_plus_c_over_u() {
    // min w s.t. w >= log2(1 + c / u) (NOTES.md form), u = 2.5, c = 7: log2(1 + 2.8).
    let (c, u0) = (7.0f64, 2.5);
    let ln2 = std::f64::consts::LN_2;
    let mut m = Model::new();
    let (w, u, y1, y2, z1, z2) = (m.var(), m.var(), m.var(), m.var(), m.var(), m.var());
    m.eq(u - u0);
    m.exp_cone(Affine::term(w, -ln2), 1.0, y1);
    m.exp_cone(z2, 1.0, y2);
    m.exp_cone(z1, 1.0, u);
    m.le(y1 + y2, 1.0);
    m.le(Affine::constant(c.ln()).plus(w, -ln2), z1 + z2);
    m.minimize(w.into());
    close(
        solver().solve(&m).expect("solves").value(w),
        (1.0 + c / u0).log2(),
        1e-6,
    );
}

#[test]
fn power_cone_cube() {
    // min t s.t. t >= r^3 via (t, 1, r) in K_pow(1/3), r = 2: t = 8.
    let mut m = Model::new();
    let (t, r) = (m.var(), m.var());
    m.pow_cone(t, 1.0, r, 1.0 / 3.0);
    m.eq(r - 2.0);
    m.minimize(t.into());
    close(solver().solve(&m).expect("solves").value(t), 8.0, 1e-5);
}

#[test]
fn without_iterative_refinement_the_cones_reach_the_same_optimum() {
    // max ln(1 + 3x) + r/2 - r^3 s.t. ||(x, r)|| <= 1, r >= 0: exponential, power and
    // second-order cones, what the default design's power, trajectory and joint solves are
    // made of, solved as they are (no refinement of the KKT solves) and as the baselines'.
    let mut m = Model::new();
    let (w, x, t, r) = (m.var(), m.var(), m.var(), m.var());
    m.le_ln(w, Affine::constant(1.0).plus(x, 3.0));
    m.pow_cone(t, 1.0, r, 1.0 / 3.0);
    m.soc(1.0, vec![x.into(), r.into()]);
    m.nonneg(r);
    m.maximize(Affine::sum([(w, 1.0), (r, 0.5), (t, -1.0)]));
    let refined = solver().solve(&m).expect("solves with refinement");
    let mut plain = Solver::new(SolverSettings {
        refinement: false,
        ..SolverSettings::default()
    });
    let unrefined = plain.solve(&m).expect("solves without refinement");
    close(unrefined.objective, refined.objective, 1e-7);
    for v in [x, r] {
        close(unrefined.value(v), refined.value(v), 1e-5);
    }
    // The optimum itself: on the circle, with the objective's gradient
    // (3 / (1 + 3x), 1/2 - 3 r^2) along the normal (x, r).
    let (xs, rs) = (unrefined.value(x), unrefined.value(r));
    close(xs * xs + rs * rs, 1.0, 1e-6);
    assert!(rs > 0.1, "r = {rs}: the optimum is inside the cone r >= 0");
    close(
        3.0 / (1.0 + 3.0 * xs) * rs,
        (0.5 - 3.0 * rs * rs) * xs,
        1e-4,
    );
}

#[test]
fn same_pattern_is_updated_in_place_and_matches_a_fresh_solve() {
    let build = |b: f64, zero_coef: f64| {
        let mut m = Model::new();
        let (x, y) = (m.var(), m.var());
        // The zero coefficient stays in the pattern.
        m.le(Affine::sum([(x, 1.0), (y, zero_coef)]), b);
        m.soc(Affine::constant(b), vec![x.into(), y.into()]);
        m.maximize(x + y * 0.5);
        (m, x)
    };
    let mut s = solver();
    let (m1, _) = build(1.0, 0.0);
    assert!(!s.solve(&m1).expect("solves").reused);
    let (m2, x2) = build(2.0, 1.0);
    let warm = s.solve(&m2).expect("solves");
    assert!(
        warm.reused,
        "same sparsity pattern must reuse the resident solver"
    );
    let fresh = solver().solve(&m2).expect("solves");
    close(warm.value(x2), fresh.value(x2), 1e-7);
    close(warm.objective, fresh.objective, 1e-7);
}

#[test]
fn infeasible_problem_is_a_typed_error() {
    let mut m = Model::new();
    let x = m.var();
    m.ge(x, 1.0);
    m.le(x, 0.0);
    m.minimize(x.into());
    assert!(matches!(solver().solve(&m), Err(ConicError::Infeasible(_))));
}
