//! Subcommands of the `relay_planner` binary.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use crate::model::Scenario;
use crate::params::{load_scenario, to_yaml};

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

mod bench;
mod error;
mod paper;
mod plan;

pub use error::CliError;
pub use paper::PAPER_TABLE;
use plan::{scenario, ScenarioArgs};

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
    /// Print the effective parameters as a ROS 2 parameter file.
    Params(ScenarioArgs),
    /// Replay a rosbag2 bag (MCAP or SQLite3) through the planner; write what the node
    /// would publish to an MCAP bag.
    Replay(ReplayArgs),
    /// Write a scripted input bag (e.g. a walking eavesdropper) for demos and tests.
    MakeBag(MakeBagArgs),
}

#[derive(Debug, Args)]
struct ReplayArgs {
    /// Input bag: a folder with metadata.yaml, or a single .mcap or .db3 file.
    input: PathBuf,
    /// Output bag folder (must not exist; written as OUT.partial, then renamed).
    #[arg(long, short, value_name = "OUT")]
    output: Option<PathBuf>,
    /// ROS 2 parameter file (default: the paper's scenario).
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Map bag topic names onto the node's: FROM:=TO (repeatable).
    #[arg(long, value_name = "FROM:=TO", num_args = 1..)]
    topics_remap: Vec<String>,
    /// Also write every output message as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    dump_json: Option<PathBuf>,
    /// Print the planner's info lines too.
    #[arg(long)]
    verbose: bool,
}

#[derive(Debug, Args)]
struct MakeBagArgs {
    /// Output bag folder (must not exist).
    output: PathBuf,
    /// Storage of the bag.
    #[arg(long, value_enum, default_value = "mcap")]
    storage: crate::bag::writer::Storage,
    /// What the bag scripts.
    #[arg(long, value_enum, default_value = "walking-eavesdropper")]
    scenario: crate::bag::make::ScriptKind,
    /// ROS 2 parameter file giving S, D and the eavesdroppers' start (default: the paper's).
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Bag length, s.
    #[arg(long, default_value_t = 20.0)]
    duration_s: f64,
    /// Position messages per second per topic.
    #[arg(long, default_value_t = 1.0)]
    rate_hz: f64,
    /// /clock messages per second (0: none; log time is the clock).
    #[arg(long, default_value_t = 10.0)]
    clock_hz: f64,
    /// Walking speed of the eavesdroppers, m/s.
    #[arg(long, default_value_t = 5.0)]
    speed_mps: f64,
    /// Bag time of the first message, s.
    #[arg(long, default_value_t = 1000.0)]
    start_time_s: f64,
    /// rosbag2 zstd compression.
    #[arg(long, value_enum, default_value = "none")]
    compression: crate::bag::writer::Compression,
    /// MCAP chunk compression.
    #[arg(long, value_enum, default_value = "zstd")]
    chunk_compression: crate::bag::writer::ChunkCompression,
}

/// Runs the command line; errors are printed with their causes.
pub fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let ros = match crate::ros_args::parse(args.get(1..).unwrap_or_default()) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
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
        None | Some(Command::Node) => {
            crate::ros::run(ros).map_err(|e| CliError::Other(e.to_string()))
        }
        Some(command) => run(command),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            let mut msg = format!("error: {e}");
            let mut src = std::error::Error::source(&e);
            while let Some(s) = src {
                msg.push_str(&format!("\n  caused by: {s}"));
                src = s.source();
            }
            eprintln!("{msg}");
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
        Command::Replay(a) => cmd_replay(a),
        Command::MakeBag(a) => cmd_make_bag(a),
        Command::Params(a) => {
            out!("{}", to_yaml(&scenario(&a)?, crate::params::NODE_NAME));
            Ok(())
        }
    }
}

fn bag_error(e: crate::bag::BagError) -> CliError {
    CliError::Other(e.to_string())
}

fn cmd_replay(a: ReplayArgs) -> Result<(), CliError> {
    let scenario = match &a.params {
        Some(p) => load_scenario(p)?,
        None => Scenario::paper(),
    };
    let remaps = a
        .topics_remap
        .iter()
        .map(|r| crate::bag::replay::parse_remap(r))
        .collect::<Result<Vec<_>, _>>()
        .map_err(bag_error)?;
    let output = a.output.clone().unwrap_or_else(|| {
        let name = a.input.file_stem().unwrap_or_default().to_string_lossy();
        a.input.with_file_name(format!("{name}_replay"))
    });
    crate::interrupt::install();
    let summary = crate::bag::replay(&crate::bag::ReplayOptions {
        input: a.input,
        output,
        scenario,
        remaps,
        dump_json: a.dump_json,
        verbose: a.verbose,
    })
    .map_err(bag_error)?;
    for (topic, n) in &summary.skipped {
        eprintln!("warning: skipped unknown topic {topic} ({n} messages)");
    }
    eprintln!("{summary}");
    Ok(())
}

fn cmd_make_bag(a: MakeBagArgs) -> Result<(), CliError> {
    let scenario = match &a.params {
        Some(p) => load_scenario(p)?,
        None => Scenario::paper(),
    };
    let mut o = crate::bag::make::MakeOptions::new(&a.output, scenario);
    o.writer = crate::bag::writer::WriterOptions {
        storage: a.storage,
        compression: a.compression,
        chunk_compression: a.chunk_compression,
    };
    o.kind = a.scenario;
    o.duration_s = a.duration_s;
    o.rate_hz = a.rate_hz;
    o.clock_hz = a.clock_hz;
    o.speed_mps = a.speed_mps;
    o.start_time_s = a.start_time_s;
    crate::interrupt::install();
    let n = crate::bag::make::make_bag(&o).map_err(bag_error)?;
    eprintln!("wrote {} ({n} messages)", a.output.display());
    Ok(())
}
