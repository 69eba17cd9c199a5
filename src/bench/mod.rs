//! The figures behind `relay_planner bench`: cold plans with where their time goes, time per
//! outer iteration against N, one and two threads, warm replans after an eavesdropper move,
//! the default design against plain Algorithm 1 on a set of random scenarios, and the anytime
//! curve ([`anytime`]).

pub mod anytime;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use nalgebra::Vector2;
use thiserror::Error;

use crate::model::{Plan, Scenario};
use crate::params::{load_scenario, ParamsError};
use crate::planner::{
    plan_mission_observed, plan_mission_warm, Design, Mission, PlanError, PlanOutcome, Silent,
};

/// Why a benchmark could not run.
#[derive(Debug, Error)]
pub enum BenchError {
    #[error(transparent)]
    Params(#[from] ParamsError),
    #[error("{what}")]
    Plan {
        what: String,
        #[source]
        source: PlanError,
    },
    #[error("{path}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: no scenario files (*.yaml)")]
    Empty { path: PathBuf },
    #[error("thread pool: {0}")]
    Pool(String),
}

/// One scenario of the comparison.
#[derive(Debug, Clone)]
pub struct ScenarioRow {
    pub name: String,
    pub horizon_s: f64,
    pub eavesdroppers: usize,
    /// SEE of the default design, plain Algorithm 1 (`joint_step: false`) and DCF/wo, bit/J.
    pub default_bits_per_joule: f64,
    pub algorithm1_bits_per_joule: f64,
    pub dcf_bits_per_joule: f64,
    /// Default over plain Algorithm 1.
    pub ratio_to_algorithm1: f64,
    pub default_time_s: f64,
    pub algorithm1_time_s: f64,
}

fn plan_timed(s: &Scenario, design: Design, what: &str) -> Result<(f64, f64), BenchError> {
    let t0 = Instant::now();
    let out = plan_mission_observed(s, &Mission::from_scenario(s), design, None, &Silent).map_err(
        |source| BenchError::Plan {
            what: what.to_string(),
            source,
        },
    )?;
    Ok((
        out.evaluation.see_bits_per_joule,
        t0.elapsed().as_secs_f64(),
    ))
}

/// The scenario files of `dir` (`*.yaml`), sorted by name.
pub fn scenario_files(dir: &Path) -> Result<Vec<PathBuf>, BenchError> {
    let io = |source| BenchError::Io {
        path: dir.to_owned(),
        source,
    };
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(BenchError::Empty {
            path: dir.to_owned(),
        });
    }
    Ok(files)
}

/// Plans every scenario file with the default design, plain Algorithm 1 and DCF/wo, `jobs`
/// scenarios at a time, each on one core; rows in file order.
pub fn compare_scenarios(
    files: &[PathBuf],
    jobs: usize,
    on_row: &(dyn Fn(&ScenarioRow) + Sync),
) -> Result<Vec<ScenarioRow>, BenchError> {
    in_jobs(files, jobs, |path| compare_one(path, on_row))
}

/// `f` of every item, at most `jobs` at a time, each on a one-thread rayon pool (a plan's
/// climbs take as many cores as its pool has threads, module `planner::cores`); results in
/// item order, the first error if any (no new item begins after it). Each job is a thread
/// of its own taking the next item, not `par_iter` over a pool of `jobs` threads: a worker
/// waiting in another pool's `install` steals more items meanwhile, and every scenario ran
/// at once.
fn in_jobs<T: Sync, R: Send>(
    items: &[T],
    jobs: usize,
    f: impl Fn(&T) -> Result<R, BenchError> + Sync,
) -> Result<Vec<R>, BenchError> {
    let next = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let done: Mutex<Vec<Option<Result<R, BenchError>>>> =
        Mutex::new(items.iter().map(|_| None).collect());
    let job = || -> Result<(), BenchError> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .map_err(|e| BenchError::Pool(e.to_string()))?;
        while !failed.load(Ordering::Relaxed) {
            let i = next.fetch_add(1, Ordering::Relaxed);
            let Some(item) = items.get(i) else { break };
            let result = pool.install(|| f(item));
            failed.fetch_or(result.is_err(), Ordering::Relaxed);
            done.lock().unwrap_or_else(|e| e.into_inner())[i] = Some(result);
        }
        Ok(())
    };
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..jobs.clamp(1, items.len().max(1)))
            .map(|_| scope.spawn(job))
            .collect();
        // A panic in a job is a bug: it goes on as the caller's.
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
            .collect::<Result<Vec<()>, _>>()
    })?;
    let done = done.into_inner().unwrap_or_else(|e| e.into_inner());
    // In item order: the first error, else every result (none is missing without an error).
    done.into_iter().flatten().collect()
}

/// One row of [`compare_scenarios`].
fn compare_one(
    path: &Path,
    on_row: &(dyn Fn(&ScenarioRow) + Sync),
) -> Result<ScenarioRow, BenchError> {
    let base = load_scenario(path)?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut default = base.clone();
    default.joint_step = true;
    let mut alg1 = base.clone();
    alg1.joint_step = false;
    let what = |d: &str| format!("{} ({d})", path.display());
    let (see_d, t_d) = plan_timed(&default, Design::Proposed, &what("default"))?;
    let (see_a, t_a) = plan_timed(&alg1, Design::Proposed, &what("algorithm 1"))?;
    let (see_c, _) = plan_timed(&base, Design::Dcf, &what("dcf"))?;
    let row = ScenarioRow {
        name,
        horizon_s: base.horizon_s,
        eavesdroppers: base.eavesdroppers_xy_m.len(),
        default_bits_per_joule: see_d,
        algorithm1_bits_per_joule: see_a,
        dcf_bits_per_joule: see_c,
        ratio_to_algorithm1: see_d / see_a,
        default_time_s: t_d,
        algorithm1_time_s: t_a,
    };
    on_row(&row);
    Ok(row)
}

/// A warm replan after the (first) eavesdropper moves `move_m` metres (along +x), from the
/// state at slot `at_slot` of a cold plan, against a cold plan of the same remaining mission.
#[derive(Debug, Clone)]
pub struct ReplanRow {
    pub horizon_s: f64,
    pub at_slot: usize,
    pub remaining_slots: usize,
    pub warm_time_s: f64,
    pub warm_iterations: u32,
    pub warm_bits_per_joule: f64,
    /// The run the warm replan's plan came from (the warm run, or its run through the
    /// coarse grid).
    pub warm_start: String,
    pub cold_time_s: f64,
    pub cold_bits_per_joule: f64,
    /// Warm over cold.
    pub ratio: f64,
}

/// The replan after the (first) eavesdropper moves `move_m` metres (along +x), from the
/// state at slot `at_slot` of `first`, a plan of `s` (at most two slots before its end): the
/// scenario and mission of the remaining slots, as the engine builds them for a replan, and
/// the rest of the plan to warm-start from.
pub fn replan_after_move(
    s: &Scenario,
    first: &PlanOutcome,
    at_slot: usize,
    move_m: f64,
) -> (Scenario, Mission, Plan) {
    let p = &first.plan;
    let mut moved = s.clone();
    if let Some(e) = moved.eavesdroppers_xy_m.first_mut() {
        *e += Vector2::new(move_m, 0.0);
    }
    let n = p.slots();
    let at = at_slot.min(n.saturating_sub(2));
    let mission = Mission {
        slots: n - at,
        start_xy_m: p.position_m[at],
        start_velocity_mps: Some(p.velocity_mps[at]),
        final_xy_m: s.final_xy_m,
        final_velocity_mps: Some(p.velocity_mps[n]),
        initial_buffer_bits: first.evaluation.slots[..at]
            .last()
            .map_or(0.0, |sl| sl.buffer_bits),
    };
    moved.horizon_s = mission.slots as f64 * s.slot_s;
    moved.start_xy_m = mission.start_xy_m;
    let rest = p.tail(at, mission.initial_buffer_bits);
    (moved, mission, rest)
}

/// Measures one warm replan (see [`ReplanRow`]).
pub fn warm_replan(
    s: &Scenario,
    at_slot: usize,
    move_m: f64,
    warm_iterations: u32,
) -> Result<ReplanRow, BenchError> {
    let err = |what: &str| {
        let what = what.to_string();
        move |source| BenchError::Plan { what, source }
    };
    let first = plan_mission_warm(s, &Mission::from_scenario(s), Design::Proposed, None)
        .map_err(err("initial plan"))?;
    let (moved, mission, rest) = replan_after_move(s, &first, at_slot, move_m);
    let at = first.plan.slots() - mission.slots;
    let mut warm_s = moved.clone();
    warm_s.max_iterations = warm_iterations;
    let t0 = Instant::now();
    let warm = plan_mission_warm(&warm_s, &mission, Design::Proposed, Some(&rest))
        .map_err(err("warm replan"))?;
    let warm_time_s = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let cold =
        plan_mission_warm(&moved, &mission, Design::Proposed, None).map_err(err("cold replan"))?;
    let cold_time_s = t0.elapsed().as_secs_f64();
    Ok(ReplanRow {
        horizon_s: s.horizon_s,
        at_slot: at,
        remaining_slots: mission.slots,
        warm_time_s,
        warm_iterations: warm.iterations,
        warm_bits_per_joule: warm.evaluation.see_bits_per_joule,
        warm_start: warm.start.clone(),
        cold_time_s,
        cold_bits_per_joule: cold.evaluation.see_bits_per_joule,
        ratio: warm.evaluation.see_bits_per_joule / cold.evaluation.see_bits_per_joule,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_most_jobs_items_run_at_once_each_on_one_thread_in_item_order() {
        let active = AtomicUsize::new(0);
        let most = AtomicUsize::new(0);
        let items: Vec<usize> = (0..12).collect();
        let out = in_jobs(&items, 2, |&i| {
            let now = active.fetch_add(1, Ordering::SeqCst) + 1;
            most.fetch_max(now, Ordering::SeqCst);
            std::thread::sleep(std::time::Duration::from_millis(5));
            let threads = rayon::current_num_threads();
            active.fetch_sub(1, Ordering::SeqCst);
            Ok((i, threads))
        })
        .expect("no item fails");
        assert_eq!(out, items.iter().map(|&i| (i, 1)).collect::<Vec<_>>());
        let most = most.load(Ordering::SeqCst);
        assert!(
            (1..=2).contains(&most),
            "{most} items ran at once with 2 jobs"
        );
    }

    #[test]
    fn the_first_error_in_item_order_is_returned_and_no_item_begins_after_it() {
        let begun = AtomicUsize::new(0);
        let items: Vec<usize> = (0..50).collect();
        let out = in_jobs(&items, 1, |&i| {
            begun.fetch_add(1, Ordering::SeqCst);
            if i == 3 {
                Err(BenchError::Pool(format!("item {i}")))
            } else {
                Ok(i)
            }
        });
        match out {
            Err(BenchError::Pool(what)) => assert_eq!(what, "item 3"),
            other => panic!("expected item 3's error, got {other:?}"),
        }
        assert_eq!(begun.load(Ordering::SeqCst), 4);
    }
}
