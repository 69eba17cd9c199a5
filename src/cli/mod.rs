//! Subcommands of the `relay_planner` binary: the clap tree and the dispatch here, each
//! family of subcommands in a child (plan, paper: table and sweep-power, bench, params, bag:
//! replay and make-bag).

use clap::{Parser, Subcommand};

/// `println!` for command output: a closed stdout (e.g. `| head`) ends the program quietly
/// instead of panicking.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout().lock(), $($arg)*) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                std::process::exit(0);
            }
            eprintln!("error: writing to stdout: {e}");
            std::process::exit(1);
        }
    }};
}

/// `print!` counterpart of [`outln!`].
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = write!(std::io::stdout().lock(), $($arg)*) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                std::process::exit(0);
            }
            eprintln!("error: writing to stdout: {e}");
            std::process::exit(1);
        }
    }};
}

mod bag;
mod bench;
mod bench_memory;
mod error;
mod paper;
mod params;
mod plan;

pub use error::CliError;

use crate::error_chain::Chain;
pub use paper::PAPER_TABLE;

#[derive(Debug, Parser)]
#[command(
    name = "relay_planner",
    version,
    about = "Secrecy-energy-efficient UAV relay planning (Xiao et al., Algorithm 1)",
    after_help = "Without a subcommand the ROS 2 node runs. ROS arguments follow --ros-args, e.g.\n  relay_planner --ros-args --params-file config/paper.yaml -p horizon_s:=150.0 -r __ns:=/uav1"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run the ROS 2 node (the default); ROS arguments follow `--ros-args`.
    Node,
    /// Plan one mission and print its summary (or JSON).
    Plan(plan::PlanArgs),
    /// Reproduce the paper's table: SEE of the three designs for several horizons.
    Table(paper::TableArgs),
    /// SEE versus the source power budget (the paper's Fig. 4).
    SweepPower(paper::SweepArgs),
    /// Median wall times of cold plans and of the three subproblem solves (release build).
    Bench(bench::BenchArgs),
    /// Print the effective parameters as a ROS 2 parameter file (or, with --reference, the
    /// node's parameter table).
    Params(params::ParamsArgs),
    /// Replay a rosbag2 bag (MCAP or SQLite3) through the planner; write what the node
    /// would publish to an MCAP bag.
    Replay(bag::ReplayArgs),
    /// Write a scripted input bag (e.g. a walking eavesdropper) for demos and tests.
    MakeBag(bag::MakeBagArgs),
}

/// Runs the command line; errors are printed with their causes ([`Chain`]).
pub fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let ros = match crate::ros_args::parse(args.get(1..).unwrap_or_default()) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {}", Chain(&e));
            return std::process::ExitCode::FAILURE;
        }
    };
    let mut clap_args = vec![args
        .first()
        .cloned()
        .unwrap_or_else(|| "relay_planner".into())];
    clap_args.extend(ros.user_args.iter().cloned());
    let cli = Cli::parse_from(clap_args);
    let result = match cli.command {
        None | Some(Command::Node) => crate::ros::run(ros).map_err(CliError::from),
        Some(command) => run(command),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // One line: this layer's words, then each cause once.
            eprintln!("error: {}", Chain(&e));
            match crate::interrupt::caught() {
                // As a shell reports a process a signal ended.
                Some((_, signal)) => std::process::ExitCode::from(128 + signal as u8),
                None => std::process::ExitCode::FAILURE,
            }
        }
    }
}

fn run(command: Command) -> Result<(), CliError> {
    match command {
        Command::Node => Ok(()),
        Command::Plan(a) => plan::cmd_plan(a),
        Command::Table(a) => paper::cmd_table(a),
        Command::SweepPower(a) => paper::cmd_sweep(a),
        Command::Bench(a) => bench::cmd_bench(a),
        Command::Replay(a) => bag::cmd_replay(a),
        Command::MakeBag(a) => bag::cmd_make_bag(a),
        Command::Params(a) => params::cmd_params(a),
    }
}
