//! Hooks through which a caller watches a planning run: where the time goes and how the SEE
//! climbs. The planner only reports events; an observer may read a clock, the planner never
//! does, so nothing it returns depends on one.

/// A unit of planner work an observer may time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Work {
    /// One subproblem step: building its model, assembling it for Clarabel, and the solve.
    Step(Subproblem),
    /// Repair, validation and model evaluation of candidate plans.
    Evaluation,
}

pub use crate::conic::SolveStats;

/// The conic subproblems of Algorithm 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Subproblem {
    /// The initial trajectory's projection onto the motion constraints.
    Initial,
    /// (P1.1), the schedule LP.
    Schedule,
    /// (P1.2.2), the power step.
    Power,
    /// (P1.3.2), the paper's trajectory step.
    Trajectory,
    /// The joint power-trajectory step.
    Joint,
}

impl Subproblem {
    /// Name used in reports.
    pub fn name(self) -> &'static str {
        match self {
            Subproblem::Initial => "initial projection",
            Subproblem::Schedule => "schedule (P1.1)",
            Subproblem::Power => "power (P1.2.2)",
            Subproblem::Trajectory => "trajectory (P1.3.2)",
            Subproblem::Joint => "joint power-trajectory",
        }
    }
}

/// One accepted outer iteration of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Progress<'a> {
    /// Which run: the start's name and the grid level ("coarse 5 s" or "fine").
    pub run: &'a str,
    /// Slots N of the run's grid.
    pub slots: usize,
    /// Outer iteration just finished (1-based; 0 is the initial point).
    pub iteration: u32,
    /// SEE of the best valid iterate so far, bit/J, as the model evaluates it on the run's
    /// grid.
    pub see_bits_per_joule: f64,
}

/// Receives planner events. Runs may proceed on several threads at once, so the methods take
/// `&self`; every method has an empty default.
pub trait Observer: Sync {
    /// `work` starts on the calling thread.
    fn begin(&self, _work: Work) {}
    /// The `work` last begun on the calling thread ends; a step reports its conic solve
    /// (Clarabel's own time and iteration count) when the solver ran.
    fn end(&self, _work: Work, _solve: Option<SolveStats>) {}
    /// An outer iteration finished.
    fn progress(&self, _p: &Progress<'_>) {}
    /// Whether the caller wants the run stopped: checked before each outer iteration, a
    /// stopped run returns its best iterate so far (the caller then knows the result is cut
    /// short, so it stays deterministic where no one stops it).
    fn stop_requested(&self) -> bool {
        false
    }
}

/// An observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;

impl Observer for Silent {}
