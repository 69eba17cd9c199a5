//! The command line's error: what every subcommand returns, one variant per kind of failure,
//! each with its cause as `source()` (printed once, by [`crate::error_chain::Chain`]).

use std::path::PathBuf;

use thiserror::Error;

use crate::bag::BagError;
use crate::bench::BenchError;
use crate::output::OutputError;
use crate::params::ParamsError;
use crate::planner::{Design, PlanError};
use crate::plot::PlotError;
use crate::ros::NodeError;

/// Errors of the command line.
#[derive(Debug, Error)]
pub enum CliError {
    #[error(transparent)]
    Params(#[from] ParamsError),
    #[error("planning {design} for T = {horizon_s} s")]
    Plan {
        design: Design,
        horizon_s: f64,
        #[source]
        source: PlanError,
    },
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error("{path}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// The node (the default subcommand) could not run.
    #[error(transparent)]
    Node(#[from] NodeError),
    /// `replay` or `make-bag` failed.
    #[error(transparent)]
    Bag(#[from] BagError),
    /// `bench` failed.
    #[error(transparent)]
    Bench(#[from] BenchError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// `bench --memory`: a child run could not be started, waited for, or failed.
    #[error("bench --memory: {what}")]
    Measure {
        what: String,
        #[source]
        source: Option<std::io::Error>,
    },
    /// Output meant for stdout could not be written as JSON.
    #[error("cannot write the output as JSON")]
    Json(#[from] serde_json::Error),
}
