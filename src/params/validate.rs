//! Validation of a scenario, parameter by parameter and across parameters, and each
//! parameter's bounds as its descriptor states them.

use nalgebra::Vector2;

use super::error::invalid;
use super::table::{flat_points, xy};
use super::value::format_double;
use super::{ParamValue, ParamsError};
use crate::model::{limits, Scenario};

fn finite(name: &str, x: f64) -> Result<(), ParamsError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(invalid(name, ParamValue::Double(x), "must be finite"))
    }
}

fn positive(name: &str, x: f64) -> Result<(), ParamsError> {
    finite(name, x)?;
    if x > 0.0 {
        Ok(())
    } else {
        Err(invalid(name, ParamValue::Double(x), "must be positive"))
    }
}

fn finite_xy(name: &str, p: &Vector2<f64>) -> Result<(), ParamsError> {
    if !p.iter().all(|c| c.is_finite()) {
        return Err(invalid(name, xy(p), "must be finite"));
    }
    if p.amax() > limits::MAX_COORDINATE_M {
        let reason = format!(
            "must lie within {} m of the origin in x and y",
            format_double(limits::MAX_COORDINATE_M)
        );
        return Err(invalid(name, xy(p), reason));
    }
    Ok(())
}

/// Finite, and within the physics range of `name` ([`limits::PHYSICS_RANGES`]) if it has one.
fn in_range(name: &str, x: f64) -> Result<(), ParamsError> {
    finite(name, x)?;
    match limits::physics_range(name) {
        Some((min, max)) if !(min..=max).contains(&x) => Err(ParamsError::OutOfRange {
            name: name.to_owned(),
            value: x,
            min,
            max,
        }),
        _ => Ok(()),
    }
}

fn at_least_one(name: &str, n: u32) -> Result<(), ParamsError> {
    if n >= 1 {
        Ok(())
    } else {
        Err(invalid(
            name,
            ParamValue::Integer(i64::from(n)),
            "must be at least 1",
        ))
    }
}

/// The per-parameter rule of [`validate_scenario`] for a value on its own, as a parameter
/// descriptor states it (the rules that tie parameters together are checked on every set).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bounds {
    /// Any finite value (dB and dBm values, coordinates) or any value of its type.
    Finite,
    /// Finite and strictly positive.
    Positive,
    /// Finite and at least this.
    AtLeast(f64),
    /// From `min` to `max`, inclusive (the physics ranges of [`limits::PHYSICS_RANGES`]).
    Range { min: f64, max: f64 },
    /// An integer from `min` to `max`.
    Integer { min: i64, max: i64 },
    /// A finite value, or `+inf` for "no cap".
    FiniteOrInfinity,
    /// A non-empty string.
    NonEmpty,
}

/// The [`Bounds`] of parameter `name`.
pub fn bounds(name: &str) -> Bounds {
    if let Some((min, max)) = limits::physics_range(name) {
        return Bounds::Range { min, max };
    }
    match name {
        "horizon_s"
        | "slot_s"
        | "altitude_m"
        | "bandwidth_hz"
        | "ground_path_loss_exponent"
        | "v_max_mps"
        | "a_max_mps2"
        | "c1"
        | "c2"
        | "gravity_mps2"
        | "tolerance" => Bounds::Positive,
        "ground_path_loss_constant" | "replan_threshold_m" | "min_replan_interval_s" => {
            Bounds::AtLeast(0.0)
        }
        "max_iterations" | "subslots" | "replan_max_iterations" => Bounds::Integer {
            min: 1,
            max: i64::from(u32::MAX),
        },
        "source_power_peak_dbm" | "relay_power_peak_dbm" => Bounds::FiniteOrInfinity,
        "frame_id" => Bounds::NonEmpty,
        _ => Bounds::Finite,
    }
}

/// Check a scenario against the rules of the parameter table and return the first
/// violation: first each parameter on its own in table order, then the rules that tie
/// parameters together (whole number of slots, reachable final point), so that a bad
/// `slot_s` is reported as such rather than as a bad `horizon_s`.
pub fn validate_scenario(s: &Scenario) -> Result<(), ParamsError> {
    positive("horizon_s", s.horizon_s)?;
    in_range("slot_s", s.slot_s)?;
    in_range("altitude_m", s.altitude_m)?;
    in_range("bandwidth_hz", s.bandwidth_hz)?;
    in_range("noise_power_dbm", s.noise_power_dbm)?;
    in_range("reference_gain_db", s.reference_gain_db)?;
    finite("ground_path_loss_constant", s.ground_path_loss_constant)?;
    if s.ground_path_loss_constant < 0.0 {
        return Err(invalid(
            "ground_path_loss_constant",
            ParamValue::Double(s.ground_path_loss_constant),
            "must not be negative",
        ));
    }
    in_range("ground_path_loss_exponent", s.ground_path_loss_exponent)?;
    in_range("source_power_avg_dbm", s.source_power_avg_dbm)?;
    in_range("relay_power_avg_dbm", s.relay_power_avg_dbm)?;
    in_range("v_max_mps", s.v_max_mps)?;
    in_range("a_max_mps2", s.a_max_mps2)?;
    positive("c1", s.c1)?;
    positive("c2", s.c2)?;
    in_range("gravity_mps2", s.gravity_mps2)?;
    finite_xy("start_xy_m", &s.start_xy_m)?;
    finite_xy("final_xy_m", &s.final_xy_m)?;
    finite_xy("source_xy_m", &s.source_xy_m)?;
    finite_xy("destination_xy_m", &s.destination_xy_m)?;
    let eavesdroppers = "eavesdroppers_xy_m";
    if s.eavesdroppers_xy_m.is_empty() {
        return Err(invalid(
            eavesdroppers,
            flat_points(&s.eavesdroppers_xy_m),
            "needs at least one eavesdropper [x1, y1]",
        ));
    }
    let n = s.eavesdroppers_xy_m.len();
    if n > limits::MAX_EAVESDROPPERS {
        return Err(invalid(
            eavesdroppers,
            ParamValue::String(format!("{n} eavesdroppers")),
            format!("at most {} eavesdroppers", limits::MAX_EAVESDROPPERS),
        ));
    }
    if !s
        .eavesdroppers_xy_m
        .iter()
        .flat_map(|p| p.iter())
        .all(|c| c.is_finite())
    {
        return Err(invalid(
            eavesdroppers,
            flat_points(&s.eavesdroppers_xy_m),
            "must be finite",
        ));
    }
    if s.eavesdroppers_xy_m
        .iter()
        .any(|p| p.amax() > limits::MAX_COORDINATE_M)
    {
        let reason = format!(
            "must lie within {} m of the origin in x and y",
            format_double(limits::MAX_COORDINATE_M)
        );
        return Err(invalid(
            eavesdroppers,
            flat_points(&s.eavesdroppers_xy_m),
            reason,
        ));
    }
    positive("tolerance", s.tolerance)?;
    for (name, x) in [
        ("replan_threshold_m", s.replan_threshold_m),
        ("min_replan_interval_s", s.min_replan_interval_s),
    ] {
        finite(name, x)?;
        if x < 0.0 {
            return Err(invalid(name, ParamValue::Double(x), "must not be negative"));
        }
    }
    if s.frame_id.trim().is_empty() {
        return Err(invalid(
            "frame_id",
            ParamValue::String(s.frame_id.clone()),
            "must not be empty",
        ));
    }
    at_least_one("max_iterations", s.max_iterations)?;
    at_least_one("subslots", s.subslots)?;
    at_least_one("replan_max_iterations", s.replan_max_iterations)?;
    // Peak below average is allowed: the average budget then simply never binds. A stored
    // `Some(inf)` is rejected because `None` is the one spelling of "no cap".
    for (name, p) in [
        ("source_power_peak_dbm", s.source_power_peak_dbm),
        ("relay_power_peak_dbm", s.relay_power_peak_dbm),
    ] {
        if let Some(x) = p {
            if !x.is_finite() {
                let reason = "must be finite, or .inf for no cap";
                return Err(invalid(name, ParamValue::Double(x), reason));
            }
        }
    }

    let slots = s.horizon_s / s.slot_s;
    let whole = slots.round();
    if !slots.is_finite() || (slots - whole).abs() > 1e-9 * slots {
        return Err(invalid(
            "horizon_s",
            ParamValue::Double(s.horizon_s),
            format!(
                "is not a whole number of slots of slot_s = {} ({slots} slots)",
                format_double(s.slot_s)
            ),
        ));
    }
    if whole > limits::MAX_SLOTS as f64 {
        return Err(invalid(
            "horizon_s",
            ParamValue::Double(s.horizon_s),
            format!(
                "is {whole} slots of slot_s = {}, more than the limit of {} slots",
                format_double(s.slot_s),
                limits::MAX_SLOTS
            ),
        ));
    }
    if whole < 2.0 {
        return Err(invalid(
            "horizon_s",
            ParamValue::Double(s.horizon_s),
            format!(
                "is {whole} slot(s) of slot_s = {}, needs at least 2",
                format_double(s.slot_s)
            ),
        ));
    }
    let distance = (s.final_xy_m - s.start_xy_m).norm();
    let reach = s.v_max_mps * s.horizon_s;
    if distance > reach {
        return Err(invalid(
            "final_xy_m",
            xy(&s.final_xy_m),
            format!(
                "is {distance:.1} m from start_xy_m = {}, farther than \
                 v_max_mps * horizon_s = {reach:.1} m",
                xy(&s.start_xy_m)
            ),
        ));
    }
    Ok(())
}
