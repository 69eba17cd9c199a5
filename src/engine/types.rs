//! The engine's public types: what it is told ([`Input`]), what it asks the door to do
//! ([`Output`]), the plans and setpoints it hands out, its settings and the parameter lists,
//! and [`solve`], which runs a [`SolveRequest`] wherever the door chooses.

use nalgebra::Vector2;
use thiserror::Error;

use super::ledger::Ledger;
use super::leg::{self, Leg, LegKind};
use crate::model::{Evaluation, Plan, Scenario};
use crate::planner::{
    plan_mission_capped, plan_mission_observed, Design, Mission, Observer, PlanError, PlanOutcome,
    Silent,
};

/// Replanning settings (node parameters beside the scenario's).
#[derive(Debug, Clone, PartialEq)]
pub struct EngineConfig {
    /// Smallest move of a ground node or eavesdropper that triggers a replan, m.
    pub replan_threshold_m: f64,
    /// Shortest time between two replan requests, s.
    pub min_replan_interval_s: f64,
}

impl Default for EngineConfig {
    fn default() -> Self {
        EngineConfig::from_scenario(&Scenario::paper())
    }
}

impl EngineConfig {
    /// The replanning parameters of a scenario.
    pub fn from_scenario(s: &Scenario) -> Self {
        EngineConfig {
            replan_threshold_m: s.replan_threshold_m,
            min_replan_interval_s: s.min_replan_interval_s,
        }
    }
}

/// Parameters that change how the node replans or publishes, not what it plans.
pub const NODE_PARAMETERS: [&str; 5] = [
    "replan_threshold_m",
    "min_replan_interval_s",
    "frame_id",
    "replan_max_iterations",
    "anytime",
];

/// Parameters that fix the mission itself (its slots, its clock, where it starts): refused
/// while a mission is planned or flying, taken for the next mission once it is complete.
pub const MISSION_PARAMETERS: [&str; 3] = ["slot_s", "horizon_s", "start_xy_m"];

/// Why a set of a [`MISSION_PARAMETERS`] member is refused while a mission flies.
pub fn mission_parameter_refusal(name: &str) -> String {
    format!(
        "parameter '{name}' cannot change while a mission is planned or flying (it fixes the \
         mission's slots); set it once the mission is complete, then call the replan service \
         to start a new mission with it"
    )
}

/// What the engine is told.
#[derive(Debug, Clone, PartialEq)]
pub enum Input {
    /// Source position, m.
    Source(Vector2<f64>),
    /// Destination position, m.
    Destination(Vector2<f64>),
    /// Eavesdropper positions, m (one or more).
    Eavesdroppers(Vec<Vector2<f64>>),
    /// A message of this many eavesdropper positions, over [`MAX_EAVESDROPPERS`]: the door
    /// did not keep them (a huge message is counted, not copied), the engine refuses it.
    ///
    /// [`MAX_EAVESDROPPERS`]: crate::model::limits::MAX_EAVESDROPPERS
    EavesdroppersOverLimit(usize),
    /// UAV odometry: position, m, and velocity, m/s.
    Odometry {
        position: Vector2<f64>,
        velocity: Vector2<f64>,
    },
    /// A validated new scenario after the parameter `name` was set.
    ParameterSet {
        name: String,
        scenario: Box<Scenario>,
    },
    /// The replan service was called.
    ReplanRequested,
    /// Time passes (the door ticks at least once per slot).
    Tick,
    /// A requested solve ended.
    SolveFinished {
        id: u64,
        result: Result<Box<PlanOutcome>, SolveError>,
        solve_time_s: f64,
    },
}

/// Why a solve gave no plan (the engine keeps the plan in force and tries again later).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolveError {
    /// The planner found no plan: a subproblem's solver failed, or no start gave a valid plan.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// The planner panicked; `what` is the panic's message.
    #[error("the planner panicked ({what})")]
    Panicked { what: String },
}

/// Everything a solve needs; [`solve`] runs it.
#[derive(Debug, Clone, PartialEq)]
pub struct SolveRequest {
    pub id: u64,
    pub scenario: Scenario,
    pub mission: Mission,
    pub warm: Option<Plan>,
    /// Mission slot index of the plan's slot 1.
    pub first_slot: u32,
    /// The leg of the anytime sequence this solve is.
    pub leg: Leg,
    /// Why: the leg's label.
    pub trigger: String,
}

/// Runs a request (blocking; deterministic). A panic in the planner is caught and returned
/// as an error, so the caller keeps flying the current plan.
pub fn solve(req: &SolveRequest) -> Result<Box<PlanOutcome>, SolveError> {
    solve_observed(req, &Silent)
}

/// As [`solve`], watched by `obs`, which may stop it ([`Output::CancelSolve`]).
pub fn solve_observed(
    req: &SolveRequest,
    obs: &dyn Observer,
) -> Result<Box<PlanOutcome>, SolveError> {
    let (s, m) = (&req.scenario, &req.mission);
    let run = || match req.leg.kind {
        LegKind::Quick => plan_mission_capped(s, m, leg::QUICK_COARSE_ITERATIONS, 0, obs),
        LegKind::Coarse => {
            plan_mission_capped(s, m, s.max_iterations, leg::COARSE_LEG_FINE_ITERATIONS, obs)
        }
        LegKind::Cold | LegKind::Warm { .. } => {
            plan_mission_observed(s, m, Design::Proposed, req.warm.as_ref(), obs)
        }
    };
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)) {
        Ok(result) => result.map(Box::new).map_err(SolveError::from),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown cause".into());
            Err(SolveError::Panicked { what })
        }
    }
}

/// A plan being flown: slots `first_slot..first_slot + plan.slots()` of the mission.
#[derive(Debug, Clone, PartialEq)]
pub struct ActivePlan {
    pub plan_id: u32,
    pub first_slot: u32,
    pub plan: Plan,
    pub evaluation: Evaluation,
    pub scenario: Scenario,
    pub iterations: u32,
    pub solve_time_s: f64,
    pub trigger: String,
    pub status: String,
    /// The leg that made it (`None` for the fallback).
    pub leg: Option<Leg>,
}

/// One slot's setpoint.
#[derive(Debug, Clone, PartialEq)]
pub struct Setpoint {
    pub plan_id: u32,
    /// Mission slot index (1-based).
    pub slot: u32,
    /// Start of the slot, mission clock, s.
    pub stamp_s: f64,
    pub position_m: Vector2<f64>,
    pub altitude_m: f64,
    pub velocity_mps: Vector2<f64>,
    pub acceleration_mps2: Vector2<f64>,
    pub source_power_w: f64,
    pub relay_power_w: f64,
    pub receive_fraction: f64,
}

/// Severity of a log line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    Info,
    Warn,
    Error,
}

/// Health figures for `/diagnostics`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Diagnostics {
    pub solver_status: String,
    pub last_solve_time_s: f64,
    pub see_bits_per_joule: f64,
    pub inputs_rejected: u64,
    /// The newest rejection: the input, why, and the mission-clock time (s).
    pub last_rejection: Option<Rejection>,
    pub plans_published: u32,
    pub mission_complete: bool,
    /// Another plan is on its way (an anytime leg, a replan, a plan waiting for its slot).
    pub refining: bool,
    /// The mission flown so far: the engine's ledger itself (every setpoint sent, across plans).
    pub flown: Ledger,
}

/// An input the engine refused.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rejection {
    /// Which input (`source`, `eavesdroppers`, `odometry`, ...).
    pub input: String,
    /// Why, naming the value and the limit.
    pub reason: String,
    /// When, on the mission clock (s).
    pub at_s: f64,
}

/// What the engine asks the door to do.
#[derive(Debug, Clone, PartialEq)]
pub enum Output {
    /// Publish this plan (with the mission start, s, and the mission flown before it).
    Plan {
        plan: Box<ActivePlan>,
        mission_start_s: f64,
        flown: Ledger,
    },
    /// Publish this setpoint.
    Setpoint(Setpoint),
    /// Run this solve and report back with [`Input::SolveFinished`].
    SolveRequested(Box<SolveRequest>),
    /// Stop this solve at its next outer iteration (a newer trigger supersedes it) and
    /// report back as usual; the engine drops its result. A door that runs solves inline
    /// (the replay) has nothing to stop.
    CancelSolve(u64),
    /// The last slot has ended.
    MissionComplete,
    /// Log a line.
    Log(Level, String),
    /// Publish diagnostics.
    Diagnostics(Diagnostics),
}
