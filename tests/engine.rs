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
    // One plan per trigger: these tests follow single replans; the anytime legs have
    // their own tests below (`anytime()`).
    s.anytime = false;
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
    start_anytime(engine)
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

/// The log lines among `out`, at any level.
fn log_lines(out: &[Output]) -> Vec<String> {
    out.iter()
        .filter_map(|o| match o {
            Output::Log(_, m) => Some(m.clone()),
            _ => None,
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

/// Runs `req`'s solve inline and reports it finished at `now_s`, as if each of its outer
/// iterations on the mission's grid (at least one) took `per_iteration_s`; returns those
/// iterations and the engine's outputs.
fn finish_at_pace(
    e: &mut Engine,
    req: &relay_planner::engine::SolveRequest,
    now_s: f64,
    per_iteration_s: f64,
) -> (f64, Vec<Output>) {
    let result = relay_planner::engine::solve(req);
    let iters = result
        .as_ref()
        .map(|o| o.equivalent_iterations)
        .expect("plans");
    let out = e.handle(
        now_s,
        Input::SolveFinished {
            id: req.id,
            result,
            solve_time_s: per_iteration_s * iters.max(1.0),
        },
    );
    (iters, out)
}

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

/// Flies a whole mission with an eavesdropper walking 5 m/s (a replan every other slot) and
/// returns every setpoint sent and the engine.
fn fly_with_a_walking_eavesdropper(s: Scenario) -> (Vec<relay_planner::engine::Setpoint>, Engine) {
    let mut e = Engine::new(
        s.clone(),
        EngineConfig {
            replan_threshold_m: 5.0,
            min_replan_interval_s: 0.0,
        },
    );
    let mut sent: Vec<_> = setpoints(&start(&mut e)).into_iter().cloned().collect();
    let slots = s.slots();
    for k in 1..=slots {
        let t = k as f64;
        let eve = Vector2::new(100.0 + 5.0 * t, -200.0 + 5.0 * t);
        let out = drive(&mut e, t - 0.5, Input::Eavesdroppers(vec![eve]));
        sent.extend(setpoints(&out).into_iter().cloned());
        let out = drive(&mut e, t, Input::Tick);
        sent.extend(setpoints(&out).into_iter().cloned());
    }
    drive(&mut e, slots as f64 + 1.0, Input::Tick);
    (sent, e)
}

#[test]
fn flown_averages_keep_the_budgets_over_many_replans() {
    flown_averages_keep_the_budgets(short());
}

#[test]
fn flown_averages_keep_the_budgets_over_many_anytime_legs() {
    let mut s = short();
    s.anytime = true;
    flown_averages_keep_the_budgets(s);
}

fn flown_averages_keep_the_budgets(s: Scenario) {
    let (sent, e) = fly_with_a_walking_eavesdropper(s.clone());
    assert!(e.is_complete());
    let n = s.slots();
    assert_eq!(sent.len(), n, "one setpoint per slot");
    let plans_flown: std::collections::BTreeSet<u32> = sent.iter().map(|p| p.plan_id).collect();
    assert!(plans_flown.len() >= 5, "replanned: {plans_flown:?}");
    // From the setpoints alone: the mission's averages are within its budgets.
    let mean =
        |f: fn(&relay_planner::engine::Setpoint) -> f64| sent.iter().map(f).sum::<f64>() / n as f64;
    let source = mean(|p| p.source_power_w);
    let relay = mean(|p| p.relay_power_w);
    assert!(
        source <= s.source_power_avg_w() * (1.0 + 1e-6),
        "source {source} W"
    );
    assert!(
        relay <= s.relay_power_avg_w() * (1.0 + 1e-6),
        "relay {relay} W"
    );
    // The ledger is the sum of what was sent, and the mission ends where it was asked to.
    let flown = e.flown();
    assert_eq!(flown.slots as usize, n);
    assert!((flown.mean_source_power_w() - source).abs() <= 1e-12 * source.max(1.0));
    assert!((flown.mean_relay_power_w() - relay).abs() <= 1e-12 * relay.max(1.0));
    assert!(flown.secrecy_bits > 0.0 && flown.see_bits_per_joule() > 0.0);
    let last = sent.last().expect("setpoints");
    assert!(
        (last.position_m - s.final_xy_m).norm() < 1e-6,
        "{:?}",
        last.position_m
    );
    for p in &sent {
        assert!(p.velocity_mps.norm() <= s.v_max_mps * (1.0 + 1e-9));
        assert!(
            p.acceleration_mps2.norm() <= s.a_max_mps2 * (1.0 + 1e-9),
            "slot {} plan {} accel {:e} over",
            p.slot,
            p.plan_id,
            p.acceleration_mps2.norm() / s.a_max_mps2 - 1.0
        );
    }
}

#[test]
fn the_ledger_travels_with_every_plan_and_a_new_mission_clears_it() {
    let s = short();
    let mut e = Engine::new(
        s.clone(),
        EngineConfig {
            replan_threshold_m: 5.0,
            min_replan_interval_s: 0.0,
        },
    );
    start(&mut e);
    drive(&mut e, 1.0, Input::Tick);
    drive(&mut e, 2.0, Input::Tick);
    let out = drive(&mut e, 2.5, Input::ReplanRequested);
    let mut out = out;
    out.extend(drive(&mut e, 3.0, Input::Tick));
    let flown_at_plan = out.iter().find_map(|o| match o {
        Output::Plan { plan, flown, .. } => Some((plan.first_slot, *flown)),
        _ => None,
    });
    let (first_slot, flown) = flown_at_plan.expect("a replan took over");
    assert_eq!(
        flown.slots,
        first_slot - 1,
        "the plan carries the slots flown before it"
    );
    for k in 4..=s.slots() as u32 + 1 {
        drive(&mut e, k as f64, Input::Tick);
    }
    assert!(e.is_complete());
    drive(&mut e, 100.0, Input::ReplanRequested);
    assert_eq!(
        e.flown().slots,
        1,
        "a new mission starts its own ledger at its slot 1"
    );
}

/// A door held up for longer than a slot ticks the engine a slot or more late. The slots in
/// between were flown under the plan in force: the ledger counts them as a tick per slot
/// would have, so their energy does not return to the next replan's budgets.
#[test]
fn slots_that_pass_without_a_tick_count_as_flown() {
    let s = short();
    let mut every = Engine::new(s.clone(), replanning());
    let mut late = Engine::new(s, replanning());
    start(&mut every);
    start(&mut late);
    for k in 1..=4 {
        drive(&mut every, f64::from(k), Input::Tick);
    }
    drive(&mut late, 1.0, Input::Tick);
    let out = drive(&mut late, 4.5, Input::Tick);
    let sent: Vec<u32> = setpoints(&out).iter().map(|sp| sp.slot).collect();
    assert_eq!(sent, vec![5], "only the slot in progress gets a setpoint");
    let warned = out
        .iter()
        .any(|o| matches!(o, Output::Log(_, m) if m.contains("slots 3..4 passed without a tick")));
    assert!(warned, "{out:?}");
    assert_eq!(late.flown().slots, 5);
    assert_eq!(late.flown(), every.flown());
    // The promise it keeps: the next replan gets the budgets it would have had.
    let budgets = |e: &mut Engine| {
        let out = e.handle(5.5, Input::ReplanRequested);
        let req = *requests(&out).first().expect("a replan is asked for");
        (
            req.scenario.source_power_avg_dbm,
            req.scenario.relay_power_avg_dbm,
        )
    };
    assert_eq!(budgets(&mut late), budgets(&mut every));
}

/// A replan ready before its first slot whose tick never came was no slow solve: it is
/// asked for again as it was, where one that finished after its slot began counts as late.
#[test]
fn a_plan_whose_slot_began_without_a_tick_is_not_a_late_plan() {
    let logs = |finish_at_s: f64| -> Vec<String> {
        let mut e = Engine::new(short(), replanning());
        start(&mut e);
        drive(&mut e, 1.0, Input::Tick);
        let out = e.handle(1.2, Input::ReplanRequested);
        let req = *requests(&out).first().expect("a replan is asked for");
        assert_eq!(req.first_slot, 3);
        let result = relay_planner::engine::solve(req);
        let id = req.id;
        let mut out = e.handle(
            finish_at_s,
            Input::SolveFinished {
                id,
                result,
                solve_time_s: 0.5,
            },
        );
        out.extend(e.handle(3.5, Input::Tick));
        log_lines(&out)
    };
    let in_time = logs(1.4);
    assert!(
        in_time
            .iter()
            .any(|m| m.contains("was ready for slot 3, but no tick came")),
        "{in_time:?}"
    );
    let late = logs(3.2);
    assert!(
        late.iter()
            .any(|m| m.contains("arrived after slot 3 began")),
        "{late:?}"
    );
}

/// A clock that misses slots at every message (a simulated clock faster than the door's
/// ticks) gives one warning a second, with the slots missed since the last.
#[test]
fn slots_missed_within_a_second_are_reported_in_the_next_line() {
    let mut s = short();
    s.slot_s = 0.5;
    let mut e = Engine::new(s, replanning());
    start(&mut e);
    let warnings = |out: &[Output]| -> Vec<String> {
        out.iter()
            .filter_map(|o| match o {
                Output::Log(_, m) if m.contains("without a tick") => Some(m.clone()),
                _ => None,
            })
            .collect()
    };
    // Slots of 0.5 s: 2.6 s is slot 6, 3.55 s slot 8, 4.7 s slot 10.
    assert_eq!(
        warnings(&drive(&mut e, 1.0, Input::Tick)),
        vec![
            "slot 2 passed without a tick (the clock moved 1.000 s since the last input, at \
             0.000 s): counted as flown under plan 1"
                .to_string()
        ]
    );
    assert_eq!(warnings(&drive(&mut e, 2.6, Input::Tick)).len(), 1);
    assert!(warnings(&drive(&mut e, 3.55, Input::Tick)).is_empty());
    let w = warnings(&drive(&mut e, 4.7, Input::Tick));
    assert_eq!(w.len(), 1);
    assert!(
        w[0].starts_with("slot 9 passed") && w[0].ends_with("(1 more since the last report)"),
        "{}",
        w[0]
    );
    assert_eq!(e.flown().slots, 10);
}

/// A clock gone back (a simulation reset, a bag played again) leaves the slots sent flown:
/// the next setpoint goes when its slot begins on the new clock, and the node says so once.
#[test]
fn a_clock_gone_back_holds_the_setpoints_until_the_next_slot_and_says_why() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    for now in [1.0, 2.0, 3.0] {
        drive(&mut e, now, Input::Tick);
    }
    assert_eq!(e.flown().slots, 4);
    let out = drive(&mut e, 1.5, Input::Tick);
    assert_eq!(
        log_lines(&out),
        vec![
            "the clock went back 1.500 s, from 3.000 s to 1.500 s (slot 2), after slot 4's \
             setpoint was sent: slot 5's setpoint goes when it begins, at 4.000 s"
                .to_string()
        ]
    );
    assert!(setpoints(&out).is_empty(), "{out:?}");
    // Forward again before slot 5, and back again within the same hold (a looped bag, two
    // clocks taking turns): nothing more to send or say.
    let quiet = |out: &[Output]| setpoints(out).is_empty() && log_lines(out).is_empty();
    for now in [2.5, 3.5, 1.5, 3.5] {
        let out = drive(&mut e, now, Input::Tick);
        assert!(quiet(&out), "{out:?}");
    }
    let out = drive(&mut e, 4.0, Input::Tick);
    let sent: Vec<u32> = setpoints(&out).iter().map(|sp| sp.slot).collect();
    assert_eq!(sent, vec![5]);
    assert!(log_lines(&out).is_empty(), "{out:?}");
    // Back within the slot in progress costs nothing: its setpoint is out either way.
    for now in [4.6, 4.2] {
        let out = drive(&mut e, now, Input::Tick);
        assert!(quiet(&out), "{out:?}");
    }
    assert_eq!(e.flown().slots, 5);
    // A hold after that one is told again.
    let out = drive(&mut e, 1.5, Input::Tick);
    let lines = log_lines(&out);
    assert_eq!(lines.len(), 1, "{out:?}");
    assert!(lines[0].contains("slot 6's setpoint goes"), "{out:?}");
}

/// The slot boundaries a scripted clock ticks at (`bench --anytime`, the replay) are where
/// the engine counts the next slot, whatever the rounding of the mission's start.
#[test]
fn the_next_boundary_is_the_first_time_of_the_next_slot() {
    for start_s in [0.0, 0.1 + 0.2, 2.157731366, 3.13779241, 1e5 + 1.0 / 3.0] {
        let mut e = Engine::new(short(), EngineConfig::default());
        let out = e.start(start_s);
        let Some(Output::SolveRequested(req)) = out.first() else {
            panic!("no start-up request: {out:?}");
        };
        e.handle(
            start_s,
            Input::SolveFinished {
                id: req.id,
                result: relay_planner::engine::solve(req),
                solve_time_s: 0.5,
            },
        );
        let mut now = start_s;
        for k in 1..=40 {
            assert_eq!(e.slot_at(now), Some(k), "start {start_s}");
            let b = e.next_boundary_s(now).expect("started");
            assert!(b > now);
            assert_eq!(e.slot_at(b), Some(k + 1), "start {start_s}, slot {k}");
            assert_eq!(
                e.slot_at(b.next_down()),
                Some(k),
                "start {start_s}, slot {k}"
            );
            now = b;
        }
    }
}

/// Odometry is checked against the envelope (`model::limits`): far faster than the speed
/// limit is refused with the speed and the limit; a little over it (a gust, estimator
/// noise) is taken, and the replan starts at the limit on the same heading.
#[test]
fn odometry_over_the_speed_limit_is_refused_or_brought_to_the_limit() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let v_max = short().v_max_mps;
    let position = Vector2::new(-380.0, -200.0);
    e.handle(
        2.1,
        Input::Odometry {
            position,
            velocity: Vector2::new(1.0e5, 0.0),
        },
    );
    let why = e.diagnostics().last_rejection.expect("rejected").reason;
    assert!(
        why.contains("100000.000 m/s") && why.contains("44.000 m/s"),
        "{why}"
    );
    e.handle(
        2.2,
        Input::Odometry {
            position,
            velocity: Vector2::new(0.0, 1.05 * v_max),
        },
    );
    assert_eq!(
        e.diagnostics().inputs_rejected,
        1,
        "a small excess is no rejection"
    );
    let out = e.handle(2.3, Input::Source(Vector2::new(-300.0, 400.0)));
    let req = requests(&out).into_iter().next().expect("a replan").clone();
    let v0 = req.mission.start_velocity_mps.expect("from odometry");
    assert!((v0.norm() - v_max).abs() < 1e-9 && v0.x == 0.0, "{v0:?}");
    let plan = relay_planner::engine::solve(&req).expect("a plan from the limit");
    assert!(validate_with(&req.scenario, &plan.plan, req.mission.final_velocity_mps).is_empty());
}

/// A stream of refused inputs is counted in full but logged at most once a second per
/// input, with how many were refused meanwhile; another input is logged at once.
#[test]
fn refusals_of_a_stream_are_logged_once_a_second_with_a_count() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let fast = Input::Odometry {
        position: Vector2::new(-380.0, -200.0),
        velocity: Vector2::new(1.0e5, 0.0),
    };
    let warns = |out: &[Output]| {
        out.iter()
            .filter_map(|o| match o {
                Output::Log(_, m) if m.contains("rejected") => Some(m.clone()),
                _ => None,
            })
            .collect::<Vec<_>>()
    };
    let mut lines = Vec::new();
    // 100 Hz for 1.5 s.
    for k in 0..150 {
        lines.extend(warns(&e.handle(2.0 + f64::from(k) * 0.01, fast.clone())));
    }
    assert_eq!(e.diagnostics().inputs_rejected, 150);
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines[1].contains("(99 more refused since the last report)"),
        "{}",
        lines[1]
    );
    // Another input is its own stream: logged at once.
    let out = e.handle(3.6, Input::Source(Vector2::new(f64::NAN, 0.0)));
    assert_eq!(warns(&out).len(), 1);
}

fn requests(out: &[Output]) -> Vec<&relay_planner::engine::SolveRequest> {
    out.iter()
        .filter_map(|o| match o {
            Output::SolveRequested(r) => Some(r.as_ref()),
            _ => None,
        })
        .collect()
}

fn replanning() -> EngineConfig {
    EngineConfig {
        replan_threshold_m: 10.0,
        min_replan_interval_s: 0.0,
    }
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
            result: Err("no".into()),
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
fn a_panic_in_the_planner_is_an_error_and_the_plan_keeps_flying() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let out = e.handle(1.5, Input::ReplanRequested);
    let mut req = requests(&out)[0].clone();
    // Slots beyond any allocation: the planner panics (capacity overflow).
    req.mission.slots = usize::MAX / 4;
    req.warm = None;
    let result = relay_planner::engine::solve(&req);
    let err = result.as_ref().err().cloned().unwrap_or_default();
    assert!(err.contains("panicked"), "{err}");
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

/// The short scenario planned anytime, over 60 slots (a coarse grid of 20 fits).
fn anytime() -> Scenario {
    let mut s = short();
    s.horizon_s = 60.0;
    s.anytime = true;
    s
}

/// Starts the engine, running every requested solve inline (the legs that follow too).
fn start_anytime(engine: &mut Engine) -> Vec<Output> {
    let mut out = engine.start(0.0);
    let mut i = 0;
    while i < out.len() {
        if let Output::SolveRequested(req) = &out[i] {
            let result = relay_planner::engine::solve(req);
            out.extend(engine.handle(
                0.0,
                Input::SolveFinished {
                    id: req.id,
                    result,
                    solve_time_s: 0.5,
                },
            ));
        }
        i += 1;
    }
    out
}

/// Ticks once per slot from `from` to `to` s (inclusive), solving inline.
fn fly(e: &mut Engine, from: u32, to: u32) -> Vec<Output> {
    (from..=to)
        .flat_map(|t| drive(e, f64::from(t), Input::Tick))
        .collect()
}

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
    assert_eq!(
        MissionState::from_json(&newer).unwrap_err(),
        StateError::Version { found: "2".into() }
    );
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
fn a_message_of_a_million_eavesdroppers_is_refused_with_its_count() {
    let mut e = Engine::new(short(), replanning());
    start(&mut e);
    let out = drive(&mut e, 1.5, Input::EavesdroppersOverLimit(1_000_000));
    let logs = format!("{out:?}");
    assert!(
        logs.contains("eavesdroppers rejected: 1000000 positions, more than the limit of 64"),
        "{logs}"
    );
    assert!(requests(&out).is_empty());
    assert_eq!(e.diagnostics().inputs_rejected, 1);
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
