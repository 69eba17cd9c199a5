//! `relay_planner` command line: plan, reproduce the paper's table and figures, benchmark.

use std::process::ExitCode;

fn main() -> ExitCode {
    relay_planner::cli::main()
}
