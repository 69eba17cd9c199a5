//! Anytime legs: a quick plan at once, then better legs while they gain; how a trigger's
//! first leg is timed, a late first leg asked for again, and a newer trigger stopping a leg.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, Input, Output};
use relay_planner::model::validate::validate_with;

use crate::support::{
    anytime, drive, finish_at_pace, fly, plans, replanning, requests, setpoints, start_anytime,
};

#[test]
fn anytime_startup_flies_a_quick_plan_at_once_then_better_legs_while_they_gain() {
    let s = anytime();
    let mut e = Engine::new(s.clone(), replanning());
    let mut out = start_anytime(&mut e);
    // The quick plan is there at once: the mission starts with it.
    assert_eq!(e.mission_start_s(), Some(0.0));
    assert!(e.refining());
    out.extend(fly(&mut e, 0, 59));
    let p = plans(&out);
    assert!(p.len() >= 2, "{p:?}");
    assert_eq!((p[0].trigger.as_str(), p[0].first_slot), ("startup", 1));
    for (i, plan) in p.iter().enumerate() {
        let leg = plan.leg.as_ref().expect("a planned leg");
        assert_eq!(leg.number as usize, i + 1);
        assert!(
            validate_with(
                &plan.scenario,
                &plan.plan,
                (i > 0).then(|| *plan.plan.velocity_mps.last().unwrap())
            )
            .is_empty(),
            "leg {} invalid",
            i + 1
        );
        assert_eq!(plan.first_slot as usize + plan.plan.slots() - 1, 60);
    }
    assert_eq!(p[1].trigger, "startup, leg 2");
    // The sequence ended (a leg gained too little), better than the quick plan.
    assert!(!e.refining());
    let (quick, last) = (&p[0].evaluation, &p.last().unwrap().evaluation);
    assert!(
        last.see_bits_per_joule > quick.see_bits_per_joule,
        "{} <= {}",
        last.see_bits_per_joule,
        quick.see_bits_per_joule
    );
    // Every slot flown once, the budgets kept.
    let sp = setpoints(&out);
    assert_eq!(sp.len(), 60);
    let n = sp.len() as f64;
    let mean_source = sp.iter().map(|s| s.source_power_w).sum::<f64>() / n;
    assert!(mean_source <= s.source_power_avg_w() * (1.0 + 1e-6));
}

#[test]
fn anytime_replans_fly_a_one_iteration_plan_from_the_next_slot_then_legs() {
    let s = anytime();
    let mut e = Engine::new(s, replanning());
    start_anytime(&mut e);
    // Solves report 0.5 s (one outer iteration's worth): the cold leg is asked for some
    // 20 slots ahead, and the sequence has ended by slot 31.
    fly(&mut e, 0, 30);
    assert!(!e.refining(), "the start-up sequence has ended by slot 31");
    let moved = vec![Vector2::new(100.0, 100.0)];
    let mut out = drive(&mut e, 30.3, Input::Eavesdroppers(moved));
    let reqs = requests(&out);
    assert_eq!(reqs.len(), 1);
    // As many outer iterations as fit in what is left of the slot at the last solve's pace
    // (no first leg has run since start-up).
    assert!(matches!(
        reqs[0].leg.kind,
        relay_planner::engine::LegKind::Warm { cap: 1..=5 }
    ));
    out.extend(fly(&mut e, 31, 59));
    let p = plans(&out);
    // Within one slot boundary of the trigger: slot 32 starts at 31 s.
    assert_eq!(p[0].first_slot, 32);
    assert!(
        p[0].trigger.starts_with("eavesdroppers moved"),
        "{}",
        p[0].trigger
    );
    assert!(p.len() >= 2, "legs follow: {p:?}");
    for (i, plan) in p.iter().enumerate() {
        assert_eq!(plan.leg.as_ref().unwrap().number as usize, i + 1);
        assert!(plan.first_slot > p[0].first_slot || i == 0);
    }
    assert!(!e.refining());
}

/// An anytime engine whose start-up sequence has ended, at slot 31 (solves of 0.5 s).
fn anytime_after_startup() -> Engine {
    let mut e = Engine::new(anytime(), replanning());
    start_anytime(&mut e);
    fly(&mut e, 0, 30);
    assert!(!e.refining());
    e
}

#[test]
fn a_triggers_first_leg_is_timed_on_the_last_first_legs_pace_not_the_last_legs() {
    let mut e = anytime_after_startup();
    // The first leg after a move solves at 0.4 s per outer iteration...
    let out = e.handle(
        30.05,
        Input::Eavesdroppers(vec![Vector2::new(100.0, 100.0)]),
    );
    let first = requests(&out)[0].clone();
    finish_at_pace(&mut e, &first, 30.05, 0.4);
    // ... and the legs after it at 0.5 s a solve, at most 0.1 s per iteration at their
    // cap of 5.
    fly(&mut e, 31, 45);
    assert!(!e.refining(), "the sequence has ended by slot 46");
    // The next move's first leg fits in what is left of slot 46 (0.95 s) at 0.4 s per
    // iteration with the lead's margin of 1.5: one iteration, so its plan can take over at
    // slot 47. Timed on the last leg's pace it would run five (0.75 s at 0.1 s, 2 s at 0.4).
    let out = e.handle(
        45.05,
        Input::Eavesdroppers(vec![Vector2::new(-100.0, 100.0)]),
    );
    let reqs = requests(&out);
    assert_eq!(reqs.len(), 1, "{out:?}");
    assert_eq!(
        reqs[0].leg.kind,
        relay_planner::engine::LegKind::Warm { cap: 1 }
    );
    assert_eq!(reqs[0].first_slot, 47);
}

#[test]
fn a_late_first_leg_is_asked_for_again_as_a_first_leg_that_fits_the_next_slot() {
    let mut e = anytime_after_startup();
    let out = e.handle(
        30.05,
        Input::Eavesdroppers(vec![Vector2::new(100.0, 100.0)]),
    );
    let first = requests(&out)[0].clone();
    assert_eq!(first.first_slot, 32);
    // Its solve ends at 32.2 s, during slot 33, at 0.4 s per outer iteration.
    let (_, mut out) = finish_at_pace(&mut e, &first, 32.2, 0.4);
    out.extend(e.handle(32.2, Input::Tick));
    assert!(plans(&out).is_empty(), "a late plan is not published");
    let reqs = requests(&out);
    assert_eq!(reqs.len(), 1, "{out:?}");
    // 0.8 s left of slot 33 fit one iteration at 0.4 s with the lead's margin: the plan can
    // take over at slot 34 (the same leg with twice the lead would start at slot 36 or later).
    assert_eq!(
        reqs[0].leg.kind,
        relay_planner::engine::LegKind::Warm { cap: 1 }
    );
    assert_eq!(reqs[0].leg.number, 1);
    assert_eq!(reqs[0].first_slot, 34);
}

#[test]
fn a_newer_trigger_stops_a_refining_leg_and_starts_its_own_sequence() {
    let mut e = Engine::new(anytime(), replanning());
    let out = e.start(0.0);
    let quick = requests(&out)[0].clone();
    let result = relay_planner::engine::solve(&quick);
    let out = e.handle(
        0.0,
        Input::SolveFinished {
            id: quick.id,
            result,
            solve_time_s: 0.5,
        },
    );
    // The quick plan flies; the coarse leg is in flight (not run here).
    let coarse = requests(&out)[0].clone();
    assert_eq!(coarse.leg.number, 2);
    let out = e.handle(0.4, Input::Eavesdroppers(vec![Vector2::new(100.0, 100.0)]));
    assert!(
        out.iter()
            .any(|o| matches!(o, Output::CancelSolve(id) if *id == coarse.id)),
        "{out:?}"
    );
    assert!(requests(&out).is_empty(), "one solve at a time");
    // The stopped solve reports back; its result is dropped and the new sequence starts.
    let stopped = relay_planner::engine::solve(&coarse);
    let out = e.handle(
        0.5,
        Input::SolveFinished {
            id: coarse.id,
            result: stopped,
            solve_time_s: 0.1,
        },
    );
    assert!(plans(&out).is_empty());
    let r = requests(&out);
    assert_eq!(r.len(), 1, "{out:?}");
    assert!(
        r[0].trigger.starts_with("eavesdroppers moved"),
        "{}",
        r[0].trigger
    );
    // The quick plan's pace (0.5 s for an outer iteration's worth): one fits in a slot.
    assert_eq!(
        r[0].leg.kind,
        relay_planner::engine::LegKind::Warm { cap: 1 }
    );
    // A sequence's first leg is never stopped.
    let out = e.handle(0.6, Input::Eavesdroppers(vec![Vector2::new(300.0, 300.0)]));
    assert!(!out.iter().any(|o| matches!(o, Output::CancelSolve(_))));
}
