//! `bench`: median wall times of cold plans with where the time went, time per outer
//! iteration against N, warm replans, the anytime curve, and the scenario comparison.

use nalgebra::Vector2;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;

use super::error::CliError;
use super::plan::{profiled_plan, time_breakdown, with_horizon};
use crate::model::Scenario;
use crate::params::{set_parameter, ParamValue};
use crate::planner::observe::{Subproblem, Work};
use crate::planner::Design;
use crate::profile::{Profile, WorkTotals};

#[derive(Debug, Args)]
pub(super) struct BenchArgs {
    /// Repetitions per figure (the median is reported).
    #[arg(long, default_value_t = 3)]
    repeats: usize,
    /// Horizons for the cold-plan figures, s.
    #[arg(long, value_delimiter = ',', default_value = "100,300,450")]
    horizons: Vec<f64>,
    /// Slot counts N for time per outer iteration against N: slots of 1 s (T = N s), then N
    /// slots over --scaling-horizon-s.
    #[arg(long, value_delimiter = ',', default_value = "100,300,500,700,900")]
    scaling: Vec<f64>,
    /// Horizon of the second time-per-iteration table, s.
    #[arg(long, value_name = "T", default_value_t = 300.0)]
    scaling_horizon_s: f64,
    /// Skip the time-per-iteration figures.
    #[arg(long)]
    no_scaling: bool,
    /// Skip the warm-replan figures (T = 300 s, eavesdropper moved 100 m).
    #[arg(long)]
    no_replan: bool,
    /// Outer-iteration cap of the warm replans (default: replan_max_iterations).
    #[arg(long, value_name = "N")]
    replan_iterations: Option<u32>,
    /// Instead of the figures above: compare the default design with plain Algorithm 1
    /// and DCF/wo on every scenario file (*.yaml) of DIR, e.g. bench/scenarios.
    #[arg(long, value_name = "DIR")]
    scenarios: Option<PathBuf>,
    /// Scenarios planned at once with --scenarios, each on one core (its times are one-core times).
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Instead of the figures above: the anytime curve at T = 300 s, the SEE of each plan
    /// the engine publishes against the time since start-up and since an eavesdropper
    /// moved 100 m at 60 s (measured solve times on a simulated mission clock).
    #[arg(long)]
    anytime: bool,
    /// Instead of the figures above: the peak resident memory of the node, of a plan of the
    /// envelope's largest mission and of replays of a 1 GB bag, against their ceilings.
    #[arg(long)]
    memory: bool,
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs.get(xs.len() / 2).copied().unwrap_or(f64::NAN)
}

/// The `q` quantile of `xs` (0 < q < 1), interpolated between the two nearest values; NaN
/// for no values.
fn quantile(mut xs: Vec<f64>, q: f64) -> f64 {
    xs.sort_by(f64::total_cmp);
    let Some(last) = xs.len().checked_sub(1) else {
        return f64::NAN;
    };
    let at = q * last as f64;
    let (lo, hi) = (at.floor() as usize, at.ceil() as usize);
    xs[lo] + (xs[hi] - xs[lo]) * (at - lo as f64)
}

pub(super) fn cmd_bench(a: BenchArgs) -> Result<(), CliError> {
    if cfg!(debug_assertions) {
        eprintln!(
            "warning: debug build; run `cargo run --release -- bench` for meaningful figures"
        );
    }
    if let Some(dir) = &a.scenarios {
        return bench_scenarios(dir, a.jobs);
    }
    if a.anytime {
        bench_anytime();
        return Ok(());
    }
    if a.memory {
        return super::bench_memory::bench_memory();
    }
    let repeats = a.repeats.max(1);
    outln!("cold plans (proposed design, converged to tolerance), median of {repeats}:");
    outln!(
        "{:>6} {:>6} {:>10} {:>8} {:>14} {:>12}",
        "T (s)",
        "N",
        "time (s)",
        "iters",
        "s/iter (all)",
        "SEE kbit/J"
    );
    let mut profiles = Vec::new();
    for &t in &a.horizons {
        let s = with_horizon(&Scenario::paper(), t)?;
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..repeats {
            let (out, secs, profile) = profiled_plan(&s, Design::Proposed)?;
            times.push(secs);
            last = Some((out, profile));
        }
        let Some((out, profile)) = last else { continue };
        let med = median(times);
        let iterations = profile.history().iter().filter(|p| p.iteration > 0).count();
        outln!(
            "{:>6} {:>6} {:>10.3} {:>8} {:>14.4} {:>12.3}",
            t,
            s.slots(),
            med,
            iterations,
            med / iterations.max(1) as f64,
            out.evaluation.see_bits_per_joule / 1e3
        );
        profiles.push((t, profile));
    }
    outln!(
        "(iters: outer iterations of every run, coarse and fine, some in parallel; \
         s/iter (all): time over them)"
    );
    for (t, profile) in &profiles {
        outln!("\nwhere the time went, T = {t} s (last repeat, summed over threads):");
        for line in time_breakdown(profile) {
            outln!("  {line}");
        }
    }
    if !a.no_scaling {
        bench_scaling(&a.scaling, a.scaling_horizon_s)?;
    }
    if !a.no_replan {
        bench_replan(a.replan_iterations)?;
    }
    Ok(())
}

/// Time per outer iteration against N: plain Algorithm 1's iteration and the default
/// design's fine-grid iteration, from the double-circle start, a fixed number of iterations;
/// first with slots of 1 s (T = N s: the mission grows with N), then with N slots over one
/// horizon (the same mission on finer grids). The joint solve's interior-point iterations
/// and its time per interior-point iteration separate the two ways a solve grows with N.
fn bench_scaling(slots: &[f64], fixed_horizon_s: f64) -> Result<(), CliError> {
    const ITERATIONS: u32 = 5;
    outln!("\ntime per outer iteration against N ({ITERATIONS} iterations from the double circle, one grid):");
    let header = || {
        outln!(
            "{:>6} {:>8} {:>13} {:>13} {:>13} {:>13} {:>10} {:>15}",
            "N",
            "slot (s)",
            "joint (s/it)",
            "paper (s/it)",
            "joint/slot",
            "paper/slot",
            "joint IPM",
            "IPM it/slot"
        )
    };
    let tables = [
        (
            "slots of 1 s (T = N s)".to_string(),
            slots.iter().map(|&n| (n, 1.0)).collect::<Vec<_>>(),
        ),
        (
            format!("N slots over T = {fixed_horizon_s} s"),
            slots
                .iter()
                .map(|&n| (fixed_horizon_s, fixed_horizon_s / n))
                .collect(),
        ),
    ];
    for (title, grid) in &tables {
        outln!("{title}:");
        header();
        for &(horizon_s, slot_s) in grid {
            let mut base = with_horizon(&Scenario::paper(), horizon_s)?;
            set_parameter(&mut base, "slot_s", &ParamValue::Double(slot_s))?;
            let mut per_it = Vec::new();
            let mut joint_solves = WorkTotals::default();
            for joint in [true, false] {
                let mut s = base.clone();
                s.max_iterations = ITERATIONS;
                s.joint_step = joint;
                let profile = Profile::new();
                let t0 = Instant::now();
                let out = crate::planner::plan_single_grid(&s, &profile).map_err(|source| {
                    CliError::Plan {
                        design: Design::Proposed,
                        horizon_s,
                        source,
                    }
                })?;
                per_it.push(t0.elapsed().as_secs_f64() / out.iterations.max(1) as f64);
                if joint {
                    joint_solves = profile
                        .totals()
                        .into_iter()
                        .find(|(w, _)| *w == Work::Step(Subproblem::Joint))
                        .map_or_else(WorkTotals::default, |(_, t)| t);
                }
            }
            let n = base.slots() as f64;
            let ipm = joint_solves.ipm_iterations as f64;
            outln!(
                "{:>6} {:>8.3} {:>13.4} {:>13.4} {:>10.3} ms {:>10.3} ms {:>10.1} {:>12.2} us",
                n,
                slot_s,
                per_it[0],
                per_it[1],
                per_it[0] / n * 1e3,
                per_it[1] / n * 1e3,
                ipm / joint_solves.count.max(1) as f64,
                joint_solves.solve_s / ipm.max(1.0) / n * 1e6
            );
        }
    }
    outln!(
        "(joint/slot, paper/slot: time per outer iteration per slot; joint IPM: interior-point \
         iterations per joint solve; IPM it/slot: Clarabel's time per interior-point iteration \
         of the joint solve, per slot)"
    );
    Ok(())
}

/// The anytime curve (module `bench::anytime`), and the same mission planned once per
/// trigger (`anytime: false`) for comparison.
fn bench_anytime() {
    let move_at_s = 60.0;
    for anytime in [true, false] {
        let mut s = Scenario::paper();
        s.anytime = anytime;
        let moved: Vec<Vector2<f64>> = s
            .eavesdroppers_xy_m
            .iter()
            .map(|e| e + Vector2::new(100.0, 0.0))
            .collect();
        outln!(
            "{} (T = {} s; start-up, then the eavesdropper moved 100 m at {move_at_s} s of the \
             mission; each plan taking over at a slot boundary):",
            if anytime {
                "anytime plans"
            } else {
                "\none plan per trigger (anytime: false)"
            },
            s.horizon_s
        );
        outln!(
            "{:>20} {:>10} {:>6} {:>5} {:>6} {:>14} {:>16}",
            "trigger",
            "after (s)",
            "plan",
            "leg",
            "slot",
            "plan kbit/J",
            "mission kbit/J"
        );
        for p in crate::bench::anytime::anytime_curve(&s, move_at_s, moved) {
            outln!(
                "{:>20} {:>10.3} {:>6} {:>5} {:>6} {:>14.3} {:>16.3}",
                p.trigger,
                p.since_trigger_s,
                p.plan_id,
                p.leg,
                p.first_slot,
                p.plan_see_bits_per_joule / 1e3,
                p.mission_see_bits_per_joule / 1e3
            );
        }
    }
    outln!(
        "\n'after': from the trigger to the plan taking over; 'mission': SEE of the whole \
         mission if that plan flies to the end (the flown slots and the plan's)."
    );
}

/// A warm replan at T = 300 s after the eavesdropper moves 100 m, against a cold plan of
/// the same remaining mission.
fn bench_replan(iterations: Option<u32>) -> Result<(), CliError> {
    let s = Scenario::paper();
    let cap = iterations.unwrap_or(s.replan_max_iterations).max(1);
    outln!(
        "\nwarm replans (T = {} s, eavesdropper moved 100 m, warm start capped at {cap} \
         outer iterations):",
        s.horizon_s
    );
    outln!(
        "{:>8} {:>10} {:>12} {:>8} {:>12} {:>12} {:>12} {:>8}  warm plan from",
        "at slot",
        "remaining",
        "warm (s)",
        "iters",
        "warm kbit/J",
        "cold (s)",
        "cold kbit/J",
        "ratio"
    );
    for at in [10, 100] {
        let r = crate::bench::warm_replan(&s, at, 100.0, cap)?;
        outln!(
            "{:>8} {:>10} {:>12.3} {:>8} {:>12.3} {:>12.3} {:>12.3} {:>8.4}  {}",
            r.at_slot,
            r.remaining_slots,
            r.warm_time_s,
            r.warm_iterations,
            r.warm_bits_per_joule / 1e3,
            r.cold_time_s,
            r.cold_bits_per_joule / 1e3,
            r.ratio,
            r.warm_start
        );
    }
    Ok(())
}

/// The default design against plain Algorithm 1 and DCF/wo on every scenario of `dir`.
fn bench_scenarios(dir: &Path, jobs: usize) -> Result<(), CliError> {
    let files = crate::bench::scenario_files(dir)?;
    outln!(
        "{} scenarios of {}: default design vs plain Algorithm 1 (joint_step: false) and DCF/wo",
        files.len(),
        dir.display()
    );
    outln!(
        "{:<8} {:>6} {:>3} {:>12} {:>12} {:>12} {:>9} {:>10} {:>10}",
        "name",
        "T (s)",
        "K",
        "default",
        "algorithm 1",
        "dcf",
        "ratio",
        "def. (s)",
        "alg. 1 (s)"
    );
    let print = |r: &crate::bench::ScenarioRow| {
        outln!(
            "{:<8} {:>6} {:>3} {:>12.3} {:>12.3} {:>12.3} {:>9.4} {:>10.2} {:>10.2}",
            r.name,
            r.horizon_s,
            r.eavesdroppers,
            r.default_bits_per_joule / 1e3,
            r.algorithm1_bits_per_joule / 1e3,
            r.dcf_bits_per_joule / 1e3,
            r.ratio_to_algorithm1,
            r.default_time_s,
            r.algorithm1_time_s
        );
    };
    let rows = crate::bench::compare_scenarios(&files, jobs, &print)?;
    // A scenario where no design has any secrecy (0 / 0) has no ratio.
    let ratios: Vec<f64> = rows
        .iter()
        .map(|r| r.ratio_to_algorithm1)
        .filter(|r| r.is_finite())
        .collect();
    let below_dcf = rows
        .iter()
        .filter(|r| r.default_bits_per_joule < r.dcf_bits_per_joule)
        .count();
    let min = ratios.iter().copied().fold(f64::INFINITY, f64::min);
    let below = ratios.iter().filter(|&&r| r < 0.995).count();
    let time = |f: fn(&crate::bench::ScenarioRow) -> f64| median(rows.iter().map(f).collect());
    outln!(
        "\ndefault / algorithm 1 over the {} scenarios with any secrecy (of {}): min {:.4}, lower \
         quartile {:.4}, median {:.4}, max {:.4}; {} more than 0.5 % below; {} below DCF/wo; \
         median time {:.2} s (default) vs {:.2} s (algorithm 1)",
        ratios.len(),
        rows.len(),
        min,
        quantile(ratios.clone(), 0.25),
        quantile(ratios.clone(), 0.5),
        ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        below,
        below_dcf,
        time(|r| r.default_time_s),
        time(|r| r.algorithm1_time_s)
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::quantile;

    #[test]
    fn quantiles_interpolate_between_the_nearest_values() {
        assert_eq!(quantile(vec![4.0, 1.0, 3.0, 2.0], 0.5), 2.5);
        assert_eq!(quantile(vec![4.0, 1.0, 3.0, 2.0], 0.25), 1.75);
        assert_eq!(quantile(vec![7.0], 0.25), 7.0);
        assert!(quantile(Vec::new(), 0.5).is_nan());
    }
}
