//! `nav_msgs`: [`Odometry`] and [`Path`].

use serde::{Deserialize, Serialize};

use super::geometry_msgs::{PoseStamped, PoseWithCovariance, TwistWithCovariance};
use super::std_msgs::Header;

/// Jazzy's `nav_msgs/msg/Odometry.msg`.
pub const ODOMETRY_DEFINITION: &str = r#"# This represents an estimate of a position and velocity in free space.
# The pose in this message should be specified in the coordinate frame given by header.frame_id
# The twist in this message should be specified in the coordinate frame given by the child_frame_id

# Includes the frame id of the pose parent.
std_msgs/Header header

# Frame id the pose points to. The twist is in this coordinate frame.
string child_frame_id

# Estimated pose that is typically relative to a fixed world frame.
geometry_msgs/PoseWithCovariance pose

# Estimated linear and angular velocity relative to child_frame_id.
geometry_msgs/TwistWithCovariance twist
"#;

/// Jazzy's `nav_msgs/msg/Path.msg`.
pub const PATH_DEFINITION: &str = r#"# An array of poses that represents a Path for a robot to follow.

# Indicates the frame_id of the path.
std_msgs/Header header

# Array of poses to follow.
geometry_msgs/PoseStamped[] poses
"#;

/// `nav_msgs/msg/Odometry`: pose in `header.frame_id`, twist in `child_frame_id`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct Odometry {
    pub header: Header,
    pub child_frame_id: String,
    pub pose: PoseWithCovariance,
    pub twist: TwistWithCovariance,
}

/// `nav_msgs/msg/Path`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct Path {
    pub header: Header,
    pub poses: Vec<PoseStamped>,
}

ros_message!(Odometry, "nav_msgs/msg/Odometry", ODOMETRY_DEFINITION);
ros_message!(Path, "nav_msgs/msg/Path", PATH_DEFINITION);
