//! `rosgraph_msgs`: [`Clock`] (the `/clock` topic).

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;

/// Jazzy's `rosgraph_msgs/msg/Clock.msg`.
pub const CLOCK_DEFINITION: &str = r#"# This message communicates the current time.
#
# For more information, see https://design.ros2.org/articles/clock_and_time.html.
builtin_interfaces/Time clock
"#;

/// `rosgraph_msgs/msg/Clock`.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct Clock {
    pub clock: Time,
}

ros_message!(Clock, "rosgraph_msgs/msg/Clock", CLOCK_DEFINITION);
