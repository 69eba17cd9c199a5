//! relay_planner: secrecy-energy-efficient planning for a UAV relay.
//!
//! Rooms (`docs/DESIGN.md`), dependencies pointing down: the pure core, [`model`] (the
//! physics and the independent judge), [`conic`] (a small modelling layer over Clarabel),
//! [`planner`] (the paper's Algorithm 1 and the default design, `docs/planner.md`) and
//! [`params`] (the parameters); above it [`engine`], the pure replanning state machine; on
//! top the doors: [`ros`] (the node) with [`ros_args`] and [`msgs`] (the wire types),
//! [`bag`] (rosbag2 replay), [`cli`] (the subcommands) with [`bench`](mod@bench),
//! [`output`], [`plot`] and [`profile`]; beside them all, [`error_chain`] (how an error
//! and its causes are printed, each once).

// Slot loops index several per-slot arrays (positions, powers, lambda) by the paper's slot
// index, as its equations do; an iterator over one of them would hide that.
#![allow(clippy::needless_range_loop)]

pub mod bag;
pub mod bench;
pub mod cli;
pub mod conic;
pub mod engine;
pub mod error_chain;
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
