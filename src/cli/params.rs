//! `relay_planner params`: the effective parameters as a ROS 2 parameter file, or the
//! node's parameter reference (the table of docs/node.md).

use clap::Args;

use super::error::CliError;
use super::plan::{scenario, ScenarioArgs};
use crate::params::to_yaml;

#[derive(Debug, Args)]
pub(super) struct ParamsArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Instead, print the node's parameter reference as a Markdown table: every parameter's
    /// type, unit, default, range and when a set applies (the table of docs/node.md).
    #[arg(long, conflicts_with_all = ["params", "horizon_s"])]
    reference: bool,
}

pub(super) fn cmd_params(a: ParamsArgs) -> Result<(), CliError> {
    if a.reference {
        out!("{}", crate::ros::reference::parameter_reference());
    } else {
        out!(
            "{}",
            to_yaml(&scenario(&a.scenario)?, crate::params::NODE_NAME)
        );
    }
    Ok(())
}
