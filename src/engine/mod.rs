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

mod clock;
mod dispatch;
pub mod fallback;
mod ledger;
pub mod leg;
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
    Level, Output, Rejection, Setpoint, SolveRequest, MISSION_PARAMETERS, NODE_PARAMETERS,
};

use crate::model::validate::validate_with;
use crate::model::{evaluate, Plan, Scenario};
use crate::planner::{Mission, PlanOutcome};

/// A lead is this many times a leg's expected solve time.
const LEAD_MARGIN: f64 = 1.5;
/// Longest lead, slots.
const MAX_LEAD_SLOTS: u32 = 1000;
/// Most slots a cold leg's anchor moves later to find a coarse grid.
const MAX_ANCHOR_SHIFT: u32 = 4;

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

    /// The first leg of a sequence for `reason` (`cold`: no plan to warm-start from), asked
    /// for with `window_s` left before the next slot boundary.
    fn first_leg(&self, reason: String, cold: bool, window_s: f64) -> Leg {
        let s = &self.wanted;
        if self.instant_solves {
            return Leg::first(reason, cold, false, s.replan_max_iterations, u32::MAX);
        }
        // Outer iterations that fit before the next slot boundary, with the lead's margin, at
        // the pace a first leg is timed on (before any solve has reported, the cap alone).
        let pace_s = if cold {
            self.pace_s
        } else {
            self.first_leg_pace()
        };
        let per_iteration_s = LEAD_MARGIN * pace_s;
        let fits = if per_iteration_s > 0.0 {
            (window_s.clamp(0.0, s.slot_s) / per_iteration_s)
                .floor()
                .min(f64::from(u32::MAX)) as u32
        } else {
            u32::MAX
        };
        Leg::first(reason, cold, s.anytime, s.replan_max_iterations, fits)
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

    /// The state at the end of mission slot `k` under the current plan (k >= first - 1).
    fn state_after(&self, k: u32) -> Option<(Vector2<f64>, Vector2<f64>, f64)> {
        let cur = self.current.as_ref()?;
        let i = k.checked_sub(cur.first_slot - 1)? as usize;
        let q = *cur.plan.position_m.get(i)?;
        let v = *cur.plan.velocity_mps.get(i)?;
        let buffer = if i == 0 {
            cur.plan.initial_buffer_bits
        } else {
            cur.evaluation.slots.get(i - 1)?.buffer_bits
        };
        Some((q, v, buffer))
    }

    /// Slots from a request to the slot its plan takes over at, when `left_s` of the current
    /// slot remain: the fewest that leave 1.5 times the leg's expected solve time at its pace
    /// (times the late factor) before the plan's first slot, at least one. The plan starts
    /// at a slot boundary, so a trigger late in a slot may need one slot more than one early
    /// in it.
    fn lead_slots(&self, leg: &Leg, left_s: f64) -> u32 {
        // A refitted first leg is timed on its own late solve: no factor on top.
        let late = if self.refits(leg) {
            1
        } else {
            self.late_factor
        };
        let pace_s = if leg.is_first_warm() {
            self.first_leg_pace()
        } else {
            self.pace_s
        };
        let expected_s = pace_s * leg.expected_iterations() * f64::from(late);
        let beyond_s = LEAD_MARGIN * expected_s - left_s.clamp(0.0, self.wanted.slot_s);
        let slots = 1.0 + (beyond_s / self.wanted.slot_s).ceil().max(0.0);
        if slots.is_finite() {
            (slots as u32).clamp(1, MAX_LEAD_SLOTS)
        } else {
            MAX_LEAD_SLOTS
        }
    }

    /// Whether `leg` is a first warm leg of an anytime sequence: its cap is what fits before
    /// the next slot boundary at the measured pace, sized afresh when it is asked for again
    /// after its plan came late, and its lead has no late factor (a single replan keeps its
    /// cap of `replan_max_iterations` and waits for a longer lead).
    fn refits(&self, leg: &Leg) -> bool {
        self.wanted.anytime && leg.is_first_warm()
    }

    /// The pace a trigger's first warm leg is timed on: the slower of the last solve's and
    /// the last first leg's.
    fn first_leg_pace(&self) -> f64 {
        self.pace_s.max(self.first_leg_pace_s)
    }

    /// The anchor at or up to [`MAX_ANCHOR_SHIFT`] slots after `k` that leaves a remainder
    /// with the coarsest multilevel grid (the first such), so a cold plan gets its coarse
    /// start: a 3 s grid where a 5 s one is four slots later was measured to end 1 % lower.
    fn coarse_anchor(&self, k: u32) -> u32 {
        let factor = |k: u32| {
            let left = self.mission_slots.saturating_sub(k) as usize;
            crate::planner::coarse_factor(&self.wanted, left).unwrap_or(0)
        };
        let last = (k + MAX_ANCHOR_SHIFT).min(self.mission_slots.saturating_sub(2).max(k));
        let best = (k..=last).map(factor).max().unwrap_or(0);
        (k..=last).find(|&j| factor(j) == best).unwrap_or(k)
    }

    /// Source and relay energy, J, of the flown slots and of the current plan's slots up to
    /// mission slot `k`.
    fn committed_energy_j(&self, k: u32) -> (f64, f64) {
        let (mut source_j, mut relay_j) = (self.diag.flown.source_j, self.diag.flown.relay_j);
        if let Some(cur) = &self.current {
            let dt = cur.scenario.slot_s;
            for slot in self.last_setpoint_slot + 1..=k {
                let Some(i) = slot.checked_sub(cur.first_slot).map(|i| i as usize) else {
                    continue;
                };
                source_j += cur.plan.source_power_w.get(i).copied().unwrap_or(0.0) * dt;
                relay_j += cur.plan.relay_power_w.get(i).copied().unwrap_or(0.0) * dt;
            }
        }
        (source_j, relay_j)
    }

    /// The current plan's slots after mission slot `k`, as a plan of its own.
    fn remainder_after(&self, k: u32) -> Option<Plan> {
        let cur = self.current.as_ref()?;
        let i = k.checked_sub(cur.first_slot - 1)? as usize;
        let p = &cur.plan;
        if i >= p.slots() {
            return None;
        }
        let (_, _, buffer) = self.state_after(k)?;
        Some(p.tail(i, buffer))
    }

    fn new_mission(&mut self, now_s: f64, out: &mut Vec<Output>) {
        if self.in_flight.is_some() {
            out.push(Output::Log(
                Level::Warn,
                "new mission refused: a solve is in flight".into(),
            ));
            return;
        }
        let here = self
            .odometry
            .map(|(p, _)| p)
            .or_else(|| {
                self.current
                    .as_ref()
                    .and_then(|c| c.plan.position_m.last().copied())
            })
            .unwrap_or(self.wanted.start_xy_m);
        let mut s = self.wanted.clone();
        s.start_xy_m = here;
        if let Err(e) = crate::params::validate_scenario(&s) {
            out.push(Output::Log(
                Level::Error,
                format!("new mission refused: {e}"),
            ));
            return;
        }
        self.wanted = s.clone();
        self.mission_slots = s.slots() as u32;
        self.mission_start_s = None;
        self.current = None;
        self.staged = None;
        self.complete = false;
        self.diag.mission_complete = false;
        self.last_setpoint_slot = 0;
        self.clock_back_logged = None;
        self.final_velocity = None;
        self.diag.flown = Ledger::default();
        self.pending_trigger = None;
        self.next_leg = None;
        let mission = Mission::from_scenario(&s);
        let leg = self.first_leg("service: new mission".into(), true, self.wanted.slot_s);
        let req = self.request(now_s, s, mission, None, 1, leg);
        out.push(Output::SolveRequested(req));
    }

    fn solve_finished(
        &mut self,
        now_s: f64,
        id: u64,
        result: Result<Box<PlanOutcome>, String>,
        solve_time_s: f64,
        out: &mut Vec<Output>,
    ) {
        let Some(req) = self.in_flight.take_if(|r| r.id == id) else {
            out.push(Output::Log(
                Level::Warn,
                format!("solve {id} finished but is not the one in flight; ignored"),
            ));
            return;
        };
        self.diag.last_solve_time_s = solve_time_s;
        if self.cancelled.take() == Some(id) {
            self.next_leg = None;
            return;
        }
        let fallback_waits = self.staged.as_ref().is_some_and(|st| st.leg.is_none());
        if fallback_waits || self.current.as_ref().map(|c| c.plan_id) != self.in_flight_basis {
            out.push(Output::Log(
                Level::Info,
                format!(
                    "plan for '{}' dropped: the fallback replaced the plan it started from",
                    req.trigger
                ),
            ));
            return;
        }
        // The pace for the next leads: time per outer iteration on the mission's grid (a
        // multilevel plan's work counts in such iterations).
        let iterations = result
            .as_ref()
            .map_or(1.0, |o| o.equivalent_iterations.max(1.0));
        self.pace_s = solve_time_s / iterations;
        if req.leg.is_first_warm() {
            self.first_leg_pace_s = self.pace_s;
        }
        let outcome = match result {
            Ok(o) => o,
            Err(e) => {
                self.diag.solver_status = format!("failed: {e}");
                out.push(Output::Log(
                    Level::Error,
                    format!(
                        "plan for '{}' failed: {e}; keeping the current plan",
                        req.trigger
                    ),
                ));
                self.retry_later();
                return;
            }
        };
        let mut violations =
            validate_with(&req.scenario, &outcome.plan, req.mission.final_velocity_mps);
        // A solve for limits since lowered is not flown either.
        violations.extend(fallback::limit_breaches(&self.wanted, &outcome.plan));
        if !violations.is_empty() {
            self.diag.solver_status = "rejected: plan failed validation".into();
            let list: Vec<String> = violations.iter().take(5).map(|v| v.to_string()).collect();
            out.push(Output::Log(
                Level::Error,
                format!(
                    "plan for '{}' failed validation ({}); keeping the current plan",
                    req.trigger,
                    list.join("; ")
                ),
            ));
            self.retry_later();
            return;
        }
        self.diag.solver_status = "ok".into();
        // The sequence goes on unless this leg gained too little over the plan it started
        // from (`Leg::next`).
        let first = outcome.start_see_bits_per_joule;
        let last = outcome.evaluation.see_bits_per_joule;
        let gain = (last - first) / first.abs().max(1e-300);
        let gain = if gain.is_finite() {
            gain
        } else {
            f64::INFINITY
        };
        self.next_leg = if self.wanted.anytime {
            req.leg.next(
                outcome.converged,
                outcome.equivalent_iterations,
                gain,
                self.wanted.replan_max_iterations,
            )
        } else {
            None
        };
        let active = ActivePlan {
            plan_id: self.next_plan_id,
            first_slot: req.first_slot,
            evaluation: evaluate(&req.scenario, &outcome.plan),
            plan: outcome.plan.clone(),
            scenario: req.scenario.clone(),
            iterations: outcome.iterations,
            solve_time_s,
            trigger: req.trigger.clone(),
            status: "ok".into(),
            leg: Some(req.leg.clone()),
        };
        self.next_plan_id += 1;
        if self.mission_start_s.is_none() {
            // The start-up plan: the mission clock starts now.
            self.mission_start_s = Some(now_s);
            self.final_velocity = outcome.plan.velocity_mps.last().copied();
            self.publish(active, out);
        } else {
            self.staged_in_time = self.slot_at(now_s).is_some_and(|k| k < active.first_slot);
            self.staged = Some(active);
        }
    }

    /// After a failed or refused solve, what has no plan to go on with is tried again
    /// after the minimum interval: the start-up plan (a parameter set may have lowered a
    /// limit under it), and a replan while the fallback flies (its slowing down may have made
    /// the new limits reachable).
    fn retry_later(&mut self) {
        self.next_leg = None;
        if self.complete {
            return;
        }
        let why = if self.mission_start_s.is_none() {
            "startup (retry)"
        } else if self.current.as_ref().is_some_and(|c| c.leg.is_none()) {
            "retry after the fallback"
        } else {
            return;
        };
        self.pending_trigger.get_or_insert_with(|| (why.into(), 0));
    }

    fn publish(&mut self, active: ActivePlan, out: &mut Vec<Output>) {
        self.diag.see_bits_per_joule = active.evaluation.see_bits_per_joule;
        self.diag.plans_published += 1;
        out.push(Output::Log(
            Level::Info,
            format!(
                "plan {} ({}): slots {}..{}, SEE {:.3} kbit/J, {} iterations, {:.2} s",
                active.plan_id,
                active.trigger,
                active.first_slot,
                active.first_slot as usize + active.plan.slots() - 1,
                active.evaluation.see_bits_per_joule / 1e3,
                active.iterations,
                active.solve_time_s
            ),
        ));
        out.push(Output::Plan {
            plan: Box::new(active.clone()),
            mission_start_s: self.mission_start_s.unwrap_or(0.0),
            flown: self.diag.flown,
        });
        self.current = Some(active);
        out.push(Output::Diagnostics(self.diagnostics()));
    }
}
