//! The ROS 2 message mirrors against their `.msg` definitions, and their CDR encoding.
//!
//! - Field for field: a small `.msg` parser against the serde field names and shapes of the
//!   structs (recorded by a probing `serde::Serializer`), for ours against `msg/*.msg` and for
//!   the standard types against their `DEFINITION` texts.
//! - CDR: round trips in both byte orders, known bytes (some recorded from rclpy / Fast-DDS
//!   on Jazzy), every truncation an error, random and mutated input never a panic.
//! - The rosbag2 `ros2msg` schema, `plan_message`, `validate_message` and the `Time` helpers.

mod cdr;
mod conversions;
mod fields;
mod probe;
mod rclpy;
mod samples;
mod schemas;
