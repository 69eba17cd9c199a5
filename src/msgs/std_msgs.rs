//! `std_msgs`: [`Header`] and [`ColorRGBA`].

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;

/// Jazzy's `std_msgs/msg/Header.msg`.
pub const HEADER_DEFINITION: &str = r#"# Standard metadata for higher-level stamped data types.
# This is generally used to communicate timestamped data
# in a particular coordinate frame.

# Two-integer timestamp that is expressed as seconds and nanoseconds.
builtin_interfaces/Time stamp

# Transform frame with which this data is associated.
string frame_id
"#;

/// Jazzy's `std_msgs/msg/ColorRGBA.msg`.
pub const COLOR_RGBA_DEFINITION: &str = r#"float32 r
float32 g
float32 b
float32 a
"#;

/// `std_msgs/msg/Header`: timestamp and coordinate frame of stamped data.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}

impl Header {
    /// A header for `frame_id` at `stamp`.
    pub fn new(stamp: Time, frame_id: impl Into<String>) -> Self {
        Header {
            stamp,
            frame_id: frame_id.into(),
        }
    }
}

/// `std_msgs/msg/ColorRGBA`: components in `[0, 1]`.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq, Default)]
pub struct ColorRGBA {
    pub r: f32,
    pub g: f32,
    pub b: f32,
    pub a: f32,
}

impl ColorRGBA {
    /// A colour from its components.
    pub const fn new(r: f32, g: f32, b: f32, a: f32) -> Self {
        ColorRGBA { r, g, b, a }
    }
}

ros_message!(Header, "std_msgs/msg/Header", HEADER_DEFINITION);
ros_message!(ColorRGBA, "std_msgs/msg/ColorRGBA", COLOR_RGBA_DEFINITION);
