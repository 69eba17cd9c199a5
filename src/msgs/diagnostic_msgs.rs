//! `diagnostic_msgs`: [`DiagnosticArray`], [`DiagnosticStatus`] and [`KeyValue`].

use serde::{Deserialize, Serialize};

use super::std_msgs::Header;

/// Jazzy's `diagnostic_msgs/msg/DiagnosticArray.msg`.
pub const DIAGNOSTIC_ARRAY_DEFINITION: &str = r#"# This message is used to send diagnostic information about the state of the robot.
std_msgs/Header header # for timestamp
DiagnosticStatus[] status # an array of components being reported on
"#;

/// Jazzy's `diagnostic_msgs/msg/DiagnosticStatus.msg`.
pub const DIAGNOSTIC_STATUS_DEFINITION: &str = r#"# This message holds the status of an individual component of the robot.

# Possible levels of operations.
byte OK=0
byte WARN=1
byte ERROR=2
byte STALE=3

# Level of operation enumerated above.
byte level
# A description of the test/component reporting.
string name
# A description of the status.
string message
# A hardware unique string.
string hardware_id
# An array of values associated with the status.
KeyValue[] values

"#;

/// Jazzy's `diagnostic_msgs/msg/KeyValue.msg`.
pub const KEY_VALUE_DEFINITION: &str = r#"# What to label this value when viewing.
string key
# A value to track over time.
string value
"#;

/// `diagnostic_msgs/msg/DiagnosticArray`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct DiagnosticArray {
    pub header: Header,
    pub status: Vec<DiagnosticStatus>,
}

/// `diagnostic_msgs/msg/DiagnosticStatus`: the state of one component.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct DiagnosticStatus {
    /// [`DiagnosticStatus::OK`], `WARN`, `ERROR` or `STALE` (`byte` on the wire).
    pub level: u8,
    pub name: String,
    pub message: String,
    pub hardware_id: String,
    pub values: Vec<KeyValue>,
}

impl DiagnosticStatus {
    /// Level: operating normally.
    pub const OK: u8 = 0;
    /// Level: warning.
    pub const WARN: u8 = 1;
    /// Level: error.
    pub const ERROR: u8 = 2;
    /// Level: no recent data.
    pub const STALE: u8 = 3;
}

/// `diagnostic_msgs/msg/KeyValue`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct KeyValue {
    pub key: String,
    pub value: String,
}

impl KeyValue {
    /// A key-value pair.
    pub fn new(key: impl Into<String>, value: impl Into<String>) -> Self {
        KeyValue {
            key: key.into(),
            value: value.into(),
        }
    }
}

ros_message!(
    DiagnosticArray,
    "diagnostic_msgs/msg/DiagnosticArray",
    DIAGNOSTIC_ARRAY_DEFINITION
);
ros_message!(
    DiagnosticStatus,
    "diagnostic_msgs/msg/DiagnosticStatus",
    DIAGNOSTIC_STATUS_DEFINITION
);
ros_message!(
    KeyValue,
    "diagnostic_msgs/msg/KeyValue",
    KEY_VALUE_DEFINITION
);
