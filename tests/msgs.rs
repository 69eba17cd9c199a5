//! The ROS 2 message mirrors against their `.msg` definitions, and their CDR encoding.
//!
//! - Field for field: a small `.msg` parser against the serde field names and shapes of the
//!   structs (recorded by a probing `serde::Serializer`), for ours against `msg/*.msg` and for
//!   the standard types against their `DEFINITION` texts.
//! - CDR: round trips in both byte orders, known bytes (some recorded from rclpy / Fast-DDS
//!   on Jazzy), every truncation an error, random and mutated input never a panic.
//! - The rosbag2 `ros2msg` schema, `plan_message`, `validate_message` and the `Time` helpers.

use std::collections::BTreeSet;
use std::fmt;

use nalgebra::Vector2;
use serde::ser::{self, Impossible, Serialize};

use relay_planner::engine::Ledger;
use relay_planner::model::{Evaluation, Plan};
use relay_planner::msgs::builtin_interfaces::{Duration, Time};
use relay_planner::msgs::diagnostic_msgs::{DiagnosticArray, DiagnosticStatus, KeyValue};
use relay_planner::msgs::geometry_msgs::{
    Covariance, Point, PointStamped, Pose, PoseArray, PoseStamped, PoseWithCovariance, Quaternion,
    Twist, TwistWithCovariance, Vector3,
};
use relay_planner::msgs::nav_msgs::{Odometry, Path};
use relay_planner::msgs::rcl_interfaces::Log;
use relay_planner::msgs::rosgraph_msgs::Clock;
use relay_planner::msgs::sensor_msgs::CompressedImage;
use relay_planner::msgs::std_msgs::{ColorRGBA, Header};
use relay_planner::msgs::std_srvs::{TriggerRequest, TriggerResponse};
use relay_planner::msgs::visualization_msgs::{Marker, MarkerArray, MeshFile, UVCoordinate};
use relay_planner::msgs::{
    dds_type_name, definition, from_cdr, from_cdr_named, full_definition, plan_message,
    registered_types, slot_start, to_cdr, to_cdr_with, validate_message, Endianness, MsgError,
    PlanMeta, RelayPlan, RosMessage, SlotSetpoint, ROS2MSG_SEPARATOR,
};

// ---------------------------------------------------------------------------------------
// A serializer that records the shape of a value: struct names, field names in order,
// primitive types, sequences and fixed arrays (with their first element's shape).

#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Prim(&'static str),
    Struct {
        name: &'static str,
        fields: Vec<(&'static str, Shape)>,
    },
    /// A length-prefixed sequence; the element's shape if it had one.
    Seq(Option<Box<Shape>>),
    /// A fixed-length array (serde tuple): length and first element's shape.
    Array(usize, Option<Box<Shape>>),
}

#[derive(Debug)]
struct ProbeError(String);

impl fmt::Display for ProbeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProbeError {}

impl ser::Error for ProbeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        ProbeError(msg.to_string())
    }
}

struct Probe;

fn unsupported<T>(what: &str) -> Result<T, ProbeError> {
    Err(ProbeError(format!("{what} has no .msg equivalent")))
}

impl ser::Serializer for Probe {
    type Ok = Shape;
    type Error = ProbeError;
    type SerializeSeq = SeqProbe;
    type SerializeTuple = SeqProbe;
    type SerializeTupleStruct = SeqProbe;
    type SerializeTupleVariant = Impossible<Shape, ProbeError>;
    type SerializeMap = Impossible<Shape, ProbeError>;
    type SerializeStruct = StructProbe;
    type SerializeStructVariant = Impossible<Shape, ProbeError>;

    fn serialize_bool(self, _: bool) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("bool"))
    }
    fn serialize_i8(self, _: i8) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int8"))
    }
    fn serialize_i16(self, _: i16) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int16"))
    }
    fn serialize_i32(self, _: i32) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int32"))
    }
    fn serialize_i64(self, _: i64) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int64"))
    }
    fn serialize_u8(self, _: u8) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint8"))
    }
    fn serialize_u16(self, _: u16) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint16"))
    }
    fn serialize_u32(self, _: u32) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint32"))
    }
    fn serialize_u64(self, _: u64) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint64"))
    }
    fn serialize_f32(self, _: f32) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("float32"))
    }
    fn serialize_f64(self, _: f64) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("float64"))
    }
    fn serialize_char(self, _: char) -> Result<Shape, ProbeError> {
        unsupported("char (a u32 in CDR)")
    }
    fn serialize_str(self, _: &str) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("string"))
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<Shape, ProbeError> {
        Ok(Shape::Seq(Some(Box::new(Shape::Prim("uint8")))))
    }
    fn serialize_none(self) -> Result<Shape, ProbeError> {
        unsupported("Option")
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<Shape, ProbeError> {
        unsupported("Option")
    }
    fn serialize_unit(self) -> Result<Shape, ProbeError> {
        unsupported("()")
    }
    fn serialize_unit_struct(self, name: &'static str) -> Result<Shape, ProbeError> {
        unsupported(name)
    }
    fn serialize_unit_variant(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<Shape, ProbeError> {
        unsupported(name)
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<Shape, ProbeError> {
        // Transparent in CDR.
        value.serialize(Probe)
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Shape, ProbeError> {
        unsupported(name)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<SeqProbe, ProbeError> {
        Ok(SeqProbe {
            fixed: None,
            first: None,
        })
    }
    fn serialize_tuple(self, len: usize) -> Result<SeqProbe, ProbeError> {
        Ok(SeqProbe {
            fixed: Some(len),
            first: None,
        })
    }
    fn serialize_tuple_struct(self, _: &'static str, len: usize) -> Result<SeqProbe, ProbeError> {
        Ok(SeqProbe {
            fixed: Some(len),
            first: None,
        })
    }
    fn serialize_tuple_variant(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, ProbeError> {
        unsupported(name)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, ProbeError> {
        unsupported("map")
    }
    fn serialize_struct(self, name: &'static str, _: usize) -> Result<StructProbe, ProbeError> {
        Ok(StructProbe {
            name,
            fields: Vec::new(),
        })
    }
    fn serialize_struct_variant(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, ProbeError> {
        unsupported(name)
    }
}

struct SeqProbe {
    fixed: Option<usize>,
    first: Option<Box<Shape>>,
}

impl SeqProbe {
    fn element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        // The first element stands for all (samples put a populated one first).
        let shape = value.serialize(Probe)?;
        if self.first.is_none() {
            self.first = Some(Box::new(shape));
        }
        Ok(())
    }

    fn finish(self) -> Shape {
        match self.fixed {
            Some(len) => Shape::Array(len, self.first),
            None => Shape::Seq(self.first),
        }
    }
}

impl ser::SerializeSeq for SeqProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        self.element(value)
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(self.finish())
    }
}

impl ser::SerializeTuple for SeqProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        self.element(value)
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(self.finish())
    }
}

impl ser::SerializeTupleStruct for SeqProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_field<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        self.element(value)
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(self.finish())
    }
}

struct StructProbe {
    name: &'static str,
    fields: Vec<(&'static str, Shape)>,
}

impl ser::SerializeStruct for StructProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), ProbeError> {
        self.fields.push((key, value.serialize(Probe)?));
        Ok(())
    }
    fn skip_field(&mut self, key: &'static str) -> Result<(), ProbeError> {
        Err(ProbeError(format!(
            "field {key} is skipped (CDR is positional)"
        )))
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(Shape::Struct {
            name: self.name,
            fields: self.fields,
        })
    }
}

// ---------------------------------------------------------------------------------------
// A small .msg parser: field lines `TYPE NAME [DEFAULT]`; comments, blank lines, constants
// (`TYPE NAME=VALUE`) and a service's `---` skipped.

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

// ---------------------------------------------------------------------------------------
// One sample of every type, with every sequence populated (element shapes are checked)
// and odd lengths so that alignment padding is exercised.

trait Sample: RosMessage + fmt::Debug + Clone + PartialEq + Default {
    fn sample() -> Self;
}

fn time() -> Time {
    Time {
        sec: 1_700_000_000,
        nanosec: 123_456_789,
    }
}

fn header(frame: &str) -> Header {
    Header::new(time(), frame)
}

impl Sample for Time {
    fn sample() -> Self {
        time()
    }
}
impl Sample for Duration {
    fn sample() -> Self {
        Duration::from_secs_f64(-1.7)
    }
}
impl Sample for Header {
    fn sample() -> Self {
        header("map")
    }
}
impl Sample for ColorRGBA {
    fn sample() -> Self {
        ColorRGBA::new(0.1, 0.2, 0.3, 0.4)
    }
}
impl Sample for Point {
    fn sample() -> Self {
        Point {
            x: 1.5,
            y: -2.25,
            z: 100.0,
        }
    }
}
impl Sample for Vector3 {
    fn sample() -> Self {
        Vector3 {
            x: 3.0,
            y: -4.0,
            z: 0.5,
        }
    }
}
impl Sample for Quaternion {
    fn sample() -> Self {
        // Exact in binary (a rotation about z by 2 atan(0.75)), so rclpy can mirror it.
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.6,
            w: 0.8,
        }
    }
}
impl Sample for Pose {
    fn sample() -> Self {
        Pose {
            position: Point::sample(),
            orientation: Quaternion::sample(),
        }
    }
}
impl Sample for PoseStamped {
    fn sample() -> Self {
        PoseStamped {
            header: header("odom"),
            pose: Pose::sample(),
        }
    }
}
impl Sample for PoseArray {
    fn sample() -> Self {
        PoseArray {
            header: header("world"),
            poses: vec![Pose::sample(), Pose::default(), Pose::sample()],
        }
    }
}
impl Sample for PointStamped {
    fn sample() -> Self {
        PointStamped {
            header: header("m"),
            point: Point::sample(),
        }
    }
}
impl Sample for Twist {
    fn sample() -> Self {
        Twist {
            linear: Vector3::sample(),
            angular: Vector3 {
                x: 0.0,
                y: 0.0,
                z: 0.1,
            },
        }
    }
}
fn covariance() -> Covariance {
    let mut c = [0.0; 36];
    for (i, v) in c.iter_mut().enumerate() {
        *v = i as f64 * 0.5 - 3.0;
    }
    Covariance(c)
}
impl Sample for TwistWithCovariance {
    fn sample() -> Self {
        TwistWithCovariance {
            twist: Twist::sample(),
            covariance: covariance(),
        }
    }
}
impl Sample for PoseWithCovariance {
    fn sample() -> Self {
        PoseWithCovariance {
            pose: Pose::sample(),
            covariance: Covariance::diagonal([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]),
        }
    }
}
impl Sample for Odometry {
    fn sample() -> Self {
        Odometry {
            header: header("map"),
            child_frame_id: "base_link".into(),
            pose: PoseWithCovariance::sample(),
            twist: TwistWithCovariance::sample(),
        }
    }
}
impl Sample for Path {
    fn sample() -> Self {
        Path {
            header: header("map"),
            poses: vec![PoseStamped::sample(), PoseStamped::default()],
        }
    }
}
impl Sample for CompressedImage {
    fn sample() -> Self {
        CompressedImage {
            header: header("cam"),
            format: "png".into(),
            data: vec![0x89, b'P', b'N', b'G', 0],
        }
    }
}
impl Sample for UVCoordinate {
    fn sample() -> Self {
        UVCoordinate { u: 0.25, v: 0.75 }
    }
}
impl Sample for MeshFile {
    fn sample() -> Self {
        MeshFile {
            filename: "relay.stl".into(),
            data: vec![1, 2, 3, 4, 5, 6, 7],
        }
    }
}
impl Sample for Marker {
    fn sample() -> Self {
        Marker {
            header: header("map"),
            ns: "trajectory".into(),
            id: 7,
            marker_type: Marker::LINE_STRIP,
            action: Marker::ADD,
            pose: Pose::sample(),
            scale: Vector3 {
                x: 2.0,
                y: 2.0,
                z: 2.0,
            },
            color: ColorRGBA::sample(),
            lifetime: Duration { sec: 3, nanosec: 5 },
            frame_locked: true,
            points: vec![Point::sample(), Point::default(), Point::sample()],
            colors: vec![ColorRGBA::sample(); 3],
            texture_resource: "embedded://t".into(),
            texture: CompressedImage::sample(),
            uv_coordinates: vec![UVCoordinate::sample(); 3],
            text: "slot 12".into(),
            mesh_resource: "embedded://relay".into(),
            mesh_file: MeshFile::sample(),
            mesh_use_embedded_materials: true,
        }
    }
}
impl Sample for MarkerArray {
    fn sample() -> Self {
        MarkerArray {
            markers: vec![Marker::sample(), Marker::default()],
        }
    }
}
impl Sample for KeyValue {
    fn sample() -> Self {
        KeyValue::new("solve_time_s", "1.25")
    }
}
impl Sample for DiagnosticStatus {
    fn sample() -> Self {
        DiagnosticStatus {
            level: DiagnosticStatus::WARN,
            name: "relay_planner: solver".into(),
            message: "replan arrived late".into(),
            hardware_id: "uav1".into(),
            values: vec![KeyValue::sample(), KeyValue::new("plans", "3")],
        }
    }
}
impl Sample for DiagnosticArray {
    fn sample() -> Self {
        DiagnosticArray {
            header: header(""),
            status: vec![DiagnosticStatus::sample(), DiagnosticStatus::default()],
        }
    }
}
impl Sample for Clock {
    fn sample() -> Self {
        Clock { clock: time() }
    }
}
impl Sample for TriggerRequest {
    fn sample() -> Self {
        TriggerRequest::default()
    }
}
impl Sample for TriggerResponse {
    fn sample() -> Self {
        TriggerResponse {
            success: true,
            message: "replanning".into(),
        }
    }
}
impl Sample for Log {
    fn sample() -> Self {
        Log {
            stamp: time(),
            level: Log::WARN,
            name: "relay_planner".into(),
            msg: "plan 3 kept".into(),
            file: "src/engine/mod.rs".into(),
            function: "tick".into(),
            line: 545,
        }
    }
}
fn setpoint(slot: u32, frame: &str) -> SlotSetpoint {
    SlotSetpoint {
        header: Header::new(Time::new(100 + i64::from(slot), 0), frame),
        plan_id: 3,
        slot,
        position: Point {
            x: f64::from(slot) * 10.0,
            y: -200.0,
            z: 100.0,
        },
        velocity: Vector3 {
            x: 30.0,
            y: 1.0,
            z: 0.0,
        },
        acceleration: Vector3 {
            x: 0.1,
            y: -0.2,
            z: 0.0,
        },
        source_power_w: 0.01,
        relay_power_w: 0.02,
        receive_fraction: 0.5,
    }
}
fn relay_plan(slots: u32, frame: &str) -> RelayPlan {
    RelayPlan {
        header: Header::new(Time::new(99, 5), frame),
        plan_id: 3,
        mission_start: Time::new(100, 0),
        slot_s: 1.0,
        first_slot: 1,
        slots: (1..=slots).map(|n| setpoint(n, frame)).collect(),
        see_bits_per_joule: 12_345.6,
        secrecy_bits: 9.0e7,
        energy_j: 7.3e4,
        buffered_bits_at_start: 12.5,
        iterations: 17,
        solve_time_s: 2.5,
        trigger: "eavesdroppers moved 212.4 m".into(),
        status: "ok".into(),
        flown_slots: 7,
        flown_secrecy_bits: 2.5e6,
        flown_energy_j: 900.5,
        flown_see_bits_per_joule: 2776.2,
        flown_mean_source_power_w: 0.0125,
        flown_mean_relay_power_w: 0.0075,
    }
}
impl Sample for SlotSetpoint {
    fn sample() -> Self {
        setpoint(4, "map")
    }
}
impl Sample for RelayPlan {
    fn sample() -> Self {
        relay_plan(3, "map")
    }
}

/// Calls `$f::<T>()` for every message type.
macro_rules! every_type {
    ($f:ident) => {{
        $f::<SlotSetpoint>();
        $f::<RelayPlan>();
        $f::<Time>();
        $f::<Duration>();
        $f::<Header>();
        $f::<ColorRGBA>();
        $f::<Point>();
        $f::<Vector3>();
        $f::<Quaternion>();
        $f::<Pose>();
        $f::<PoseStamped>();
        $f::<PoseArray>();
        $f::<PointStamped>();
        $f::<Twist>();
        $f::<TwistWithCovariance>();
        $f::<PoseWithCovariance>();
        $f::<Odometry>();
        $f::<Path>();
        $f::<CompressedImage>();
        $f::<Marker>();
        $f::<MarkerArray>();
        $f::<UVCoordinate>();
        $f::<MeshFile>();
        $f::<DiagnosticArray>();
        $f::<DiagnosticStatus>();
        $f::<KeyValue>();
        $f::<Clock>();
        $f::<TriggerRequest>();
        $f::<TriggerResponse>();
        $f::<Log>();
    }};
}

// ---------------------------------------------------------------------------------------
// Field for field.

fn read_msg_file(name: &str) -> String {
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

// ---------------------------------------------------------------------------------------
// CDR.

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

// ---------------------------------------------------------------------------------------
// Schemas.

fn check_registered<T: Sample>() {
    assert_eq!(definition(T::TYPE_NAME), Some(T::DEFINITION));
    let full = T::full_definition().unwrap_or_else(|| panic!("{}", T::TYPE_NAME));
    assert!(
        full.starts_with(T::DEFINITION.trim_end()),
        "{}",
        T::TYPE_NAME
    );
    // Every nested message type appears exactly once.
    let sections = full.matches("\nMSG: ").count();
    assert_eq!(
        full.lines().filter(|l| l.starts_with("====")).count(),
        sections
    );
}

#[test]
fn every_type_is_registered_with_a_full_definition() {
    every_type!(check_registered);
    let mut listed = Vec::new();
    macro_rules! name {
        ($($t:ty),*) => { $(listed.push(<$t>::TYPE_NAME);)* };
    }
    name!(
        SlotSetpoint,
        RelayPlan,
        Time,
        Duration,
        Header,
        ColorRGBA,
        Point,
        Vector3,
        Quaternion,
        Pose,
        PoseStamped,
        PoseArray,
        PointStamped,
        Twist,
        TwistWithCovariance,
        PoseWithCovariance,
        Odometry,
        Path,
        CompressedImage,
        Marker,
        MarkerArray,
        UVCoordinate,
        MeshFile,
        DiagnosticArray,
        DiagnosticStatus,
        KeyValue,
        Clock,
        TriggerRequest,
        TriggerResponse,
        Log
    );
    let registered: BTreeSet<&str> = registered_types().collect();
    assert_eq!(registered, listed.into_iter().collect::<BTreeSet<_>>());
}

#[test]
fn relay_plan_schema_for_rosbag2() {
    let full = full_definition("relay_planner/msg/RelayPlan").expect("known type");
    assert_eq!(
        full_definition("relay_planner/RelayPlan").as_deref(),
        Some(full.as_str())
    );
    for section in [
        "MSG: relay_planner/SlotSetpoint",
        "MSG: std_msgs/Header",
        "MSG: builtin_interfaces/Time",
        "MSG: geometry_msgs/Point",
        "MSG: geometry_msgs/Vector3",
    ] {
        let n = full.lines().filter(|l| *l == section).count();
        assert_eq!(n, 1, "{section} appears {n} times in\n{full}");
    }
    assert!(!full.contains("/msg/"), "no /msg/ in section names");
    let separators: Vec<&str> = full.lines().filter(|l| l.starts_with('=')).collect();
    assert_eq!(separators.len(), 5);
    assert!(separators.iter().all(|l| *l == "=".repeat(80)));
    assert_eq!(ROS2MSG_SEPARATOR, "=".repeat(80));
    // Each separator is followed by its MSG line.
    let lines: Vec<&str> = full.lines().collect();
    for (i, l) in lines.iter().enumerate() {
        if l.starts_with('=') {
            assert!(lines[i + 1].starts_with("MSG: "), "line {i}");
        }
    }
    assert!(full.starts_with(&read_msg_file("RelayPlan.msg")));
    // Depth first: Header (and its Time) before SlotSetpoint, whose Point and Vector3 follow.
    let at = |s: &str| full.find(s).expect("present");
    assert!(at("MSG: std_msgs/Header") < at("MSG: builtin_interfaces/Time"));
    assert!(at("MSG: builtin_interfaces/Time") < at("MSG: relay_planner/SlotSetpoint"));
    assert!(at("MSG: relay_planner/SlotSetpoint") < at("MSG: geometry_msgs/Point"));
    assert!(at("MSG: geometry_msgs/Point") < at("MSG: geometry_msgs/Vector3"));
}

#[test]
fn schema_format_exactly() {
    let sep = "=".repeat(80);
    let expected = format!(
        "{}\n{sep}\nMSG: std_msgs/Header\n{}\n{sep}\nMSG: builtin_interfaces/Time\n{}\n\
         {sep}\nMSG: geometry_msgs/Pose\n{}\n{sep}\nMSG: geometry_msgs/Point\n{}\n\
         {sep}\nMSG: geometry_msgs/Quaternion\n{}\n",
        PoseStamped::DEFINITION.trim_end(),
        Header::DEFINITION.trim_end(),
        Time::DEFINITION.trim_end(),
        Pose::DEFINITION.trim_end(),
        Point::DEFINITION.trim_end(),
        Quaternion::DEFINITION.trim_end(),
    );
    assert_eq!(
        full_definition("geometry_msgs/msg/PoseStamped"),
        Some(expected)
    );
    let marker = full_definition("visualization_msgs/msg/Marker").expect("known");
    for section in [
        "MSG: sensor_msgs/CompressedImage",
        "MSG: visualization_msgs/UVCoordinate",
        "MSG: visualization_msgs/MeshFile",
        "MSG: builtin_interfaces/Duration",
        "MSG: std_msgs/ColorRGBA",
        "MSG: geometry_msgs/Quaternion",
    ] {
        assert_eq!(
            marker.lines().filter(|l| *l == section).count(),
            1,
            "{section}"
        );
    }
    assert_eq!(
        full_definition("builtin_interfaces/msg/Time").as_deref(),
        Some(Time::DEFINITION)
    );
    assert_eq!(full_definition("std_msgs/msg/Nope"), None);
    assert_eq!(full_definition("nonsense"), None);
    assert_eq!(full_definition(""), None);
    assert_eq!(
        dds_type_name("relay_planner/msg/RelayPlan").as_deref(),
        Some("relay_planner::msg::dds_::RelayPlan_")
    );
    assert_eq!(
        dds_type_name("std_srvs/srv/Trigger_Request").as_deref(),
        Some("std_srvs::srv::dds_::Trigger_Request_")
    );
    assert_eq!(dds_type_name("bad"), None);
}

// ---------------------------------------------------------------------------------------
// Conversions.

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

// ---------------------------------------------------------------------------------------
// Bytes recorded from rclpy's `serialize_message` (Fast-DDS, ROS 2 Jazzy) for the samples
// above. Fast-DDS leaves alignment padding uninitialised (the stray non-zero bytes), and
// pads the one-byte Trigger request to four.

/// `SlotSetpoint::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_SLOT_SETPOINT: &str =
    "000100006800000000000000040000006d6170000300000004000000000000000000444000000000000069c0\
     00000000000059400000000000003e40000000000000f03f00000000000000009a9999999999b93f9a999999\
     9999c9bf00000000000000007b14ae47e17a843f7b14ae47e17a943f000000000000e03f";

/// `RelayPlan::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_RELAY_PLAN: &str =
    "000100006300000005000000040000006d61700003000000640000000000000097007c01000000000000f03f\
     01000000030000006500000000000000040000006d6170000300000001000000000000000000244000000000\
     000069c000000000000059400000000000003e40000000000000f03f00000000000000009a9999999999b93f\
     9a9999999999c9bf00000000000000007b14ae47e17a843f7b14ae47e17a943f000000000000e03f66000000\
     00000000040000006d6170000300000002000000000000000000344000000000000069c00000000000005940\
     0000000000003e40000000000000f03f00000000000000009a9999999999b93f9a9999999999c9bf00000000\
     000000007b14ae47e17a843f7b14ae47e17a943f000000000000e03f6700000000000000040000006d617000\
     03000000030000000000000000003e4000000000000069c000000000000059400000000000003e4000000000\
     0000f03f00000000000000009a9999999999b93f9a9999999999c9bf00000000000000007b14ae47e17a843f\
     7b14ae47e17a943f000000000000e03fcdcccccccc1cc840000000002a7595410000000080d2f14000000000\
     00002940110000000000000000000000000004401c000000656176657364726f7070657273206d6f76656420\
     3231322e34206d00030000006f6b0000070000000000000000000000d01243410000000000248c4066666666\
     66b0a5409a9999999999893fb81e85eb51b87e3f";

/// `PointStamped::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_POINT_STAMPED: &str =
    "0001000000f1536515cd5b07020000006d00726f000000000000f83f00000000000002c00000000000005940";

/// `Odometry::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_ODOMETRY: &str =
    "0001000000f1536515cd5b07040000006d6170000a000000626173655f6c696e6b000000000000000000f83f\
     00000000000002c0000000000000594000000000000000000000000000000000333333333333e33f9a999999\
     9999e93f000000000000f03f0000000000000000000000000000000000000000000000000000000000000000\
     0000000000000000000000000000000000000000000000400000000000000000000000000000000000000000\
     0000000000000000000000000000000000000000000000000000000000000000000008400000000000000000\
     0000000000000000000000000000000000000000000000000000000000000000000000000000000000000000\
     0000104000000000000000000000000000000000000000000000000000000000000000000000000000000000\
     0000000000000000000000000000144000000000000000000000000000000000000000000000000000000000\
     00000000000000000000000000000000000000000000000000001840000000000000084000000000000010c0\
     000000000000e03f000000000000000000000000000000009a9999999999b93f00000000000008c000000000\
     000004c000000000000000c0000000000000f8bf000000000000f0bf000000000000e0bf0000000000000000\
     000000000000e03f000000000000f03f000000000000f83f0000000000000040000000000000044000000000\
     000008400000000000000c400000000000001040000000000000124000000000000014400000000000001640\
     00000000000018400000000000001a400000000000001c400000000000001e40000000000000204000000000\
     0000214000000000000022400000000000002340000000000000244000000000000025400000000000002640\
     0000000000002740000000000000284000000000000029400000000000002a400000000000002b4000000000\
     00002c400000000000002d40";

/// `Marker::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_MARKER: &str =
    "0001000000f1536515cd5b07040000006d6170000b0000007472616a6563746f727900000700000004000000\
     0000000000121590000000000000f83f00000000000002c00000000000005940000000000000000000000000\
     00000000333333333333e33f9a9999999999e93f000000000000004000000000000000400000000000000040\
     cdcccc3dcdcc4c3e9a99993ecdcccc3e0300000005000000011d161103000000000000000000f83f00000000\
     000002c00000000000005940000000000000000000000000000000000000000000000000000000000000f83f\
     00000000000002c0000000000000594003000000cdcccc3dcdcc4c3e9a99993ecdcccc3ecdcccc3dcdcc4c3e\
     9a99993ecdcccc3ecdcccc3dcdcc4c3e9a99993ecdcccc3e0d000000656d6265646465643a2f2f740001800a\
     00f1536515cd5b070400000063616d0004000000706e67000500000089504e4700a021d8030000000000803e\
     0000403f0000803e0000403f0000803e0000403f08000000736c6f742031320011000000656d626564646564\
     3a2f2f72656c61790028f1030a00000072656c61792e73746c000128070000000102030405060701";

/// `DiagnosticArray::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_DIAGNOSTIC_ARRAY: &str =
    "0001000000f1536515cd5b07010000000000000002000000010000001600000072656c61795f706c616e6e65\
     723a20736f6c766572005940140000007265706c616e2061727269766564206c617465000500000075617631\
     00000000020000000d000000736f6c76655f74696d655f730000000005000000312e32350000000006000000\
     706c616e73000000020000003300000001000000000000000100000000000000010000000000000000000000";

/// `Log::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_LOG: &str =
    "0001000000f1536515cd5b071e7f00000e00000072656c61795f706c616e6e657200b5410c000000706c616e\
     2033206b65707400120000007372632f656e67696e652f6d6f642e727300b841050000007469636b00550000\
     21020000";

/// `TriggerRequest::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_TRIGGER_REQUEST: &str = "0001000000550000";

/// `TriggerResponse::sample()` as rclpy's `serialize_message` wrote it.
const RCLPY_TRIGGER_RESPONSE: &str = "00010000015500000b0000007265706c616e6e696e6700";

fn unhex(hex: &str) -> Vec<u8> {
    (0..hex.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).expect("hex"))
        .collect()
}

/// Decodes what Fast-DDS wrote, and writes the same bytes but for padding (zero here).
fn check_rclpy<T: Sample>(hex: &str) {
    let name = T::TYPE_NAME;
    let theirs = unhex(hex);
    assert_eq!(T::decode_cdr(&theirs), Ok(T::sample()), "{name}");
    let ours = to_cdr(&T::sample()).expect("encodes");
    assert!(
        theirs.len() >= ours.len() && theirs.len() - ours.len() <= 3,
        "{name}"
    );
    for (i, (a, b)) in theirs.iter().zip(&ours).enumerate() {
        assert!(
            a == b || *b == 0,
            "{name}: byte {i} is {b:#04x}, Fast-DDS wrote {a:#04x}"
        );
    }
}

#[test]
fn interoperates_with_fast_dds() {
    check_rclpy::<SlotSetpoint>(RCLPY_SLOT_SETPOINT);
    check_rclpy::<RelayPlan>(RCLPY_RELAY_PLAN);
    check_rclpy::<PointStamped>(RCLPY_POINT_STAMPED);
    check_rclpy::<Odometry>(RCLPY_ODOMETRY);
    check_rclpy::<Marker>(RCLPY_MARKER);
    check_rclpy::<DiagnosticArray>(RCLPY_DIAGNOSTIC_ARRAY);
    check_rclpy::<Log>(RCLPY_LOG);
    check_rclpy::<TriggerRequest>(RCLPY_TRIGGER_REQUEST);
    check_rclpy::<TriggerResponse>(RCLPY_TRIGGER_RESPONSE);
    // Only padding differs, so the first bytes of the plan (header, plan_id) are exact.
    assert_eq!(
        &to_cdr(&RelayPlan::sample()).expect("encodes")[..28],
        &unhex(RCLPY_RELAY_PLAN)[..28]
    );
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
