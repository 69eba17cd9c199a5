//! The paper's Algorithm 1 and its two benchmarks.
//!
//! - [`Design::Proposed`]: scheduling (P1.1), power (P1.2.2) and trajectory (P1.3.2) in
//!   turn from the double-circular start (and, with `multi_start`, a 2-lap double circle and
//!   straight flight), the best converged plan kept; a cold plan with no secrecy from them
//!   is planned again from a flight towards S and D.
//! - [`Design::Dcf`] ("DCF/wo"): the double-circular trajectory (1 lap per circle, made
//!   kinematically feasible) kept fixed; scheduling and powers optimised.
//! - [`Design::Sf`] ("SF/w"): straight flight q0 -> qF at constant speed; scheduling and
//!   powers optimised.
//!
//! The planner is pure and deterministic: no clock, no I/O. Independent runs (starts, grid
//! levels) may proceed on several threads; the result never depends on their order.
//!
//! The planner's files:
//! - `entry.rs`: the entry points (cold, warm, capped, single-grid plans) and their outcome.
//! - `climbs.rs`: the multilevel plan: each coarse model's climb and its fine run.
//! - `starts.rs`: the starts of a plan's runs, their run options, the best of a set of runs.
//! - `warm.rs`: warm replans, with a run through the coarse grid beside them.
//! - `ranking.rs`: which climb leads while they are finished side by side.
//! - `cores.rs`: the cores the climbs share.
//! - `multilevel.rs`: the coarse grid and the exact transfer between grids.
//! - `algorithm.rs`: Algorithm 1, its outer iteration and a run of it.
//! - `schedule.rs`: (P1.1), the receive/forward schedule.
//! - `power.rs`: (P1.2.2), the powers.
//! - `trajectory.rs`: (P1.3.2), the trajectory.
//! - `joint.rs`: the joint power-and-trajectory step.
//! - `cones.rs`: how the joint step writes its logarithms and its cubic term.
//! - `causality.rs`: information causality in banded relay-buffer form.
//! - `kinematics.rs`: the motion constraints of (P1).
//! - `initial.rs`: the initial trajectories, projected onto the motion constraints.
//! - `repair.rs`: exact feasibility in the model's arithmetic.
//! - `context.rs`: per-run constants and the iterate.
//! - `mission.rs`: what a run must achieve, and the scaling units.
//! - `observe.rs`: the hooks through which a caller watches a run.

mod algorithm;
mod causality;
mod climbs;
mod cones;
mod context;
mod cores;
mod entry;
mod initial;
mod joint;
mod kinematics;
mod mission;
mod multilevel;
pub mod observe;
mod power;
mod ranking;
mod repair;
mod schedule;
mod starts;
mod trajectory;
mod warm;

use std::fmt;
use std::str::FromStr;

use thiserror::Error;

pub use algorithm::{Blocks, Step5};
pub use climbs::RESTART_ITERATIONS;
pub use context::{Iterate, Trajectory};
pub use entry::{
    coarse_factor, plan, plan_mission, plan_mission_capped, plan_mission_observed,
    plan_mission_warm, plan_single_grid,
};
pub use mission::{Mission, Units};
pub use observe::{Observer, Silent};
pub use ranking::RANKED_AFTER_ITERATIONS;

use crate::conic::ConicError;
use crate::model::{Evaluation, Plan};

/// Which design to plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Design {
    /// Joint scheduling, power and trajectory (Algorithm 1).
    Proposed,
    /// Double-circular flight, fixed ("DCF/wo").
    Dcf,
    /// Straight flight with optimised resources ("SF/w").
    Sf,
}

impl Design {
    /// Name as used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Design::Proposed => "proposed",
            Design::Dcf => "dcf",
            Design::Sf => "sf",
        }
    }
}

impl fmt::Display for Design {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Design {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "proposed" => Ok(Design::Proposed),
            "dcf" => Ok(Design::Dcf),
            "sf" => Ok(Design::Sf),
            other => Err(format!(
                "unknown design '{other}': expected proposed, dcf or sf"
            )),
        }
    }
}

/// Why no plan could be made.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    /// A subproblem solve failed where no fallback exists.
    #[error("{step}")]
    Solver {
        step: &'static str,
        #[source]
        source: ConicError,
    },
    /// No start produced a plan that passes validation.
    #[error("no valid plan: {0}")]
    NoValidPlan(String),
}

/// A finished plan with its figures.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOutcome {
    pub design: Design,
    pub plan: Plan,
    pub evaluation: Evaluation,
    /// Outer iterations of the run that produced the plan (on the mission's grid; for a warm
    /// replan through the coarse grid, those after it).
    pub iterations: u32,
    /// The work behind the plan in outer iterations on the mission's grid: iterations times
    /// slots over N, summed along the longest path of runs one after the other (of the
    /// climbs that ran side by side, each with its fine run, an outranked one's up to its
    /// rank, the longest). A coarse iteration costs about its share of slots, so solve time
    /// over this estimates one iteration on the mission's grid, which is what a warm replan's
    /// cap counts (an under-estimate where a warm replan's run through the coarse grid ends
    /// later than its warm run: its ten exact-cone coarse iterations cost more than their
    /// share). It does not depend on the threads' timing.
    pub equivalent_iterations: f64,
    /// SEE (bit/J) after each outer iteration of that run.
    pub history: Vec<f64>,
    /// Whether that run stopped at the tolerance (not at its cap or on request).
    pub converged: bool,
    /// SEE (bit/J) of what the plan improved on: the warm plan for a warm replan (a run
    /// through the coarse grid starts lower than it), else the start of that run.
    pub start_see_bits_per_joule: f64,
    /// Which start the plan came from.
    pub start: String,
}
