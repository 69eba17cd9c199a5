//! The state file and resuming from it: a saved mission resumes at the current slot, a state
//! that does not fit is refused, and a plan over a limit by rounding only is published at it.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, Input};

use crate::support::{drive, fly, plans, replanning, requests, setpoints, short, start};

/// A mission flown to slot 10 (after one replan), saved, and the engine that kept flying it.
fn saved_at_slot_10() -> (relay_planner::engine::state::MissionState, Engine) {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    fly(&mut e, 1, 4);
    drive(
        &mut e,
        4.5,
        Input::Eavesdroppers(vec![Vector2::new(150.0, -150.0)]),
    );
    fly(&mut e, 5, 9);
    assert_eq!(e.current().map(|c| c.plan_id), Some(2), "the replan flies");
    assert_eq!(e.flown().slots, 10);
    let state = e
        .mission_state("/uav1/relay_planner")
        .expect("a mission flies");
    (state, e)
}

#[test]
fn a_saved_mission_resumes_at_the_current_slot_with_its_plan_ledger_and_positions() {
    use relay_planner::engine::state::MissionState;
    let (state, mut kept) = saved_at_slot_10();
    let back = MissionState::from_json(&state.to_json()).expect("its own file reads back");
    assert_eq!(back, state);
    // No node ran for slots 11..14; the new one starts during slot 15.
    let (mut e, out) = Engine::resume(&short(), back, "/uav1/relay_planner", 14.2).unwrap();
    let republished = plans(&out);
    assert_eq!(republished.len(), 1, "the plan in force is published again");
    assert_eq!(republished[0].plan_id, 2);
    let logs = format!("{out:?}");
    assert!(
        logs.contains("slots 11..14 passed while no node ran"),
        "{logs}"
    );
    assert!(
        logs.contains("resumed the saved mission at slot 15 of 40"),
        "{logs}"
    );
    assert_eq!(
        e.scenario().eavesdroppers_xy_m,
        vec![Vector2::new(150.0, -150.0)]
    );
    // The mission that kept flying: its ledger after slot 14 is the resumed one's.
    fly(&mut kept, 10, 13);
    assert_eq!(e.flown(), kept.flown());
    // Slot 15 is flown from the saved plan, and a replan from the current slot follows.
    let out = drive(&mut e, 14.2, Input::Tick);
    let sp = setpoints(&out);
    assert_eq!(sp.len(), 1, "{out:?}");
    assert_eq!((sp[0].slot, sp[0].plan_id), (15, 2));
    let plan = &state.plan;
    let i = (15 - plan.first_slot + 1) as usize;
    assert_eq!(sp[0].position_m, plan.plan.position_m[i]);
    let reqs = requests(&out);
    assert_eq!(reqs.len(), 1, "{out:?}");
    assert_eq!(reqs[0].trigger, "resumed");
    assert_eq!(reqs[0].first_slot, 16);
    let next = drive(&mut e, 15.0, Input::Tick);
    let taken = plans(&next);
    assert_eq!(taken.len(), 1, "{next:?}");
    assert_eq!(
        (taken[0].first_slot, taken[0].plan_id),
        (16, state.next_plan_id)
    );
}

#[test]
fn a_state_of_another_node_mission_or_format_or_one_that_breaks_a_limit_is_refused() {
    use relay_planner::engine::state::{MissionState, StateError};
    let (state, _) = saved_at_slot_10();
    let node = "/uav1/relay_planner";
    let resume = |s: MissionState, now: f64| Engine::resume(&short(), s, node, now).map(|_| ());
    let err = Engine::resume(&short(), state.clone(), "/uav2/relay_planner", 11.0).unwrap_err();
    assert!(matches!(err, StateError::OtherNode { .. }), "{err}");
    assert!(err.to_string().contains("/uav1/relay_planner"), "{err}");
    let mut longer = short();
    longer.horizon_s = 80.0;
    let err = Engine::resume(&longer, state.clone(), node, 11.0).unwrap_err();
    assert!(err.to_string().contains("horizon_s = 40"), "{err}");
    for text in [
        "",
        "{}",
        "[1, 2]",
        "not json",
        "{\"format\": \"something else\"}",
    ] {
        let err = MissionState::from_json(text).unwrap_err();
        assert!(matches!(err, StateError::NotAState(_)), "{text}: {err}");
    }
    let newer = state.to_json().replace("\"version\":1", "\"version\":2");
    assert!(matches!(
        MissionState::from_json(&newer).unwrap_err(),
        StateError::Version { found } if found == "2"
    ));
    let text = state
        .to_json()
        .replace("\"version\":1", "\"version\":\"1\"");
    let err = MissionState::from_json(&text).unwrap_err();
    assert!(err.to_string().contains("state version \"1\""), "{err}");
    // A plan that jumps 5 km in a slot breaks the speed limit: never flown.
    let mut jump = state.clone();
    jump.plan.plan.position_m[20].x += 5000.0;
    let err = resume(jump, 11.0).unwrap_err();
    assert!(err.to_string().contains("its plan breaks"), "{err}");
    let mut short_plan = state.clone();
    short_plan.plan.first_slot += 1;
    let err = resume(short_plan, 11.0).unwrap_err();
    assert!(err.to_string().contains("covers slots"), "{err}");
    let mut spent = state.clone();
    spent.flown.relay_j = -1.0;
    assert!(resume(spent, 11.0)
        .unwrap_err()
        .to_string()
        .contains("ledger"));
    let err = resume(state.clone(), -5.0).unwrap_err();
    assert!(err.to_string().contains("another clock"), "{err}");
    // Each field that could make the resumed mission misbehave, out of its range.
    type Case = (&'static str, fn(&mut MissionState));
    let cases: Vec<Case> = vec![
        ("another clock", |s| s.mission_start_s = -1e300),
        ("was sent, but now is slot", |s| s.last_setpoint_slot = 30),
        ("marked complete", |s| s.complete = true),
        ("final velocity", |s| {
            s.final_velocity_mps = Some(Vector2::new(1e6, 1e6))
        }),
        ("plan id", |s| {
            s.plan.plan_id = u32::MAX;
            s.next_plan_id = u32::MAX;
        }),
        ("plan id", |s| s.plan.plan_id = s.next_plan_id),
        ("ledger", |s| s.flown.flown_s = 1e300),
        ("ledger", |s| s.flown.slots = u32::MAX),
        ("plans published", |s| s.plans_published = u32::MAX),
        ("relay buffer", |s| s.plan.plan.initial_buffer_bits = 1e300),
        ("its own scenario", |s| s.plan.scenario.horizon_s = 120.0),
    ];
    for (why, spoil) in cases {
        let mut bad = state.clone();
        spoil(&mut bad);
        let err = resume(bad, 11.0).unwrap_err();
        assert!(err.to_string().contains(why), "{why}: {err}");
    }
    // Past its end: complete, nothing more flown.
    let (mut e, _) = Engine::resume(&short(), state, node, 100.0).unwrap();
    let out = drive(&mut e, 100.0, Input::Tick);
    assert!(e.is_complete() && setpoints(&out).is_empty(), "{out:?}");
    assert_eq!(e.flown().slots, 40);
}

#[test]
fn a_saved_plan_over_a_limit_by_rounding_only_is_published_at_the_limit() {
    let (mut state, _) = saved_at_slot_10();
    // Limits lowered so that the plan's fastest state and largest acceleration are over them
    // by 5e-7 (validation accepts 1e-6), as a file written by a planner with other rounding.
    let plan = &state.plan.plan;
    let n = plan.velocity_mps.len();
    let speed = |i: usize| plan.velocity_mps[i].norm();
    let fastest = (0..n)
        .max_by(|&i, &j| speed(i).total_cmp(&speed(j)))
        .expect("states");
    assert!(
        fastest > 0 && fastest < n - 1,
        "the fastest state is planned, not a given boundary velocity: {fastest}"
    );
    let v_max = speed(fastest) / (1.0 + 5e-7);
    let a_max = plan
        .acceleration_mps2
        .iter()
        .map(|a| a.norm())
        .fold(0.0, f64::max)
        / (1.0 + 5e-7);
    for s in [&mut state.scenario, &mut state.plan.scenario] {
        s.v_max_mps = v_max;
        s.a_max_mps2 = a_max;
    }
    let first_slot = state.plan.first_slot;
    // Within validation's tolerance: resumed, not refused.
    let (mut e, out) = Engine::resume(&short(), state, "/uav1/relay_planner", 10.2)
        .expect("a plan over a limit by rounding only resumes");
    let republished = plans(&out);
    assert_eq!(republished.len(), 1);
    let p = &republished[0].plan;
    assert!(
        p.velocity_mps[1..n - 1].iter().all(|v| v.norm() <= v_max),
        "{p:?}"
    );
    assert!(
        p.acceleration_mps2.iter().all(|a| a.norm() <= a_max),
        "{p:?}"
    );
    assert!(
        (p.velocity_mps[fastest].norm() - v_max).abs() <= 1e-9 * v_max,
        "brought to the limit, not below it"
    );
    // The setpoint of the slot that state `fastest` begins (its velocity) reads at the limit.
    let slot = first_slot + fastest as u32;
    let mut sent = Vec::new();
    for k in 11..=slot {
        sent.extend(
            setpoints(&drive(&mut e, f64::from(k) - 1.0, Input::Tick))
                .into_iter()
                .cloned(),
        );
    }
    assert!(
        sent.iter().all(|s| s.velocity_mps.norm() <= v_max),
        "{sent:?}"
    );
}
