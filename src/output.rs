//! The plan report and the CLI's output directory: `plan.json`, `plan.csv`,
//! `trajectory.svg` and `causality.svg`.
//!
//! The report flattens a [`Plan`] and its [`Evaluation`] into one row per slot, using the
//! plan's index convention (see [`crate::model::plan`]): row n (1..=N) holds the state at the
//! end of slot n, `q[n]` and `v[n]`, and the acceleration `a[n-1]` applied during it.

use std::fmt::Write as _;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::model::{Evaluation, Plan, Scenario};
use crate::plot::{self, f64_or_nan, PlotError};

// At its old path too (`output::ConvergencePoint`).
pub use crate::plot::ConvergencePoint;

/// The UAV state at t = 0: `q[0]` and `v[0]`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct StartState {
    /// `q[0]`, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub x_m: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub y_m: f64,
    /// `v[0]`, m/s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub vx_mps: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub vy_mps: f64,
}

/// One slot n of the plan with its evaluated figures.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct SlotRow {
    /// Slot number n, 1..=N.
    pub slot: u32,
    /// End time of the slot, n * slot_s, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub t_s: f64,
    /// `q[n]`, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub x_m: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub y_m: f64,
    /// `v[n]`, m/s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub vx_mps: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub vy_mps: f64,
    /// `a[n-1]`, the acceleration applied during slot n, m/s^2.
    #[serde(deserialize_with = "f64_or_nan")]
    pub ax_mps2: f64,
    #[serde(deserialize_with = "f64_or_nan")]
    pub ay_mps2: f64,
    /// p_s in slot n, W.
    #[serde(deserialize_with = "f64_or_nan")]
    pub source_power_w: f64,
    /// p_r in slot n, W.
    #[serde(deserialize_with = "f64_or_nan")]
    pub relay_power_w: f64,
    /// `lambda[n]`: share of the slot spent receiving from S.
    #[serde(deserialize_with = "f64_or_nan")]
    pub receive_fraction: f64,
    /// Secrecy bits delivered to D in the slot, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub secrecy_bits: f64,
    /// Secure bits received by the relay in the slot, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub received_bits: f64,
    /// Bits forwarded to D in the slot, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub forwarded_bits: f64,
    /// Relay buffer at the end of the slot, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub buffer_bits: f64,
    /// Propulsion power during the slot, W.
    #[serde(deserialize_with = "f64_or_nan")]
    pub propulsion_w: f64,
}

/// Everything the CLI reports about one plan (written as `plan.json`).
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct PlanReport {
    /// Name of the design that produced the plan, e.g. "proposed".
    pub design: String,
    /// Mission duration T, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub horizon_s: f64,
    /// Slot length, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub slot_s: f64,
    /// Secrecy energy efficiency, bit/J.
    #[serde(deserialize_with = "f64_or_nan")]
    pub see_bits_per_joule: f64,
    /// The same in kbit/J, the unit of the paper's figures.
    #[serde(deserialize_with = "f64_or_nan")]
    pub see_kbits_per_joule: f64,
    /// Secrecy bits delivered to D over the mission, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub secrecy_bits: f64,
    /// Propulsion energy over the mission, J.
    #[serde(deserialize_with = "f64_or_nan")]
    pub energy_j: f64,
    /// Secure bits received by the relay over the mission, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub received_bits: f64,
    /// Bits forwarded to D over the mission, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub forwarded_bits: f64,
    /// Secure bits held by the relay before slot 1, bit.
    #[serde(deserialize_with = "f64_or_nan")]
    pub initial_buffer_bits: f64,
    /// Outer iterations of the planner.
    pub iterations: u32,
    /// Wall-clock solve time, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub solve_time_s: f64,
    /// Violated (P1) constraints, empty for a valid plan.
    pub violations: Vec<String>,
    /// State at t = 0.
    pub start: StartState,
    /// One row per slot, n = 1..=N.
    pub slots: Vec<SlotRow>,
    /// The planner's outer iterations with the SEE and elapsed time after each (every run:
    /// each start on the coarse grid, then the fine grid), in the order they finished.
    #[serde(default)]
    pub convergence: Vec<ConvergencePoint>,
}

/// Builds the report of `plan` and its evaluation `eval` (which must be `evaluate(s, plan)`).
///
/// A malformed plan (inconsistent lengths, which `violations` then names) gives rows only for
/// the slots that every vector covers, so the report never indexes out of range.
pub fn plan_report(
    design: &str,
    s: &Scenario,
    plan: &Plan,
    eval: &Evaluation,
    iterations: u32,
    solve_time_s: f64,
    violations: &[String],
) -> PlanReport {
    let n_slots = eval
        .slots
        .len()
        .min(plan.position_m.len().saturating_sub(1))
        .min(plan.velocity_mps.len().saturating_sub(1))
        .min(plan.acceleration_mps2.len())
        .min(plan.source_power_w.len())
        .min(plan.relay_power_w.len())
        .min(plan.receive_fraction.len());
    let slots = (1..=n_slots)
        .map(|n| {
            let (q, v, a) = (
                plan.position_m[n],
                plan.velocity_mps[n],
                plan.acceleration_mps2[n - 1],
            );
            let f = &eval.slots[n - 1];
            SlotRow {
                slot: u32::try_from(n).unwrap_or(u32::MAX),
                t_s: n as f64 * s.slot_s,
                x_m: q.x,
                y_m: q.y,
                vx_mps: v.x,
                vy_mps: v.y,
                ax_mps2: a.x,
                ay_mps2: a.y,
                source_power_w: plan.source_power_w[n - 1],
                relay_power_w: plan.relay_power_w[n - 1],
                receive_fraction: plan.receive_fraction[n - 1],
                secrecy_bits: f.secrecy_bits,
                received_bits: f.received_bits,
                forwarded_bits: f.forwarded_bits,
                buffer_bits: f.buffer_bits,
                propulsion_w: f.propulsion_w,
            }
        })
        .collect();
    // An empty plan still reports where the mission starts: the scenario's q0, at rest.
    let q0 = plan.position_m.first().copied().unwrap_or(s.start_xy_m);
    let v0 = plan.velocity_mps.first().copied().unwrap_or_default();
    PlanReport {
        design: design.to_owned(),
        horizon_s: s.horizon_s,
        slot_s: s.slot_s,
        see_bits_per_joule: eval.see_bits_per_joule,
        see_kbits_per_joule: eval.see_bits_per_joule / 1e3,
        secrecy_bits: eval.secrecy_bits,
        energy_j: eval.energy_j,
        received_bits: eval.received_bits,
        forwarded_bits: eval.forwarded_bits,
        initial_buffer_bits: plan.initial_buffer_bits,
        iterations,
        solve_time_s,
        violations: violations.to_vec(),
        start: StartState {
            x_m: q0.x,
            y_m: q0.y,
            vx_mps: v0.x,
            vy_mps: v0.y,
        },
        slots,
        convergence: Vec::new(),
    }
}

/// Column names of `plan.csv`, in [`SlotRow`] field order.
const CSV_HEADER: &str = "slot,t_s,x_m,y_m,vx_mps,vy_mps,ax_mps2,ay_mps2,source_power_w,\
relay_power_w,receive_fraction,secrecy_bits,received_bits,forwarded_bits,buffer_bits,propulsion_w";

/// Writes the slot rows as CSV: a header line, then one line per slot. Floats use `{}`,
/// the shortest text that reads back to the same f64.
pub fn write_csv(report: &PlanReport, w: &mut impl Write) -> io::Result<()> {
    writeln!(w, "{CSV_HEADER}")?;
    for r in &report.slots {
        writeln!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.slot,
            r.t_s,
            r.x_m,
            r.y_m,
            r.vx_mps,
            r.vy_mps,
            r.ax_mps2,
            r.ay_mps2,
            r.source_power_w,
            r.relay_power_w,
            r.receive_fraction,
            r.secrecy_bits,
            r.received_bits,
            r.forwarded_bits,
            r.buffer_bits,
            r.propulsion_w,
        )?;
    }
    Ok(())
}

/// Violations listed by [`human_summary`] before it only counts the rest.
const SUMMARY_MAX_VIOLATIONS: usize = 10;

/// A few aligned lines for the terminal: design, horizon, SEE, secrecy bits, energy,
/// iterations, solve time and validity (at most ten violations are listed, then counted).
pub fn human_summary(report: &PlanReport) -> String {
    let mut out = String::new();
    let mut line = |key: &str, value: String| {
        // Writing to a String cannot fail.
        let _ = writeln!(out, "{key:<12}{value}");
    };
    line("design", report.design.clone());
    line(
        "horizon",
        format!(
            "{} s, {} slots of {} s",
            report.horizon_s,
            report.slots.len(),
            report.slot_s
        ),
    );
    line("SEE", format!("{:.3} kbit/J", report.see_kbits_per_joule));
    line("secrecy", format!("{:.3} Mbit", report.secrecy_bits / 1e6));
    line("energy", format!("{:.3} kJ", report.energy_j / 1e3));
    line("iterations", report.iterations.to_string());
    line("solve time", format!("{:.2} s", report.solve_time_s));
    if report.violations.is_empty() {
        out.push_str("valid: all (P1) constraints hold\n");
    } else {
        let _ = writeln!(
            out,
            "INVALID: {} violated constraint(s):",
            report.violations.len()
        );
        // A bad plan can break one constraint per slot; the full list is in plan.json.
        for v in report.violations.iter().take(SUMMARY_MAX_VIOLATIONS) {
            let _ = writeln!(out, "  - {v}");
        }
        let more = report
            .violations
            .len()
            .saturating_sub(SUMMARY_MAX_VIOLATIONS);
        if more > 0 {
            let _ = writeln!(out, "  ... and {more} more");
        }
    }
    out
}

/// Writing the output directory failed; every variant names the file concerned.
#[derive(Debug, Error)]
pub enum OutputError {
    /// Creating the directory or writing, syncing or renaming a file failed.
    #[error("cannot write {}", path.display())]
    Io { path: PathBuf, source: io::Error },
    /// The report could not be serialised.
    #[error("cannot serialise {}", path.display())]
    Json {
        path: PathBuf,
        source: serde_json::Error,
    },
    /// A figure could not be drawn.
    #[error("cannot draw {}", path.display())]
    Plot { path: PathBuf, source: PlotError },
}

/// Creates `dir` and writes `plan.json` (pretty), `plan.csv`, `trajectory.svg` and
/// `causality.svg` into it.
///
/// Every file is rendered in memory first, so a failing figure leaves no file touched, and
/// each is written to `<name>.tmp` beside its target and then renamed, so an interrupted run
/// never leaves a half-written file under the final name.
pub fn write_outputs(
    dir: &Path,
    report: &PlanReport,
    s: &Scenario,
    plan: &Plan,
    eval: &Evaluation,
) -> Result<(), OutputError> {
    let path = |name: &str| dir.join(name);

    let json_path = path("plan.json");
    let mut json = serde_json::to_vec_pretty(report).map_err(|source| OutputError::Json {
        path: json_path.clone(),
        source,
    })?;
    json.push(b'\n');

    let csv_path = path("plan.csv");
    let mut csv = Vec::new();
    write_csv(report, &mut csv).map_err(|source| OutputError::Io {
        path: csv_path.clone(),
        source,
    })?;

    let trajectory_path = path("trajectory.svg");
    let trajectory = plot::trajectory_svg(s, plan, eval).map_err(|source| OutputError::Plot {
        path: trajectory_path.clone(),
        source,
    })?;

    let causality_path = path("causality.svg");
    let causality = plot::causality_svg(s, plan, eval).map_err(|source| OutputError::Plot {
        path: causality_path.clone(),
        source,
    })?;

    let convergence_path = path("convergence.svg");
    let convergence = plot::convergence_svg(
        &report.convergence,
        &format!(
            "Convergence, {} design, T = {} s",
            report.design, report.horizon_s
        ),
    )
    .map_err(|source| OutputError::Plot {
        path: convergence_path.clone(),
        source,
    })?;

    fs::create_dir_all(dir).map_err(|source| OutputError::Io {
        path: dir.to_owned(),
        source,
    })?;
    write_set(&[
        (json_path, json.as_slice()),
        (csv_path, csv.as_slice()),
        (trajectory_path, trajectory.as_bytes()),
        (causality_path, causality.as_bytes()),
        (convergence_path, convergence.as_bytes()),
    ])
    .map_err(|(path, source)| OutputError::Io { path, source })
}

/// Writes a set of files as one: each to `<target>.tmp` (flushed to disk) first, and only
/// when all are written are they renamed into place. A failure while writing (a full disk,
/// a read-only file) removes every temporary file and leaves the old set untouched, never a
/// mix of old and new files. The error names the file.
pub fn write_set(files: &[(PathBuf, &[u8])]) -> Result<(), (PathBuf, io::Error)> {
    let tmp_of = |target: &Path| {
        let mut name = target.as_os_str().to_owned();
        name.push(".tmp");
        PathBuf::from(name)
    };
    let mut written: Vec<PathBuf> = Vec::new();
    for (target, bytes) in files {
        let tmp = tmp_of(target);
        let result = (|| {
            let mut file = fs::File::create(&tmp)?;
            file.write_all(bytes)?;
            // Synced before the rename, so a crash cannot leave a new name on empty content.
            file.sync_all()
        })();
        if let Err(e) = result {
            for t in written.iter().chain(std::iter::once(&tmp)) {
                // Best effort: the write error is the one worth reporting.
                let _ = fs::remove_file(t);
            }
            return Err((target.clone(), e));
        }
        written.push(tmp);
    }
    for ((target, _), tmp) in files.iter().zip(&written) {
        fs::rename(tmp, target).map_err(|e| (target.clone(), e))?;
    }
    Ok(())
}

/// Checks, before any work, that files can be written in `dir` (created if missing): a
/// probe file is created there and removed. A run that could not keep its results is
/// refused before it starts, not after.
pub fn check_writable_dir(dir: &Path) -> io::Result<()> {
    fs::create_dir_all(dir)?;
    let probe = dir.join(format!(".relay_planner-probe-{}", std::process::id()));
    fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)?;
    fs::remove_file(&probe)
}

/// As [`check_writable_dir`] for the file `path`: its folder must exist (it is not created)
/// and take a new file, and `path` must not be a folder.
pub fn check_writable_file(path: &Path) -> io::Result<()> {
    if path.is_dir() {
        return Err(io::Error::new(
            io::ErrorKind::IsADirectory,
            "is a folder, not a file",
        ));
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(io::Error::new(
            io::ErrorKind::NotFound,
            format!("no folder {}", dir.display()),
        ));
    }
    check_writable_dir(dir)
}
