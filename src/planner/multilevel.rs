//! The multilevel start: plan the mission on a coarse slot grid, where an outer iteration is
//! several times cheaper and the climb of Algorithm 1 takes as many iterations, then carry the
//! plan to the fine grid exactly and finish there.
//!
//! Holding a coarse slot's acceleration over its f fine slots reproduces the coarse positions
//! and velocities at the coarse slot boundaries exactly (the kinematics of eq.
//! location_va_relationship are exact for constant acceleration), and speed and acceleration
//! stay within their limits between them (|v| is convex along a straight line in v). Powers
//! and receive fractions are held per coarse slot, so budgets hold as averages; the repair
//! then makes causality exact on the fine grid.
//!
//! A warm replan goes the other way first ([`restrict`]): the plan being flown, carried to the
//! coarse grid, climbs there for a few iterations and comes back.

use nalgebra::Vector2;

use super::context::{Context, Iterate, Trajectory};
use super::initial::project;
use super::mission::Mission;
use super::observe::Observer;
use super::repair::repair;
use super::PlanError;
use crate::model::{energy::propulsion_power_w, Scenario};

/// Fewest slots a coarse grid may have: below this the double circle does not fit.
const MIN_COARSE_SLOTS: usize = 20;
/// Longest coarse slot, s: coarser grids misjudge the channel along the path.
const MAX_COARSE_SLOT_S: f64 = 5.0;

/// The number of fine slots per coarse slot, or `None` when no coarse grid of at least
/// [`MIN_COARSE_SLOTS`] slots of at most [`MAX_COARSE_SLOT_S`] divides the mission.
pub fn factor(s: &Scenario, mission: &Mission) -> Option<usize> {
    let n = mission.slots;
    let max_f = ((MAX_COARSE_SLOT_S / s.slot_s + 1e-9).floor() as usize).min(n / MIN_COARSE_SLOTS);
    (2..=max_f).rev().find(|&f| n.is_multiple_of(f))
}

/// The scenario and mission on the grid with slots `f` times longer.
pub fn coarsen(s: &Scenario, mission: &Mission, f: usize) -> (Scenario, Mission) {
    let mut cs = s.clone();
    cs.slot_s = s.slot_s * f as f64;
    let cm = Mission {
        slots: mission.slots / f,
        ..mission.clone()
    };
    (cs, cm)
}

/// The coarse iterate carried to the fine grid of `fine` (acceleration, powers and receive
/// fractions held per coarse slot; positions and velocities integrated with the fine slot).
fn refine(fine: &Context, coarse: &Iterate, f: usize) -> Iterate {
    let dt = fine.scenario.slot_s;
    let n = fine.n();
    let mut q = Vec::with_capacity(n + 1);
    let mut v = Vec::with_capacity(n + 1);
    let mut a = Vec::with_capacity(n);
    let hold = |x: &[f64]| -> Vec<f64> { (0..n).map(|i| x[i / f]).collect() };
    for c in 0..coarse.traj.a.len() {
        // Start each coarse slot from its own boundary state, so rounding never accumulates.
        let (mut qi, mut vi) = (coarse.traj.q[c], coarse.traj.v[c]);
        let ac = coarse.traj.a[c];
        for _ in 0..f {
            q.push(qi);
            v.push(vi);
            a.push(ac);
            qi += vi * dt + ac * (0.5 * dt * dt);
            vi += ac * dt;
        }
    }
    let last = |x: &[Vector2<f64>]| x.last().copied().unwrap_or_default();
    q.push(last(&coarse.traj.q));
    v.push(last(&coarse.traj.v));
    Iterate {
        traj: Trajectory { q, v, a },
        ps_w: hold(&coarse.ps_w),
        pr_w: hold(&coarse.pr_w),
        lambda: hold(&coarse.lambda),
    }
}

/// [`refine`], then repaired on the fine grid: the start of the fine run.
pub fn transfer(fine: &Context, coarse: &Iterate, f: usize) -> Iterate {
    let mut it = refine(fine, coarse, f);
    repair(fine, &mut it);
    it
}

/// An iterate of the fine grid carried to the grid of `coarse`, `f` fine slots per coarse
/// slot: the coarse path closest to its positions at the coarse slot boundaries
/// ([`project`]: the coarse kinematics cannot follow the fine accelerations exactly), with
/// its powers and receive fractions averaged over each coarse slot, so the average-power
/// budgets hold as they did. The run from it repairs causality.
pub fn restrict(
    coarse: &Context,
    fine: &Iterate,
    f: usize,
    obs: &dyn Observer,
) -> Result<Iterate, PlanError> {
    let nc = coarse.n();
    let n = nc * f;
    let lengths = [
        ("positions", fine.traj.q.len(), n + 1),
        ("source powers", fine.ps_w.len(), n),
        ("relay powers", fine.pr_w.len(), n),
        ("receive fractions", fine.lambda.len(), n),
    ];
    if f == 0 {
        return Err(PlanError::NoValidPlan(
            "no coarse grid of 0 slots per slot".into(),
        ));
    }
    if let Some((what, got, want)) = lengths.into_iter().find(|(_, got, want)| got != want) {
        return Err(PlanError::NoValidPlan(format!(
            "a plan with {got} {what} does not fit {nc} coarse slots of {f} ({want} expected)"
        )));
    }
    let waypoints: Vec<Vector2<f64>> = (0..=nc).map(|c| fine.traj.q[c * f]).collect();
    let traj = project(coarse, &waypoints, obs)?;
    let mean = |x: &[f64]| -> Vec<f64> {
        x.chunks_exact(f)
            .map(|c| c.iter().sum::<f64>() / f as f64)
            .collect()
    };
    Ok(Iterate {
        traj,
        ps_w: mean(&fine.ps_w),
        pr_w: mean(&fine.pr_w),
        lambda: mean(&fine.lambda),
    })
}

/// Propulsion energy of a coarse trajectory flown with its accelerations held, charged by the
/// context's propulsion rule, J: with [`Propulsion::fine_slots`] exactly the energy of the
/// plan [`refine`] makes of it.
///
/// [`Propulsion::fine_slots`]: super::context::Propulsion::fine_slots
pub fn held_energy_j(ctx: &Context, it: &Iterate) -> f64 {
    let dt = ctx.scenario.slot_s;
    let offsets = ctx.propulsion.offsets();
    let weight = dt / offsets.len() as f64;
    let mut e = 0.0;
    for (v, a) in it.traj.v.iter().zip(&it.traj.a) {
        for &offset in offsets {
            let vk = v + a * (offset * dt);
            e += propulsion_power_w(ctx.scenario, &vk, a) * weight;
        }
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refine_reproduces_the_coarse_states_and_holds_the_controls() {
        let s = Scenario::paper();
        let mission = Mission::from_scenario(&s);
        let f = factor(&s, &mission).expect("300 slots divide");
        assert_eq!(f, 5);
        let (cs, cm) = coarsen(&s, &mission, f);
        assert_eq!(cm.slots, 60);
        assert_eq!(cs.slot_s, 5.0);
        // A coarse trajectory with varying acceleration, integrated on the coarse grid.
        let nc = cm.slots;
        let dt = cs.slot_s;
        let a: Vec<Vector2<f64>> = (0..nc)
            .map(|c| Vector2::new((c as f64 * 0.3).sin(), (c as f64 * 0.7).cos()) * 2.0)
            .collect();
        let (mut q, mut v) = (vec![s.start_xy_m], vec![Vector2::new(25.0, 3.0)]);
        for c in 0..nc {
            q.push(q[c] + v[c] * dt + a[c] * (0.5 * dt * dt));
            v.push(v[c] + a[c] * dt);
        }
        let coarse = Iterate {
            traj: Trajectory { q, v, a },
            ps_w: (0..nc).map(|c| c as f64 * 1e-4).collect(),
            pr_w: (0..nc).map(|c| (nc - c) as f64 * 1e-4).collect(),
            lambda: (0..nc).map(|c| if c < 30 { 1.0 } else { 0.25 }).collect(),
        };
        let fine_ctx = Context::new(&s, mission.clone());
        let fine = refine(&fine_ctx, &coarse, f);
        assert_eq!(fine.traj.q.len(), 301);
        assert_eq!(fine.traj.a.len(), 300);
        for c in 0..=nc {
            assert!((fine.traj.q[c * f] - coarse.traj.q[c]).norm() < 1e-9);
            assert!((fine.traj.v[c * f] - coarse.traj.v[c]).norm() < 1e-9);
        }
        // The fine kinematics hold exactly, slot by slot.
        for i in 0..300 {
            let (q0, v0, a0) = (fine.traj.q[i], fine.traj.v[i], fine.traj.a[i]);
            let q1 = q0 + v0 * s.slot_s + a0 * (0.5 * s.slot_s * s.slot_s);
            assert!((fine.traj.q[i + 1] - q1).norm() < 1e-8, "q at {i}");
            assert!((fine.traj.v[i + 1] - (v0 + a0 * s.slot_s)).norm() < 1e-9);
            assert_eq!(fine.lambda[i], coarse.lambda[i / f]);
            assert_eq!(fine.ps_w[i], coarse.ps_w[i / f]);
        }
        let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
        assert!((mean(&fine.ps_w) - mean(&coarse.ps_w)).abs() < 1e-15);
    }

    #[test]
    fn restrict_undoes_refine() {
        // A coarse plan carried to the fine grid and back is the coarse plan again: its
        // boundary positions lie on a coarse path, and its controls were held per slot.
        let s = Scenario::paper();
        let mission = Mission::from_scenario(&s);
        let (cs, cm) = coarsen(&s, &mission, 5);
        let coarse_ctx = Context::new(&cs, cm);
        let nc = coarse_ctx.n();
        let waypoints: Vec<Vector2<f64>> = (0..=nc)
            .map(|c| {
                let t = c as f64 / nc as f64;
                s.start_xy_m
                    + (s.final_xy_m - s.start_xy_m) * t
                    + Vector2::new(0.0, 300.0 * (t * 3.0).sin() * t * (1.0 - t))
            })
            .collect();
        let traj = project(&coarse_ctx, &waypoints, &crate::planner::Silent).expect("projection");
        let coarse = Iterate {
            traj,
            ps_w: (0..nc).map(|c| 0.01 + c as f64 * 1e-4).collect(),
            pr_w: (0..nc).map(|c| 0.02 - c as f64 * 1e-4).collect(),
            lambda: (0..nc).map(|c| if c < 30 { 0.75 } else { 0.25 }).collect(),
        };
        let fine = refine(&Context::new(&s, mission), &coarse, 5);
        let back = restrict(&coarse_ctx, &fine, 5, &crate::planner::Silent).expect("restrict");
        for c in 0..=nc {
            assert!(
                (back.traj.q[c] - coarse.traj.q[c]).norm() < 1e-3,
                "q at {c}: {} against {}",
                back.traj.q[c],
                coarse.traj.q[c]
            );
        }
        for c in 0..nc {
            assert!((back.ps_w[c] - coarse.ps_w[c]).abs() < 1e-15);
            assert!((back.pr_w[c] - coarse.pr_w[c]).abs() < 1e-15);
            assert!((back.lambda[c] - coarse.lambda[c]).abs() < 1e-15);
        }
        // A plan the coarse grid cannot follow exactly (powers varying within each coarse
        // slot, a path wiggling within them): the nearest coarse path, the averages kept.
        let fine_ctx = Context::new(&s, Mission::from_scenario(&s));
        let wiggle: Vec<Vector2<f64>> = fine
            .traj
            .q
            .iter()
            .enumerate()
            .map(|(i, q)| q + Vector2::new(0.0, 4.0 * (i as f64 * 1.3).sin()))
            .collect();
        let traj = project(&fine_ctx, &wiggle, &crate::planner::Silent).expect("projection");
        let varied = Iterate {
            traj,
            ps_w: (0..300).map(|i| 0.01 + (i % 5) as f64 * 1e-3).collect(),
            ..fine.clone()
        };
        let back = restrict(&coarse_ctx, &varied, 5, &crate::planner::Silent).expect("restrict");
        let mut worst_m: f64 = 0.0;
        for c in 0..=nc {
            worst_m = worst_m.max((back.traj.q[c] - varied.traj.q[c * 5]).norm());
        }
        assert!(
            worst_m < 10.0,
            "{worst_m} m from the plan's boundary positions"
        );
        assert!(
            (back.traj.q[nc] - s.final_xy_m).norm() < 1e-3,
            "the final point kept"
        );
        for c in 0..nc {
            assert!((back.ps_w[c] - 0.012).abs() < 1e-15, "{}", back.ps_w[c]);
        }
        // A plan of another length is refused with the reason.
        let short = Iterate {
            ps_w: fine.ps_w[..10].to_vec(),
            ..fine
        };
        let e = restrict(&coarse_ctx, &short, 5, &crate::planner::Silent).unwrap_err();
        assert!(e.to_string().contains("10 source powers"), "{e}");
        assert!(e.to_string().contains("300 expected"), "{e}");
    }

    #[test]
    fn short_missions_and_prime_slot_counts_have_no_coarse_grid() {
        let mut s = Scenario::paper();
        s.horizon_s = 30.0;
        assert_eq!(
            factor(&s, &Mission::from_scenario(&s)),
            None,
            "at most 15 coarse slots"
        );
        s.horizon_s = 60.0;
        assert_eq!(
            factor(&s, &Mission::from_scenario(&s)),
            Some(3),
            "20 slots of 3 s"
        );
        s.horizon_s = 101.0;
        assert_eq!(
            factor(&s, &Mission::from_scenario(&s)),
            None,
            "101 is prime"
        );
        s.horizon_s = 100.0;
        assert_eq!(factor(&s, &Mission::from_scenario(&s)), Some(5));
    }

    #[test]
    fn the_two_point_rule_charges_a_turn_nearly_as_the_mission_grid_does() {
        use super::super::context::Propulsion;
        use crate::model::evaluate;
        // A coarse trajectory turning hard at the limit of its acceleration: the speed dips
        // inside each coarse slot, which the first velocity does not see.
        let s = Scenario::paper();
        let mission = Mission::from_scenario(&s);
        let f = factor(&s, &mission).expect("300 slots divide");
        let (cs, cm) = coarsen(&s, &mission, f);
        let nc = cm.slots;
        let dt = cs.slot_s;
        let (mut q, mut v, mut a) = (vec![s.start_xy_m], vec![Vector2::new(15.0, 0.0)], vec![]);
        for c in 0..nc {
            // Against the velocity, turned a little: the speed falls, then rises again.
            let ac = Vector2::new(-v[c].y, v[c].x).normalize() * 3.0 - v[c].normalize() * 1.5;
            q.push(q[c] + v[c] * dt + ac * (0.5 * dt * dt));
            v.push(v[c] + ac * dt);
            a.push(ac);
        }
        let coarse = Iterate {
            traj: Trajectory { q, v, a },
            ps_w: vec![1e-3; nc],
            pr_w: vec![1e-3; nc],
            lambda: vec![0.5; nc],
        };
        let fine_ctx = Context::new(&s, mission.clone());
        let flown = evaluate(&s, &refine(&fine_ctx, &coarse, f).to_plan(&fine_ctx)).energy_j;
        let energy = |rule: Propulsion| {
            held_energy_j(
                &Context::new(&cs, cm.clone()).with_propulsion(rule),
                &coarse,
            )
        };
        let exact = energy(Propulsion::fine_slots(f));
        let two_point = energy(Propulsion::gauss_two_point(f));
        let first = energy(Propulsion::first_velocity());
        assert!((exact - flown).abs() < 1e-6 * flown, "{exact} {flown}");
        let err = |e: f64| (e - flown).abs() / flown;
        assert!(
            err(first) > 0.01,
            "the first velocity misses the dips: {first} {flown}"
        );
        assert!(
            err(two_point) < 0.2 * err(first),
            "two points {two_point}, first velocity {first}, flown {flown}"
        );
    }

    #[test]
    fn the_two_point_rule_integrates_cubics_over_the_fine_slots_exactly() {
        use super::super::context::Propulsion;
        // The fine slots' indices k = 0..f-1 read as the interval [-1/2, f - 1/2], in
        // fractions of the coarse slot: a length of 1 from -1/(2f).
        let p = |t: f64| 4.0 * t.powi(3) - 2.0 * t * t + 0.5 * t + 1.0;
        let antiderivative = |t: f64| t.powi(4) - 2.0 / 3.0 * t.powi(3) + 0.25 * t * t + t;
        for f in [3, 4, 5] {
            let rule = Propulsion::gauss_two_point(f);
            let offsets = rule.offsets();
            assert_eq!(offsets.len(), 2);
            let mean = offsets.iter().map(|&t| p(t)).sum::<f64>() / 2.0;
            let lo = -0.5 / f as f64;
            let integral = antiderivative(lo + 1.0) - antiderivative(lo);
            assert!(
                (mean - integral).abs() < 1e-12,
                "f = {f}: {mean} {integral}"
            );
            assert!(
                offsets.iter().all(|&t| (0.0..1.0).contains(&t)),
                "{offsets:?}"
            );
        }
        assert_eq!(Propulsion::first_velocity().offsets(), &[0.0]);
        assert!(Propulsion::first_velocity().is_first_velocity());
        assert_eq!(Propulsion::fine_slots(4).offsets(), &[0.0, 0.25, 0.5, 0.75]);
        // Two fine slots are summed exactly at the same cost.
        assert_eq!(Propulsion::gauss_two_point(2), Propulsion::fine_slots(2));
        assert!(!Propulsion::gauss_two_point(5).is_first_velocity());
    }
}
