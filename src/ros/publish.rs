//! The node's publishers and the engine's outputs written to them.

use super::outputs::{self, OutMessage};
use crate::engine::{Engine, Output};
use crate::msgs::diagnostic_msgs::DiagnosticArray;
use crate::msgs::nav_msgs::Path;
use crate::msgs::visualization_msgs::MarkerArray;
use crate::msgs::{RelayPlan, SlotSetpoint};
use ros2_client::Publisher;

/// One publisher per output topic.
pub(super) struct Outputs {
    pub(super) plan: Publisher<RelayPlan>,
    pub(super) setpoint: Publisher<SlotSetpoint>,
    pub(super) path: Publisher<Path>,
    pub(super) markers: Publisher<MarkerArray>,
    pub(super) diagnostics: Publisher<DiagnosticArray>,
}

/// Writes the messages of engine output `o` (the plan in force's id stamps diagnostics).
pub(super) fn publish(
    out: &Outputs,
    engine: &Engine,
    o: Output,
    frame_id: &str,
    hardware_id: &str,
    now_s: f64,
) {
    let current = engine.current().map_or(0, |c| c.plan_id);
    let by = outputs::Publisher {
        frame_id,
        hardware_id,
    };
    for m in outputs::messages(&o, current, by, now_s) {
        // Publishing is best effort, as before: a failed write is not fatal.
        match m {
            OutMessage::Plan(msg) => drop(out.plan.publish(msg)),
            OutMessage::Setpoint(msg) => drop(out.setpoint.publish(msg)),
            OutMessage::Path(msg) => drop(out.path.publish(msg)),
            OutMessage::Markers(msg) => drop(out.markers.publish(msg)),
            OutMessage::Diagnostics(msg) => drop(out.diagnostics.publish(msg)),
        }
    }
}
