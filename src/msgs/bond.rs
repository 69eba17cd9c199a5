//! `bond`: [`Status`], the heartbeat nav2's lifecycle manager watches on `bond`. No bond
//! package is among the Jazzy wheels, so the type is mirrored here from its public field
//! list; its hash is checked against the one rosidl computes from bond_core's `Status.msg`.

use serde::{Deserialize, Serialize};

use super::std_msgs::Header;

/// The fields of `bond/msg/Status.msg` (bond_core, ros2 branch; it has no constants).
pub const STATUS_DEFINITION: &str = "std_msgs/Header header
string id
string instance_id
bool active
float32 heartbeat_timeout
float32 heartbeat_period
";

/// `(pkg/msg/Type, .msg text)`, for [`super::type_hash`].
pub const TEXTS: &[(&str, &str)] = &[("bond/msg/Status", STATUS_DEFINITION)];

/// `bond/msg/Status`: one heartbeat of one side of a bond.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct Status {
    pub header: Header,
    /// The bond's id: a managed node's name.
    pub id: String,
    /// This side's unique id (bondcpp: a UUID).
    pub instance_id: String,
    /// Alive; `false` once, as this side leaves.
    pub active: bool,
    /// s.
    pub heartbeat_timeout: f32,
    /// s.
    pub heartbeat_period: f32,
}

impl ros2_client::Message for Status {}
