//! The ROS 2 command-line arguments: command lines as `ros2 run` and `ros2 launch` pass
//! them, every error case, topic resolution and remapping, and `ROS_DOMAIN_ID`; one file per
//! job, the shared parsing helpers in `support`.

mod command_lines;
mod errors;
mod names;
mod no_panics;
mod params;
mod remaps;
mod support;
