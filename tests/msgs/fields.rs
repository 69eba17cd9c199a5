//! Field for field: a small .msg parser (field lines `TYPE NAME [DEFAULT]`; comments, blank
//! lines, constants `TYPE NAME=VALUE` and a service's `---` skipped) against the recorded
//! shapes, for ours against `msg/*.msg` and every type against its `DEFINITION`; constants.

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
use relay_planner::msgs::{RelayPlan, RosMessage, SlotSetpoint};
use serde::ser::Serialize;

use crate::probe::{Probe, Shape};
use crate::samples::{every_type, Sample};

#[derive(Debug, Clone, PartialEq)]
struct MsgField {
    ty: String,
    name: String,
}

fn parse_msg(text: &str) -> Vec<MsgField> {
    let mut fields = Vec::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() || line == "---" {
            continue;
        }
        let mut tokens = line.split_whitespace();
        let ty = tokens.next().expect("non-empty line has a token");
        let rest: String = tokens.collect::<Vec<_>>().join(" ");
        if rest.contains('=') {
            continue; // a constant
        }
        let name = rest
            .split_whitespace()
            .next()
            .unwrap_or_else(|| panic!("field line without a name: '{line}'"));
        fields.push(MsgField {
            ty: ty.to_string(),
            name: name.to_string(),
        });
    }
    fields
}

/// Whether a `.msg` type matches a recorded shape.
fn compatible(msg_type: &str, shape: &Shape) -> bool {
    if let Some(open) = msg_type.find('[') {
        let (base, bracket) = msg_type.split_at(open);
        let inner = &bracket[1..bracket.len() - 1];
        return match (inner, shape) {
            ("", Shape::Seq(Some(elem))) => compatible(base, elem),
            (n, Shape::Array(len, Some(elem))) if !n.starts_with("<=") => {
                n.parse::<usize>().ok() == Some(*len) && compatible(base, elem)
            }
            (n, Shape::Seq(Some(elem))) if n.starts_with("<=") => compatible(base, elem),
            _ => false,
        };
    }
    let base = msg_type.split("<=").next().unwrap_or(msg_type);
    let primitive = match base {
        "byte" | "char" => Some("uint8"),
        "bool" | "int8" | "uint8" | "int16" | "uint16" | "int32" | "uint32" | "int64"
        | "uint64" | "float32" | "float64" | "string" => Some(base),
        _ => None,
    };
    match (primitive, shape) {
        (Some(p), Shape::Prim(q)) => p == *q,
        (None, Shape::Struct { name, .. }) => base.rsplit('/').next() == Some(*name),
        _ => false,
    }
}

/// Checks a type's fields (names, order, shapes) against a `.msg` text.
fn check_fields_against<T: Serialize>(sample: &T, type_name: &str, text: &str) {
    let shape = sample
        .serialize(Probe)
        .unwrap_or_else(|e| panic!("{type_name}: {e}"));
    let Shape::Struct { fields, .. } = shape else {
        panic!("{type_name}: not a struct: {shape:?}");
    };
    let msg = parse_msg(text);
    if msg.is_empty() {
        // An empty IDL struct gets one uint8 member.
        assert_eq!(
            fields,
            vec![("structure_needs_at_least_one_member", Shape::Prim("uint8"))],
            "{type_name}: an empty message must be one uint8"
        );
        return;
    }
    let ours: Vec<&str> = fields.iter().map(|(name, _)| *name).collect();
    let theirs: Vec<&str> = msg.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(ours, theirs, "{type_name}: field names or order differ");
    for ((name, shape), field) in fields.iter().zip(&msg) {
        assert!(
            compatible(&field.ty, shape),
            "{type_name}.{name}: .msg type {} but the struct has {shape:?}",
            field.ty
        );
    }
}

pub(crate) fn read_msg_file(name: &str) -> String {
    let path = format!("{}/msg/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn ours_match_the_msg_files_field_for_field() {
    let slot_text = read_msg_file("SlotSetpoint.msg");
    let plan_text = read_msg_file("RelayPlan.msg");
    assert_eq!(SlotSetpoint::DEFINITION, slot_text);
    assert_eq!(RelayPlan::DEFINITION, plan_text);
    check_fields_against(&SlotSetpoint::sample(), SlotSetpoint::TYPE_NAME, &slot_text);
    check_fields_against(&RelayPlan::sample(), RelayPlan::TYPE_NAME, &plan_text);
    // The parser sees what the files say.
    let names: Vec<String> = parse_msg(&slot_text).into_iter().map(|f| f.name).collect();
    assert_eq!(
        names,
        [
            "header",
            "plan_id",
            "slot",
            "position",
            "velocity",
            "acceleration",
            "source_power_w",
            "relay_power_w",
            "receive_fraction"
        ]
    );
}

fn check_fields<T: Sample>() {
    check_fields_against(&T::sample(), T::TYPE_NAME, T::DEFINITION);
    // Default values serialize with the same shape, sequences aside.
    assert!(T::default().serialize(Probe).is_ok(), "{}", T::TYPE_NAME);
}

#[test]
fn every_type_matches_its_definition_field_for_field() {
    every_type!(check_fields);
}

#[test]
fn the_parser_skips_constants_comments_and_defaults() {
    let marker = parse_msg(Marker::DEFINITION);
    assert_eq!(marker.len(), 19);
    assert_eq!(marker[3].name, "type");
    assert_eq!(marker[3].ty, "int32");
    assert!(marker.iter().all(|f| f.name != "ARROW" && f.name != "ADD"));
    let q = parse_msg(Quaternion::DEFINITION);
    assert_eq!(
        q.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(),
        ["x", "y", "z", "w"]
    );
    assert_eq!(Quaternion::default().w, 1.0);
    assert_eq!(parse_msg(DiagnosticArray::DEFINITION).len(), 2);
    assert_eq!(parse_msg(Log::DEFINITION).len(), 7);
    assert!(parse_msg(TriggerRequest::DEFINITION).is_empty());
}

#[test]
fn constants_match_the_definitions() {
    let consts = |text: &str| -> Vec<(String, i64)> {
        text.lines()
            .map(|l| l.split('#').next().unwrap_or("").trim())
            .filter_map(|l| {
                let (_, rest) = l.split_once(' ')?;
                let (name, value) = rest.split_once('=')?;
                Some((name.trim().to_string(), value.trim().parse().ok()?))
            })
            .collect()
    };
    let marker = consts(Marker::DEFINITION);
    let ours = [
        ("ARROW", Marker::ARROW),
        ("CUBE", Marker::CUBE),
        ("SPHERE", Marker::SPHERE),
        ("CYLINDER", Marker::CYLINDER),
        ("LINE_STRIP", Marker::LINE_STRIP),
        ("LINE_LIST", Marker::LINE_LIST),
        ("CUBE_LIST", Marker::CUBE_LIST),
        ("SPHERE_LIST", Marker::SPHERE_LIST),
        ("POINTS", Marker::POINTS),
        ("TEXT_VIEW_FACING", Marker::TEXT_VIEW_FACING),
        ("MESH_RESOURCE", Marker::MESH_RESOURCE),
        ("TRIANGLE_LIST", Marker::TRIANGLE_LIST),
        ("ARROW_STRIP", Marker::ARROW_STRIP),
        ("ADD", Marker::ADD),
        ("MODIFY", Marker::MODIFY),
        ("DELETE", Marker::DELETE),
        ("DELETEALL", Marker::DELETEALL),
    ];
    assert_eq!(
        marker,
        ours.iter()
            .map(|(n, v)| (n.to_string(), i64::from(*v)))
            .collect::<Vec<_>>()
    );
    let levels = consts(DiagnosticStatus::DEFINITION);
    assert_eq!(
        levels,
        [
            ("OK", DiagnosticStatus::OK),
            ("WARN", DiagnosticStatus::WARN),
            ("ERROR", DiagnosticStatus::ERROR),
            ("STALE", DiagnosticStatus::STALE)
        ]
        .map(|(n, v)| (n.to_string(), i64::from(v)))
    );
    let log = consts(Log::DEFINITION);
    assert_eq!(
        log,
        [
            ("DEBUG", Log::DEBUG),
            ("INFO", Log::INFO),
            ("WARN", Log::WARN),
            ("ERROR", Log::ERROR),
            ("FATAL", Log::FATAL)
        ]
        .map(|(n, v)| (n.to_string(), i64::from(v)))
    );
}
