//! The mission state a door saves so that a restarted node resumes the same mission: the
//! plan in force, the slots flown and their ledger, and the live parameters and positions
//! (the relay buffer is the plan's, from its evaluation). Pure: the door reads and writes
//! the bytes ([`MissionState::to_json`], [`MissionState::from_json`]).
//!
//! What is not saved is rebuilt: a solve in flight or a plan waiting for its slot is asked
//! for again (the resumed engine wants a replan), odometry comes from the topic again.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::{ActivePlan, Engine, EngineConfig, Ledger, Leg, Level, Output};
use crate::model::validate::validate_with;
use crate::model::{evaluate, Plan, Scenario};
use crate::params::ParamsError;

/// What the first field of a state file says it is.
pub const FORMAT: &str = "relay_planner mission state";
/// The layout this build reads and writes.
pub const VERSION: u32 = 1;

/// Why a state file was refused: one variant per check, naming the values that fail it.
/// The messages of those that find the parts of a state at odds begin "inconsistent: ".
#[derive(Debug, Error)]
pub enum StateError {
    #[error("not a relay_planner mission state")]
    NotAState(#[source] NotAState),
    #[error("state version {found}; this build reads version {VERSION}")]
    Version { found: String },
    #[error("written by node {written_by}, not by this node ({this_node})")]
    OtherNode {
        written_by: String,
        this_node: String,
    },
    #[error(
        "its mission has {name} = {saved}, the parameters here give {here}: a mission \
         parameter cannot change mid-mission (remove the file to start a new mission)"
    )]
    OtherMission {
        name: &'static str,
        saved: String,
        here: String,
    },
    #[error("inconsistent: its scenario")]
    Scenario(#[source] ParamsError),
    #[error(
        "inconsistent: its plan has {plan_slots} slots, its own scenario {scenario_slots} \
         slots of {plan_slot_s} s (the mission's are {slot_s} s)"
    )]
    PlanSlots {
        plan_slots: usize,
        scenario_slots: usize,
        plan_slot_s: f64,
        slot_s: f64,
    },
    #[error(
        "inconsistent: its plan covers slots {first_slot}..{last_slot}, the mission \
         1..{mission_slots}"
    )]
    PlanCoverage {
        first_slot: u32,
        last_slot: usize,
        mission_slots: u32,
    },
    #[error("inconsistent: last slot sent {last_sent} with a plan from slot {first_slot}")]
    LastSent { last_sent: u32, first_slot: u32 },
    /// The saved plan breaks (P1) or a limit of the live scenario (the first few, as text).
    #[error("inconsistent: its plan breaks {}", .violations.join("; "))]
    PlanBreaks { violations: Vec<String> },
    #[error("inconsistent: its ledger {ledger:?} after {last_sent} slots")]
    Ledger { ledger: Ledger, last_sent: u32 },
    #[error(
        "inconsistent: its relay buffer of {bits} bits at slot {first_slot} (at most \
         {most_bits} bits)"
    )]
    RelayBuffer {
        bits: f64,
        first_slot: u32,
        most_bits: f64,
    },
    #[error(
        "inconsistent: its final velocity ({}, {}) m/s, over v_max_mps {v_max_mps}",
        .velocity_mps.x,
        .velocity_mps.y
    )]
    FinalVelocity {
        velocity_mps: Vector2<f64>,
        v_max_mps: f64,
    },
    #[error("inconsistent: plan id {plan_id} with the next plan id {next_plan_id}")]
    PlanIds { plan_id: u32, next_plan_id: u32 },
    #[error(
        "inconsistent: {published} plans published, more than the {next_plan_id} plan ids \
         given"
    )]
    PlansPublished { published: u32, next_plan_id: u32 },
    #[error(
        "inconsistent: its mission starts at {start_s} s, not between 0 and now ({now_s} s): \
         another clock?"
    )]
    MissionStart { start_s: f64, now_s: f64 },
    #[error("inconsistent: slot {last_sent} was sent, but now is slot {now_slot}: another clock?")]
    SentAhead { last_sent: u32, now_slot: u32 },
    #[error("inconsistent: marked complete, but now is slot {now_slot} of {mission_slots}")]
    CompleteEarly { now_slot: u32, mission_slots: u32 },
}

/// Why a text is no mission state at all.
#[derive(Debug, Error)]
pub enum NotAState {
    /// Not JSON, or JSON without a field of the layout.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
    #[error("no \"format\": \"{FORMAT}\"")]
    NoFormat,
}

/// The plan in force, as saved (its evaluation is recomputed on resume).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SavedPlan {
    pub plan_id: u32,
    pub first_slot: u32,
    pub plan: Plan,
    pub scenario: Scenario,
    pub iterations: u32,
    pub solve_time_s: f64,
    pub trigger: String,
    pub status: String,
    /// The safe fallback (no planner leg made it): a replan from it starts cold.
    pub fallback: bool,
}

/// A mission in flight, as a door saves it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MissionState {
    /// [`FORMAT`].
    pub format: String,
    /// [`VERSION`].
    pub version: u32,
    /// Fully qualified name of the node that flies it.
    pub node: String,
    /// Start of slot 1, door clock (ROS time), s.
    pub mission_start_s: f64,
    /// Live parameters and positions (what the next plan is made with).
    pub scenario: Scenario,
    pub plan: SavedPlan,
    /// The last slot whose setpoint was sent.
    pub last_setpoint_slot: u32,
    pub flown: Ledger,
    /// Final velocity of the mission (its first plan's), kept by replans.
    pub final_velocity_mps: Option<Vector2<f64>>,
    pub next_plan_id: u32,
    pub plans_published: u32,
    pub complete: bool,
}

impl MissionState {
    pub fn to_json(&self) -> String {
        // Plain data (numbers, strings, vectors): serialization cannot fail.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Parses a saved state; checks only that it is one, of this version.
    pub fn from_json(text: &str) -> Result<MissionState, StateError> {
        let not_a_state = |e: serde_json::Error| StateError::NotAState(e.into());
        let value: serde_json::Value = serde_json::from_str(text).map_err(not_a_state)?;
        if value.get("format").and_then(|f| f.as_str()) != Some(FORMAT) {
            return Err(StateError::NotAState(NotAState::NoFormat));
        }
        let version = value.get("version");
        if version.and_then(|v| v.as_u64()) != Some(u64::from(VERSION)) {
            return Err(StateError::Version {
                found: version.map_or("missing".into(), |v| v.to_string()),
            });
        }
        serde_json::from_value(value).map_err(not_a_state)
    }
}

impl Engine {
    /// The mission state to save, once the mission has a plan (`node`: the door's fully
    /// qualified node name).
    pub fn mission_state(&self, node: &str) -> Option<MissionState> {
        let cur = self.current.as_ref()?;
        Some(MissionState {
            format: FORMAT.into(),
            version: VERSION,
            node: node.into(),
            mission_start_s: self.mission_start_s?,
            scenario: self.wanted.clone(),
            plan: SavedPlan {
                plan_id: cur.plan_id,
                first_slot: cur.first_slot,
                plan: cur.plan.clone(),
                scenario: cur.scenario.clone(),
                iterations: cur.iterations,
                solve_time_s: cur.solve_time_s,
                trigger: cur.trigger.clone(),
                status: cur.status.clone(),
                fallback: cur.leg.is_none(),
            },
            last_setpoint_slot: self.last_setpoint_slot,
            flown: self.diag.flown,
            final_velocity_mps: self.final_velocity,
            next_plan_id: self.next_plan_id,
            plans_published: self.diag.plans_published,
            complete: self.complete,
        })
    }

    /// The engine of a saved mission, resumed at `now_s` by node `node` started with the
    /// parameters `launch`, and what to publish at once (the plan in force again, logs).
    ///
    /// Refused (by `check`): a state of another node, or of a mission with other `slot_s` or
    /// `horizon_s`; a scenario, plan, ledger or plan id out of its range; a clock that does
    /// not fit the saved one. Otherwise the saved live parameters and positions win over `launch` (those
    /// that differ are logged). The slots that passed while no node ran are counted as
    /// flown under the plan in force (its plan was published whole, and the budgets must hold
    /// whatever the transmitters did), and a replan from the current slot is wanted.
    pub fn resume(
        launch: &Scenario,
        state: MissionState,
        node: &str,
        now_s: f64,
    ) -> Result<(Engine, Vec<Output>), StateError> {
        let now_slot = check(launch, &state, node, now_s)?;
        let s = &state.scenario;
        let p = &state.plan;
        let mission_slots = s.slots() as u32;
        let mut out = Vec::new();
        let differ: Vec<&str> = crate::params::parameters(launch)
            .into_iter()
            .filter(|(name, value)| crate::params::get_parameter(s, name).as_ref() != Some(value))
            .map(|(name, _)| name)
            .collect();
        if !differ.is_empty() {
            out.push(Output::Log(
                Level::Info,
                format!(
                    "the saved mission's values of {} are kept over the parameters given",
                    differ.join(", ")
                ),
            ));
        }
        let mut engine = Engine::new(s.clone(), EngineConfig::from_scenario(s));
        let leg = (!p.fallback).then(|| Leg::first("resumed".into(), false, false, 1, 1));
        // `check` accepts a plan over a limit by validation's tolerance; as a planned one, it
        // is published at the limit (its given boundary velocities kept).
        let plan = p
            .plan
            .clone()
            .with_limits_rounded(&p.scenario, given_final_velocity(p));
        engine.current = Some(ActivePlan {
            plan_id: p.plan_id,
            first_slot: p.first_slot,
            evaluation: evaluate(&p.scenario, &plan),
            plan,
            scenario: p.scenario.clone(),
            iterations: p.iterations,
            solve_time_s: p.solve_time_s,
            trigger: p.trigger.clone(),
            status: p.status.clone(),
            leg,
        });
        engine.mission_start_s = Some(state.mission_start_s);
        engine.last_setpoint_slot = state.last_setpoint_slot;
        engine.diag.flown = state.flown;
        engine.diag.plans_published = state.plans_published;
        engine.diag.solver_status = "resumed".into();
        engine.final_velocity = state.final_velocity_mps;
        engine.next_plan_id = state.next_plan_id;
        engine.complete = state.complete;
        engine.diag.mission_complete = state.complete;

        // The slots that began while no node ran, up to the one before the current.
        let missed_to = now_slot.saturating_sub(1).min(mission_slots);
        let missed_from = engine.last_setpoint_slot + 1;
        for slot in missed_from..=missed_to {
            if let Some(sp) = engine.setpoint(slot) {
                engine.record_flown(&sp);
            }
        }
        if missed_to >= missed_from {
            engine.last_setpoint_slot = missed_to;
            out.push(Output::Log(
                Level::Warn,
                format!(
                    "slots {missed_from}..{missed_to} passed while no node ran: counted as \
                     flown under plan {}",
                    p.plan_id
                ),
            ));
        }
        out.push(Output::Log(
            Level::Info,
            if now_slot > mission_slots {
                format!("resumed the saved mission after its end (slot {mission_slots}): complete")
            } else {
                format!(
                    "resumed the saved mission at slot {now_slot} of {mission_slots} with plan {}",
                    p.plan_id
                )
            },
        ));
        if let Some(cur) = engine.current.clone() {
            out.push(Output::Plan {
                plan: Box::new(cur),
                mission_start_s: state.mission_start_s,
                flown: engine.diag.flown,
            });
        }
        if !engine.complete {
            engine.want_replan("resumed".into());
        }
        out.push(Output::Diagnostics(engine.diagnostics()));
        Ok((engine, out))
    }
}

/// The final velocity a saved plan was made for, if given: the start-up plan ends as it
/// starts (v[N] = v[0]); a replan at the velocity it was made for, which was checked then, so
/// its limits are checked (and rounded) at its other velocities only.
fn given_final_velocity(p: &SavedPlan) -> Option<Vector2<f64>> {
    (p.first_slot > 1)
        .then(|| p.plan.velocity_mps.last().copied())
        .flatten()
}

/// Why `state` cannot be resumed at `now_s` by `node` started with `launch` (see
/// [`Engine::resume`]), or the mission slot now.
fn check(
    launch: &Scenario,
    state: &MissionState,
    node: &str,
    now_s: f64,
) -> Result<u32, StateError> {
    if state.node != node {
        return Err(StateError::OtherNode {
            written_by: state.node.clone(),
            this_node: node.into(),
        });
    }
    let s = &state.scenario;
    for (name, saved, here) in [
        ("slot_s", s.slot_s, launch.slot_s),
        ("horizon_s", s.horizon_s, launch.horizon_s),
    ] {
        if saved != here {
            return Err(StateError::OtherMission {
                name,
                saved: saved.to_string(),
                here: here.to_string(),
            });
        }
    }
    crate::params::validate_scenario(s).map_err(StateError::Scenario)?;
    let p = &state.plan;
    let mission_slots = s.slots() as u32;
    if p.scenario.slot_s != s.slot_s || p.scenario.slots() != p.plan.slots() {
        return Err(StateError::PlanSlots {
            plan_slots: p.plan.slots(),
            scenario_slots: p.scenario.slots(),
            plan_slot_s: p.scenario.slot_s,
            slot_s: s.slot_s,
        });
    }
    let last_slot = (p.first_slot as usize + p.plan.slots()).saturating_sub(1);
    if p.first_slot == 0 || last_slot != mission_slots as usize {
        return Err(StateError::PlanCoverage {
            first_slot: p.first_slot,
            last_slot,
            mission_slots,
        });
    }
    if state.last_setpoint_slot > mission_slots || state.last_setpoint_slot + 1 < p.first_slot {
        return Err(StateError::LastSent {
            last_sent: state.last_setpoint_slot,
            first_slot: p.first_slot,
        });
    }
    let mut violations: Vec<String> = validate_with(&p.scenario, &p.plan, given_final_velocity(p))
        .iter()
        .chain(&super::fallback::limit_breaches(s, &p.plan))
        .map(|v| v.to_string())
        .collect();
    violations.truncate(3);
    if !violations.is_empty() {
        return Err(StateError::PlanBreaks { violations });
    }
    let f = &state.flown;
    let figures = [
        f.flown_s,
        f.secrecy_bits,
        f.propulsion_j,
        f.source_j,
        f.relay_j,
    ];
    let flown_most_s = f64::from(state.last_setpoint_slot) * s.slot_s * (1.0 + 1e-9);
    if figures.iter().any(|x| !x.is_finite() || *x < 0.0)
        || f.slots > state.last_setpoint_slot
        || f.flown_s > flown_most_s
    {
        return Err(StateError::Ledger {
            ledger: *f,
            last_sent: state.last_setpoint_slot,
        });
    }
    // Bits the relay holds at the plan's start: at most what 64 bit/s/Hz (far above any
    // link here) could have brought in over the slots before it.
    let buffer_most = s.bandwidth_hz * f64::from(p.first_slot - 1) * s.slot_s * 64.0;
    let buffer = p.plan.initial_buffer_bits;
    if !(0.0..=buffer_most).contains(&buffer) {
        return Err(StateError::RelayBuffer {
            bits: buffer,
            first_slot: p.first_slot,
            most_bits: buffer_most,
        });
    }
    if let Some(v) = state.final_velocity_mps {
        if !(v.x.is_finite() && v.y.is_finite() && v.norm() <= s.v_max_mps * (1.0 + 1e-9)) {
            return Err(StateError::FinalVelocity {
                velocity_mps: v,
                v_max_mps: s.v_max_mps,
            });
        }
    }
    if p.plan_id == 0 || state.next_plan_id <= p.plan_id || state.next_plan_id == u32::MAX {
        return Err(StateError::PlanIds {
            plan_id: p.plan_id,
            next_plan_id: state.next_plan_id,
        });
    }
    if state.plans_published > state.next_plan_id {
        return Err(StateError::PlansPublished {
            published: state.plans_published,
            next_plan_id: state.next_plan_id,
        });
    }
    let start = state.mission_start_s;
    if !(0.0..=crate::model::limits::MAX_TIME_S).contains(&start) || start > now_s {
        return Err(StateError::MissionStart {
            start_s: start,
            now_s,
        });
    }
    // Slots on the saved mission's clock: what was sent cannot be ahead of now, and a
    // mission marked complete must be over.
    let now_slot = super::clock::slot_number(start, now_s, s.slot_s);
    if state.last_setpoint_slot > now_slot {
        return Err(StateError::SentAhead {
            last_sent: state.last_setpoint_slot,
            now_slot,
        });
    }
    if state.complete && now_slot <= mission_slots {
        return Err(StateError::CompleteEarly {
            now_slot,
            mission_slots,
        });
    }
    Ok(now_slot)
}
