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
    let mut buffer = causality::Buffer::start(ctx);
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
        buffer.add_slot(&mut m, Affine::term(lambda[i], recv), forwarded);
    }
    m.maximize(reward);
    let sol: Solution = solver.solve(&m)?;
    Ok(lambda
        .iter()
        .map(|&v| sol.value(v).clamp(0.0, 1.0))
        .collect())
}

/// Sub-slots by which a share may lie above the grid and still round down onto it.
const SNAP_SUBSLOTS: f64 = 1e-3;

/// The paper's sub-slot rounding with `subslots` (eta) sub-slots per slot, rounding the
/// receive share up: forwarding less can never break causality (docs/planner.md, pitfalls).
pub fn round(lambda: &[f64], subslots: u32) -> Vec<f64> {
    let eta = subslots.max(1) as f64;
    lambda
        .iter()
        // A share within a thousandth of a sub-slot above the grid is the interior-point
        // solver's noise (1e-7 of a slot): it must not cost a whole sub-slot. Rounding it
        // down breaks causality by at most that, and `repair` lowers the relay power to match.
        .map(|&l| ((l * eta - SNAP_SUBSLOTS).ceil() / eta).clamp(0.0, 1.0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::conic::SolverSettings;
    use crate::model::Scenario;
    use crate::planner::initial;
    use crate::planner::mission::Mission;

    /// The relay buffer reaches about a thousand rate units at T = 300 s. Its rows are
    /// scaled (module `causality`) so that the LP's receive shares come out exact to the
    /// solver's tolerance: a share 1e-5 off 0 or 1 would be rounded up to a whole sub-slot.
    #[test]
    fn sub_slot_rounding_adds_no_sub_slot_at_t300() {
        let s = Scenario::paper();
        let ctx = Context::new(&s, Mission::from_scenario(&s));
        let n = ctx.n();
        assert_eq!(n, 300);
        let q = initial::straight(&ctx).q;
        let ps = vec![s.source_power_avg_w(); n];
        let pr = vec![s.relay_power_avg_w(); n];
        let links = Links::at(&ctx, &q, &ps, &pr);
        let lambda = solve(&mut Solver::new(SolverSettings::default()), &ctx, &links)
            .expect("the schedule LP solves");
        let rounded = round(&lambda, s.subslots);
        // Sub-slots the rounding adds, one per share that was not already on the grid.
        let added: Vec<(usize, f64)> = lambda
            .iter()
            .zip(&rounded)
            .enumerate()
            .map(|(i, (l, r))| (i, (r - l) * s.subslots as f64))
            .filter(|&(_, d)| d > 0.5)
            .collect();
        assert!(
            added.is_empty(),
            "the rounding added a sub-slot in {} of {n} slots, e.g. {:?}",
            added.len(),
            &added[..added.len().min(5)]
        );
    }
}
