//! The command line's error: what every subcommand returns.

use std::path::PathBuf;

use thiserror::Error;

use crate::output::OutputError;
use crate::params::ParamsError;
use crate::planner::{Design, PlanError};

/// Errors of the command line.
#[derive(Debug, Error)]
pub enum CliError {
    #[error(transparent)]
    Params(#[from] ParamsError),
    #[error("planning {design} for T = {horizon_s} s: {source}")]
    Plan {
        design: Design,
        horizon_s: f64,
        #[source]
        source: PlanError,
    },
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{0}")]
    Other(String),
}
