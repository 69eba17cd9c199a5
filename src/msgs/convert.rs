//! From the planner's [`Plan`] to [`RelayPlan`] / [`SlotSetpoint`] messages, and a light
//! consistency check of a received [`RelayPlan`].
//!
//! Index convention ([`crate::model::plan`]): plan slot `i` (0-based, mission slot
//! `n = first_slot + i`) flies from `q[i]` to `q[i + 1]` under `a[i]` with powers and lambda
//! at index `i`. Its setpoint carries the end state `q[i + 1]`, `v[i + 1]` and `a[i]`,
//! stamped at the start of the slot, `mission_start + (n - 1) slot_s`.

use crate::engine::Ledger;
use crate::model::{Evaluation, Plan};

use super::builtin_interfaces::Time;
use super::geometry_msgs::{Point, Vector3};
use super::relay_planner::{RelayPlan, SlotSetpoint};
use super::std_msgs::Header;

/// Largest difference accepted by [`validate_message`] between a setpoint's stamp and the
/// start of its slot, s (other writers may round differently).
const STAMP_TOLERANCE_S: f64 = 1e-6;

/// Everything a [`RelayPlan`] says beside the plan and its evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanMeta<'a> {
    /// Increases with every plan published.
    pub plan_id: u32,
    /// Mission slot index (1-based) of the plan's first slot.
    pub first_slot: u32,
    /// When the plan is published (the plan's header stamp).
    pub stamp: Time,
    /// The planning frame, e.g. `"map"`.
    pub frame_id: &'a str,
    /// Start of mission slot 1.
    pub mission_start: Time,
    /// Slot length, s.
    pub slot_s: f64,
    /// Flight altitude, m (the z of every waypoint).
    pub altitude_m: f64,
    /// Outer iterations of Algorithm 1 on the mission's slots (for a plan first climbed on a
    /// coarser slot grid, those of its finish on the mission's slots).
    pub iterations: u32,
    /// Wall time of the solve, s.
    pub solve_time_s: f64,
    /// Why the plan was made.
    pub trigger: &'a str,
    /// `"ok"`, or why the plan is kept.
    pub status: &'a str,
    /// The mission flown before the plan's first slot.
    pub flown: Ledger,
}

/// Start of mission slot `slot` (1-based): `mission_start + (slot - 1) slot_s`, rounded to
/// the nanosecond and saturating (slot 0 is treated as slot 1).
pub fn slot_start(mission_start: Time, slot: u32, slot_s: f64) -> Time {
    mission_start.add_secs_f64(f64::from(slot.saturating_sub(1)) * slot_s)
}

/// The setpoint of plan slot `index` (0-based; mission slot `first_slot + index`), or `None`
/// if the plan has no such slot (or the slot number would overflow u32).
pub fn slot_setpoint(plan: &Plan, index: usize, meta: &PlanMeta<'_>) -> Option<SlotSetpoint> {
    let slot = meta.first_slot.checked_add(u32::try_from(index).ok()?)?;
    let q = plan.position_m.get(index + 1)?;
    let v = plan.velocity_mps.get(index + 1)?;
    let a = plan.acceleration_mps2.get(index)?;
    Some(SlotSetpoint {
        header: Header::new(
            slot_start(meta.mission_start, slot, meta.slot_s),
            meta.frame_id,
        ),
        plan_id: meta.plan_id,
        slot,
        position: Point {
            x: q.x,
            y: q.y,
            z: meta.altitude_m,
        },
        velocity: Vector3 {
            x: v.x,
            y: v.y,
            z: 0.0,
        },
        acceleration: Vector3 {
            x: a.x,
            y: a.y,
            z: 0.0,
        },
        source_power_w: *plan.source_power_w.get(index)?,
        relay_power_w: *plan.relay_power_w.get(index)?,
        receive_fraction: *plan.receive_fraction.get(index)?,
    })
}

/// The [`RelayPlan`] of a plan: one setpoint per plan slot (a malformed plan gives the slots
/// that all its arrays cover), the figures of `evaluation`, and `meta`.
pub fn plan_message(plan: &Plan, evaluation: &Evaluation, meta: &PlanMeta<'_>) -> RelayPlan {
    let slots = (0..plan.slots())
        .map_while(|i| slot_setpoint(plan, i, meta))
        .collect();
    RelayPlan {
        header: Header::new(meta.stamp, meta.frame_id),
        plan_id: meta.plan_id,
        mission_start: meta.mission_start,
        slot_s: meta.slot_s,
        first_slot: meta.first_slot,
        slots,
        see_bits_per_joule: evaluation.see_bits_per_joule,
        secrecy_bits: evaluation.secrecy_bits,
        energy_j: evaluation.energy_j,
        buffered_bits_at_start: plan.initial_buffer_bits,
        iterations: meta.iterations,
        solve_time_s: meta.solve_time_s,
        trigger: meta.trigger.to_string(),
        status: meta.status.to_string(),
        flown_slots: meta.flown.slots,
        flown_secrecy_bits: meta.flown.secrecy_bits,
        flown_energy_j: meta.flown.propulsion_j,
        flown_see_bits_per_joule: meta.flown.see_bits_per_joule(),
        flown_mean_source_power_w: meta.flown.mean_source_power_w(),
        flown_mean_relay_power_w: meta.flown.mean_relay_power_w(),
    }
}

/// What is inconsistent in a received [`RelayPlan`] (empty: nothing found): slot numbers not
/// consecutive from `first_slot` (>= 1), setpoints of another plan or frame, stamps not at
/// their slot's start, non-finite numbers, negative powers or lambda outside `[0, 1]`.
pub fn validate_message(msg: &RelayPlan) -> Vec<String> {
    let mut problems = Vec::new();
    if msg.first_slot == 0 {
        problems.push("first_slot is 0 (slots are 1-based)".to_string());
    }
    if !(msg.slot_s.is_finite() && msg.slot_s > 0.0) {
        problems.push(format!("slot_s {} is not a positive number", msg.slot_s));
    }
    if !msg.header.stamp.is_normalized() || !msg.mission_start.is_normalized() {
        problems.push("a stamp has nanosec >= 1e9".to_string());
    }
    for (name, value) in [
        ("see_bits_per_joule", msg.see_bits_per_joule),
        ("secrecy_bits", msg.secrecy_bits),
        ("energy_j", msg.energy_j),
        ("buffered_bits_at_start", msg.buffered_bits_at_start),
        ("solve_time_s", msg.solve_time_s),
    ] {
        if !value.is_finite() {
            problems.push(format!("{name} is {value}"));
        }
    }
    for (i, sp) in msg.slots.iter().enumerate() {
        let expected = u32::try_from(i)
            .ok()
            .and_then(|i| msg.first_slot.checked_add(i));
        if Some(sp.slot) != expected {
            problems.push(format!(
                "slots[{i}] is slot {}, expected first_slot + {i}",
                sp.slot
            ));
        }
        if sp.plan_id != msg.plan_id {
            problems.push(format!(
                "slot {} belongs to plan {}, not {}",
                sp.slot, sp.plan_id, msg.plan_id
            ));
        }
        if sp.header.frame_id != msg.header.frame_id {
            problems.push(format!(
                "slot {} is in frame '{}', the plan in '{}'",
                sp.slot, sp.header.frame_id, msg.header.frame_id
            ));
        }
        let start = slot_start(msg.mission_start, sp.slot, msg.slot_s);
        let off_s = (sp.header.stamp.as_nanos() - start.as_nanos()) as f64 * 1e-9;
        if off_s.abs() > STAMP_TOLERANCE_S {
            problems.push(format!(
                "slot {} is stamped {off_s:+.9} s from its start",
                sp.slot
            ));
        }
        let numbers = [
            sp.position.x,
            sp.position.y,
            sp.position.z,
            sp.velocity.x,
            sp.velocity.y,
            sp.velocity.z,
            sp.acceleration.x,
            sp.acceleration.y,
            sp.acceleration.z,
            sp.source_power_w,
            sp.relay_power_w,
            sp.receive_fraction,
        ];
        if numbers.iter().any(|x| !x.is_finite()) {
            problems.push(format!("slot {} has a non-finite number", sp.slot));
        }
        if sp.source_power_w < 0.0 || sp.relay_power_w < 0.0 {
            problems.push(format!("slot {} has a negative power", sp.slot));
        }
        if !(0.0..=1.0).contains(&sp.receive_fraction) {
            problems.push(format!(
                "slot {} has receive_fraction {} outside [0, 1]",
                sp.slot, sp.receive_fraction
            ));
        }
    }
    problems
}
