//! The `.msg` texts of every type, and the rosbag2 `ros2msg` schema built from them.

use super::builtin_interfaces::{Duration, Time};
use super::diagnostic_msgs::{DiagnosticArray, DiagnosticStatus, KeyValue};
use super::geometry_msgs::{
    Point, PointStamped, Pose, PoseArray, PoseStamped, PoseWithCovariance, Quaternion, Twist,
    TwistWithCovariance, Vector3,
};
use super::nav_msgs::{Odometry, Path};
use super::rcl_interfaces::Log;
use super::relay_planner::{RelayPlan, SlotSetpoint};
use super::rosgraph_msgs::Clock;
use super::sensor_msgs::CompressedImage;
use super::std_msgs::{ColorRGBA, Header};
use super::std_srvs::{TriggerRequest, TriggerResponse};
use super::visualization_msgs::{Marker, MarkerArray, MeshFile, UVCoordinate};
use super::RosMessage;

/// The line between two definitions in a `ros2msg` schema: 80 `=`.
pub const ROS2MSG_SEPARATOR: &str =
    "================================================================================";

/// `(TYPE_NAME, DEFINITION)` of every type in [`super`].
const REGISTRY: &[(&str, &str)] = &[
    entry::<SlotSetpoint>(),
    entry::<RelayPlan>(),
    entry::<Time>(),
    entry::<Duration>(),
    entry::<Header>(),
    entry::<ColorRGBA>(),
    entry::<Point>(),
    entry::<Vector3>(),
    entry::<Quaternion>(),
    entry::<Pose>(),
    entry::<PoseStamped>(),
    entry::<PoseArray>(),
    entry::<PointStamped>(),
    entry::<Twist>(),
    entry::<TwistWithCovariance>(),
    entry::<PoseWithCovariance>(),
    entry::<Odometry>(),
    entry::<Path>(),
    entry::<CompressedImage>(),
    entry::<Marker>(),
    entry::<MarkerArray>(),
    entry::<UVCoordinate>(),
    entry::<MeshFile>(),
    entry::<DiagnosticArray>(),
    entry::<DiagnosticStatus>(),
    entry::<KeyValue>(),
    entry::<Clock>(),
    entry::<TriggerRequest>(),
    entry::<TriggerResponse>(),
    entry::<Log>(),
];

const fn entry<T: RosMessage>() -> (&'static str, &'static str) {
    (T::TYPE_NAME, T::DEFINITION)
}

/// Primitive `.msg` types (no nested definition).
const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring",
];

/// The full ROS names (`pkg/msg/Type`, `pkg/srv/Type_Request`) of every type known here.
pub fn registered_types() -> impl Iterator<Item = &'static str> {
    REGISTRY.iter().map(|(name, _)| *name)
}

/// The full name and `.msg` text of a type given as `pkg/msg/Type` or `pkg/Type`.
fn lookup(type_name: &str) -> Option<(&'static str, &'static str)> {
    let full = normalize(type_name)?;
    REGISTRY.iter().copied().find(|(name, _)| *name == full)
}

/// `pkg/Type` -> `pkg/msg/Type`; `pkg/kind/Type` unchanged; anything else `None`.
fn normalize(type_name: &str) -> Option<String> {
    let parts: Vec<&str> = type_name.split('/').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return None;
    }
    match parts.as_slice() {
        [pkg, ty] => Some(format!("{pkg}/msg/{ty}")),
        [_, _, _] => Some(type_name.to_string()),
        _ => None,
    }
}

/// The `.msg` text of a type (`pkg/msg/Type` or `pkg/Type`), nested types not expanded.
pub fn definition(type_name: &str) -> Option<&'static str> {
    lookup(type_name).map(|(_, text)| text)
}

/// The DDS topic type name of a ROS type: `pkg/msg/Type` -> `pkg::msg::dds_::Type_`.
pub fn dds_type_name(type_name: &str) -> Option<String> {
    let full = normalize(type_name)?;
    let mut parts = full.split('/');
    let (pkg, kind, ty) = (parts.next()?, parts.next()?, parts.next()?);
    Some(format!("{pkg}::{kind}::dds_::{ty}_"))
}

/// The rosbag2 `ros2msg` schema of a type (`pkg/msg/Type` or `pkg/Type`): its `.msg` text,
/// then for every nested message type, depth-first in field order and each once, a line of
/// 80 `=` ([`ROS2MSG_SEPARATOR`]), a line `MSG: pkg/Type` and that type's text. Each text
/// ends with one newline (trailing blank lines dropped); comments are kept.
///
/// `None` if the type, or any type it nests, is not one of this module's.
pub fn full_definition(type_name: &str) -> Option<String> {
    let (name, text) = lookup(type_name)?;
    let mut out = String::new();
    push_text(&mut out, text);
    let mut seen = vec![name];
    append_nested(name, text, &mut seen, &mut out)?;
    Some(out)
}

fn push_text(out: &mut String, text: &str) {
    let text = text.trim_end();
    if !text.is_empty() {
        out.push_str(text);
        out.push('\n');
    }
}

fn append_nested(
    name: &str,
    text: &str,
    seen: &mut Vec<&'static str>,
    out: &mut String,
) -> Option<()> {
    let package = name.split('/').next().unwrap_or_default();
    for field_type in field_types(text) {
        let Some(nested) = nested_type(field_type, package) else {
            continue;
        };
        let (nested_name, nested_text) = lookup(&nested)?;
        if seen.contains(&nested_name) {
            continue;
        }
        seen.push(nested_name);
        out.push_str(ROS2MSG_SEPARATOR);
        out.push('\n');
        out.push_str("MSG: ");
        out.push_str(&short_name(nested_name));
        out.push('\n');
        push_text(out, nested_text);
        append_nested(nested_name, nested_text, seen, out)?;
    }
    Some(())
}

/// `pkg/msg/Type` -> `pkg/Type`.
fn short_name(full: &str) -> String {
    let mut parts = full.split('/');
    match (parts.next(), parts.next(), parts.next()) {
        (Some(pkg), Some(_), Some(ty)) => format!("{pkg}/{ty}"),
        _ => full.to_string(),
    }
}

/// The type token of every field line, in order.
fn field_types(text: &str) -> impl Iterator<Item = &str> {
    fields(text).map(|(ty, _, _)| ty)
}

/// `(type, name, default value)` of every field line (constants, comments, blank lines and
/// the `---` of a service skipped), in order; the default is empty when there is none.
pub(super) fn fields(text: &str) -> impl Iterator<Item = (&str, &str, &str)> {
    text.lines().filter_map(|line| {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || line.starts_with("---") {
            return None;
        }
        let (ty, rest) = line.split_once(char::is_whitespace)?;
        let rest = rest.trim_start();
        // A constant is `TYPE NAME=VALUE` (spaces allowed around `=`).
        let name_end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        let (name, after_name) = rest.split_at(name_end);
        if after_name.trim_start().starts_with('=') {
            return None;
        }
        let default = after_name.split('#').next().unwrap_or("").trim();
        Some((ty, name, default))
    })
}

/// The full name of a field's message type (array and string bounds stripped), relative
/// names resolved in `package`; `None` for a primitive.
pub(super) fn nested_type(field_type: &str, package: &str) -> Option<String> {
    let base = field_type.split(['[', '<']).next().unwrap_or(field_type);
    if PRIMITIVES.contains(&base) {
        return None;
    }
    if base.contains('/') {
        // A malformed name stays as it is, so that the lookup fails.
        Some(normalize(base).unwrap_or_else(|| base.to_string()))
    } else {
        Some(format!("{package}/msg/{base}"))
    }
}
