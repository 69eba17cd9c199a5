//! Variables and affine expressions.

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// A scalar decision variable of a [`crate::conic::Model`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Var(pub(crate) usize);

impl Var {
    /// Column index in the assembled problem.
    pub fn index(self) -> usize {
        self.0
    }
}

/// `constant + sum coef * var`. Terms with a zero coefficient are kept on purpose: the
/// sparsity pattern must not depend on the data, so that a problem rebuilt with new numbers
/// can be updated in place.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Affine {
    pub(crate) terms: Vec<(usize, f64)>,
    pub(crate) constant: f64,
}

impl Affine {
    /// The zero expression.
    pub fn zero() -> Self {
        Affine::default()
    }

    /// A constant.
    pub fn constant(c: f64) -> Self {
        Affine {
            terms: Vec::new(),
            constant: c,
        }
    }

    /// `coef * var`.
    pub fn term(var: Var, coef: f64) -> Self {
        Affine {
            terms: vec![(var.0, coef)],
            constant: 0.0,
        }
    }

    /// `sum coef_i * var_i`.
    pub fn sum(terms: impl IntoIterator<Item = (Var, f64)>) -> Self {
        Affine {
            terms: terms.into_iter().map(|(v, c)| (v.0, c)).collect(),
            constant: 0.0,
        }
    }

    /// Adds `coef * var` in place (builder style).
    pub fn add_term(&mut self, var: Var, coef: f64) -> &mut Self {
        self.terms.push((var.0, coef));
        self
    }

    /// `self + coef * var`.
    pub fn plus(mut self, var: Var, coef: f64) -> Self {
        self.terms.push((var.0, coef));
        self
    }

    /// `self + c`.
    pub fn plus_const(mut self, c: f64) -> Self {
        self.constant += c;
        self
    }

    /// The constant part.
    pub fn constant_part(&self) -> f64 {
        self.constant
    }

    /// Value at the point `x` (indexed by variable).
    pub fn value(&self, x: &[f64]) -> f64 {
        self.constant + self.terms.iter().map(|&(i, c)| c * x[i]).sum::<f64>()
    }

    /// Merges repeated variables, keeping first-appearance order (and zero coefficients).
    pub(crate) fn compacted(&self) -> Vec<(usize, f64)> {
        let mut out: Vec<(usize, f64)> = Vec::with_capacity(self.terms.len());
        for &(i, c) in &self.terms {
            match out.iter_mut().find(|(j, _)| *j == i) {
                Some(t) => t.1 += c,
                None => out.push((i, c)),
            }
        }
        out
    }
}

impl From<Var> for Affine {
    fn from(v: Var) -> Self {
        Affine::term(v, 1.0)
    }
}

impl From<f64> for Affine {
    fn from(c: f64) -> Self {
        Affine::constant(c)
    }
}

impl AddAssign<&Affine> for Affine {
    fn add_assign(&mut self, rhs: &Affine) {
        self.terms.extend_from_slice(&rhs.terms);
        self.constant += rhs.constant;
    }
}

impl SubAssign<&Affine> for Affine {
    fn sub_assign(&mut self, rhs: &Affine) {
        self.terms.extend(rhs.terms.iter().map(|&(i, c)| (i, -c)));
        self.constant -= rhs.constant;
    }
}

impl<T: Into<Affine>> Add<T> for Affine {
    type Output = Affine;
    fn add(mut self, rhs: T) -> Affine {
        self += &rhs.into();
        self
    }
}

impl<T: Into<Affine>> Sub<T> for Affine {
    type Output = Affine;
    fn sub(mut self, rhs: T) -> Affine {
        self -= &rhs.into();
        self
    }
}

impl Mul<f64> for Affine {
    type Output = Affine;
    fn mul(mut self, k: f64) -> Affine {
        for t in &mut self.terms {
            t.1 *= k;
        }
        self.constant *= k;
        self
    }
}

impl Neg for Affine {
    type Output = Affine;
    fn neg(self) -> Affine {
        self * -1.0
    }
}

impl<T: Into<Affine>> Add<T> for Var {
    type Output = Affine;
    fn add(self, rhs: T) -> Affine {
        Affine::from(self) + rhs
    }
}

impl<T: Into<Affine>> Sub<T> for Var {
    type Output = Affine;
    fn sub(self, rhs: T) -> Affine {
        Affine::from(self) - rhs
    }
}

impl Mul<f64> for Var {
    type Output = Affine;
    fn mul(self, k: f64) -> Affine {
        Affine::term(self, k)
    }
}

impl Neg for Var {
    type Output = Affine;
    fn neg(self) -> Affine {
        Affine::term(self, -1.0)
    }
}
