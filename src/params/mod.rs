//! ROS 2 parameters for the planner: the typed parameter table, get/set with validation, and
//! ROS 2 parameter files (`<node>:` / `ros__parameters:`) in and out.
//!
//! The parameter names are the field names of [`Scenario`](crate::model::Scenario); every value is one of the ROS 2
//! parameter kinds ([`ParamValue`]). Loading starts from [`Scenario::paper`](crate::model::Scenario::paper) and applies the
//! file on top, so a file only needs the parameters it changes.
//!
//! Unset peak powers: ROS 2 parameters cannot be "unset" from a YAML file, so
//! `source_power_peak_dbm` / `relay_power_peak_dbm` use the Double `+inf` (YAML `.inf`) for
//! "no per-slot cap". It is the physically honest value (a cap at infinite power binds
//! nothing, matching [`Scenario::source_power_peak_w`](crate::model::Scenario::source_power_peak_w)) and both `rcl_yaml_param_parser` and
//! YAML libraries read `.inf` as a double. `None` is reported, dumped and accepted as `+inf`;
//! `.nan` and `-.inf` are rejected like any other non-finite value.
//!
//! One file per job: `table` (the parameters and their values in a scenario), `value` (the
//! ROS 2 kinds, written as YAML), `assign` (typed set), `validate` (the rules and
//! bounds), `yaml` (parameter files in and
//! out, and the `-p` override text), `error`.

mod assign;
mod error;
mod table;
#[cfg(test)]
mod tests;
mod validate;
mod value;
mod yaml;

pub use assign::{apply_overrides, assign_parameter, set_parameter};
pub use error::ParamsError;
pub use table::{get_parameter, parameters, ParamInfo, PARAMETERS};
pub use validate::{bounds, validate_scenario, Bounds};
pub use value::ParamValue;
pub use yaml::{
    load_scenario, managed_in, parse_param_value, parse_scenario, parse_scenario_onto,
    read_parameter_file, state_file_in, to_yaml, use_sim_time_in,
};

/// The node name whose section a parameter file is read from (besides the `/**` wildcard).
pub const NODE_NAME: &str = "relay_planner";

/// The ROS 2 clock parameter every node has; accepted and ignored by the scenario.
const USE_SIM_TIME: &str = "use_sim_time";

/// The node's mission state file (read-only, read at start-up); accepted and ignored by the
/// scenario.
pub const STATE_FILE: &str = "state_file";

/// Whether the node is a managed (lifecycle) node (read-only, read at start-up); accepted
/// and ignored by the scenario.
pub const MANAGED: &str = "managed";
