//! A planner observer that reads the clock: the SEE history with elapsed times, and where the
//! time goes (per subproblem: wall time, Clarabel's solve time, interior-point iterations).
//! Used by `plan` and `bench`; the planner itself never reads a clock.

use std::collections::{BTreeMap, HashMap};
use std::sync::Mutex;
use std::thread::{self, ThreadId};
use std::time::Instant;

use crate::output::ConvergencePoint;
use crate::planner::observe::{Observer, Progress, SolveStats, Work};

/// Totals for one kind of work.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WorkTotals {
    /// How many times it ran.
    pub count: u64,
    /// Wall time summed over threads, s.
    pub wall_s: f64,
    /// Of which Clarabel's own solve time, s (the rest: model building and assembly).
    pub solve_s: f64,
    /// Interior-point iterations, summed.
    pub ipm_iterations: u64,
}

#[derive(Debug, Default)]
struct State {
    history: Vec<ConvergencePoint>,
    open: HashMap<ThreadId, Vec<(Work, Instant)>>,
    totals: BTreeMap<Work, WorkTotals>,
}

/// Records everything a planning run reports, with times from one start instant.
#[derive(Debug)]
pub struct Profile {
    t0: Instant,
    state: Mutex<State>,
}

impl Default for Profile {
    fn default() -> Self {
        Self::new()
    }
}

impl Profile {
    /// A profile whose elapsed times count from now.
    pub fn new() -> Self {
        Profile {
            t0: Instant::now(),
            state: Mutex::new(State::default()),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        // A poisoned lock only means another thread panicked mid-record: the data is still
        // a valid (if partial) record.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The SEE history, in the order the iterations finished.
    pub fn history(&self) -> Vec<ConvergencePoint> {
        self.lock().history.clone()
    }

    /// Totals per kind of work, in a fixed order.
    pub fn totals(&self) -> Vec<(Work, WorkTotals)> {
        self.lock().totals.iter().map(|(w, t)| (*w, *t)).collect()
    }
}

impl Observer for Profile {
    fn begin(&self, work: Work) {
        let now = Instant::now();
        self.lock()
            .open
            .entry(thread::current().id())
            .or_default()
            .push((work, now));
    }

    fn end(&self, work: Work, solve: Option<SolveStats>) {
        let now = Instant::now();
        let mut st = self.lock();
        let Some((w, t)) = st
            .open
            .get_mut(&thread::current().id())
            .and_then(|v| v.pop())
        else {
            return;
        };
        debug_assert_eq!(w, work);
        let e = st.totals.entry(work).or_default();
        e.count += 1;
        e.wall_s += (now - t).as_secs_f64();
        if let Some(s) = solve {
            e.solve_s += s.solve_s;
            e.ipm_iterations += u64::from(s.ipm_iterations);
        }
    }

    fn progress(&self, p: &Progress<'_>) {
        let elapsed_s = self.t0.elapsed().as_secs_f64();
        self.lock().history.push(ConvergencePoint {
            run: p.run.to_string(),
            slots: p.slots,
            iteration: p.iteration,
            see_bits_per_joule: p.see_bits_per_joule,
            elapsed_s,
        });
    }
}

/// Name of a kind of work in reports.
pub fn work_name(w: Work) -> String {
    match w {
        Work::Step(sp) => sp.name().to_string(),
        Work::Evaluation => "repair, validate, evaluate".to_string(),
    }
}
