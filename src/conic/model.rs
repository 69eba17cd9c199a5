//! A conic program under construction: variables, cone constraints and a linear objective.

use super::expr::{Affine, Var};

/// The cone an affine vector is constrained to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ConeKind {
    /// Every entry = 0.
    Zero,
    /// Every entry >= 0.
    Nonnegative,
    /// `(t, x) : ||x||_2 <= t`.
    SecondOrder,
    /// `(x, y, z) : y exp(x / y) <= z`, y > 0.
    Exponential,
    /// `(x, y, z) : x^a y^(1-a) >= |z|`, x, y >= 0, with 0 < a < 1.
    Power(f64),
}

/// One cone constraint: the affine vector `exprs` lies in `kind`.
#[derive(Debug, Clone)]
pub(crate) struct ConeBlock {
    pub kind: ConeKind,
    pub exprs: Vec<Affine>,
}

/// A conic program: minimise `cost` subject to cone constraints.
#[derive(Debug, Clone, Default)]
pub struct Model {
    pub(crate) n_vars: usize,
    pub(crate) cost: Affine,
    pub(crate) blocks: Vec<ConeBlock>,
    pub(crate) maximize: bool,
}

impl Model {
    /// An empty model.
    pub fn new() -> Self {
        Model::default()
    }

    /// A new free variable.
    pub fn var(&mut self) -> Var {
        self.n_vars += 1;
        Var(self.n_vars - 1)
    }

    /// `n` new free variables.
    pub fn vars(&mut self, n: usize) -> Vec<Var> {
        (0..n).map(|_| self.var()).collect()
    }

    /// Number of variables.
    pub fn n_vars(&self) -> usize {
        self.n_vars
    }

    /// Number of constraint rows.
    pub fn n_rows(&self) -> usize {
        self.blocks.iter().map(|b| b.exprs.len()).sum()
    }

    /// Minimise `cost` (its constant is reported in the objective value).
    pub fn minimize(&mut self, cost: Affine) {
        self.cost = cost;
        self.maximize = false;
    }

    /// Maximise `reward`.
    pub fn maximize(&mut self, reward: Affine) {
        self.cost = -reward;
        self.maximize = true;
    }

    fn push(&mut self, kind: ConeKind, exprs: Vec<Affine>) {
        self.blocks.push(ConeBlock { kind, exprs });
    }

    /// `e == 0`.
    pub fn eq(&mut self, e: impl Into<Affine>) {
        self.push(ConeKind::Zero, vec![e.into()]);
    }

    /// `e >= 0`.
    pub fn nonneg(&mut self, e: impl Into<Affine>) {
        self.push(ConeKind::Nonnegative, vec![e.into()]);
    }

    /// `lhs <= rhs`.
    pub fn le(&mut self, lhs: impl Into<Affine>, rhs: impl Into<Affine>) {
        self.nonneg(rhs.into() - lhs.into());
    }

    /// `lhs >= rhs`.
    pub fn ge(&mut self, lhs: impl Into<Affine>, rhs: impl Into<Affine>) {
        self.nonneg(lhs.into() - rhs.into());
    }

    /// `||x||_2 <= t`.
    pub fn soc(&mut self, t: impl Into<Affine>, x: Vec<Affine>) {
        let mut exprs = Vec::with_capacity(x.len() + 1);
        exprs.push(t.into());
        exprs.extend(x);
        self.push(ConeKind::SecondOrder, exprs);
    }

    /// Rotated cone `2 x y >= ||z||^2`, `x, y >= 0`, as the ordinary second-order cone
    /// `||(sqrt(2) z, x - y)|| <= x + y` (Clarabel has no rotated cone type; docs/planner.md,
    /// conic forms).
    pub fn rsoc(&mut self, x: impl Into<Affine>, y: impl Into<Affine>, z: Vec<Affine>) {
        let (x, y) = (x.into(), y.into());
        let mut rest: Vec<Affine> = z
            .into_iter()
            .map(|e| e * std::f64::consts::SQRT_2)
            .collect();
        rest.push(x.clone() - y.clone());
        self.soc(x + y, rest);
    }

    /// `(x, y, z) in K_exp`, i.e. `y exp(x / y) <= z`.
    pub fn exp_cone(&mut self, x: impl Into<Affine>, y: impl Into<Affine>, z: impl Into<Affine>) {
        self.push(ConeKind::Exponential, vec![x.into(), y.into(), z.into()]);
    }

    /// `(x, y, z) in K_pow(alpha)`, i.e. `x^alpha y^(1-alpha) >= |z|`.
    pub fn pow_cone(
        &mut self,
        x: impl Into<Affine>,
        y: impl Into<Affine>,
        z: impl Into<Affine>,
        alpha: f64,
    ) {
        self.push(ConeKind::Power(alpha), vec![x.into(), y.into(), z.into()]);
    }

    /// `w <= ln(e)`, for affine `e` (hypograph of the logarithm): `(w, 1, e) in K_exp`.
    pub fn le_ln(&mut self, w: impl Into<Affine>, e: impl Into<Affine>) {
        self.exp_cone(w, 1.0, e);
    }

    /// `t >= exp(e)`: `(e, 1, t) in K_exp`.
    pub fn ge_exp(&mut self, t: impl Into<Affine>, e: impl Into<Affine>) {
        self.exp_cone(e, 1.0, t);
    }
}
