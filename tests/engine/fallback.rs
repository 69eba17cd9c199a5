//! Limits lowered in flight: the plan in force that breaks them gives way to the fallback,
//! then to a replan within them; a start-up plan made under the old limits is planned again.

use relay_planner::engine::{Engine, EngineConfig, Input, Output};

use crate::support::{drive, plans, replanning, requests, setpoints, short, start};

/// An engine that has sent slot 2 of its start-up plan, told at 1.5 s of a speed limit
/// 2 m/s below that plan's fastest (at least 25 m/s): the engine, the plan in force before
/// the set, the new limit and the set's outputs.
fn speed_limit_lowered_in_slot_2() -> (Engine, relay_planner::engine::ActivePlan, f64, Vec<Output>)
{
    let mut e = Engine::new(
        short(),
        EngineConfig {
            replan_threshold_m: 10.0,
            min_replan_interval_s: 0.0,
        },
    );
    start(&mut e);
    drive(&mut e, 1.0, Input::Tick);
    let flown = e.current().expect("plan").clone();
    let fastest = flown
        .plan
        .velocity_mps
        .iter()
        .map(|v| v.norm())
        .fold(0.0, f64::max);
    let mut lowered = e.scenario().clone();
    lowered.v_max_mps = (fastest - 2.0).max(25.0);
    let v_max = lowered.v_max_mps;
    let out = drive(
        &mut e,
        1.5,
        Input::ParameterSet {
            name: "v_max_mps".into(),
            scenario: Box::new(lowered),
        },
    );
    (e, flown, v_max, out)
}

#[test]
fn a_speed_limit_lowered_in_flight_binds_on_the_replanned_slots() {
    let (mut e, _, v_max, mut out) = speed_limit_lowered_in_slot_2();
    // The plan in force breaks the new limit: the fallback takes over at the next slot.
    assert!(
        out.iter().any(|o| matches!(o, Output::Log(_, m)
            if m.contains("breaks the new limits") && m.contains("over v_max_mps"))),
        "{out:?}"
    );
    // Slot 2 is flying (its setpoint went at 1.0 s): the fallback flies slot 3, and a replan
    // is asked for from its state, to take over after the engine's lead.
    let mut now = 2.0;
    let first = loop {
        out.extend(drive(&mut e, now, Input::Tick));
        let asked = out.iter().find_map(|o| match o {
            Output::SolveRequested(r) => Some(r.first_slot),
            _ => None,
        });
        if let Some(k) = asked {
            break k;
        }
        now += 1.0;
        assert!(now < 10.0, "no replan asked for: {out:?}");
    };
    assert!(
        first >= 4,
        "the replan takes over after the fallback's slot: {first}"
    );
    while now < f64::from(first) - 1.0 {
        now += 1.0;
        out.extend(drive(&mut e, now, Input::Tick));
    }
    let p = plans(&out);
    assert_eq!(p.len(), 2, "{out:?}");
    assert_eq!(
        (p[0].trigger.as_str(), p[0].first_slot),
        ("fallback: parameter v_max_mps", 3)
    );
    assert!(p[0].status.starts_with("fallback"), "{}", p[0].status);
    // Then a replan from the fallback's state meets the limit.
    assert_eq!(
        (p[1].trigger.as_str(), p[1].first_slot),
        ("parameter v_max_mps", first)
    );
    let v = &p[1].plan.velocity_mps;
    for speed in v[1..v.len() - 1].iter().map(|v| v.norm()) {
        assert!(speed <= v_max * (1.0 + 1e-6), "{speed} > {v_max}");
    }
    // No setpoint after the set goes faster than the UAV was going or the new limit.
    // Slots 3 to `first`: the fallback's, then the replan's first.
    let sp = setpoints(&out);
    assert_eq!(sp.len(), (first - 2) as usize);
    let at_set = p[0].plan.velocity_mps[0].norm().max(v_max);
    assert!(sp.iter().all(|s| s.velocity_mps.norm() <= at_set + 1e-9));
    let last = sp.last().expect("setpoints");
    assert_eq!(last.plan_id, p[1].plan_id);
    assert!(last.velocity_mps.norm() <= v_max * (1.0 + 1e-6));
}

#[test]
fn a_fallback_staged_for_a_slot_the_door_ticked_past_takes_over_from_the_slot_that_begins_now() {
    // The fallback is staged for slot 3 ...
    let (mut e, flown, v_max, out) = speed_limit_lowered_in_slot_2();
    assert!(
        out.iter().any(|o| matches!(o, Output::Log(_, m)
            if m.contains("flying the fallback from slot 3"))),
        "{out:?}"
    );
    // ... but the next tick comes in slot 5: slots 3 and 4 were flown under plan 1, whose
    // setpoints the UAV had, and the fallback starts where that plan is when slot 5 begins.
    let out = drive(&mut e, 4.2, Input::Tick);
    assert!(
        out.iter().any(|o| matches!(o, Output::Log(_, m)
            if m == "slots 3..4 passed without a tick (the clock moved 2.700 s since the last \
                     input, at 1.500 s): counted as flown under plan 1")),
        "{out:?}"
    );
    let p = plans(&out);
    assert_eq!(p.len(), 1, "{out:?}");
    let fb = p[0];
    assert_eq!(
        (fb.trigger.as_str(), fb.first_slot),
        ("fallback: parameter v_max_mps", 5)
    );
    assert!(fb.status.starts_with("fallback"), "{}", fb.status);
    assert!(fb.plan_id > flown.plan_id);
    let i = (5 - flown.first_slot) as usize;
    assert!((fb.plan.position_m[0] - flown.plan.position_m[i]).norm() < 1e-9);
    assert!((fb.plan.velocity_mps[0] - flown.plan.velocity_mps[i]).norm() < 1e-9);
    assert_eq!(fb.plan.position_m.len(), flown.plan.position_m.len() - i);
    // Slot 5's setpoint is the fallback's, no faster than the UAV was going or the new limit.
    let sp = setpoints(&out);
    assert_eq!(sp.len(), 1, "{out:?}");
    assert_eq!((sp[0].plan_id, sp[0].slot), (fb.plan_id, 5));
    let at_set = fb.plan.velocity_mps[0].norm().max(v_max);
    assert!(sp[0].velocity_mps.norm() <= at_set + 1e-9);
    assert_eq!(e.current().map(|c| c.plan_id), Some(fb.plan_id));
}

#[test]
fn a_start_up_plan_refused_for_a_limit_lowered_meanwhile_is_planned_again() {
    let mut e = Engine::new(short(), replanning());
    let req = requests(&e.start(0.0))[0].clone();
    let made = relay_planner::engine::solve(&req);
    let fastest = made
        .as_ref()
        .unwrap()
        .plan
        .velocity_mps
        .iter()
        .map(|v| v.norm())
        .fold(0.0, f64::max);
    // While the start-up solve runs, the speed limit is lowered below what it flies.
    let mut lowered = e.scenario().clone();
    lowered.v_max_mps = fastest - 3.0;
    let v_max = lowered.v_max_mps;
    drive(
        &mut e,
        0.1,
        Input::ParameterSet {
            name: "v_max_mps".into(),
            scenario: Box::new(lowered),
        },
    );
    let out = drive(
        &mut e,
        0.2,
        Input::SolveFinished {
            id: req.id,
            result: made,
            solve_time_s: 0.1,
        },
    );
    // Refused, asked for again with the new limit, and that plan starts the mission.
    assert!(out
        .iter()
        .any(|o| matches!(o, Output::Log(_, m) if m.contains("over v_max_mps"))));
    let p = plans(&out);
    assert_eq!(p.len(), 1, "{out:?}");
    assert_eq!(e.mission_start_s(), Some(0.2));
    let top = p[0]
        .plan
        .velocity_mps
        .iter()
        .map(|v| v.norm())
        .fold(0.0, f64::max);
    assert!(top <= v_max * (1.0 + 1e-6), "{top} > {v_max}");
}
