//! The bag subcommands: `replay` (a rosbag2 bag through the planner) and `make-bag`
//! (a scripted input bag).

use std::path::PathBuf;

use clap::Args;

use super::error::CliError;
use crate::model::Scenario;
use crate::params::load_scenario;

#[derive(Debug, Args)]
pub(super) struct ReplayArgs {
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
pub(super) struct MakeBagArgs {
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
    /// Also /camera/image/compressed (sensor_msgs/msg/CompressedImage), this many
    /// incompressible bytes per image, which the node does not read: a bag that is mostly
    /// another sensor's.
    #[arg(long, value_name = "BYTES", default_value_t = 0)]
    payload_bytes: usize,
    /// Images per second (with --payload-bytes).
    #[arg(long, default_value_t = 10.0)]
    payload_hz: f64,
}

pub(super) fn cmd_replay(a: ReplayArgs) -> Result<(), CliError> {
    let scenario = match &a.params {
        Some(p) => load_scenario(p)?,
        None => Scenario::paper(),
    };
    let remaps = a
        .topics_remap
        .iter()
        .map(|r| crate::bag::replay::parse_remap(r))
        .collect::<Result<Vec<_>, _>>()?;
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
    })?;
    for (topic, n) in &summary.skipped {
        eprintln!("warning: skipped unknown topic {topic} ({n} messages)");
    }
    eprintln!("{summary}");
    Ok(())
}

pub(super) fn cmd_make_bag(a: MakeBagArgs) -> Result<(), CliError> {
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
    o.payload_bytes = a.payload_bytes;
    o.payload_hz = a.payload_hz;
    crate::interrupt::install();
    let n = crate::bag::make::make_bag(&o)?;
    eprintln!("wrote {} ({n} messages)", a.output.display());
    Ok(())
}
