//! Refused inputs: odometry over the speed limit, a stream of refusals logged once a second,
//! a message of too many eavesdroppers.

use nalgebra::Vector2;
use relay_planner::engine::{Engine, Input, Output};
use relay_planner::model::validate::validate_with;

use crate::support::{drive, replanning, requests, short, start};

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
