//! A thin conic modelling layer over Clarabel.
//!
//! Variables and affine expressions ([`Var`], [`Affine`]), constraints that put an affine
//! vector in a cone (zero, nonnegative, second-order, exponential, power), assembly to
//! Clarabel's CSC form, and a [`Solver`] that keeps one Clarabel instance per sparsity
//! pattern and updates its data in place when the pattern repeats. Nothing else in the crate
//! touches Clarabel's matrices.
//!
//! Cone conventions are Clarabel's (docs/planner.md, conic forms):
//! `K_exp = closure{(x, y, z) : y > 0, y exp(x / y) <= z}`,
//! `K_pow(a) = {(x, y, z) : x^a y^(1-a) >= |z|, x, y >= 0}`.

mod expr;
mod model;
mod solver;

pub use expr::{Affine, Var};
pub use model::{ConeKind, Model};
pub use solver::{ConicError, Solution, SolveStats, SolveStatus, Solver, SolverSettings};
