//! Our interfaces, `relay_planner/msg/SlotSetpoint` and `relay_planner/msg/RelayPlan`.
//!
//! `msg/*.msg` is the single source of truth: the texts are included from there and
//! `tests/msgs/` checks these structs against them field for field.

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;
use super::geometry_msgs::{Point, Vector3};
use super::std_msgs::Header;

/// `msg/SlotSetpoint.msg`.
pub const SLOT_SETPOINT_DEFINITION: &str = include_str!("../../msg/SlotSetpoint.msg");

/// `msg/RelayPlan.msg`.
pub const RELAY_PLAN_DEFINITION: &str = include_str!("../../msg/RelayPlan.msg");

/// `relay_planner/msg/SlotSetpoint`: the setpoint of one slot, published at its start.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct SlotSetpoint {
    /// stamp: start of the slot (mission clock); frame_id: the planning frame.
    pub header: Header,
    /// Plan this setpoint belongs to.
    pub plan_id: u32,
    /// 1-based slot index in the mission.
    pub slot: u32,
    /// Waypoint at the end of the slot, m; z = flight altitude.
    pub position: Point,
    /// Velocity at the end of the slot, m/s.
    pub velocity: Vector3,
    /// Acceleration applied during the slot, m/s^2.
    pub acceleration: Vector3,
    /// Source transmit power during the slot, W.
    pub source_power_w: f64,
    /// Relay transmit power during the slot, W.
    pub relay_power_w: f64,
    /// Share of the slot spent receiving from the source (lambda).
    pub receive_fraction: f64,
}

/// `relay_planner/msg/RelayPlan`: trajectory, powers and schedule for the remaining slots.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Default)]
pub struct RelayPlan {
    /// stamp: when the plan was published; frame_id: the planning frame.
    pub header: Header,
    /// Increases with every plan published by the node.
    pub plan_id: u32,
    /// Start of slot 1 of the mission.
    pub mission_start: Time,
    /// Slot length, s.
    pub slot_s: f64,
    /// Mission slot index of `slots[0]` (1-based).
    pub first_slot: u32,
    /// One setpoint per remaining slot.
    pub slots: Vec<SlotSetpoint>,
    /// Secrecy energy efficiency of the planned slots, bit/J.
    pub see_bits_per_joule: f64,
    /// Secrecy bits the planned slots deliver, bit.
    pub secrecy_bits: f64,
    /// Propulsion energy of the planned slots, J.
    pub energy_j: f64,
    /// Secure bits held by the relay before `first_slot`, bit.
    pub buffered_bits_at_start: f64,
    /// Outer iterations of Algorithm 1 on the mission's slots (for a plan first climbed on a
    /// coarser slot grid, those of its finish on the mission's slots).
    pub iterations: u32,
    /// Wall time of the solve, s.
    pub solve_time_s: f64,
    /// Why this plan was made (e.g. "startup", "service").
    pub trigger: String,
    /// "ok", or why the plan is kept.
    pub status: String,
    /// Slots flown before `first_slot` (every setpoint sent, across plans).
    pub flown_slots: u32,
    /// Secrecy bits the flown slots delivered, bit.
    pub flown_secrecy_bits: f64,
    /// Propulsion energy of the flown slots, J.
    pub flown_energy_j: f64,
    /// Secrecy energy efficiency of the flown slots, bit/J.
    pub flown_see_bits_per_joule: f64,
    /// Mean source power over the flown slots, W.
    pub flown_mean_source_power_w: f64,
    /// Mean relay power over the flown slots, W.
    pub flown_mean_relay_power_w: f64,
}

ros_message!(
    SlotSetpoint,
    "relay_planner/msg/SlotSetpoint",
    SLOT_SETPOINT_DEFINITION
);
ros_message!(
    RelayPlan,
    "relay_planner/msg/RelayPlan",
    RELAY_PLAN_DEFINITION
);
