//! The ROS 2 command-line arguments (`--ros-args ... [--]`), parsed the way rcl parses them,
//! and the name resolution that rcl does with them: the node's name and namespace, topic
//! names (`foo`, `/foo`, `~/foo`) and remapping rules.
//!
//! ros2-client parses none of this, and `ros2 run` / `ros2 launch` pass it all on the
//! command line, e.g.
//!
//! ```text
//! relay_planner --ros-args -r __node:=planner -r __ns:=/uav1 --params-file /tmp/p.yaml \
//!     -p horizon_s:=150.0 -r /relay/source:=/gs/source --log-level debug -- extra
//! ```
//!
//! [`parse`] splits such a command line into the program's own arguments
//! ([`Parsed::user_args`]) and the ROS arguments, validated as rcl validates them (the
//! remapping and parameter rules follow rcl's lexer grammar), with errors that name the
//! offending argument and the rule it breaks. [`resolve_topic`] and [`apply_remaps`] are
//! `rcl_expand_topic_name` and `rcl_remap_topic_name`; [`domain_id_from_env`] reads
//! `ROS_DOMAIN_ID`.
//!
//! # The grammar
//!
//! Everything outside `--ros-args` sections is a user argument, kept in order. A section
//! starts at `--ros-args` and ends at `--` or at the end of the command line; there may be
//! several, and a `--ros-args` inside a section is ignored. Inside a section:
//!
//! | argument | meaning |
//! | --- | --- |
//! | `-p`/`--param [node:]name:=value` | parameter override; `value` is YAML ([`crate::params::parse_param_value`]) |
//! | `--params-file FILE` | parameter file, repeatable, kept in order |
//! | `-r`/`--remap [node:]from:=to` | topic/service remap; `from` may start `rostopic://` or `rosservice://` |
//! | `-r [node:]__node:=name` (or `__name`) | node name |
//! | `-r [node:]__ns:=/ns` | node namespace |
//! | `--log-level LEVEL` / `--log-level logger:=LEVEL` | `unset`, `debug`, `info`, `warn`, `error`, `fatal`, any case |
//! | `--log-config-file FILE`, `--log-file-name NAME` | logging configuration |
//! | `-e`/`--enclave /enclave` | security enclave |
//! | `--{enable,disable}-{rosout,stdout,external-lib}-logs` | flags, recorded in order |
//!
//! Anything else in a section is an error (rclcpp and rclpy refuse unknown ROS arguments).
//! When rules conflict, rcl's choices hold: the first matching `__node`/`__ns`/topic remap
//! wins, the last default log level wins, and parameter overrides are applied in order so
//! the last one wins.
//!
//! # Where this differs from rcl, and why
//!
//! - A bare `from:=to` outside any section is a user argument here; rcl still reads it as
//!   a remapping in its long-deprecated pre-Foxy form.
//! - Parameter files are not opened here (this module is pure); [`crate::params`] reads
//!   them. rcl opens them while parsing the arguments.
//! - `-p` values are read by [`crate::params::parse_param_value`], so text that is no ROS parameter value
//!   (a YAML mapping, say) becomes a string where rcl would refuse it.
//! - `__ns:=/ns/` (trailing `/`) is refused here; rcl's parser accepts it and node
//!   creation then fails on it.
//! - `ROS_DOMAIN_ID` must be plain decimal; rcl's `strtoul(.., 0)` would also read hex,
//!   octal (`010` is 8) and trailing junk (`12abc` is 12).
//! - A node-prefixed override `node:name:=value` applies to the node named `node` after
//!   remapping, whatever its namespace (as [`crate::params`] treats file sections); rclcpp
//!   compares the prefix with the fully qualified name `/node`.

//!
//! # The module's files
//!
//! `args.rs` holds what a command line gives (the [`Parsed`] arguments and log levels),
//! `rule.rs` one rule of it (a parameter override or a remap), `parse.rs` splits a command
//! line, `rules.rs` is rcl's lexer for remapping and parameter rules and their parsers,
//! `names.rs` validates, expands and remaps names (and reads `ROS_DOMAIN_ID`), `error.rs`
//! says why an argument was refused.

mod args;
mod error;
mod names;
mod parse;
mod rule;
mod rules;
#[cfg(test)]
mod tests;

pub use args::{LogLevel, Parsed};
pub use error::RosArgsError;
pub use names::{
    apply_remaps, domain_id_from_env, remapped_namespace, remapped_node_name, resolve_topic,
    validate_namespace, validate_node_name,
};
pub use parse::parse;
pub use rule::{ParamOverride, Remap, RemapKind, RemapScope};

/// The argument that starts a section of ROS arguments.
pub const ROS_ARGS_FLAG: &str = "--ros-args";

/// The argument that ends a section of ROS arguments.
pub const ROS_ARGS_END: &str = "--";

/// The root namespace, the namespace of a node that is given none.
pub const ROOT_NAMESPACE: &str = "/";

/// The largest ROS domain id accepted: DDS port numbers overflow 16 bits above it.
pub const MAX_DOMAIN_ID: u16 = 232;

/// rmw's limit on a node name.
const NODE_NAME_MAX_LENGTH: usize = 255;

/// rmw's limit on a fully qualified topic name (255 less 8 reserved for DDS prefixes).
const TOPIC_NAME_MAX_LENGTH: usize = 247;

/// rmw's limit on a namespace (room is left for the shortest topic, `/X`).
const NAMESPACE_MAX_LENGTH: usize = TOPIC_NAME_MAX_LENGTH - 2;

/// rcl's limit on an enclave name.
const ENCLAVE_MAX_LENGTH: usize = 255;
