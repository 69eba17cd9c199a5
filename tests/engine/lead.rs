//! How far ahead a replan starts: the lead follows the solves' pace, a trigger late in a
//! slot leads by a slot more, and a long expected solve shortens the lead.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, Input, Output};

use crate::support::{drive, finish_at_pace, replanning, requests, short};

/// The request a moved eavesdropper causes at `now_s`, after a start-up solve at 0 s whose
/// outer iterations on the mission's grid took `per_iteration_s` each.
fn replan_request_at(per_iteration_s: f64, now_s: f64) -> relay_planner::engine::SolveRequest {
    let mut e = Engine::new(short(), replanning());
    let mut out = e.start(0.0);
    let Some(Output::SolveRequested(req)) = out.pop() else {
        panic!("no start-up request")
    };
    let (iters, _) = finish_at_pace(&mut e, &req, 0.0, per_iteration_s);
    assert!(iters > 1.0);
    let out = e.handle(
        now_s,
        Input::Eavesdroppers(vec![Vector2::new(100.0, 100.0)]),
    );
    let reqs = requests(&out);
    assert_eq!(reqs.len(), 1, "{out:?}");
    reqs[0].clone()
}

/// Seconds from `now_s` to the start of a request's first slot (1 s slots from 0 s).
fn time_to_first_slot_s(req: &relay_planner::engine::SolveRequest, now_s: f64) -> f64 {
    f64::from(req.first_slot - 1) * short().slot_s - now_s
}

#[test]
fn slow_solves_start_replans_further_ahead() {
    // 0.4 s per outer iteration on the mission's grid (the coarse grid's counted by their
    // share of slots): a replan, capped at replan_max_iterations, is expected to take
    // 0.4 * cap s, and its plan starts 1.5 times that after the request, at the first slot
    // boundary after, whatever the planner's iteration count.
    let cap = short().replan_max_iterations;
    let needed_s = 1.5 * 0.4 * f64::from(cap);
    assert!(needed_s > 1.0);
    let req = replan_request_at(0.4, 2.5);
    let lead = 1 + (needed_s - 0.5).ceil() as u32;
    assert_eq!(req.first_slot, 3 + lead);
    assert_eq!(req.mission.slots as u32, 40 - (3 + lead - 1));
    assert_eq!(req.scenario.max_iterations, cap);
    let ahead_s = time_to_first_slot_s(&req, 2.5);
    assert!(
        ahead_s >= needed_s && ahead_s < needed_s + 1.0,
        "{ahead_s} s"
    );
}

#[test]
fn a_trigger_late_in_a_slot_leads_by_a_slot_more_when_the_solve_needs_more_than_is_left() {
    // Expected to take 0.4 s, so 0.6 s are needed before the new plan's first slot.
    let cap = f64::from(short().replan_max_iterations);
    let per_iteration_s = 0.4 / cap;
    // Early in slot 6, what is left of it is enough: the plan takes over at slot 7.
    let early = replan_request_at(per_iteration_s, 5.1);
    assert_eq!(early.first_slot, 7);
    // Late in slot 6 it is not: slot 8, not slot 7 with 0.3 s to solve in.
    let late = replan_request_at(per_iteration_s, 5.7);
    assert_eq!(late.first_slot, 8);
    for (req, now_s) in [(&early, 5.1), (&late, 5.7)] {
        let ahead_s = time_to_first_slot_s(req, now_s);
        assert!((0.6..1.6).contains(&ahead_s), "{ahead_s} s from {now_s} s");
    }
}

#[test]
fn a_long_expected_solve_shortens_the_lead_instead_of_skipping_the_replan() {
    let mut e = Engine::new(short(), replanning());
    let out = e.start(0.0);
    let req = requests(&out)[0].clone();
    let result = relay_planner::engine::solve(&req);
    // A start-up solve that took 1000 s: the lead for replans would pass the mission's end.
    e.handle(
        0.0,
        Input::SolveFinished {
            id: req.id,
            result,
            solve_time_s: 1000.0,
        },
    );
    drive(&mut e, 1.0, Input::Tick);
    let out = e.handle(5.5, Input::ReplanRequested);
    let reqs = requests(&out);
    assert_eq!(reqs.len(), 1, "{out:?}");
    assert!(reqs[0].first_slot <= 40 && reqs[0].mission.slots >= 2);
}
