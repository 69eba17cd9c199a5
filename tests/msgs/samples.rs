//! One sample of every type, with every sequence populated (element shapes are checked)
//! and odd lengths so that alignment padding is exercised; `every_type!` runs a check on each.

use std::fmt;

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
use relay_planner::msgs::{RelayPlan, RosMessage, SlotSetpoint};

pub(crate) trait Sample: RosMessage + fmt::Debug + Clone + PartialEq + Default {
    fn sample() -> Self;
}

pub(crate) fn time() -> Time {
    Time {
        sec: 1_700_000_000,
        nanosec: 123_456_789,
    }
}

pub(crate) fn header(frame: &str) -> Header {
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

pub(crate) fn relay_plan(slots: u32, frame: &str) -> RelayPlan {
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

pub(crate) use every_type;
