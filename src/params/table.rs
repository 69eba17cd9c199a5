//! The parameter table: every parameter's name, unit and description, and its value in a
//! scenario.

use nalgebra::Vector2;

use super::ParamValue;
use crate::model::Scenario;

/// One row of the parameter table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParamInfo {
    /// The ROS 2 parameter name (= the [`Scenario`] field name).
    pub name: &'static str,
    /// The unit, empty for dimensionless values.
    pub unit: &'static str,
    /// One line for humans: meaning and constraints.
    pub description: &'static str,
}

const fn info(name: &'static str, unit: &'static str, description: &'static str) -> ParamInfo {
    ParamInfo {
        name,
        unit,
        description,
    }
}

/// Every planner parameter, in [`Scenario`] field order. The value kinds are those of
/// [`parameters`]: Double, DoubleArray `[x, y]` for points, Integer for `max_iterations` and
/// `subslots`, Bool for `multi_start`.
pub const PARAMETERS: &[ParamInfo] = &[
    info(
        "horizon_s",
        "s",
        "mission duration T, a whole number (>= 2) of slots",
    ),
    info("slot_s", "s", "slot length delta_t"),
    info("altitude_m", "m", "flight altitude H"),
    info("bandwidth_hz", "Hz", "channel bandwidth B"),
    info("noise_power_dbm", "dBm", "receiver noise power sigma^2"),
    info("reference_gain_db", "dB", "channel power gain beta0 at 1 m"),
    info(
        "ground_path_loss_constant",
        "",
        "ground S->E path-loss constant K (linear, >= 0)",
    ),
    info(
        "ground_path_loss_exponent",
        "",
        "ground S->E path-loss exponent alpha (> 0)",
    ),
    info(
        "source_power_avg_dbm",
        "dBm",
        "source average power budget P_bar_s",
    ),
    info(
        "relay_power_avg_dbm",
        "dBm",
        "relay average power budget P_bar_r",
    ),
    info("v_max_mps", "m/s", "UAV speed limit V_max"),
    info("a_max_mps2", "m/s^2", "UAV acceleration limit a_max"),
    info(
        "c1",
        "W s^3/m^3",
        "propulsion coefficient c1 (parasitic power)",
    ),
    info("c2", "W m/s", "propulsion coefficient c2 (induced power)"),
    info("gravity_mps2", "m/s^2", "gravity g in the propulsion model"),
    info("start_xy_m", "m", "UAV start point q0 [x, y]"),
    info(
        "final_xy_m",
        "m",
        "UAV final point qF [x, y], within v_max_mps * horizon_s of q0",
    ),
    info("source_xy_m", "m", "source S [x, y]"),
    info("destination_xy_m", "m", "destination D [x, y]"),
    info(
        "eavesdroppers_xy_m",
        "m",
        "eavesdroppers E_k, flat [x1, y1, x2, y2, ...], at least one",
    ),
    info(
        "tolerance",
        "",
        "relative SEE gain below which Algorithm 1 stops (epsilon)",
    ),
    info(
        "max_iterations",
        "",
        "outer-iteration cap of Algorithm 1 (integer >= 1)",
    ),
    info(
        "subslots",
        "",
        "sub-slots per slot (eta) for rounding the schedule (integer >= 1)",
    ),
    info(
        "source_power_peak_dbm",
        "dBm",
        "per-slot source power cap; .inf = no cap",
    ),
    info(
        "relay_power_peak_dbm",
        "dBm",
        "per-slot relay power cap; .inf = no cap",
    ),
    info(
        "multi_start",
        "",
        "try several initial trajectories and keep the best",
    ),
    info(
        "joint_step",
        "",
        "after (P1.1) and (P1.2.2), one joint power-trajectory SCA step instead of (P1.3.2)",
    ),
    info(
        "replan_threshold_m",
        "m",
        "node: a ground node or eavesdropper moving farther than this triggers a replan",
    ),
    info(
        "min_replan_interval_s",
        "s",
        "node: shortest time between two replan requests",
    ),
    info(
        "frame_id",
        "",
        "node: frame of every published position (header.frame_id)",
    ),
    info(
        "replan_max_iterations",
        "",
        "node: outer-iteration cap of a replan (warm-started), bounding replan latency",
    ),
    info(
        "anytime",
        "",
        "node: a quick plan within a slot of start-up and of each replan trigger, then \
         improved plans in legs of 1, 2, 4, ... outer iterations while they gain",
    ),
];

pub(super) fn xy(p: &Vector2<f64>) -> ParamValue {
    ParamValue::DoubleArray(vec![p.x, p.y])
}

pub(super) fn flat_points(points: &[Vector2<f64>]) -> ParamValue {
    ParamValue::DoubleArray(points.iter().flat_map(|p| [p.x, p.y]).collect())
}

/// `None` (no cap) is the Double `+inf`; see the module docs.
fn peak(p: Option<f64>) -> ParamValue {
    ParamValue::Double(p.unwrap_or(f64::INFINITY))
}

/// The current value of parameter `name`, or `None` if the scenario has no such parameter
/// (`use_sim_time` included: it is not part of the scenario).
pub fn get_parameter(s: &Scenario, name: &str) -> Option<ParamValue> {
    use ParamValue::{Bool, Double, Integer};
    Some(match name {
        "horizon_s" => Double(s.horizon_s),
        "slot_s" => Double(s.slot_s),
        "altitude_m" => Double(s.altitude_m),
        "bandwidth_hz" => Double(s.bandwidth_hz),
        "noise_power_dbm" => Double(s.noise_power_dbm),
        "reference_gain_db" => Double(s.reference_gain_db),
        "ground_path_loss_constant" => Double(s.ground_path_loss_constant),
        "ground_path_loss_exponent" => Double(s.ground_path_loss_exponent),
        "source_power_avg_dbm" => Double(s.source_power_avg_dbm),
        "relay_power_avg_dbm" => Double(s.relay_power_avg_dbm),
        "v_max_mps" => Double(s.v_max_mps),
        "a_max_mps2" => Double(s.a_max_mps2),
        "c1" => Double(s.c1),
        "c2" => Double(s.c2),
        "gravity_mps2" => Double(s.gravity_mps2),
        "start_xy_m" => xy(&s.start_xy_m),
        "final_xy_m" => xy(&s.final_xy_m),
        "source_xy_m" => xy(&s.source_xy_m),
        "destination_xy_m" => xy(&s.destination_xy_m),
        "eavesdroppers_xy_m" => flat_points(&s.eavesdroppers_xy_m),
        "tolerance" => Double(s.tolerance),
        "max_iterations" => Integer(i64::from(s.max_iterations)),
        "subslots" => Integer(i64::from(s.subslots)),
        "source_power_peak_dbm" => peak(s.source_power_peak_dbm),
        "relay_power_peak_dbm" => peak(s.relay_power_peak_dbm),
        "multi_start" => Bool(s.multi_start),
        "joint_step" => Bool(s.joint_step),
        "anytime" => Bool(s.anytime),
        "replan_threshold_m" => Double(s.replan_threshold_m),
        "min_replan_interval_s" => Double(s.min_replan_interval_s),
        "frame_id" => ParamValue::String(s.frame_id.clone()),
        "replan_max_iterations" => Integer(i64::from(s.replan_max_iterations)),
        _ => return None,
    })
}

/// All parameters with their current values, in [`PARAMETERS`] order (for declaring them on
/// a node or dumping them).
pub fn parameters(s: &Scenario) -> Vec<(&'static str, ParamValue)> {
    PARAMETERS
        .iter()
        .filter_map(|p| get_parameter(s, p.name).map(|v| (p.name, v)))
        .collect()
}
