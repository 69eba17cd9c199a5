//! How near a limit counts as within it: the tolerance `validate` judges inequality limits
//! by, apart so that a plan's rounding to its limits (`Plan::with_limits_rounded`) uses the
//! same rule without depending on the validator.

/// Relative tolerance on inequality limits (speed, acceleration, power budgets).
pub(crate) const TOL_REL: f64 = 1e-6;

/// Whether a norm `x` keeps to its `limit` up to the tolerance on inequality limits.
pub(crate) fn within_limit(x: f64, limit: f64) -> bool {
    x <= limit * (1.0 + TOL_REL) + 1e-9
}

/// Whether velocity `i` of an `n`-slot plan is given, not planned: a replan's boundary
/// states v\[0\] and v\[N\] when it must end at `velocity_final`. The speed limit does not
/// bind them (see `validate_with`).
pub(crate) fn velocity_given(
    velocity_final: Option<nalgebra::Vector2<f64>>,
    i: usize,
    n: usize,
) -> bool {
    velocity_final.is_some() && (i == 0 || i == n)
}
