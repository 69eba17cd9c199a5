//! The paper's figures: `table` (SEE of the three designs for several horizons, beside
//! the paper's Table) and `sweep-power` (SEE versus the source power budget, Fig. 4).

use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;

use super::error::CliError;
use super::plan::{scenario, timed_plan, with_horizon, ScenarioArgs};
use crate::params::{set_parameter, ParamValue};
use crate::planner::Design;
use crate::plot::{power_sweep_svg, SweepRow};

/// The paper's Table (docs/planner.md, "The paper's scenario"): T, proposed, DCF/wo, SF/w in
/// kbit/J.
pub const PAPER_TABLE: [(f64, f64, f64, f64); 8] = [
    (100.0, 12.27, 5.52, 3.87),
    (150.0, 12.79, 8.07, 2.60),
    (200.0, 12.21, 7.96, 1.95),
    (250.0, 12.02, 7.17, 1.56),
    (300.0, 11.08, 6.31, 1.30),
    (350.0, 10.52, 5.51, 1.12),
    (400.0, 11.34, 4.82, 0.96),
    (450.0, 10.89, 4.32, 0.87),
];

#[derive(Debug, Args)]
pub(super) struct TableArgs {
    /// ROS 2 parameter file for everything but the horizon.
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Horizons, s, comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "100,150,200,250,300,350,400,450"
    )]
    horizons: Vec<f64>,
    /// Print `{"rows": [...]}` on stdout.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
pub(super) struct SweepArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Source average power budgets, dBm, comma separated.
    #[arg(long, value_delimiter = ',', default_value = "0,5,10,15,20,25,30")]
    powers_dbm: Vec<f64>,
    /// Write power_sweep.svg and power_sweep.json into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Serialize)]
struct TableRow {
    horizon_s: f64,
    proposed_kbits_per_joule: f64,
    dcf_kbits_per_joule: f64,
    sf_kbits_per_joule: f64,
    proposed_solve_time_s: f64,
    proposed_iterations: u32,
    paper_proposed_kbits_per_joule: Option<f64>,
    paper_dcf_kbits_per_joule: Option<f64>,
    paper_sf_kbits_per_joule: Option<f64>,
}

fn progress(len: u64) -> ProgressBar {
    let bar = ProgressBar::new(len);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:30} {pos}/{len} {msg} [{elapsed_precise}]")
    {
        bar.set_style(style);
    }
    bar
}

pub(super) fn cmd_table(a: TableArgs) -> Result<(), CliError> {
    let base = scenario(&ScenarioArgs {
        params: a.params.clone(),
        horizon_s: None,
    })?;
    let bar = progress((a.horizons.len() * 3) as u64);
    let mut rows = Vec::new();
    for &t in &a.horizons {
        let s = with_horizon(&base, t)?;
        let mut see = [0.0; 3];
        let mut prop_time = 0.0;
        let mut prop_iters = 0;
        for (k, design) in [Design::Proposed, Design::Dcf, Design::Sf]
            .into_iter()
            .enumerate()
        {
            bar.set_message(format!("T = {t} s, {design}"));
            let (out, secs) = timed_plan(&s, design)?;
            see[k] = out.evaluation.see_bits_per_joule / 1e3;
            if design == Design::Proposed {
                prop_time = secs;
                prop_iters = out.iterations;
            }
            bar.inc(1);
        }
        let paper = PAPER_TABLE.iter().find(|r| (r.0 - t).abs() < 1e-9);
        rows.push(TableRow {
            horizon_s: t,
            proposed_kbits_per_joule: see[0],
            dcf_kbits_per_joule: see[1],
            sf_kbits_per_joule: see[2],
            proposed_solve_time_s: prop_time,
            proposed_iterations: prop_iters,
            paper_proposed_kbits_per_joule: paper.map(|r| r.1),
            paper_dcf_kbits_per_joule: paper.map(|r| r.2),
            paper_sf_kbits_per_joule: paper.map(|r| r.3),
        });
    }
    bar.finish_and_clear();
    if a.json {
        let v = serde_json::json!({ "rows": rows });
        outln!("{v}");
    } else {
        outln!("SEE, kbit/J (ours | paper)");
        outln!(
            "{:>6} {:>17} {:>15} {:>15} {:>8} {:>6}",
            "T (s)",
            "proposed",
            "DCF/wo",
            "SF/w",
            "time(s)",
            "iters"
        );
        let p = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.2}"));
        for r in &rows {
            outln!(
                "{:>6} {:>8.2} | {:>6} {:>6.2} | {:>6} {:>6.2} | {:>6} {:>8.2} {:>6}",
                r.horizon_s,
                r.proposed_kbits_per_joule,
                p(r.paper_proposed_kbits_per_joule),
                r.dcf_kbits_per_joule,
                p(r.paper_dcf_kbits_per_joule),
                r.sf_kbits_per_joule,
                p(r.paper_sf_kbits_per_joule),
                r.proposed_solve_time_s,
                r.proposed_iterations
            );
        }
    }
    Ok(())
}

pub(super) fn cmd_sweep(a: SweepArgs) -> Result<(), CliError> {
    let base = scenario(&a.scenario)?;
    if let Some(dir) = &a.out {
        crate::output::check_writable_dir(dir).map_err(|source| CliError::Io {
            path: dir.clone(),
            source,
        })?;
    }
    let bar = progress((a.powers_dbm.len() * 3) as u64);
    let mut rows = Vec::new();
    for &p in &a.powers_dbm {
        let mut s = base.clone();
        set_parameter(&mut s, "source_power_avg_dbm", &ParamValue::Double(p))?;
        let mut series = Vec::new();
        for (design, label) in [
            (Design::Proposed, "proposed"),
            (Design::Dcf, "DCF/wo"),
            (Design::Sf, "SF/w"),
        ] {
            bar.set_message(format!("P_s = {p} dBm, {design}"));
            let (out, _) = timed_plan(&s, design)?;
            series.push((label.to_string(), out.evaluation.see_bits_per_joule / 1e3));
            bar.inc(1);
        }
        rows.push(SweepRow {
            source_power_avg_dbm: p,
            series,
        });
    }
    bar.finish_and_clear();
    if a.json {
        outln!("{}", serde_json::to_string(&rows)?);
    } else {
        outln!(
            "SEE (kbit/J) vs source power budget, T = {} s",
            base.horizon_s
        );
        outln!(
            "{:>10} {:>10} {:>10} {:>10}",
            "P_s (dBm)",
            "proposed",
            "DCF/wo",
            "SF/w"
        );
        for r in &rows {
            let v: Vec<String> = r.series.iter().map(|(_, x)| format!("{x:>10.3}")).collect();
            outln!("{:>10} {}", r.source_power_avg_dbm, v.join(" "));
        }
    }
    if let Some(dir) = &a.out {
        let title = format!("SEE versus source power budget, T = {} s", base.horizon_s);
        let svg = power_sweep_svg(&rows, &title)?;
        let json = serde_json::to_vec_pretty(&rows)?;
        std::fs::create_dir_all(dir).map_err(|source| CliError::Io {
            path: dir.clone(),
            source,
        })?;
        crate::output::write_set(&[
            (dir.join("power_sweep.svg"), svg.as_bytes()),
            (dir.join("power_sweep.json"), json.as_slice()),
        ])
        .map_err(|(path, source)| CliError::Io { path, source })?;
    }
    Ok(())
}
