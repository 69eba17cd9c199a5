//! `std_srvs`: the [`TriggerRequest`] and [`TriggerResponse`] of `std_srvs/srv/Trigger`.
//!
//! Their ROS names are `std_srvs/srv/Trigger_Request` / `_Response` (DDS:
//! `std_srvs::srv::dds_::Trigger_Request_` / `_Response_`).

use serde::{Deserialize, Serialize};

/// Jazzy's `std_srvs/srv/Trigger.srv`.
pub const TRIGGER_DEFINITION: &str = r#"---
bool success   # indicate successful run of triggered service
string message # informational, e.g. for error messages
"#;

/// The request part of `Trigger.srv` (empty).
pub const TRIGGER_REQUEST_DEFINITION: &str = "";

/// The response part of `Trigger.srv`.
pub const TRIGGER_RESPONSE_DEFINITION: &str = r#"bool success   # indicate successful run of triggered service
string message # informational, e.g. for error messages
"#;

/// `std_srvs/srv/Trigger_Request`: no fields. An empty IDL struct gets one `uint8` member,
/// so the request is one byte on the wire (0).
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TriggerRequest {
    pub structure_needs_at_least_one_member: u8,
}

/// `std_srvs/srv/Trigger_Response`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq, Default)]
pub struct TriggerResponse {
    /// Whether the triggered action ran.
    pub success: bool,
    /// Informational, e.g. an error message.
    pub message: String,
}

ros_message!(
    TriggerRequest,
    "std_srvs/srv/Trigger_Request",
    TRIGGER_REQUEST_DEFINITION
);
ros_message!(
    TriggerResponse,
    "std_srvs/srv/Trigger_Response",
    TRIGGER_RESPONSE_DEFINITION
);
