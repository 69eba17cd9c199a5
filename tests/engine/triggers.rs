//! Triggers and their coalescing: failed solves keep the plan, triggers during a solve
//! coalesce, repeated positions ask for nothing, parameter sets in flight and between missions.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, EngineConfig, Input, Output};
use relay_planner::model::Scenario;
use relay_planner::planner::PlanError;

use crate::support::{drive, plans, replanning, requests, short, start};

#[test]
fn failed_solves_and_bad_inputs_keep_the_current_plan() {
    let mut e = Engine::new(
        short(),
        EngineConfig {
            replan_threshold_m: 10.0,
            min_replan_interval_s: 0.0,
        },
    );
    start(&mut e);
    let before = e.current().cloned();
    let out = e.handle(2.2, Input::Eavesdroppers(vec![Vector2::new(f64::NAN, 0.0)]));
    assert!(out
        .iter()
        .any(|o| matches!(o, Output::Log(_, m) if m.contains("rejected"))));
    assert_eq!(e.diagnostics().inputs_rejected, 1);
    // 10,000 eavesdroppers: refused at once with the count and the limit, not planned for.
    let crowd: Vec<_> = (0..10_000)
        .map(|k| Vector2::new(f64::from(k), 0.0))
        .collect();
    let out = e.handle(2.25, Input::Eavesdroppers(crowd));
    assert!(requests(&out).is_empty());
    let why = e.diagnostics().last_rejection.expect("rejected").reason;
    assert!(why.contains("10000") && why.contains("64"), "{why}");
    assert_eq!(e.diagnostics().inputs_rejected, 2);
    let out = e.handle(2.3, Input::Source(Vector2::new(-300.0, 400.0)));
    let Some(Output::SolveRequested(req)) = out
        .iter()
        .find(|o| matches!(o, Output::SolveRequested(_)))
        .cloned()
    else {
        panic!("no request: {out:?}")
    };
    // Inputs during a solve coalesce: no second request while one is in flight.
    let out = e.handle(2.4, Input::Destination(Vector2::new(300.0, 400.0)));
    assert!(!out.iter().any(|o| matches!(o, Output::SolveRequested(_))));
    let out = e.handle(
        2.5,
        Input::SolveFinished {
            id: req.id,
            result: Err(PlanError::NoValidPlan("solver failed".into()).into()),
            solve_time_s: 0.1,
        },
    );
    assert!(out
        .iter()
        .any(|o| matches!(o, Output::Log(_, m) if m.contains("keeping the current plan"))));
    assert_eq!(e.current().cloned(), before);
    // The coalesced destination move is requested next.
    assert!(
        out.iter()
            .any(|o| matches!(o, Output::SolveRequested(r) if r.trigger.contains("destination"))),
        "{out:?}"
    );
}

#[test]
fn coalesced_triggers_keep_the_newest_reason_and_a_count() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let out = e.handle(1.2, Input::Eavesdroppers(vec![Vector2::new(100.0, 0.0)]));
    let first = requests(&out)[0].clone();
    // A tracker at 10 Hz moving it while the solve runs.
    for i in 0..200 {
        let p = Vector2::new(100.0, 20.0 * f64::from(i % 2 + 1) + 100.0);
        e.handle(1.2 + 0.001 * f64::from(i), Input::Eavesdroppers(vec![p]));
    }
    let out = e.handle(
        1.5,
        Input::SolveFinished {
            id: first.id,
            result: Err(PlanError::NoValidPlan("no".into()).into()),
            solve_time_s: 0.1,
        },
    );
    let next = requests(&out);
    assert_eq!(next.len(), 1);
    assert!(
        next[0].trigger.starts_with("eavesdroppers moved"),
        "{}",
        next[0].trigger
    );
    assert!(next[0].trigger.ends_with("earlier)"), "{}", next[0].trigger);
    assert!(next[0].trigger.len() < 80, "{}", next[0].trigger);
}

#[test]
fn a_position_repeated_while_a_plan_waits_for_its_slot_asks_for_nothing() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let moved = Vector2::new(100.0, 100.0);
    // Solved at once, the plan waits for the next slot boundary.
    let out = drive(&mut e, 1.5, Input::Eavesdroppers(vec![moved]));
    assert_eq!(requests(&out).len(), 1);
    assert!(plans(&out).is_empty(), "staged, not yet flying");
    let out = drive(&mut e, 1.6, Input::Eavesdroppers(vec![moved]));
    assert!(requests(&out).is_empty(), "{out:?}");
}

#[test]
fn a_parameter_set_keeps_the_live_positions() {
    let file = short();
    let mut e = Engine::new(file.clone(), replanning());
    start(&mut e);
    let live = Vector2::new(100.0, 150.0);
    drive(&mut e, 1.5, Input::Eavesdroppers(vec![live]));
    drive(&mut e, 2.0, Input::Tick);
    // The door sends the parameter copy of the scenario: the file's eavesdropper, new c2.
    let mut copy = file.clone();
    copy.c2 = 2300.0;
    let out = drive(
        &mut e,
        2.5,
        Input::ParameterSet {
            name: "c2".into(),
            scenario: Box::new(copy),
        },
    );
    let reqs = requests(&out);
    assert_eq!(reqs.len(), 1, "{out:?}");
    assert_eq!(reqs[0].scenario.c2, 2300.0);
    assert_eq!(
        reqs[0].scenario.eavesdroppers_xy_m,
        vec![live],
        "the live position is kept"
    );
    assert_eq!(e.scenario().eavesdroppers_xy_m, vec![live]);
    drive(&mut e, 3.0, Input::Tick);
    // The tracker repeating the live position asks for nothing.
    let out = drive(&mut e, 3.5, Input::Eavesdroppers(vec![live]));
    assert!(requests(&out).is_empty(), "{out:?}");
}

#[test]
fn mission_parameters_are_refused_in_flight_and_taken_for_the_next_mission() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let mut copy = short();
    copy.horizon_s = 20.0;
    let set = |s: &Scenario| Input::ParameterSet {
        name: "horizon_s".into(),
        scenario: Box::new(s.clone()),
    };
    let out = drive(&mut e, 1.5, set(&copy));
    assert!(requests(&out).is_empty());
    assert_eq!(e.diagnostics().inputs_rejected, 1);
    let diagnostics = e.diagnostics();
    let why = &diagnostics
        .last_rejection
        .as_ref()
        .expect("rejected")
        .reason;
    assert!(
        why.contains("horizon_s") && why.contains("mission"),
        "{why}"
    );
    assert_eq!(e.scenario().horizon_s, 40.0);
    for k in 2..=41 {
        drive(&mut e, k as f64, Input::Tick);
    }
    assert!(e.is_complete());
    let out = drive(&mut e, 42.0, set(&copy));
    assert!(
        requests(&out).is_empty(),
        "no replan of a completed mission"
    );
    let out = drive(&mut e, 43.0, Input::ReplanRequested);
    let p = plans(&out);
    assert_eq!(p.len(), 1);
    assert_eq!(
        p[0].plan.slots(),
        20,
        "the next mission has the new horizon"
    );
    // The set made after the last mission does not fire again in the new one.
    let out = drive(&mut e, 49.0, Input::Tick);
    assert!(requests(&out).is_empty(), "{out:?}");
}
