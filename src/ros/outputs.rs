//! Engine outputs to ROS messages: the one conversion both doors (the live node and the bag
//! replay) publish through.

use crate::engine::Output;
use crate::msgs::builtin_interfaces::Time;
use crate::msgs::diagnostic_msgs::{DiagnosticArray, DiagnosticStatus, KeyValue};
use crate::msgs::geometry_msgs::{Point, Vector3};
use crate::msgs::nav_msgs::Path;
use crate::msgs::std_msgs::Header;
use crate::msgs::visualization_msgs::MarkerArray;
use crate::msgs::{plan_message, PlanMeta, RelayPlan, SlotSetpoint};

use super::markers;
use super::names;

/// One message the node publishes.
#[derive(Debug, Clone, PartialEq)]
pub enum OutMessage {
    Plan(RelayPlan),
    Setpoint(SlotSetpoint),
    Path(Path),
    Markers(MarkerArray),
    Diagnostics(DiagnosticArray),
}

impl OutMessage {
    /// The topic it is published on, as resolved in the root namespace (bags).
    pub fn topic(&self) -> &'static str {
        match self {
            OutMessage::Plan(_) => names::PLAN_IN_ROOT,
            OutMessage::Setpoint(_) => names::SETPOINT_IN_ROOT,
            OutMessage::Path(_) => names::PATH_IN_ROOT,
            OutMessage::Markers(_) => names::MARKERS_IN_ROOT,
            OutMessage::Diagnostics(_) => names::DIAGNOSTICS,
        }
    }
}

/// Who publishes: the frame of every header and the diagnostics' `hardware_id`.
#[derive(Debug, Clone, Copy)]
pub struct Publisher<'a> {
    pub frame_id: &'a str,
    /// The node's fully qualified name, so a fleet's diagnostics tell their planners apart.
    pub hardware_id: &'a str,
}

/// The messages of one engine output at `now_s` (empty for solve requests, logs and the
/// mission-complete event); `current_plan_id` is the engine's plan in force (0: none).
pub fn messages(
    o: &Output,
    current_plan_id: u32,
    by: Publisher<'_>,
    now_s: f64,
) -> Vec<OutMessage> {
    let frame_id = by.frame_id;
    let stamp = Time::from_secs_f64(now_s);
    let header = Header {
        stamp,
        frame_id: frame_id.to_string(),
    };
    match o {
        Output::Plan {
            plan,
            mission_start_s,
            flown,
        } => {
            let meta = PlanMeta {
                plan_id: plan.plan_id,
                first_slot: plan.first_slot,
                stamp,
                frame_id,
                mission_start: Time::from_secs_f64(*mission_start_s),
                slot_s: plan.scenario.slot_s,
                altitude_m: plan.scenario.altitude_m,
                iterations: plan.iterations,
                solve_time_s: plan.solve_time_s,
                trigger: &plan.trigger,
                status: &plan.status,
                flown: *flown,
            };
            vec![
                OutMessage::Plan(plan_message(&plan.plan, &plan.evaluation, &meta)),
                OutMessage::Path(markers::path(plan, &header)),
                OutMessage::Markers(markers::markers(plan, &header)),
            ]
        }
        Output::Setpoint(sp) => vec![OutMessage::Setpoint(SlotSetpoint {
            header: Header {
                stamp: Time::from_secs_f64(sp.stamp_s),
                frame_id: frame_id.to_string(),
            },
            plan_id: sp.plan_id,
            slot: sp.slot,
            position: Point {
                x: sp.position_m.x,
                y: sp.position_m.y,
                z: sp.altitude_m,
            },
            velocity: Vector3 {
                x: sp.velocity_mps.x,
                y: sp.velocity_mps.y,
                z: 0.0,
            },
            acceleration: Vector3 {
                x: sp.acceleration_mps2.x,
                y: sp.acceleration_mps2.y,
                z: 0.0,
            },
            source_power_w: sp.source_power_w,
            relay_power_w: sp.relay_power_w,
            receive_fraction: sp.receive_fraction,
        })],
        Output::Diagnostics(d) => {
            let level = if d.solver_status == "ok" || d.solver_status == "starting" {
                DiagnosticStatus::OK
            } else {
                DiagnosticStatus::WARN
            };
            let kv = |k: &str, v: String| KeyValue {
                key: k.to_string(),
                value: v,
            };
            let mut values = vec![
                kv("last_solve_time_s", format!("{:.3}", d.last_solve_time_s)),
                kv("see_bits_per_joule", format!("{:.1}", d.see_bits_per_joule)),
                kv("inputs_rejected", d.inputs_rejected.to_string()),
                kv("plans_published", d.plans_published.to_string()),
                kv("mission_complete", d.mission_complete.to_string()),
                kv("refining", d.refining.to_string()),
                kv("current_plan_id", current_plan_id.to_string()),
            ];
            let f = &d.flown;
            values.extend([
                kv("flown_slots", f.slots.to_string()),
                kv("flown_secrecy_bits", format!("{:.1}", f.secrecy_bits)),
                kv("flown_energy_j", format!("{:.3}", f.propulsion_j)),
                kv(
                    "flown_see_bits_per_joule",
                    format!("{:.1}", f.see_bits_per_joule()),
                ),
                kv(
                    "flown_mean_source_power_w",
                    format!("{:.6e}", f.mean_source_power_w()),
                ),
                kv(
                    "flown_mean_relay_power_w",
                    format!("{:.6e}", f.mean_relay_power_w()),
                ),
            ]);
            if let Some(r) = &d.last_rejection {
                values.push(kv("last_rejected_input", r.input.clone()));
                values.push(kv("last_rejected_reason", r.reason.clone()));
                values.push(kv("last_rejected_at_s", format!("{:.3}", r.at_s)));
            }
            let status = DiagnosticStatus {
                level,
                name: "relay_planner: planner".into(),
                message: d.solver_status.clone(),
                hardware_id: by.hardware_id.to_string(),
                values,
            };
            vec![OutMessage::Diagnostics(DiagnosticArray {
                header,
                status: vec![status],
            })]
        }
        Output::SolveRequested(_)
        | Output::CancelSolve(_)
        | Output::Log(..)
        | Output::MissionComplete => Vec::new(),
    }
}
