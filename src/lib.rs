//! relay_planner: secrecy-energy-efficient planning for a UAV relay.
//!
//! Rooms (see `docs/DESIGN.md`): [`model`] is the physics and the independent judge,
//! [`conic`] a small modelling layer over Clarabel, [`planner`] the paper's Algorithm 1,
//! [`params`] the ROS 2 parameter files, [`output`] and [`plot`] the CLI's artefacts.

// Slot loops index several per-slot arrays (positions, powers, lambda) by the paper's slot
// index, as its equations do; an iterator over one of them would hide that.
#![allow(clippy::needless_range_loop)]

pub mod bag;
pub mod bench;
pub mod cli;
pub mod conic;
pub mod engine;
pub mod interrupt;
pub mod model;
pub mod msgs;
pub mod output;
pub mod params;
pub mod planner;
pub mod plot;
pub mod profile;
pub mod ros;
pub mod ros_args;
pub mod text_file;
