//! `plan`, and what the other subcommands share with it: loading the scenario, and
//! planning one design timed, with where the time went.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;

use super::error::CliError;
use crate::model::{validate::validate, Scenario};
use crate::output::{human_summary, plan_report, write_outputs};
use crate::params::{load_scenario, set_parameter, ParamValue};
use crate::planner::observe::Work;
use crate::planner::{plan_mission_observed, Design, Mission, PlanOutcome};
use crate::profile::{work_name, Profile};

#[derive(Debug, Args, Clone)]
pub(super) struct ScenarioArgs {
    /// ROS 2 parameter file (`relay_planner:` or `/**:` then `ros__parameters:`); default:
    /// the paper's scenario (config/paper.yaml).
    #[arg(long, value_name = "FILE")]
    pub(super) params: Option<PathBuf>,
    /// Override horizon_s, s.
    #[arg(long, value_name = "T")]
    pub(super) horizon_s: Option<f64>,
}

#[derive(Debug, Args)]
pub(super) struct PlanArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Design: proposed (Algorithm 1), dcf (double circle fixed), sf (straight flight).
    #[arg(long, default_value = "proposed")]
    design: Design,
    /// Also write plan.json, plan.csv, trajectory.svg, causality.svg and convergence.svg into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print one JSON object on stdout instead of the summary (with the convergence
    /// history: every outer iteration of every run, its SEE and elapsed time).
    #[arg(long)]
    json: bool,
}

pub(super) fn scenario(a: &ScenarioArgs) -> Result<Scenario, CliError> {
    let mut s = match &a.params {
        Some(p) => load_scenario(p)?,
        None => Scenario::paper(),
    };
    if let Some(t) = a.horizon_s {
        set_parameter(&mut s, "horizon_s", &ParamValue::Double(t))?;
    }
    Ok(s)
}

pub(super) fn with_horizon(base: &Scenario, t: f64) -> Result<Scenario, CliError> {
    let mut s = base.clone();
    set_parameter(&mut s, "horizon_s", &ParamValue::Double(t))?;
    Ok(s)
}

/// Plans and times one design.
pub(super) fn timed_plan(s: &Scenario, design: Design) -> Result<(PlanOutcome, f64), CliError> {
    let (out, secs, _) = profiled_plan(s, design)?;
    Ok((out, secs))
}

/// Plans one design, recording its convergence and where the time went.
pub(super) fn profiled_plan(
    s: &Scenario,
    design: Design,
) -> Result<(PlanOutcome, f64, Profile), CliError> {
    let profile = Profile::new();
    let t0 = Instant::now();
    let out = plan_mission_observed(s, &Mission::from_scenario(s), design, None, &profile)
        .map_err(|source| CliError::Plan {
            design,
            horizon_s: s.horizon_s,
            source,
        })?;
    Ok((out, t0.elapsed().as_secs_f64(), profile))
}

/// Lines of where the time went: per kind of work, wall time, Clarabel's share, count and
/// interior-point iterations.
pub(super) fn time_breakdown(profile: &Profile) -> Vec<String> {
    let mut lines = vec![format!(
        "{:<28} {:>6} {:>10} {:>10} {:>10} {:>8}",
        "work", "count", "wall (s)", "solver (s)", "build (s)", "IPM/solve"
    )];
    for (w, t) in profile.totals() {
        let solver = matches!(w, Work::Step(_));
        lines.push(format!(
            "{:<28} {:>6} {:>10.3} {:>10} {:>10} {:>8}",
            work_name(w),
            t.count,
            t.wall_s,
            if solver {
                format!("{:.3}", t.solve_s)
            } else {
                "-".into()
            },
            if solver {
                format!("{:.3}", t.wall_s - t.solve_s)
            } else {
                "-".into()
            },
            if solver && t.count > 0 {
                format!("{:.1}", t.ipm_iterations as f64 / t.count as f64)
            } else {
                "-".into()
            },
        ));
    }
    lines
}

pub(super) fn cmd_plan(a: PlanArgs) -> Result<(), CliError> {
    let s = scenario(&a.scenario)?;
    if let Some(dir) = &a.out {
        crate::output::check_writable_dir(dir).map_err(|source| CliError::Io {
            path: dir.clone(),
            source,
        })?;
    }
    let (out, secs, profile) = profiled_plan(&s, a.design)?;
    let violations: Vec<String> = validate(&s, &out.plan)
        .iter()
        .map(|v| v.to_string())
        .collect();
    let mut report = plan_report(
        a.design.name(),
        &s,
        &out.plan,
        &out.evaluation,
        out.iterations,
        secs,
        &violations,
    );
    report.convergence = profile.history();
    if let Some(dir) = &a.out {
        write_outputs(dir, &report, &s, &out.plan, &out.evaluation)?;
    }
    if a.json {
        outln!("{}", serde_json::to_string(&report)?);
    } else {
        out!("{}", human_summary(&report));
        outln!("start:       {}", out.start);
        outln!("where the time went (summed over threads):");
        for line in time_breakdown(&profile) {
            outln!("  {line}");
        }
        if let Some(dir) = &a.out {
            outln!(
                "wrote:       {}/{{plan.json,plan.csv,trajectory.svg,causality.svg,convergence.svg}}",
                dir.display()
            );
        }
    }
    Ok(())
}
