//! Schemas: every type registered with its full definition, the rosbag2 `ros2msg` schema of
//! a plan, its exact format, and the DDS type names.

use std::collections::BTreeSet;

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
    dds_type_name, definition, full_definition, registered_types, RelayPlan, RosMessage,
    SlotSetpoint, ROS2MSG_SEPARATOR,
};

use crate::fields::read_msg_file;
use crate::samples::{every_type, Sample};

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
