//! Setting parameters: a value type-checked and converted into its scenario field, then the
//! whole scenario validated; unknown names get the closest known name.

use nalgebra::Vector2;

use super::error::{invalid, wrong_type};
use super::{
    validate_scenario, ParamValue, ParamsError, MANAGED, PARAMETERS, STATE_FILE, USE_SIM_TIME,
};
use crate::model::Scenario;

fn to_double(name: &str, v: &ParamValue) -> Result<f64, ParamsError> {
    match v {
        ParamValue::Double(x) => Ok(*x),
        // ROS users write `horizon_s: 300`; every realistic integer is exact in an f64.
        ParamValue::Integer(i) => Ok(*i as f64),
        _ => Err(wrong_type(name, "a double", v)),
    }
}

fn to_u32(name: &str, v: &ParamValue) -> Result<u32, ParamsError> {
    let i = match v {
        ParamValue::Integer(i) => *i,
        // A whole double is fine (some tools only write doubles); the bound keeps the cast
        // exact, and u32::try_from below does the real range check.
        ParamValue::Double(x) if x.is_finite() && x.fract() == 0.0 && x.abs() < 1e18 => *x as i64,
        _ => return Err(wrong_type(name, "an integer", v)),
    };
    u32::try_from(i).map_err(|_| {
        let reason = if i < 0 {
            "must be at least 1".to_owned()
        } else {
            format!("must be at most {}", u32::MAX)
        };
        invalid(name, v.clone(), reason)
    })
}

fn to_bool(name: &str, v: &ParamValue) -> Result<bool, ParamsError> {
    match v {
        ParamValue::Bool(b) => Ok(*b),
        _ => Err(wrong_type(name, "a bool (true or false)", v)),
    }
}

fn to_doubles(name: &str, v: &ParamValue, expected: &'static str) -> Result<Vec<f64>, ParamsError> {
    match v {
        ParamValue::DoubleArray(xs) => Ok(xs.clone()),
        ParamValue::IntegerArray(is) => Ok(is.iter().map(|&i| i as f64).collect()),
        _ => Err(wrong_type(name, expected, v)),
    }
}

fn to_xy(name: &str, v: &ParamValue) -> Result<Vector2<f64>, ParamsError> {
    let xs = to_doubles(name, v, "a list of two doubles [x, y]")?;
    match xs[..] {
        [x, y] => Ok(Vector2::new(x, y)),
        _ => Err(invalid(
            name,
            v.clone(),
            format!("has {} values, needs exactly 2 (x, y)", xs.len()),
        )),
    }
}

fn to_points(name: &str, v: &ParamValue) -> Result<Vec<Vector2<f64>>, ParamsError> {
    let xs = to_doubles(name, v, "a list of doubles [x1, y1, x2, y2, ...]")?;
    if xs.len() % 2 != 0 {
        return Err(invalid(
            name,
            v.clone(),
            format!(
                "has {} values, needs an even number (x1, y1, x2, y2, ...)",
                xs.len()
            ),
        ));
    }
    Ok(xs
        .chunks_exact(2)
        .map(|c| Vector2::new(c[0], c[1]))
        .collect())
}

/// `+inf` means no cap (module docs); anything else is kept for validation to judge.
fn to_peak(name: &str, v: &ParamValue) -> Result<Option<f64>, ParamsError> {
    let x = to_double(name, v)?;
    Ok((x != f64::INFINITY).then_some(x))
}

/// Type-check and store one value, without validating the scenario as a whole.
pub(super) fn assign(s: &mut Scenario, name: &str, v: &ParamValue) -> Result<(), ParamsError> {
    match name {
        "horizon_s" => s.horizon_s = to_double(name, v)?,
        "slot_s" => s.slot_s = to_double(name, v)?,
        "altitude_m" => s.altitude_m = to_double(name, v)?,
        "bandwidth_hz" => s.bandwidth_hz = to_double(name, v)?,
        "noise_power_dbm" => s.noise_power_dbm = to_double(name, v)?,
        "reference_gain_db" => s.reference_gain_db = to_double(name, v)?,
        "ground_path_loss_constant" => s.ground_path_loss_constant = to_double(name, v)?,
        "ground_path_loss_exponent" => s.ground_path_loss_exponent = to_double(name, v)?,
        "source_power_avg_dbm" => s.source_power_avg_dbm = to_double(name, v)?,
        "relay_power_avg_dbm" => s.relay_power_avg_dbm = to_double(name, v)?,
        "v_max_mps" => s.v_max_mps = to_double(name, v)?,
        "a_max_mps2" => s.a_max_mps2 = to_double(name, v)?,
        "c1" => s.c1 = to_double(name, v)?,
        "c2" => s.c2 = to_double(name, v)?,
        "gravity_mps2" => s.gravity_mps2 = to_double(name, v)?,
        "start_xy_m" => s.start_xy_m = to_xy(name, v)?,
        "final_xy_m" => s.final_xy_m = to_xy(name, v)?,
        "source_xy_m" => s.source_xy_m = to_xy(name, v)?,
        "destination_xy_m" => s.destination_xy_m = to_xy(name, v)?,
        "eavesdroppers_xy_m" => s.eavesdroppers_xy_m = to_points(name, v)?,
        "tolerance" => s.tolerance = to_double(name, v)?,
        "max_iterations" => s.max_iterations = to_u32(name, v)?,
        "subslots" => s.subslots = to_u32(name, v)?,
        "source_power_peak_dbm" => s.source_power_peak_dbm = to_peak(name, v)?,
        "relay_power_peak_dbm" => s.relay_power_peak_dbm = to_peak(name, v)?,
        "multi_start" => s.multi_start = to_bool(name, v)?,
        "joint_step" => s.joint_step = to_bool(name, v)?,
        "anytime" => s.anytime = to_bool(name, v)?,
        "replan_threshold_m" => s.replan_threshold_m = to_double(name, v)?,
        "min_replan_interval_s" => s.min_replan_interval_s = to_double(name, v)?,
        "replan_max_iterations" => s.replan_max_iterations = to_u32(name, v)?,
        "frame_id" => match v {
            ParamValue::String(text) => s.frame_id = text.clone(),
            other => return Err(wrong_type(name, "string", other)),
        },
        // Every ROS 2 node has it; the planner has no clock, so only the type is checked.
        USE_SIM_TIME | MANAGED => {
            to_bool(name, v)?;
        }
        STATE_FILE => {
            if !matches!(v, ParamValue::String(_)) {
                return Err(wrong_type(name, "string", v));
            }
        }
        _ => return Err(unknown(name)),
    }
    Ok(())
}

fn unknown(name: &str) -> ParamsError {
    ParamsError::Unknown {
        name: name.to_owned(),
        suggestion: suggest(name),
    }
}

/// The known name closest to `name` by edit distance, if it is plausibly a typo of it or
/// `name` is a prefix of it (`horizon` for `horizon_s`).
pub(super) fn suggest(name: &str) -> Option<&'static str> {
    let candidates = PARAMETERS
        .iter()
        .map(|p| p.name)
        .chain([USE_SIM_TIME, STATE_FILE, MANAGED]);
    let (best, distance) = candidates
        .map(|c| (c, strsim::levenshtein(name, c)))
        .min_by_key(|&(_, d)| d)?;
    let close = distance <= 2.max(name.len() / 4);
    let prefix = name.len() >= 3 && best.starts_with(name);
    (close || prefix).then_some(best)
}

/// Set one parameter: type-check and convert `value`, then validate the whole scenario.
/// On any error `s` is left unchanged. `use_sim_time` (Bool) is accepted and ignored.
pub fn set_parameter(s: &mut Scenario, name: &str, value: &ParamValue) -> Result<(), ParamsError> {
    let mut candidate = s.clone();
    assign(&mut candidate, name, value)?;
    validate_scenario(&candidate)?;
    *s = candidate;
    Ok(())
}

/// Type-check and store one value, the whole scenario left for later (a managed node's
/// configure validates it). On an error `s` is left unchanged.
pub fn assign_parameter(
    s: &mut Scenario,
    name: &str,
    value: &ParamValue,
) -> Result<(), ParamsError> {
    let mut candidate = s.clone();
    assign(&mut candidate, name, value)?;
    *s = candidate;
    Ok(())
}

/// Apply `-p name:=value` style overrides to `s` (in order, validating once at the end so
/// that e.g. `horizon_s` and `slot_s` can change together).
pub fn apply_overrides(
    s: &Scenario,
    overrides: &[(String, ParamValue)],
) -> Result<Scenario, ParamsError> {
    let mut out = s.clone();
    for (name, value) in overrides {
        assign(&mut out, name, value)?;
    }
    validate_scenario(&out)?;
    Ok(out)
}
