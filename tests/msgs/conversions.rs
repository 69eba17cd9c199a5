//! Conversions: `plan_message` from a plan (and a malformed one), `validate_message`, the
//! `Time`, `Duration` and `Quaternion` helpers, and the bounded input `PoseArray`.

use nalgebra::Vector2;
use relay_planner::engine::Ledger;
use relay_planner::model::{Evaluation, Plan};
use relay_planner::msgs::builtin_interfaces::{Duration, Time};
use relay_planner::msgs::geometry_msgs::{Covariance, Point, Pose, PoseArray, Quaternion};
use relay_planner::msgs::std_msgs::Header;
use relay_planner::msgs::{
    from_cdr, from_cdr_named, plan_message, slot_start, to_cdr, validate_message, PlanMeta,
    RelayPlan, RosMessage,
};

fn v(x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(x, y)
}

fn small_plan() -> Plan {
    Plan {
        position_m: vec![v(0.0, 0.0), v(10.0, 1.0), v(20.0, 2.0), v(30.0, 3.0)],
        velocity_mps: vec![v(10.0, 0.0), v(10.0, 1.0), v(10.0, 2.0), v(10.0, 3.0)],
        acceleration_mps2: vec![v(0.0, 1.0), v(0.0, 1.0), v(0.0, 1.5)],
        source_power_w: vec![0.01, 0.02, 0.03],
        relay_power_w: vec![0.04, 0.05, 0.06],
        receive_fraction: vec![1.0, 0.5, 0.0],
        initial_buffer_bits: 1234.0,
    }
}

fn evaluation() -> Evaluation {
    Evaluation {
        secrecy_bits: 5.0e6,
        energy_j: 400.0,
        see_bits_per_joule: 12_500.0,
        received_bits: 6.0e6,
        forwarded_bits: 5.5e6,
        slots: Vec::new(),
    }
}

fn meta() -> PlanMeta<'static> {
    PlanMeta {
        plan_id: 4,
        first_slot: 5,
        stamp: Time::new(101, 0),
        frame_id: "map",
        mission_start: Time::new(100, 500_000_000),
        slot_s: 0.5,
        altitude_m: 100.0,
        iterations: 12,
        solve_time_s: 0.75,
        trigger: "service",
        status: "ok",
        flown: Ledger {
            slots: 4,
            flown_s: 2.0,
            secrecy_bits: 1.0e6,
            propulsion_j: 200.0,
            source_j: 0.02,
            relay_j: 0.01,
        },
    }
}

#[test]
fn plan_message_from_a_small_plan() {
    let plan = small_plan();
    let msg = plan_message(&plan, &evaluation(), &meta());
    assert_eq!(msg.header, Header::new(Time::new(101, 0), "map"));
    assert_eq!(msg.plan_id, 4);
    assert_eq!(msg.first_slot, 5);
    assert_eq!(msg.mission_start, Time::new(100, 500_000_000));
    assert_eq!(msg.slot_s, 0.5);
    assert_eq!(msg.see_bits_per_joule, 12_500.0);
    assert_eq!(msg.secrecy_bits, 5.0e6);
    assert_eq!(msg.energy_j, 400.0);
    assert_eq!(msg.buffered_bits_at_start, 1234.0);
    assert_eq!(msg.iterations, 12);
    assert_eq!(msg.solve_time_s, 0.75);
    assert_eq!(msg.trigger, "service");
    assert_eq!(msg.status, "ok");
    assert_eq!(msg.flown_slots, 4);
    assert_eq!(msg.flown_secrecy_bits, 1.0e6);
    assert_eq!(msg.flown_energy_j, 200.0);
    assert_eq!(msg.flown_see_bits_per_joule, 5_000.0);
    assert_eq!(msg.flown_mean_source_power_w, 0.01);
    assert_eq!(msg.flown_mean_relay_power_w, 0.005);
    assert_eq!(msg.slots.len(), 3);
    for (i, sp) in msg.slots.iter().enumerate() {
        // Mission slot 5 + i starts at 100.5 + (4 + i) * 0.5 s.
        assert_eq!(sp.slot, 5 + i as u32);
        assert_eq!(
            sp.header.stamp,
            Time::from_secs_f64(102.5 + 0.5 * i as f64),
            "slot {}",
            sp.slot
        );
        assert_eq!(sp.header.stamp, slot_start(msg.mission_start, sp.slot, 0.5));
        assert_eq!(sp.header.frame_id, "map");
        assert_eq!(sp.plan_id, 4);
        assert_eq!(sp.position.z, 100.0);
        assert_eq!(
            (sp.position.x, sp.position.y),
            (plan.position_m[i + 1].x, plan.position_m[i + 1].y)
        );
        assert_eq!(
            (sp.velocity.x, sp.velocity.y, sp.velocity.z),
            (plan.velocity_mps[i + 1].x, plan.velocity_mps[i + 1].y, 0.0)
        );
        assert_eq!(
            (sp.acceleration.x, sp.acceleration.y),
            (plan.acceleration_mps2[i].x, plan.acceleration_mps2[i].y)
        );
        assert_eq!(sp.source_power_w, plan.source_power_w[i]);
        assert_eq!(sp.relay_power_w, plan.relay_power_w[i]);
        assert_eq!(sp.receive_fraction, plan.receive_fraction[i]);
    }
    for pair in msg.slots.windows(2) {
        assert_eq!(pair[1].slot, pair[0].slot + 1);
        assert_eq!(
            pair[1].header.stamp.as_nanos() - pair[0].header.stamp.as_nanos(),
            500_000_000
        );
    }
    assert_eq!(validate_message(&msg), Vec::<String>::new());
    assert_eq!(
        from_cdr::<RelayPlan>(&to_cdr(&msg).expect("encodes")),
        Ok(msg)
    );
}

#[test]
fn plan_message_of_a_malformed_plan_does_not_panic() {
    let mut plan = small_plan();
    plan.acceleration_mps2.truncate(1);
    let msg = plan_message(&plan, &evaluation(), &meta());
    assert_eq!(msg.slots.len(), 1);
    let mut empty = small_plan();
    empty.receive_fraction.clear();
    assert!(plan_message(&empty, &evaluation(), &meta())
        .slots
        .is_empty());
    let mut last = meta();
    last.first_slot = u32::MAX;
    assert_eq!(
        plan_message(&small_plan(), &evaluation(), &last)
            .slots
            .len(),
        1
    );
}

#[test]
fn validate_message_finds_inconsistencies() {
    let good = plan_message(&small_plan(), &evaluation(), &meta());
    let broken = |f: &dyn Fn(&mut RelayPlan)| {
        let mut m = good.clone();
        f(&mut m);
        validate_message(&m)
    };
    assert_eq!(broken(&|m| m.slots[1].slot = 9).len(), 2); // slot 9, and its stamp
    assert_eq!(broken(&|m| m.slots[2].plan_id = 1).len(), 1);
    assert_eq!(
        broken(&|m| m.slots[0].header.frame_id = "odom".into()).len(),
        1
    );
    assert_eq!(broken(&|m| m.slots[0].header.stamp.sec += 1).len(), 1);
    assert_eq!(broken(&|m| m.slots[0].receive_fraction = 1.5).len(), 1);
    assert_eq!(broken(&|m| m.slots[0].relay_power_w = -1.0).len(), 1);
    assert_eq!(broken(&|m| m.slots[0].position.x = f64::NAN).len(), 1);
    assert_eq!(broken(&|m| m.energy_j = f64::INFINITY).len(), 1);
    assert!(!broken(&|m| m.first_slot = 0).is_empty());
    assert!(!broken(&|m| m.slot_s = 0.0).is_empty());
}

#[test]
fn time_helpers() {
    assert_eq!(
        Time::from_secs_f64(-1.7),
        Time {
            sec: -2,
            nanosec: 300_000_000
        }
    );
    assert_eq!(
        Time::from_secs_f64(1.7),
        Time {
            sec: 1,
            nanosec: 700_000_000
        }
    );
    assert_eq!(Time::from_secs_f64(f64::NAN), Time::ZERO);
    assert_eq!(Time::from_secs_f64(f64::INFINITY), Time::MAX);
    assert_eq!(Time::from_secs_f64(f64::NEG_INFINITY), Time::MIN);
    assert_eq!(Time::from_secs_f64(1e12), Time::MAX);
    assert_eq!(Time::from_secs_f64(-1e12), Time::MIN);
    assert_eq!(
        Time::from_secs_f64(0.999_999_999_9),
        Time { sec: 1, nanosec: 0 }
    );
    let t = Time::from_secs_f64(1_700_000_000.25);
    assert_eq!(
        t,
        Time {
            sec: 1_700_000_000,
            nanosec: 250_000_000
        }
    );
    assert_eq!(t.as_secs_f64(), 1_700_000_000.25);
    assert_eq!(
        Time::new(1, 1_500_000_000),
        Time {
            sec: 2,
            nanosec: 500_000_000
        }
    );
    assert_eq!(
        Time::new(0, -1),
        Time {
            sec: -1,
            nanosec: 999_999_999
        }
    );
    assert_eq!(Time::new(i64::MAX, i64::MAX), Time::MAX);
    assert_eq!(Time::new(i64::MIN, 0), Time::MIN);
    let raw = Time {
        sec: 1,
        nanosec: 2_000_000_000,
    };
    assert!(!raw.is_normalized());
    assert_eq!(raw.normalized(), Time { sec: 3, nanosec: 0 });
    assert_eq!(raw.as_secs_f64(), 3.0);
    assert_eq!(
        Time {
            sec: i32::MAX,
            nanosec: u32::MAX
        }
        .normalized(),
        Time::MAX
    );
    assert_eq!(Time::MAX.add_secs_f64(1.0), Time::MAX);
    assert_eq!(Time::MIN.add_secs_f64(-1.0), Time::MIN);
    assert_eq!(Time::new(5, 0).add_secs_f64(f64::NAN), Time::new(5, 0));
    assert_eq!(
        Time::new(5, 0).add_secs_f64(-5.5),
        Time {
            sec: -1,
            nanosec: 500_000_000
        }
    );
    assert_eq!(Time::from_nanos(-1), Time::new(-1, 999_999_999));
    assert_eq!(Time::new(-2, 300_000_000).as_nanos(), -1_700_000_000);
    assert_eq!(
        Time::new(3, 0).since(&Time::new(1, 500_000_000)),
        Duration {
            sec: 1,
            nanosec: 500_000_000
        }
    );
    assert_eq!(
        Duration::from_secs_f64(-0.25),
        Duration {
            sec: -1,
            nanosec: 750_000_000
        }
    );
    assert_eq!(Duration::from_secs_f64(-0.25).as_secs_f64(), -0.25);
    assert!(Time::new(1, 0) < Time::new(1, 1));
}

#[test]
fn quaternion_helpers() {
    assert_eq!(Quaternion::from_yaw(0.0), Quaternion::IDENTITY);
    let q = Quaternion::from_yaw(std::f64::consts::PI);
    assert!(q.w.abs() < 1e-15 && (q.z - 1.0).abs() < 1e-15);
    assert_eq!(Covariance::default(), Covariance([0.0; 36]));
    let c = Covariance::diagonal([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    assert_eq!((c.0[0], c.0[7], c.0[35], c.0[1]), (1.0, 2.0, 6.0, 0.0));
}

/// The eavesdroppers' input type keeps at most 65 poses and counts them all: a PoseArray of
/// a million poses (56 MB of CDR) is counted, not copied, and one within the limit decodes
/// as the full type does.
#[test]
fn an_input_pose_array_keeps_a_bounded_number_of_poses_and_counts_all() {
    use relay_planner::msgs::bounded::{PoseArrayInput, KEPT_POSES};
    let pose = |i: usize| Pose {
        position: Point {
            x: i as f64,
            y: -(i as f64),
            z: 0.0,
        },
        orientation: Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        },
    };
    for n in [0, 1, 64, 65, 1_000_000] {
        let full = PoseArray {
            header: Header::new(Time::new(3, 4), "map"),
            poses: (0..n).map(pose).collect(),
        };
        let bytes = to_cdr(&full).unwrap();
        let input: PoseArrayInput = from_cdr_named(&bytes, PoseArray::TYPE_NAME).unwrap();
        assert_eq!(input.count, n);
        assert_eq!(input.header, full.header);
        assert_eq!(input.poses, full.poses[..n.min(KEPT_POSES)].to_vec());
        // Cut short, it is an error, as for the full type.
        let cut = &bytes[..bytes.len() - 1];
        if n > 0 {
            assert!(from_cdr_named::<PoseArrayInput>(cut, PoseArray::TYPE_NAME).is_err());
        }
    }
}
