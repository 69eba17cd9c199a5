//! The ledger of what was flown and the budgets it keeps over many replans and anytime legs;
//! it travels with every plan and a new mission clears it.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, EngineConfig, Input, Output};
use relay_planner::model::Scenario;

use crate::support::{drive, setpoints, short, start};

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
