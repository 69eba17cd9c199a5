//! ROS 2 message mirrors for the node's topics and bags, CDR encoding, and `.msg` schemas.
//!
//! - One module per ROS package: [`relay_planner`] (ours, from `msg/*.msg`),
//!   [`builtin_interfaces`], [`std_msgs`], [`geometry_msgs`], [`nav_msgs`], [`sensor_msgs`],
//!   [`visualization_msgs`], [`diagnostic_msgs`], [`rosgraph_msgs`], [`std_srvs`] and
//!   [`rcl_interfaces`]; [`lifecycle_msgs`] and [`bond`] for managed mode. Every struct lists its fields in the `.msg` order with the `.msg`
//!   names: CDR is positional, so the order *is* the wire layout (`tests/msgs/` checks it
//!   against the definitions).
//! - [`RosMessage`] gives each type its ROS name (`pkg/msg/Type`) and `.msg` text;
//!   [`full_definition`] builds the rosbag2 / MCAP `ros2msg` schema.
//! - [`to_cdr`] / [`from_cdr`] add and check the 4-byte encapsulation header (the form of a
//!   DDS payload and of a rosbag2 message).
//! - [`plan_message`] turns a [`crate::model::Plan`] into a [`RelayPlan`].
//!
//! The standard definitions are Jazzy's (common_interfaces 5.3, rcl_interfaces 2.0),
//! copied verbatim with their comments.

/// Implements [`RosMessage`] for a type: `ros_message!(Type, "pkg/msg/Type", DEFINITION);`.
macro_rules! ros_message {
    ($ty:ty, $name:literal, $definition:expr) => {
        impl $crate::msgs::RosMessage for $ty {
            const TYPE_NAME: &'static str = $name;
            const DEFINITION: &'static str = $definition;
        }
    };
}

pub mod bond;
pub mod bounded;
pub mod builtin_interfaces;
mod cdr;
mod convert;
mod definition;
pub mod diagnostic_msgs;
pub mod geometry_msgs;
pub mod lifecycle_msgs;
pub mod nav_msgs;
pub mod rcl_interfaces;
pub mod relay_planner;
pub mod rosgraph_msgs;
pub mod sensor_msgs;
pub mod service_types;
pub mod std_msgs;
pub mod std_srvs;
pub mod type_hash;
pub mod visualization_msgs;

use serde::de::DeserializeOwned;
use serde::Serialize;

pub use builtin_interfaces::{Duration, Time};
pub use cdr::{from_cdr, from_cdr_named, to_cdr, to_cdr_with, Endianness, MsgError};
pub use convert::{plan_message, slot_setpoint, slot_start, validate_message, PlanMeta};
pub use definition::{
    dds_type_name, definition, full_definition, registered_types, ROS2MSG_SEPARATOR,
};
pub use relay_planner::{RelayPlan, SlotSetpoint};

/// A ROS 2 message (or service request / response) type.
pub trait RosMessage: Serialize + DeserializeOwned {
    /// Full ROS name, e.g. `"relay_planner/msg/RelayPlan"` or `"std_srvs/srv/Trigger_Request"`.
    const TYPE_NAME: &'static str;
    /// The `.msg` text of this type alone (nested types not expanded).
    const DEFINITION: &'static str;

    /// The `.msg` text of this type alone.
    fn definition() -> &'static str {
        Self::DEFINITION
    }

    /// The rosbag2 `ros2msg` schema: this type's text and every nested type's (see
    /// [`full_definition`]). `Some` for every type of this module.
    fn full_definition() -> Option<String> {
        full_definition(Self::TYPE_NAME)
    }

    /// Encodes as little-endian CDR with the encapsulation header (see [`to_cdr`]).
    fn encode_cdr(&self) -> Result<Vec<u8>, MsgError> {
        cdr::encode(self, Self::TYPE_NAME, Endianness::Little)
    }

    /// Decodes CDR with the encapsulation header; errors name [`Self::TYPE_NAME`].
    fn decode_cdr(bytes: &[u8]) -> Result<Self, MsgError> {
        from_cdr_named(bytes, Self::TYPE_NAME)
    }
}
