//! The replanning engine: a pure, deterministic state machine from inputs to outputs.
//!
//! It never runs the solver itself: it emits [`Output::SolveRequested`] and later accepts
//! [`Input::SolveFinished`]; the door (ROS node, bag replay) decides where the solve runs.
//! Time is the mission clock in seconds (ROS time), passed with every input.
//!
//! - The first plan is requested at [`Engine::start`]; slot 1 starts when it is ready, so
//!   every slot flown is a planned one. With `anytime` (the default) it is a quick plan, and
//!   better ones follow in legs ([`leg`]), each taking over at a slot boundary.
//! - Moved inputs (a ground node or eavesdropper by more than `replan_threshold_m`), a
//!   planning-parameter change or the replan service ask for a replan from the end of the
//!   current slot over the remaining slots, to the same final point and final velocity,
//!   carrying the relay buffer. At most one solve is in flight; later inputs coalesce into
//!   one pending request; requests are at least `min_replan_interval_s` apart.
//! - A finished replan takes over at the next slot boundary if it starts there; a late,
//!   failed or invalid one is dropped and the current plan kept.
//! - A parameter set that leaves the plan in force above a lowered limit puts the safe
//!   [`fallback`] in its place from the next slot boundary, then replans from it.
//! - After the last slot the mission is complete and no setpoint is sent; the replan service
//!   then starts a new mission of `horizon_s` from where the UAV is.
//!
//! Files: `mod.rs` the [`Engine`] struct, its construction and accessors; `types.rs` the
//! public types and [`solve`]; `dispatch.rs` [`Engine::handle`] and the slot ticks;
//! `triggers.rs` what asks for a replan, and the request; `solves.rs` what a finished solve
//! becomes and the next leg's pace, lead and anchor; [`leg`] the anytime legs; [`fallback`]
//! the safe plan; `ledger.rs` the flown mission's account; `clock.rs` slot arithmetic;
//! `throttle.rs` throttled log lines; [`state`] the mission state a door saves.

mod clock;
mod dispatch;
pub mod fallback;
mod ledger;
pub mod leg;
mod solves;
pub mod state;
mod throttle;
mod triggers;
mod types;

use std::collections::BTreeMap;

use nalgebra::Vector2;

pub use ledger::{remaining_average_w, Ledger};
pub use leg::{Leg, LegKind};
pub use types::{
    mission_parameter_refusal, solve, solve_observed, ActivePlan, Diagnostics, EngineConfig, Input,
    Level, Output, Rejection, Setpoint, SolveError, SolveRequest, MISSION_PARAMETERS,
    NODE_PARAMETERS,
};

use crate::model::Scenario;

/// The replanning state machine.
#[derive(Debug, Clone)]
pub struct Engine {
    config: EngineConfig,
    /// Per input: the log lines of its refusals.
    rejection_logs: BTreeMap<String, throttle::Throttle>,
    /// The log lines of slots missed by the ticks.
    missed_slot_log: throttle::Throttle,
    /// The door's clock at the last input, s: how far it moved when slots are missed, and
    /// whether it went back.
    clock_s: Option<f64>,
    /// The last slot whose setpoint was out when a clock gone back was last logged: one
    /// line per hold, however often the clock goes back again before the next setpoint.
    clock_back_logged: Option<u32>,
    /// Whether the staged plan arrived before its first slot began (else it came late).
    staged_in_time: bool,
    /// Scenario to plan with next (latest parameters and positions).
    wanted: Scenario,
    mission_start_s: Option<f64>,
    mission_slots: u32,
    current: Option<ActivePlan>,
    staged: Option<ActivePlan>,
    in_flight: Option<Box<SolveRequest>>,
    /// Why the next replan is wanted: the newest reason, and how many came before it.
    pending_trigger: Option<(String, u32)>,
    last_request_s: f64,
    last_setpoint_slot: u32,
    odometry: Option<(Vector2<f64>, Vector2<f64>)>,
    next_id: u64,
    next_plan_id: u32,
    complete: bool,
    diag: Diagnostics,
    /// Final velocity of the mission (v[N] of its first plan), for replans.
    final_velocity: Option<Vector2<f64>>,
    /// The next leg of the anytime sequence in progress, asked for once the plan in force
    /// (or waiting) takes over.
    next_leg: Option<Leg>,
    /// Seconds of solving per outer iteration on the mission's grid, from the last solve.
    pace_s: f64,
    /// The same from the last solve of a trigger's first warm leg. It starts from a plan made
    /// for the old positions and has run slower than the legs after it (node, T = 300 s:
    /// 0.15-0.25 s per iteration against 0.10-0.18), so a first leg timed on the last
    /// leg's pace came late.
    first_leg_pace_s: f64,
    /// Factor on the lead after late plans: doubled by each, reset by one on time.
    late_factor: u32,
    /// The plan in force when the solve in flight was asked for: its plan starts from that
    /// plan's state, so it is stale once another (the fallback) has taken over.
    in_flight_basis: Option<u32>,
    /// The solve in flight asked to stop (its result is dropped).
    cancelled: Option<u64>,
    /// Solves take no time (the replay runs them inline at the time they are asked for).
    instant_solves: bool,
}

impl Engine {
    /// A new engine for `scenario` (already validated).
    pub fn new(scenario: Scenario, config: EngineConfig) -> Self {
        Engine {
            config,
            mission_slots: scenario.slots() as u32,
            wanted: scenario,
            mission_start_s: None,
            current: None,
            staged: None,
            in_flight: None,
            pending_trigger: None,
            last_request_s: f64::NEG_INFINITY,
            last_setpoint_slot: 0,
            odometry: None,
            rejection_logs: BTreeMap::new(),
            missed_slot_log: throttle::Throttle::default(),
            clock_s: None,
            clock_back_logged: None,
            staged_in_time: false,
            next_id: 1,
            next_plan_id: 1,
            complete: false,
            diag: Diagnostics {
                solver_status: "starting".into(),
                ..Diagnostics::default()
            },
            final_velocity: None,
            next_leg: None,
            pace_s: 0.0,
            first_leg_pace_s: 0.0,
            late_factor: 1,
            in_flight_basis: None,
            cancelled: None,
            instant_solves: false,
        }
    }

    /// The engine for a door whose solves take no time (the replay runs them inline): the
    /// first leg of a sequence is then a whole plan (cold and converged at start-up, warm
    /// with `replan_max_iterations` after a trigger), as if on an infinitely fast machine,
    /// since a quick first plan would only cost SEE there.
    pub fn with_instant_solves(mut self) -> Self {
        self.instant_solves = true;
        self
    }

    /// The mission flown so far (every setpoint sent, across plans).
    pub fn flown(&self) -> &Ledger {
        &self.diag.flown
    }

    /// The plan being flown.
    pub fn current(&self) -> Option<&ActivePlan> {
        self.current.as_ref()
    }

    /// The scenario the next plan will use.
    pub fn scenario(&self) -> &Scenario {
        &self.wanted
    }

    /// Replanning settings.
    pub fn config(&self) -> &EngineConfig {
        &self.config
    }

    /// Replaces the replanning settings.
    pub fn set_config(&mut self, config: EngineConfig) {
        self.config = config;
    }

    /// Mission start, s, once the first plan is ready.
    pub fn mission_start_s(&self) -> Option<f64> {
        self.mission_start_s
    }

    /// Whether the mission's last slot has ended.
    pub fn is_complete(&self) -> bool {
        self.complete
    }

    /// Whether a replan is wanted and not yet requested (queued behind a solve in flight, a
    /// plan waiting for its slot, or the minimum interval).
    pub fn replan_wanted(&self) -> bool {
        self.pending_trigger.is_some()
    }

    /// Health figures.
    pub fn diagnostics(&self) -> Diagnostics {
        Diagnostics {
            refining: self.refining(),
            ..self.diag.clone()
        }
    }

    /// Whether another plan is on its way: a leg still to ask for, a solve in flight or a
    /// plan waiting for its slot.
    pub fn refining(&self) -> bool {
        self.next_leg.is_some() || self.in_flight.is_some() || self.staged.is_some()
    }

    /// Current mission slot (1-based) at `now_s`, if the mission has started.
    pub fn slot_at(&self, now_s: f64) -> Option<u32> {
        Some(clock::slot_number(
            self.mission_start_s?,
            now_s,
            self.wanted.slot_s,
        ))
    }

    /// The end of the slot in progress at `now_s`: the first time at which [`Self::slot_at`]
    /// gives the next slot; `None` before the mission starts or where no next slot can be
    /// told (a clock past the last representable slot, or not finite). A door that ticks on
    /// its own clock ticks here: `start + k * slot_s` can round to a hair before it, where a
    /// tick would find the slot it already ticked and the next tick a slot later, one slot
    /// never ticked.
    pub fn next_boundary_s(&self, now_s: f64) -> Option<f64> {
        clock::next_boundary_s(self.mission_start_s?, now_s, self.wanted.slot_s)
    }
}
