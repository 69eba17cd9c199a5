//! The model against values worked out by hand.

use nalgebra::Vector2;
use relay_planner::model::channel::{air_rate, link_rates};
use relay_planner::model::energy::{min_power_speed_mps, propulsion_power_w};
use relay_planner::model::validate::{validate, Violation};
use relay_planner::model::{evaluate, Plan, Scenario};

fn v(x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(x, y)
}

#[test]
fn gains_and_rates_by_hand() {
    let s = Scenario::paper();
    // gamma0 = beta0 / sigma^2 = 1e-5 / 1e-14 = 1e9 per W (NOTES 5).
    assert!((s.gamma0_per_w() - 1e9).abs() < 1.0);
    // Straight above S at H = 100 m, 10 mW: SNR = 1e9 * 0.01 / 1e4 = 1000.
    let r = air_rate(&s, 0.01, &s.source_xy_m, &s.source_xy_m);
    assert!((r - 1001f64.log2()).abs() < 1e-12);
    // 300 m horizontal: d^2 = 9e4 + 1e4 = 1e5, SNR 100.
    let q = s.source_xy_m + v(300.0, 0.0);
    assert!((air_rate(&s, 0.01, &q, &s.source_xy_m) - 101f64.log2()).abs() < 1e-12);
    // S -> E: K beta0 d^-alpha / sigma^2 with d = |(-750,0)-(300,-300)| = sqrt(1050^2+300^2).
    let d: f64 = (1050f64.powi(2) + 300f64.powi(2)).sqrt();
    let h = 1e-3 * 1e-5 * d.powi(-3) / 1e-14;
    let l = link_rates(&s, &q, 0.01, 0.0);
    assert!((l.se - (1.0 + h * 0.01).log2()).abs() < 1e-15);
    assert!(
        l.se < 1e-4,
        "the S -> E link is negligible (NOTES): {}",
        l.se
    );
    assert_eq!(l.rd, 0.0);
}

#[test]
fn propulsion_by_hand() {
    let s = Scenario::paper();
    // c1 30^3 + c2 / 30 = 25.002 + 75.
    let p = propulsion_power_w(&s, &v(30.0, 0.0), &v(0.0, 0.0));
    assert!((p - (9.26e-4 * 27000.0 + 75.0)).abs() < 1e-9);
    // |a| = g doubles the induced term.
    let p = propulsion_power_w(&s, &v(0.0, 30.0), &v(9.8, 0.0));
    assert!((p - (9.26e-4 * 27000.0 + 150.0)).abs() < 1e-9);
    assert!(propulsion_power_w(&s, &v(0.0, 0.0), &v(0.0, 0.0)).is_infinite());
    let vs = min_power_speed_mps(&s);
    assert!(
        (vs - (2250.0f64 / (3.0 * 9.26e-4)).powf(0.25)).abs() < 1e-9 && (29.0..31.0).contains(&vs)
    );
}

/// Two slots of 1 s at 20 m/s along x from S: receive then forward.
fn two_slot_plan(s: &Scenario) -> Plan {
    let q0 = s.start_xy_m;
    let vel = v(20.0, 0.0);
    Plan {
        position_m: vec![q0, q0 + vel, q0 + vel * 2.0],
        velocity_mps: vec![vel; 3],
        acceleration_mps2: vec![v(0.0, 0.0); 2],
        source_power_w: vec![0.02, 0.0],
        relay_power_w: vec![0.0, 0.001],
        receive_fraction: vec![1.0, 0.0],
        initial_buffer_bits: 0.0,
    }
}

fn two_slot_scenario() -> Scenario {
    let mut s = Scenario::paper();
    s.horizon_s = 2.0;
    s.start_xy_m = v(-750.0, 0.0);
    s.final_xy_m = v(-710.0, 0.0);
    s
}

#[test]
fn evaluate_by_hand() {
    let s = two_slot_scenario();
    let plan = two_slot_plan(&s);
    let e = evaluate(&s, &plan);
    // Slot 1 at q[1] = S + (20, 0): d^2 = 400 + 1e4, SNR_SR = 1e9 * 0.02 / 10400.
    let sr = (1.0 + 1e9 * 0.02 / 10400.0f64).log2();
    let se = link_rates(&s, &plan.position_m[1], 0.02, 0.0).se;
    // Slot 2 at q[2] = S + (40, 0): to D at (750, 0): dx = 1460.
    let rd = (1.0 + 1e9 * 0.001 / (1460.0f64.powi(2) + 1e4)).log2();
    let dxe: f64 = -750.0 + 40.0 - 300.0;
    let re = (1.0 + 1e9 * 0.001 / (dxe.powi(2) + 300f64.powi(2) + 1e4)).log2();
    let b = 1e6;
    assert!((e.slots[0].received_bits - b * (sr - se)).abs() < 1e-6);
    assert!((e.slots[1].forwarded_bits - b * rd).abs() < 1e-6);
    assert!((e.secrecy_bits - b * (rd - re)).abs() < 1e-6);
    let p = 9.26e-4 * 8000.0 + 2250.0 / 20.0;
    assert!((e.energy_j - 2.0 * p).abs() < 1e-9);
    assert!((e.see_bits_per_joule - b * (rd - re) / (2.0 * p)).abs() < 1e-9);
    assert!((e.slots[1].buffer_bits - b * (sr - se - rd)).abs() < 1e-6);
    assert!(validate(&s, &plan).is_empty(), "{:?}", validate(&s, &plan));
}

#[test]
fn validate_names_every_violated_constraint() {
    let s = two_slot_scenario();
    let good = two_slot_plan(&s);
    let has = |p: &Plan, f: &dyn Fn(&Violation) -> bool| validate(&s, p).iter().any(f);

    let mut p = good.clone();
    p.receive_fraction = vec![0.0, 0.0]; // forwards in slot 1 with an empty buffer
    p.relay_power_w = vec![0.001, 0.001];
    assert!(has(&p, &|v| matches!(v, Violation::Causality { n: 0, .. })));

    let mut p = good.clone();
    p.source_power_w = vec![0.05, 0.0]; // average 25 mW > 10 mW
    assert!(has(&p, &|v| matches!(
        v,
        Violation::Budget { what: "source", .. }
    )));

    let mut p = good.clone();
    p.receive_fraction[0] = 1.5;
    assert!(has(&p, &|v| matches!(v, Violation::Schedule { .. })));

    let mut p = good.clone();
    p.position_m[2].x += 5.0;
    assert!(has(&p, &|v| matches!(v, Violation::Position { .. })));
    assert!(has(&p, &|v| matches!(v, Violation::Final { .. })));

    let mut p = good.clone();
    p.velocity_mps[2] = v(21.0, 0.0);
    assert!(has(&p, &|v| matches!(v, Violation::Periodic { .. })));

    let mut p = good.clone();
    p.position_m[0] = s.start_xy_m + v(0.0, 1.0);
    assert!(has(&p, &|v| matches!(v, Violation::Start { .. })));

    let mut s2 = s.clone();
    s2.v_max_mps = 15.0;
    s2.a_max_mps2 = 1.0;
    let mut p = good.clone();
    p.acceleration_mps2[0] = v(2.0, 0.0);
    assert!(validate(&s2, &p)
        .iter()
        .any(|v| matches!(v, Violation::Speed { .. })));
    assert!(validate(&s2, &p)
        .iter()
        .any(|v| matches!(v, Violation::Acceleration { .. })));

    let mut p = good.clone();
    p.relay_power_w[1] = f64::NAN;
    assert!(has(&p, &|v| matches!(v, Violation::NonFinite(_))));

    // A scenario outside the envelope (built directly, past the parameter checks): at a
    // vanishing gravity the propulsion energy is infinite, and such a plan is never valid.
    let mut s3 = s.clone();
    s3.gravity_mps2 = 1e-300;
    let e = validate(&s3, &good);
    assert!(
        e.iter().any(|v| matches!(v, Violation::Evaluation { .. })),
        "{e:?}"
    );
    assert!(
        e.iter().any(|v| v.to_string().contains("not a finite")),
        "{e:?}"
    );

    let mut p = good;
    p.receive_fraction.pop();
    assert!(has(&p, &|v| matches!(v, Violation::Shape(_))));
}

#[test]
fn limits_rounded_brings_solver_rounding_to_the_limit_and_leaves_real_excess_and_given_velocities()
{
    let mut s = two_slot_scenario();
    s.v_max_mps = 20.0; // the plan flies at exactly 20 m/s
    s.a_max_mps2 = 5.0;
    let mut p = two_slot_plan(&s);
    p.velocity_mps[1] = v(20.0 * (1.0 + 1e-8), 0.0);
    p.acceleration_mps2[0] = v(0.0, 5.0 * (1.0 + 1e-8));
    p.acceleration_mps2[1] = v(0.0, 6.0);
    let r = p.clone().with_limits_rounded(&s, None);
    assert!(
        r.velocity_mps[1].norm() <= s.v_max_mps,
        "{}",
        r.velocity_mps[1]
    );
    assert!(r.acceleration_mps2[0].norm() <= s.a_max_mps2);
    assert!((r.acceleration_mps2[0].norm() - s.a_max_mps2).abs() < 1e-12);
    assert_eq!(
        r.acceleration_mps2[1],
        v(0.0, 6.0),
        "a real excess is left to validate"
    );
    assert!(validate(&s, &r)
        .iter()
        .any(|x| matches!(x, Violation::Acceleration { n: 1, .. })));
    // A replan's given boundary velocity may exceed a lowered v_max: it stays as given.
    let mut q = two_slot_plan(&s);
    q.velocity_mps[0] = v(20.0 * (1.0 + 1e-8), 0.0);
    let given = q.velocity_mps[0];
    let r = q.with_limits_rounded(&s, Some(given));
    assert_eq!(r.velocity_mps[0], given);
    // Scaling to the limit can round one ulp over it; no direction may read above it.
    let mut s = two_slot_scenario();
    s.a_max_mps2 = 4.999997491063023;
    for k in 0..2000 {
        let angle = f64::from(k) * 0.001;
        let mut p = two_slot_plan(&s);
        p.acceleration_mps2[0] = v(angle.cos(), angle.sin()) * (s.a_max_mps2 * (1.0 + 5e-7));
        let r = p.with_limits_rounded(&s, None);
        let a = r.acceleration_mps2[0].norm();
        assert!(
            a <= s.a_max_mps2,
            "angle {angle}: {a:e} over {:e}",
            s.a_max_mps2
        );
    }
}
