//! The replanning engine driven by a scripted clock, with solves run inline.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, EngineConfig, Input, Output};
use relay_planner::model::validate::validate_with;
use relay_planner::model::Scenario;

fn short() -> Scenario {
    let mut s = Scenario::paper();
    s.horizon_s = 40.0;
    s.start_xy_m = Vector2::new(-400.0, -200.0);
    s.final_xy_m = Vector2::new(400.0, -200.0);
    s.source_xy_m = Vector2::new(-300.0, 0.0);
    s.destination_xy_m = Vector2::new(300.0, 0.0);
    s.eavesdroppers_xy_m = vec![Vector2::new(100.0, -200.0)];
    s.max_iterations = 30;
    // As the EngineConfig the replanning tests use (a parameter set reloads it from here).
    s.min_replan_interval_s = 0.0;
    s
}

/// Feeds `input`, runs any requested solve inline (finishing at the same time), and
/// returns every output.
fn drive(engine: &mut Engine, now: f64, input: Input) -> Vec<Output> {
    let mut out = engine.handle(now, input);
    let mut i = 0;
    while i < out.len() {
        if let Output::SolveRequested(req) = &out[i] {
            let result = relay_planner::engine::solve(req);
            let more = engine.handle(
                now,
                Input::SolveFinished {
                    id: req.id,
                    result,
                    solve_time_s: 0.5,
                },
            );
            out.extend(more);
        }
        i += 1;
    }
    out
}

fn start(engine: &mut Engine) -> Vec<Output> {
    let mut out = engine.start(0.0);
    let Some(Output::SolveRequested(req)) = out.first().cloned() else {
        panic!("no start-up request")
    };
    let result = relay_planner::engine::solve(&req);
    out.extend(engine.handle(
        0.0,
        Input::SolveFinished {
            id: req.id,
            result,
            solve_time_s: 0.5,
        },
    ));
    out
}

fn plans(out: &[Output]) -> Vec<&relay_planner::engine::ActivePlan> {
    out.iter()
        .filter_map(|o| {
            if let Output::Plan { plan, .. } = o {
                Some(plan.as_ref())
            } else {
                None
            }
        })
        .collect()
}

fn setpoints(out: &[Output]) -> Vec<&relay_planner::engine::Setpoint> {
    out.iter()
        .filter_map(|o| {
            if let Output::Setpoint(s) = o {
                Some(s)
            } else {
                None
            }
        })
        .collect()
}

#[test]
fn startup_plan_then_one_setpoint_per_slot() {
    let mut e = Engine::new(short(), EngineConfig::default());
    let out = start(&mut e);
    let p = plans(&out);
    assert_eq!(p.len(), 1);
    assert_eq!((p[0].first_slot, p[0].trigger.as_str()), (1, "startup"));
    assert!(validate_with(&p[0].scenario, &p[0].plan, None).is_empty());
    assert_eq!(setpoints(&out).len(), 1, "slot 1 starts with the plan");
    let mut all = Vec::new();
    for k in 1..10 {
        // Several ticks per slot: one setpoint each slot.
        for frac in [0.0, 0.3, 0.7] {
            let out = drive(&mut e, k as f64 + frac, Input::Tick);
            all.extend(setpoints(&out).into_iter().cloned());
        }
    }
    let slots: Vec<u32> = all.iter().map(|s| s.slot).collect();
    assert_eq!(slots, (2..=10).collect::<Vec<_>>());
    for w in all.windows(2) {
        assert!((w[1].stamp_s - w[0].stamp_s - 1.0).abs() < 1e-12);
    }
    assert!(all.iter().all(|s| s.altitude_m == 100.0 && s.plan_id == 1));
}

#[test]
fn moved_eavesdropper_replans_from_the_next_slot_and_keeps_the_mission() {
    let mut e = Engine::new(
        short(),
        EngineConfig {
            replan_threshold_m: 10.0,
            min_replan_interval_s: 0.0,
        },
    );
    start(&mut e);
    let mission_v_final = e
        .current()
        .and_then(|c| c.plan.velocity_mps.last().copied())
        .expect("plan");
    drive(&mut e, 1.0, Input::Tick);
    // A small move does nothing.
    let out = drive(
        &mut e,
        1.5,
        Input::Eavesdroppers(vec![Vector2::new(105.0, -200.0)]),
    );
    assert!(plans(&out).is_empty() && !out.iter().any(|o| matches!(o, Output::SolveRequested(_))));
    // A large one replans; the result takes over at the next slot boundary.
    let out = drive(
        &mut e,
        5.5,
        Input::Eavesdroppers(vec![Vector2::new(100.0, 100.0)]),
    );
    assert!(
        plans(&out).is_empty(),
        "a replan takes over at a slot boundary"
    );
    let out = drive(&mut e, 6.0, Input::Tick);
    let p = plans(&out);
    assert_eq!(p.len(), 1, "{out:?}");
    assert_eq!(p[0].first_slot, 7);
    assert!(
        p[0].trigger.starts_with("eavesdroppers moved"),
        "{}",
        p[0].trigger
    );
    assert!(p[0].trigger.contains("300"), "{}", p[0].trigger); // moved 300.0 m
    assert_eq!(p[0].plan.slots(), 34);
    assert_eq!(
        p[0].scenario.eavesdroppers_xy_m,
        vec![Vector2::new(100.0, 100.0)]
    );
    // Same final point and final velocity as the mission; valid on its own.
    let replan = &p[0].plan;
    let end = replan.position_m.last().copied().expect("positions");
    assert!((end - short().final_xy_m).norm() < 1e-3);
    assert!((replan.velocity_mps.last().copied().expect("v") - mission_v_final).norm() < 1e-3);
    assert!(validate_with(&p[0].scenario, replan, Some(mission_v_final)).is_empty());
    assert!(replan.initial_buffer_bits >= 0.0);
    let sp = setpoints(&out);
    assert_eq!((sp[0].slot, sp[0].plan_id), (7, 2));
}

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
            result: Err("solver failed".into()),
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
fn mission_completes_then_the_service_starts_a_new_one() {
    let mut e = Engine::new(short(), EngineConfig::default());
    start(&mut e);
    let mut sent = 0;
    let mut complete = 0;
    for k in 1..=45 {
        let out = drive(&mut e, k as f64, Input::Tick);
        sent += setpoints(&out).len();
        complete += out
            .iter()
            .filter(|o| matches!(o, Output::MissionComplete))
            .count();
    }
    assert_eq!(sent, 39, "slots 2..=40 after slot 1");
    assert_eq!(complete, 1);
    assert!(e.is_complete());
    let out = drive(&mut e, 46.0, Input::ReplanRequested);
    let p = plans(&out);
    assert_eq!(p.len(), 1, "{out:?}");
    assert_eq!(p[0].first_slot, 1);
    assert_eq!(p[0].trigger, "service: new mission");
    assert_eq!(e.mission_start_s(), Some(46.0));
}

#[test]
fn the_same_inputs_give_the_same_outputs() {
    let run = || {
        let mut e = Engine::new(
            short(),
            EngineConfig {
                replan_threshold_m: 10.0,
                min_replan_interval_s: 0.0,
            },
        );
        let mut out = start(&mut e);
        out.extend(drive(
            &mut e,
            3.5,
            Input::Eavesdroppers(vec![Vector2::new(0.0, -100.0)]),
        ));
        out.extend(drive(&mut e, 4.0, Input::Tick));
        out
    };
    assert_eq!(run(), run());
}

#[test]
fn slow_solves_start_replans_further_ahead() {
    let mut e = Engine::new(
        short(),
        EngineConfig {
            replan_threshold_m: 10.0,
            min_replan_interval_s: 0.0,
        },
    );
    let mut out = e.start(0.0);
    let Some(Output::SolveRequested(req)) = out.pop() else {
        panic!("no start-up request")
    };
    let result = relay_planner::engine::solve(&req);
    // A 3 s start-up solve of `iters` outer iterations on the mission's grid (the coarse
    // grid's counted by their share of slots): a replan (capped at replan_max_iterations)
    // is expected to take 3 / iters * cap s; it leads by 1.5 times that, in slots.
    let cap = short().replan_max_iterations;
    let iters = result
        .as_ref()
        .map(|o| o.equivalent_iterations)
        .expect("plans");
    assert!(iters > 1.0);
    let lead = (1.5 * 3.0 / iters * f64::from(cap)).ceil() as u32;
    assert!(lead > 1);
    e.handle(
        0.0,
        Input::SolveFinished {
            id: req.id,
            result,
            solve_time_s: 3.0,
        },
    );
    let out = e.handle(2.5, Input::Eavesdroppers(vec![Vector2::new(100.0, 100.0)]));
    let req = out
        .iter()
        .find_map(|o| {
            if let Output::SolveRequested(r) = o {
                Some(r.clone())
            } else {
                None
            }
        })
        .expect("a replan request");
    assert_eq!(req.first_slot, 3 + lead);
    assert_eq!(req.mission.slots as u32, 40 - (3 + lead - 1));
    assert_eq!(req.scenario.max_iterations, cap);
}

#[test]
fn a_speed_limit_lowered_in_flight_binds_on_the_replanned_slots() {
    let mut e = Engine::new(
        short(),
        EngineConfig {
            replan_threshold_m: 10.0,
            min_replan_interval_s: 0.0,
        },
    );
    start(&mut e);
    drive(&mut e, 1.0, Input::Tick);
    let fastest = e
        .current()
        .map(|c| {
            c.plan
                .velocity_mps
                .iter()
                .map(|v| v.norm())
                .fold(0.0, f64::max)
        })
        .expect("plan");
    let mut lowered = e.scenario().clone();
    lowered.v_max_mps = (fastest - 2.0).max(25.0);
    let v_max = lowered.v_max_mps;
    let mut out = drive(
        &mut e,
        1.5,
        Input::ParameterSet {
            name: "v_max_mps".into(),
            scenario: Box::new(lowered),
        },
    );
    out.extend(drive(&mut e, 2.0, Input::Tick));
    let p = plans(&out);
    assert_eq!(p.len(), 1, "{out:?}");
    assert_eq!(p[0].trigger, "parameter v_max_mps");
    let v = &p[0].plan.velocity_mps;
    for speed in v[1..v.len() - 1].iter().map(|v| v.norm()) {
        assert!(speed <= v_max * (1.0 + 1e-6), "{speed} > {v_max}");
    }
}
