//! The start-up plan, one setpoint per slot, a replan that keeps the mission, the mission's
//! end and the next one; the same inputs give the same outputs; a planner's panic or stop.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, EngineConfig, Input, Output, SolveError};
use relay_planner::model::validate::validate_with;

use crate::support::{drive, plans, replanning, requests, setpoints, short, start};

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
fn a_panic_in_the_planner_is_an_error_and_the_plan_keeps_flying() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let out = e.handle(1.5, Input::ReplanRequested);
    let mut req = requests(&out)[0].clone();
    // Slots beyond any allocation: the planner panics (capacity overflow).
    req.mission.slots = usize::MAX / 4;
    req.warm = None;
    let result = relay_planner::engine::solve(&req);
    let err = result
        .as_ref()
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(err.contains("panicked"), "{err}");
    assert!(
        matches!(result, Err(SolveError::Panicked { .. })),
        "{result:?}"
    );
    let before = e.current().cloned();
    let out = e.handle(
        1.6,
        Input::SolveFinished {
            id: req.id,
            result,
            solve_time_s: 0.1,
        },
    );
    assert!(out
        .iter()
        .any(|o| matches!(o, Output::Log(_, m) if m.contains("panicked"))));
    assert!(e.diagnostics().solver_status.contains("panicked"));
    assert_eq!(e.current().cloned(), before);
    let out = drive(&mut e, 2.0, Input::Tick);
    assert_eq!(setpoints(&out).len(), 1, "the current plan keeps flying");
}

#[test]
fn a_stop_request_cuts_a_solve_short_with_its_best_plan_so_far() {
    use relay_planner::planner::Observer;
    struct StopAfter(std::sync::atomic::AtomicU32);
    impl Observer for StopAfter {
        fn stop_requested(&self) -> bool {
            self.0.fetch_add(1, std::sync::atomic::Ordering::Relaxed) >= 2
        }
    }
    let mut e = Engine::new(short(), replanning());
    let req = requests(&e.start(0.0))[0].clone();
    let full = relay_planner::engine::solve(&req).unwrap();
    let cut = relay_planner::engine::solve_observed(&req, &StopAfter(0.into())).unwrap();
    assert!(
        cut.iterations < full.iterations,
        "{} vs {}",
        cut.iterations,
        full.iterations
    );
    assert!(validate_with(&req.scenario, &cut.plan, None).is_empty());
}
