//! CDR: every type round-trips in both byte orders, known bytes, a 450-slot plan, every
//! truncation an error that names the type, and random or mutated bytes never a panic.

use relay_planner::msgs::builtin_interfaces::{Duration, Time};
use relay_planner::msgs::diagnostic_msgs::{DiagnosticArray, DiagnosticStatus, KeyValue};
use relay_planner::msgs::geometry_msgs::{
    Point, PointStamped, Pose, PoseArray, PoseStamped, PoseWithCovariance, Quaternion, Twist,
    TwistWithCovariance, Vector3,
};
use relay_planner::msgs::nav_msgs::{Odometry, Path};
use relay_planner::msgs::rcl_interfaces::Log;
use relay_planner::msgs::rosgraph_msgs::Clock;
use relay_planner::msgs::sensor_msgs::CompressedImage;
use relay_planner::msgs::std_msgs::{ColorRGBA, Header};
use relay_planner::msgs::std_srvs::{TriggerRequest, TriggerResponse};
use relay_planner::msgs::visualization_msgs::{Marker, MarkerArray, MeshFile, UVCoordinate};
use relay_planner::msgs::{
    from_cdr, to_cdr, to_cdr_with, Endianness, MsgError, RelayPlan, RosMessage, SlotSetpoint,
};

use crate::samples::{every_type, relay_plan, Sample};

fn check_round_trip<T: Sample>() {
    let name = T::TYPE_NAME;
    for value in [T::sample(), T::default()] {
        let le = to_cdr(&value).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(&le[..4], &[0, 1, 0, 0], "{name}");
        assert_eq!(from_cdr::<T>(&le).as_ref(), Ok(&value), "{name} LE");
        assert_eq!(T::decode_cdr(&le).as_ref(), Ok(&value), "{name} LE");
        assert_eq!(value.encode_cdr().as_ref(), Ok(&le), "{name}");
        let be = to_cdr_with(&value, Endianness::Big).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(&be[..4], &[0, 0, 0, 0], "{name}");
        assert_eq!(be.len(), le.len(), "{name}");
        assert_eq!(from_cdr::<T>(&be).as_ref(), Ok(&value), "{name} BE");
        // Up to 3 bytes of trailing padding are fine, more are not.
        let mut padded = le.clone();
        padded.extend_from_slice(&[0, 0, 0]);
        assert_eq!(from_cdr::<T>(&padded).as_ref(), Ok(&value), "{name} padded");
        padded.push(0);
        assert!(
            matches!(
                from_cdr::<T>(&padded),
                Err(MsgError::TrailingBytes { count: 4, .. })
            ),
            "{name}"
        );
    }
}

#[test]
fn every_type_round_trips_in_both_byte_orders() {
    every_type!(check_round_trip);
}

#[test]
fn known_bytes() {
    let hex = |b: &[u8]| b.iter().map(|x| format!("{x:02x}")).collect::<String>();
    assert_eq!(
        to_cdr(&Time { sec: 1, nanosec: 2 }),
        Ok(vec![0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0])
    );
    assert_eq!(
        to_cdr_with(&Time { sec: 1, nanosec: 2 }, Endianness::Big),
        Ok(vec![0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 2])
    );
    let h = to_cdr(&Header::new(Time { sec: 1, nanosec: 2 }, "map")).expect("encodes");
    let mut expected = vec![0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 4, 0, 0, 0];
    expected.extend_from_slice(b"map\0");
    assert_eq!(h, expected);
    // Recorded from rclpy's serialize_message on Jazzy (Fast-DDS):
    // Header(frame_id="map") and the default relay_planner/msg/RelayPlan (with zeros where
    // Fast-DDS left its alignment padding uninitialised).
    assert_eq!(
        hex(&to_cdr(&Header::new(Time::ZERO, "map")).expect("encodes")),
        "000100000000000000000000040000006d617000"
    );
    assert_eq!(
        hex(&to_cdr(&RelayPlan::default()).expect("encodes")),
        "00010000000000000000000001000000000000000000000000000000000000000000000000000000\
         00000000000000000000000000000000000000000000000000000000000000000000000000000000\
         00000000000000000000000000000000000000000100000000000000010000000000000000000000\
         00000000000000000000000000000000000000000000000000000000000000000000000000000000\
         00000000"
    );
    // An empty request is one byte; a bool is one byte, then the string aligns to 4.
    assert_eq!(to_cdr(&TriggerRequest::default()), Ok(vec![0, 1, 0, 0, 0]));
    let r = to_cdr(&TriggerResponse {
        success: true,
        message: "ok".into(),
    })
    .expect("encodes");
    assert_eq!(
        r,
        [0, 1, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, b'o', b'k', 0].to_vec()
    );
    // float64[36] is 36 f64 with no length prefix: 4 header + 288 bytes.
    let c = to_cdr(&PoseWithCovariance::default()).expect("encodes");
    assert_eq!(c.len(), 4 + 7 * 8 + 36 * 8);
    // f64 after a u32 is aligned to 8 (relative to the end of the header).
    let mut p = SlotSetpoint::default();
    p.position.x = 1.0;
    let b = to_cdr(&p).expect("encodes");
    // header: 8 (stamp) + 4 + 1 (""), pad to 16, plan_id, slot -> position at 24.
    assert_eq!(&b[4 + 24..4 + 32], &1.0f64.to_le_bytes());
}

#[test]
fn a_450_slot_plan_round_trips() {
    let plan = relay_plan(450, "relay_planner_mission_frame_enu_origin");
    let bytes = to_cdr(&plan).expect("encodes");
    assert!(bytes.len() > 65_536, "{} bytes", bytes.len());
    assert_eq!(from_cdr::<RelayPlan>(&bytes), Ok(plan.clone()));
    let be = to_cdr_with(&plan, Endianness::Big).expect("encodes");
    assert_eq!(from_cdr::<RelayPlan>(&be), Ok(plan));
}

fn check_every_prefix<T: Sample>() {
    let name = T::TYPE_NAME;
    let bytes = to_cdr(&T::sample()).expect("encodes");
    for len in 0..bytes.len() {
        match T::decode_cdr(&bytes[..len]) {
            Err(MsgError::MissingHeader { len: l, type_name }) => {
                assert!(len < 4 && l == len && type_name == name, "{name} [..{len}]")
            }
            Err(MsgError::Truncated {
                body_len,
                type_name,
            }) => {
                assert!(len >= 4 && body_len == len - 4 && type_name == name)
            }
            other => panic!("{name} cut to {len} of {} bytes: {other:?}", bytes.len()),
        }
    }
}

#[test]
fn every_truncation_is_an_error() {
    every_type!(check_every_prefix);
}

#[test]
fn errors_name_the_type_and_the_problem() {
    let e = RelayPlan::decode_cdr(&[0, 1]).expect_err("too short");
    assert!(e.to_string().contains("relay_planner/msg/RelayPlan"), "{e}");
    assert!(e.to_string().contains("header"), "{e}");
    let e = from_cdr::<RelayPlan>(&[0, 1, 0]).expect_err("too short");
    assert!(e.to_string().contains("RelayPlan"), "{e}");
    // PL_CDR_LE / XCDR2 are not plain CDR.
    let e = Time::decode_cdr(&[0, 3, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]).expect_err("PL_CDR");
    assert_eq!(
        e,
        MsgError::UnsupportedEncapsulation {
            type_name: Time::TYPE_NAME,
            id: [0, 3]
        }
    );
    assert!(e.to_string().contains("00, 03"), "{e}");
    // A bool that is neither 0 nor 1.
    let e = TriggerResponse::decode_cdr(&[0, 1, 0, 0, 7, 0, 0, 0, 1, 0, 0, 0, 0])
        .expect_err("bad bool");
    assert!(matches!(e, MsgError::Corrupt { .. }), "{e:?}");
    assert!(e.to_string().contains("Boolean"), "{e}");
    // Invalid UTF-8 in a string.
    let e = Header::decode_cdr(&[0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0xff, 0])
        .expect_err("bad utf-8");
    assert!(matches!(e, MsgError::Corrupt { .. }), "{e:?}");
    // A length field far beyond the data.
    let e = Header::decode_cdr(&[0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255, 255, 0])
        .expect_err("huge length");
    assert!(
        matches!(e, MsgError::Truncated { body_len: 13, .. }),
        "{e:?}"
    );
    // A plan decoded as a setpoint leaves most of its bytes unread.
    let plan = to_cdr(&relay_plan(2, "map")).expect("encodes");
    assert!(matches!(
        SlotSetpoint::decode_cdr(&plan),
        Err(MsgError::TrailingBytes { .. }) | Err(MsgError::Corrupt { .. })
    ));
}

/// A 64-bit linear congruential generator (Knuth's MMIX constants).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        self.0 >> 33
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

fn decode_everything(bytes: &[u8]) -> usize {
    macro_rules! try_all {
        ($($t:ty),*) => {{
            let mut ok = 0;
            $(ok += usize::from(<$t>::decode_cdr(bytes).is_ok());)*
            ok
        }};
    }
    try_all!(
        RelayPlan,
        SlotSetpoint,
        Marker,
        MarkerArray,
        Odometry,
        Path,
        PoseArray,
        DiagnosticArray,
        Log,
        Time,
        Header,
        TriggerRequest,
        TriggerResponse,
        PoseWithCovariance
    )
}

#[test]
fn random_bytes_never_panic() {
    let mut rng = Lcg(0x5eed);
    let mut decoded = 0;
    for case in 0..4000 {
        let len = rng.below(300);
        let mut bytes: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
        // Mostly a valid header, so that the body gets parsed; small values make plausible
        // lengths and bools.
        if len >= 4 && case % 4 != 0 {
            bytes[..4].copy_from_slice(if case % 2 == 0 {
                &[0, 1, 0, 0]
            } else {
                &[0, 0, 0, 0]
            });
            if case % 3 == 0 {
                for b in &mut bytes[4..] {
                    *b %= 4;
                }
            }
        }
        decoded += decode_everything(&bytes);
    }
    // Some random inputs are valid messages (e.g. any 8 bytes are a Time).
    assert!(decoded > 0);
}

#[test]
fn mutated_messages_never_panic() {
    let mut rng = Lcg(42);
    let originals = [
        to_cdr(&relay_plan(3, "map")).expect("encodes"),
        to_cdr(&MarkerArray::sample()).expect("encodes"),
        to_cdr(&DiagnosticArray::sample()).expect("encodes"),
        to_cdr(&Odometry::sample()).expect("encodes"),
    ];
    for case in 0..3000 {
        let mut bytes = originals[case % originals.len()].clone();
        for _ in 0..1 + rng.below(4) {
            let i = rng.below(bytes.len());
            bytes[i] = match rng.below(3) {
                0 => rng.next() as u8,
                1 => 0xff,
                _ => bytes[i].wrapping_add(1),
            };
        }
        if case % 5 == 0 {
            bytes.truncate(rng.below(bytes.len()));
        }
        decode_everything(&bytes);
    }
}
