//! (P1.1): the relaxed receive/forward schedule for fixed powers and trajectory, an LP with
//! information causality in banded relay-buffer form, and the sub-slot rounding.

use super::causality;
use super::context::{Context, Links};
use crate::conic::{Affine, ConicError, Model, Solution, Solver};

/// Weight that breaks ties towards receiving (more buffered bits never hurt), relative to the
/// secrecy objective.
const RECEIVE_TIE_BREAK: f64 = 1e-6;

/// Solves (P1.1) for full-slot rates `links`; returns lambda (relaxed, in [0, 1]).
pub fn solve(solver: &mut Solver, ctx: &Context, links: &Links) -> Result<Vec<f64>, ConicError> {
    let n = ctx.n();
    let mut m = Model::new();
    let lambda = m.vars(n);
    let mut reward = Affine::zero();
    let mut prev = Affine::constant(ctx.buffer0);
    for i in 0..n {
        let recv = (links.sr[i] - links.se[i]).max(0.0);
        let (rd, secrecy) = (links.rd[i], links.rd[i] - links.re[i]);
        m.nonneg(lambda[i]);
        m.le(lambda[i], 1.0);
        // (1 - lambda) secrecy, constant dropped.
        reward.add_term(
            lambda[i],
            -secrecy / n as f64 + RECEIVE_TIE_BREAK * recv / n as f64,
        );
        // forwarded (1 - lambda) rd <= buffer before the slot (eq. casual_c_lambda).
        let forwarded = Affine::constant(rd).plus(lambda[i], -rd);
        causality::add_slot(&mut m, &mut prev, Affine::term(lambda[i], recv), forwarded);
    }
    m.maximize(reward);
    let sol: Solution = solver.solve(&m)?;
    Ok(lambda
        .iter()
        .map(|&v| sol.value(v).clamp(0.0, 1.0))
        .collect())
}

/// The paper's sub-slot rounding with `subslots` (eta) sub-slots per slot, rounding the
/// receive share up: forwarding less can never break causality (NOTES, pitfalls).
pub fn round(lambda: &[f64], subslots: u32) -> Vec<f64> {
    let eta = subslots.max(1) as f64;
    lambda
        .iter()
        // The small offset keeps solver noise (0.0100000001) from costing a whole sub-slot.
        .map(|&l| ((l * eta - 1e-6).ceil() / eta).clamp(0.0, 1.0))
        .collect()
}
