//! `bench --memory`: the peak resident memory of each door against its declared ceiling
//! (docs/node.md and docs/replay.md, "Memory"), each run as a child process of this binary
//! and measured by the kernel (`ru_maxrss` from `wait4`).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use super::error::CliError;
use crate::model::limits::{MAX_EAVESDROPPERS, MAX_SLOTS};

/// The node's declared ceiling up to 1800 slots (docs/node.md, "Memory"), bytes.
pub const NODE_CEILING_BYTES: u64 = 256 << 20;
/// The node's declared ceiling at the envelope's largest mission, bytes.
pub const LARGEST_CEILING_BYTES: u64 = 1 << 30;
/// The replay's declared ceiling, bytes.
pub const REPLAY_CEILING_BYTES: u64 = 512 << 20;

/// A finished child: its exit status, peak resident memory and wall time.
struct Run {
    ok: bool,
    peak_bytes: u64,
    wall_s: f64,
}

/// Runs `cmd` to its end (or, with `stop_after`, sends it SIGINT then), measuring it.
fn measure(cmd: &mut Command, stop_after: Option<Duration>) -> Result<Run, CliError> {
    let t0 = Instant::now();
    let child = cmd
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .map_err(|e| measure_error("cannot start a child run", e))?;
    let pid = child.id() as libc::pid_t;
    if let Some(after) = stop_after {
        std::thread::sleep(after);
        // SAFETY: signalling our own child, which has not been waited for.
        unsafe { libc::kill(pid, libc::SIGINT) };
    }
    let mut status = 0;
    // SAFETY: an all-zero rusage is valid; wait4 fills it for our child.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: waits for our own child; `status` and `usage` outlive the call.
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    if r != pid {
        return Err(measure_error("wait4", std::io::Error::last_os_error()));
    }
    Ok(Run {
        ok: libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        peak_bytes: usage.ru_maxrss as u64 * 1024,
        wall_s: t0.elapsed().as_secs_f64(),
    })
}

fn measure_error(what: &str, source: std::io::Error) -> CliError {
    CliError::Measure {
        what: what.into(),
        source: Some(source),
    }
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> CliError + '_ {
    move |source| CliError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn exe() -> Result<PathBuf, CliError> {
    std::env::current_exe().map_err(|e| measure_error("this binary's path", e))
}

fn row(what: &str, run: &Run, ceiling: u64) {
    outln!(
        "{:<58} {:>9.1} {:>9.0} {:>7.3} {:>8.1} {}",
        what,
        run.peak_bytes as f64 / f64::from(1 << 20),
        ceiling as f64 / f64::from(1 << 20),
        run.peak_bytes as f64 / ceiling as f64,
        run.wall_s,
        if run.ok { "" } else { "(failed)" }
    );
}

/// A parameter file of the envelope's largest mission: 3600 slots of 1 s and 64
/// eavesdroppers, with `iterations` outer iterations.
fn largest_mission(dir: &Path, iterations: u32) -> Result<PathBuf, CliError> {
    let eves: Vec<String> = (0..MAX_EAVESDROPPERS)
        .flat_map(|k| {
            let a = k as f64 / MAX_EAVESDROPPERS as f64 * std::f64::consts::TAU;
            [
                format!("{:.1}", 800.0 * a.cos()),
                format!("{:.1}", 800.0 * a.sin() - 200.0),
            ]
        })
        .collect();
    let text = format!(
        "/**:\n  ros__parameters:\n    horizon_s: {}.0\n    slot_s: 1.0\n    \
         eavesdroppers_xy_m: [{}]\n    max_iterations: {iterations}\n",
        MAX_SLOTS,
        eves.join(", ")
    );
    let path = dir.join("largest.yaml");
    std::fs::write(&path, text).map_err(io(&path))?;
    Ok(path)
}

pub(super) fn bench_memory() -> Result<(), CliError> {
    let exe = exe()?;
    let dir = tempfile::tempdir().map_err(|e| measure_error("a temporary folder", e))?;
    let d = dir.path();
    outln!("peak resident memory (ru_maxrss) against the declared ceilings:");
    outln!(
        "{:<58} {:>9} {:>9} {:>7} {:>8}",
        "run",
        "peak MiB",
        "ceil MiB",
        "ratio",
        "wall s"
    );
    // The node on the paper's scenario, for a cold plan and its anytime legs.
    let domain = std::env::var("ROS_DOMAIN_ID").unwrap_or_else(|_| "211".into());
    let node = measure(
        Command::new(&exe)
            .args(["--ros-args", "-r", "__ns:=/bench_memory"])
            .env("ROS_DOMAIN_ID", domain)
            .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"),
        Some(Duration::from_secs(30)),
    )?;
    row(
        "node, the paper's scenario (T = 300 s), 30 s",
        &node,
        NODE_CEILING_BYTES,
    );
    // The planner on the envelope's largest mission (what a node planning it holds).
    let largest = largest_mission(d, 2)?;
    let plan = measure(
        Command::new(&exe)
            .args(["plan", "--json", "--params"])
            .arg(&largest),
        None,
    )?;
    let what = format!("plan, {MAX_SLOTS} slots, {MAX_EAVESDROPPERS} eavesdroppers (2 iterations)");
    row(&what, &plan, LARGEST_CEILING_BYTES);
    // A 1 GB bag: the inputs for 100 s and a camera's 1 MiB images at 10 Hz.
    let big = d.join("big");
    let make = measure(
        Command::new(&exe)
            .args(["make-bag", "--scenario", "static", "--duration-s", "100"])
            .args([
                "--rate-hz",
                "10",
                "--payload-bytes",
                "1048576",
                "--payload-hz",
                "10",
            ])
            .arg(&big),
        None,
    )?;
    let bytes: u64 = std::fs::read_dir(&big)
        .map_err(io(&big))?
        .filter_map(|e| e.ok()?.metadata().ok())
        .map(|m| m.len())
        .sum();
    if !make.ok {
        return Err(CliError::Measure {
            what: "make-bag of the 1 GB bag failed".into(),
            source: None,
        });
    }
    let replay = measure(
        Command::new(&exe)
            .args(["replay", "-o"])
            .arg(d.join("big-out"))
            .arg(&big),
        None,
    )?;
    let what = format!(
        "replay, a {:.2} GB bag (1001 camera images of 1 MiB)",
        bytes as f64 / 1e9
    );
    row(&what, &replay, REPLAY_CEILING_BYTES);
    // The most input messages the tests replay: 1.2 million, all kept.
    let many = d.join("many");
    measure(
        Command::new(&exe)
            .args(["make-bag", "--scenario", "static", "--duration-s", "40"])
            .args(["--rate-hz", "10000", "--clock-hz", "0"])
            .arg(&many),
        None,
    )?;
    let replay = measure(
        Command::new(&exe)
            .args(["replay", "-o"])
            .arg(d.join("many-out"))
            .arg(&many),
        None,
    )?;
    row(
        "replay, 1.2 million input messages (40 s at 10 kHz)",
        &replay,
        REPLAY_CEILING_BYTES,
    );
    Ok(())
}
