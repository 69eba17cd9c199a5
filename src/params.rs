//! ROS 2 parameters for the planner: the typed parameter table, get/set with validation, and
//! ROS 2 parameter files (`<node>:` / `ros__parameters:`) in and out.
//!
//! The parameter names are the field names of [`Scenario`]; every value is one of the ROS 2
//! parameter kinds ([`ParamValue`]). Loading starts from [`Scenario::paper`] and applies the
//! file on top, so a file only needs the parameters it changes.
//!
//! Unset peak powers: ROS 2 parameters cannot be "unset" from a YAML file, so
//! `source_power_peak_dbm` / `relay_power_peak_dbm` use the Double `+inf` (YAML `.inf`) for
//! "no per-slot cap". It is the physically honest value (a cap at infinite power binds
//! nothing, matching [`Scenario::source_power_peak_w`]) and both `rcl_yaml_param_parser` and
//! YAML libraries read `.inf` as a double. `None` is reported, dumped and accepted as `+inf`;
//! `.nan` and `-.inf` are rejected like any other non-finite value.

use std::fmt;
use std::path::{Path, PathBuf};

use nalgebra::Vector2;
use serde_yaml_ng::{Mapping, Value};
use thiserror::Error;

use crate::model::{limits, Scenario};

/// The node name whose section a parameter file is read from (besides the `/**` wildcard).
pub const NODE_NAME: &str = "relay_planner";

/// The ROS 2 clock parameter every node has; accepted and ignored by the scenario.
const USE_SIM_TIME: &str = "use_sim_time";

/// The node's mission state file (read-only, read at start-up); accepted and ignored by the
/// scenario.
pub const STATE_FILE: &str = "state_file";

/// Why a parameter, a scenario or a parameter file was rejected.
///
/// The messages are meant for the user as they are: they name the file (when there is
/// one), the parameter, the offending value and the rule it breaks.
#[derive(Debug, Error)]
pub enum ParamsError {
    /// The parameter file could not be read.
    #[error("{}: cannot read parameter file: {error}", path.display())]
    Io {
        /// The file as given.
        path: PathBuf,
        /// The underlying I/O error.
        error: std::io::Error,
    },
    /// The parameter file is larger than any parameter file.
    #[error("{}: a parameter file of {bytes} bytes, more than the limit of {limit} bytes", path.display())]
    TooLarge {
        /// The file as given.
        path: PathBuf,
        /// Its size.
        bytes: u64,
        /// [`limits::MAX_TEXT_FILE_BYTES`].
        limit: u64,
    },
    /// The text is not valid YAML (syntax error, duplicate key, ...).
    #[error("{origin}: invalid YAML: {error}")]
    Yaml {
        /// The file name or other origin of the text.
        origin: String,
        /// The parser's error, with line and column.
        error: serde_yaml_ng::Error,
    },
    /// Valid YAML that is not a ROS 2 parameter file for this node.
    #[error("{origin}: {message}")]
    Layout {
        /// The file name or other origin of the text.
        origin: String,
        /// What is wrong with the layout.
        message: String,
    },
    /// A parameter name that the planner does not have.
    #[error("unknown parameter '{name}'{}", did_you_mean(*suggestion))]
    Unknown {
        /// The name as given.
        name: String,
        /// The closest known name, if any is close.
        suggestion: Option<&'static str>,
    },
    /// A value of the wrong ROS 2 type for the parameter.
    #[error("parameter '{name}' = {value}: expected {expected}, got {}", with_article(value.type_name()))]
    WrongType {
        /// The parameter.
        name: String,
        /// The kind the parameter takes, e.g. "a double".
        expected: &'static str,
        /// The value as given.
        value: ParamValue,
    },
    /// A value of the right type that breaks a rule.
    #[error("parameter '{name}' = {value}: {reason}")]
    Invalid {
        /// The parameter.
        name: String,
        /// The offending value.
        value: ParamValue,
        /// The rule it breaks.
        reason: String,
    },
    /// A YAML value that is no ROS 2 parameter value at all (null, nested list, mixed list).
    #[error("parameter '{name}': {reason}")]
    Unsupported {
        /// The parameter.
        name: String,
        /// What is wrong with the value.
        reason: String,
    },
    /// An error about a parameter, located in a file.
    #[error("{origin}: {error}")]
    InFile {
        /// The file name or other origin of the text.
        origin: String,
        /// The error itself.
        error: Box<ParamsError>,
    },
}

fn with_article(kind: &str) -> String {
    let article = if kind.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    };
    format!("{article} {kind}")
}

fn did_you_mean(suggestion: Option<&str>) -> String {
    suggestion.map_or_else(String::new, |s| format!(" (did you mean '{s}'?)"))
}

impl ParamsError {
    fn in_file(self, origin: &str) -> Self {
        ParamsError::InFile {
            origin: origin.to_owned(),
            error: Box::new(self),
        }
    }
}

/// A ROS 2 parameter value, mirroring the kinds of `rcl_interfaces/msg/ParameterValue`.
///
/// `Display` writes the value as YAML (flow style) that ROS 2 reads back as the same kind:
/// doubles always carry a decimal point or an exponent, strings are quoted.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    /// `PARAMETER_BOOL`.
    Bool(bool),
    /// `PARAMETER_INTEGER`.
    Integer(i64),
    /// `PARAMETER_DOUBLE`.
    Double(f64),
    /// `PARAMETER_STRING`.
    String(String),
    /// `PARAMETER_BOOL_ARRAY`.
    BoolArray(Vec<bool>),
    /// `PARAMETER_INTEGER_ARRAY`.
    IntegerArray(Vec<i64>),
    /// `PARAMETER_DOUBLE_ARRAY`.
    DoubleArray(Vec<f64>),
    /// `PARAMETER_STRING_ARRAY`.
    StringArray(Vec<String>),
}

impl ParamValue {
    /// The ROS 2 type name of this value ("double", "integer array", ...).
    pub fn type_name(&self) -> &'static str {
        match self {
            ParamValue::Bool(_) => "bool",
            ParamValue::Integer(_) => "integer",
            ParamValue::Double(_) => "double",
            ParamValue::String(_) => "string",
            ParamValue::BoolArray(_) => "bool array",
            ParamValue::IntegerArray(_) => "integer array",
            ParamValue::DoubleArray(_) => "double array",
            ParamValue::StringArray(_) => "string array",
        }
    }
}

impl From<bool> for ParamValue {
    fn from(v: bool) -> Self {
        ParamValue::Bool(v)
    }
}

impl From<i64> for ParamValue {
    fn from(v: i64) -> Self {
        ParamValue::Integer(v)
    }
}

impl From<f64> for ParamValue {
    fn from(v: f64) -> Self {
        ParamValue::Double(v)
    }
}

impl From<&str> for ParamValue {
    fn from(v: &str) -> Self {
        ParamValue::String(v.to_owned())
    }
}

impl From<Vec<f64>> for ParamValue {
    fn from(v: Vec<f64>) -> Self {
        ParamValue::DoubleArray(v)
    }
}

/// A double as YAML that every ROS 2 reader takes for a double and that parses back to the
/// same bits: Rust's shortest round-trip form, with `.0` added to a bare exponent mantissa
/// and an explicit exponent sign (YAML 1.1 readers such as PyYAML need both).
fn format_double(x: f64) -> String {
    if x.is_nan() {
        return ".nan".to_owned();
    }
    if x.is_infinite() {
        return if x > 0.0 { ".inf" } else { "-.inf" }.to_owned();
    }
    let text = format!("{x:?}");
    match text.split_once('e') {
        // Debug output of a finite f64 without exponent always has a decimal point.
        None => text,
        Some((mantissa, exponent)) => {
            let dot = if mantissa.contains('.') { "" } else { ".0" };
            let sign = if exponent.starts_with('-') { "" } else { "+" };
            format!("{mantissa}{dot}e{sign}{exponent}")
        }
    }
}

fn format_string(s: &str) -> String {
    // JSON strings are valid YAML double-quoted scalars.
    serde_json::to_string(s).unwrap_or_else(|_| format!("{s:?}"))
}

fn write_list<T>(
    f: &mut fmt::Formatter<'_>,
    items: &[T],
    item: impl Fn(&T) -> String,
) -> fmt::Result {
    let items: Vec<String> = items.iter().map(item).collect();
    write!(f, "[{}]", items.join(", "))
}

impl fmt::Display for ParamValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Integer(i) => write!(f, "{i}"),
            ParamValue::Double(x) => f.write_str(&format_double(*x)),
            ParamValue::String(s) => f.write_str(&format_string(s)),
            ParamValue::BoolArray(v) => write_list(f, v, |b| b.to_string()),
            ParamValue::IntegerArray(v) => write_list(f, v, |i| i.to_string()),
            ParamValue::DoubleArray(v) => write_list(f, v, |x| format_double(*x)),
            ParamValue::StringArray(v) => write_list(f, v, |s| format_string(s)),
        }
    }
}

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
         improved plans in legs of 1, 2, 4, ... outer iterations until one converges",
    ),
];

fn xy(p: &Vector2<f64>) -> ParamValue {
    ParamValue::DoubleArray(vec![p.x, p.y])
}

fn flat_points(points: &[Vector2<f64>]) -> ParamValue {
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

fn wrong_type(name: &str, expected: &'static str, value: &ParamValue) -> ParamsError {
    ParamsError::WrongType {
        name: name.to_owned(),
        expected,
        value: value.clone(),
    }
}

fn invalid(name: &str, value: ParamValue, reason: impl Into<String>) -> ParamsError {
    ParamsError::Invalid {
        name: name.to_owned(),
        value,
        reason: reason.into(),
    }
}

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
fn assign(s: &mut Scenario, name: &str, v: &ParamValue) -> Result<(), ParamsError> {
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
        USE_SIM_TIME => {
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
fn suggest(name: &str) -> Option<&'static str> {
    let candidates = PARAMETERS
        .iter()
        .map(|p| p.name)
        .chain([USE_SIM_TIME, STATE_FILE]);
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
        Some((lo, hi)) if !(lo..=hi).contains(&x) => Err(invalid(
            name,
            ParamValue::Double(x),
            format!(
                "must be from {} to {}",
                format_double(lo),
                format_double(hi)
            ),
        )),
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

fn unsupported(name: &str, reason: impl Into<String>) -> ParamsError {
    ParamsError::Unsupported {
        name: name.to_owned(),
        reason: reason.into(),
    }
}

/// A YAML scalar as a ROS 2 scalar parameter value.
fn scalar_from_yaml(name: &str, v: &Value) -> Result<ParamValue, ParamsError> {
    match v {
        Value::Bool(b) => Ok(ParamValue::Bool(*b)),
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => Ok(ParamValue::Integer(i)),
            (None, Some(x)) if n.is_f64() => Ok(ParamValue::Double(x)),
            // Only integers above i64::MAX get here; ROS 2 has no unsigned parameters.
            _ => Err(unsupported(name, format!("integer {n} is out of range"))),
        },
        // rcl_yaml_param_parser reads these unquoted YAML 1.1 spellings as bools; serde_yaml_ng
        // (YAML 1.2) leaves them strings. The quoting is lost by now, so a quoted 'yes' is a
        // bool too, which matters to no planner parameter (none is a string).
        Value::String(s) => {
            Ok(ros_bool(s).map_or_else(|| ParamValue::String(s.clone()), ParamValue::Bool))
        }
        Value::Null => Err(unsupported(name, "has no value")),
        Value::Sequence(_) | Value::Mapping(_) => Err(unsupported(
            name,
            "is a nested structure: parameter values are scalars or flat lists",
        )),
        Value::Tagged(t) => Err(unsupported(name, format!("has a YAML tag {}", t.tag))),
    }
}

/// A YAML value as a ROS 2 parameter value. Lists must hold one kind, except that integers
/// and doubles mix into a double array (`[1.0, 2]`); an empty list is an empty double array
/// (every list parameter of the planner holds doubles).
fn from_yaml(name: &str, v: &Value) -> Result<ParamValue, ParamsError> {
    use ParamValue as P;
    let Value::Sequence(items) = v else {
        return scalar_from_yaml(name, v);
    };
    let items = items
        .iter()
        .map(|item| scalar_from_yaml(name, item))
        .collect::<Result<Vec<_>, _>>()?;
    fn all<T>(items: &[ParamValue], f: impl Fn(&ParamValue) -> Option<T>) -> Option<Vec<T>> {
        items.iter().map(f).collect()
    }
    if items.is_empty() {
        return Ok(P::DoubleArray(Vec::new()));
    }
    let value = if let Some(v) = all(&items, |i| match i {
        P::Integer(n) => Some(*n),
        _ => None,
    }) {
        P::IntegerArray(v)
    } else if let Some(v) = all(&items, |i| match i {
        P::Integer(n) => Some(*n as f64),
        P::Double(x) => Some(*x),
        _ => None,
    }) {
        P::DoubleArray(v)
    } else if let Some(v) = all(&items, |i| match i {
        P::Bool(b) => Some(*b),
        _ => None,
    }) {
        P::BoolArray(v)
    } else if let Some(v) = all(&items, |i| match i {
        P::String(s) => Some(s.clone()),
        _ => None,
    }) {
        P::StringArray(v)
    } else {
        let kinds: Vec<&str> = items.iter().map(ParamValue::type_name).collect();
        return Err(unsupported(
            name,
            format!("mixes {} elements: a list holds one type", kinds.join(", ")),
        ));
    };
    Ok(value)
}

/// The spellings `rcl_yaml_param_parser` reads as bools in an unquoted scalar.
fn ros_bool(text: &str) -> Option<bool> {
    match text {
        "Y" | "y" | "yes" | "Yes" | "YES" | "true" | "True" | "TRUE" | "on" | "On" | "ON" => {
            Some(true)
        }
        "N" | "n" | "no" | "No" | "NO" | "false" | "False" | "FALSE" | "off" | "Off" | "OFF" => {
            Some(false)
        }
        _ => None,
    }
}

/// Parse the text of a `-p name:=value` override the way ROS 2 does: a YAML scalar or flow
/// list (`300` Integer, `300.0` Double, `true`/`yes`/`on` Bool, `[1.0, 2]` DoubleArray,
/// `'300'` String), and anything else as the String it is.
pub fn parse_param_value(text: &str) -> ParamValue {
    let trimmed = text.trim();
    match serde_yaml_ng::from_str::<Value>(trimmed) {
        // Quoted text is a string even if it spells a bool or a number, as in ROS 2.
        Ok(Value::String(s)) if trimmed.starts_with(['\'', '"']) => ParamValue::String(s),
        Ok(v @ (Value::Bool(_) | Value::Number(_) | Value::Sequence(_) | Value::String(_))) => {
            from_yaml("", &v).unwrap_or_else(|_| ParamValue::String(text.to_owned()))
        }
        _ => ParamValue::String(text.to_owned()),
    }
}

/// The `ros__parameters` mappings of a parameter file, each with its node path
/// (`relay_planner`, `/**`, `ns/relay_planner`, ...), in file order. Other top-level keys
/// with scalar values are not sections of any node and are left alone.
fn collect_sections(
    map: &Mapping,
    path: &str,
    origin: &str,
    out: &mut Vec<(String, Mapping)>,
) -> Result<(), ParamsError> {
    let layout = |message: String| ParamsError::Layout {
        origin: origin.to_owned(),
        message,
    };
    for (key, value) in map {
        let Some(key) = key.as_str() else {
            return Err(layout(format!(
                "node names must be strings, found {}",
                serde_yaml_ng::to_string(key).unwrap_or_default().trim_end()
            )));
        };
        if key == "ros__parameters" {
            if path.is_empty() {
                return Err(layout(format!(
                    "'ros__parameters' must sit under a node name, e.g. '{NODE_NAME}:' or '/**:'"
                )));
            }
            match value {
                Value::Mapping(params) => out.push((path.to_owned(), params.clone())),
                Value::Null => out.push((path.to_owned(), Mapping::new())),
                _ => {
                    return Err(layout(format!(
                        "'{path}': 'ros__parameters' must be a mapping of names to values"
                    )))
                }
            }
        } else if let Value::Mapping(inner) = value {
            let nested = if path.is_empty() {
                key.to_owned()
            } else {
                format!(
                    "{}/{}",
                    path.trim_end_matches('/'),
                    key.trim_start_matches('/')
                )
            };
            collect_sections(inner, &nested, origin, out)?;
        }
    }
    Ok(())
}

/// Flatten nested parameter mappings into ROS 2 dotted names (`a: {b: 1}` is `a.b`), which
/// then fail as unknown parameters with their full name.
fn flatten(map: &Mapping, prefix: &str, out: &mut Vec<(String, Value)>) {
    for (key, value) in map {
        let key = match key {
            Value::String(s) => s.clone(),
            other => serde_yaml_ng::to_string(other)
                .unwrap_or_default()
                .trim_end()
                .to_owned(),
        };
        let name = if prefix.is_empty() {
            key
        } else {
            format!("{prefix}.{key}")
        };
        match value {
            Value::Mapping(inner) => flatten(inner, &name, out),
            _ => out.push((name, value.clone())),
        }
    }
}

fn is_wildcard(path: &str) -> bool {
    path == "/**"
}

fn is_this_node(path: &str) -> bool {
    path == NODE_NAME
        || path
            .strip_suffix(NODE_NAME)
            .is_some_and(|p| p.ends_with('/'))
}

/// Parse a ROS 2 parameter file held in `yaml`; `origin` (usually the file name) prefixes
/// every error message.
///
/// Starts from [`Scenario::paper`], applies the `/**` section(s) and then the
/// `relay_planner` section(s) (any key ending in `/relay_planner` too), as ROS 2 does, and
/// validates once at the end so keys may come in any order. Unknown keys are errors;
/// `use_sim_time` is accepted; sections for other nodes are ignored.
pub fn parse_scenario(yaml: &str, origin: &str) -> Result<Scenario, ParamsError> {
    parse_scenario_onto(&Scenario::paper(), yaml, origin)
}

/// As [`parse_scenario`], with the file's values applied on top of `base` (for several
/// `--params-file` arguments, later files win).
pub fn parse_scenario_onto(
    base: &Scenario,
    yaml: &str,
    origin: &str,
) -> Result<Scenario, ParamsError> {
    let origin = if origin.is_empty() { "<input>" } else { origin };
    let layout = |message: String| ParamsError::Layout {
        origin: origin.to_owned(),
        message,
    };
    let expected = format!("expected '{NODE_NAME}:' or '/**:' holding 'ros__parameters:'");
    // An empty or comments-only file parses as null and is reported as a layout problem.
    let doc: Value = serde_yaml_ng::from_str(yaml).map_err(|error| ParamsError::Yaml {
        origin: origin.to_owned(),
        error,
    })?;
    let Value::Mapping(top) = doc else {
        return Err(layout(format!(
            "no parameters for node '{NODE_NAME}': {expected}"
        )));
    };
    let mut sections = Vec::new();
    collect_sections(&top, "", origin, &mut sections)?;
    let (wildcard, node): (Vec<_>, Vec<_>) = sections
        .iter()
        .filter(|(path, _)| is_wildcard(path) || is_this_node(path))
        .partition(|(path, _)| is_wildcard(path));
    if wildcard.is_empty() && node.is_empty() {
        let found: Vec<&str> = sections.iter().map(|(p, _)| p.as_str()).collect();
        let found = if found.is_empty() {
            "none".to_owned()
        } else {
            found.join(", ")
        };
        return Err(layout(format!(
            "no parameters for node '{NODE_NAME}': {expected} (sections found: {found})"
        )));
    }

    let mut scenario = base.clone();
    for (_, params) in wildcard.into_iter().chain(node) {
        let mut entries = Vec::new();
        flatten(params, "", &mut entries);
        for (name, value) in &entries {
            from_yaml(name, value)
                .and_then(|v| assign(&mut scenario, name, &v))
                .map_err(|e| e.in_file(origin))?;
        }
    }
    validate_scenario(&scenario).map_err(|e| e.in_file(origin))?;
    Ok(scenario)
}

/// Load a ROS 2 parameter file; see [`parse_scenario`]. Errors name the file.
pub fn load_scenario(path: &Path) -> Result<Scenario, ParamsError> {
    let text = read_parameter_file(path)?;
    parse_scenario(&text, &path.display().to_string())
}

/// The text of a parameter file, refused unread when larger than
/// [`limits::MAX_TEXT_FILE_BYTES`].
pub fn read_parameter_file(path: &Path) -> Result<String, ParamsError> {
    let limit = limits::MAX_TEXT_FILE_BYTES;
    crate::text_file::read_text(path, limit).map_err(|e| match e {
        crate::text_file::ReadError::Io(error) => ParamsError::Io {
            path: path.to_owned(),
            error,
        },
        crate::text_file::ReadError::TooLarge { bytes } => ParamsError::TooLarge {
            path: path.to_owned(),
            bytes,
            limit,
        },
    })
}

/// A node name as a YAML key: plain when safe (`relay_planner`, `/**`, `/ns/node`), else
/// double-quoted.
fn yaml_key(name: &str) -> String {
    let plain = name.starts_with(|c: char| c == '/' || c == '_' || c.is_ascii_alphabetic())
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '/' | '*'));
    if plain {
        name.to_owned()
    } else {
        format_string(name)
    }
}

/// The scenario as a ROS 2 parameter file for node `node_name` (e.g. `relay_planner` or
/// `/**`), every parameter in table order with a `# unit: description` comment.
/// [`parse_scenario`] reads it back to an identical scenario.
pub fn to_yaml(s: &Scenario, node_name: &str) -> String {
    let rows: Vec<(String, &ParamInfo)> = PARAMETERS
        .iter()
        .filter_map(|p| get_parameter(s, p.name).map(|v| (format!("{}: {v}", p.name), p)))
        .collect();
    let width = rows.iter().map(|(line, _)| line.len()).max().unwrap_or(0);
    let mut out = format!(
        "# {NODE_NAME} scenario (ROS 2 parameter file)\n{}:\n  ros__parameters:\n",
        yaml_key(node_name)
    );
    for (line, p) in rows {
        let comment = if p.unit.is_empty() {
            p.description.to_owned()
        } else {
            format!("{}: {}", p.unit, p.description)
        };
        // Padded by hand: a format width is at most 65,535 (a long point list exceeds it).
        let pad = " ".repeat(width - line.len());
        out.push_str(&format!("    {line}{pad}  # {comment}\n"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parameter_file_with_very_long_lines_is_written() {
        let mut s = Scenario::paper();
        s.frame_id = "f".repeat(70_000);
        let yaml = to_yaml(&s, NODE_NAME);
        let longest = yaml.lines().map(str::len).max().unwrap_or(0);
        assert!(longest > 65_535, "{longest}");
        let back = parse_scenario(&yaml, "written").expect("reads back");
        assert_eq!(back.frame_id.len(), 70_000);
    }

    #[test]
    fn too_many_eavesdroppers_are_refused_with_the_count_and_the_limit() {
        let mut s = Scenario::paper();
        s.eavesdroppers_xy_m = (0..10_000)
            .map(|k| Vector2::new(f64::from(k), -123.456_789))
            .collect();
        let e = parse_scenario(&to_yaml(&s, NODE_NAME), "many")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("eavesdroppers_xy_m") && e.contains("10000") && e.contains("at most 64"),
            "{e}"
        );
        assert!(
            e.len() < 300,
            "the message names the count, not the list: {e}"
        );
    }

    /// Each declared bound is the validator's: its edge is refused, just inside is taken.
    #[test]
    fn declared_bounds_are_the_validators() {
        for info in PARAMETERS {
            let base = Scenario::paper();
            let set = |v: ParamValue| set_parameter(&mut base.clone(), info.name, &v);
            match bounds(info.name) {
                Bounds::Positive => {
                    assert!(set(ParamValue::Double(0.0)).is_err(), "{}", info.name);
                    assert!(set(ParamValue::Double(-1.0)).is_err(), "{}", info.name);
                }
                Bounds::AtLeast(min) => {
                    assert!(
                        set(ParamValue::Double(min - 1e-9)).is_err(),
                        "{}",
                        info.name
                    );
                    assert!(set(ParamValue::Double(min)).is_ok(), "{}", info.name);
                }
                Bounds::Integer { min, .. } => {
                    assert!(set(ParamValue::Integer(min - 1)).is_err(), "{}", info.name);
                    assert!(set(ParamValue::Integer(min)).is_ok(), "{}", info.name);
                }
                Bounds::Range { min, max } => {
                    for bad in [
                        min - 1e-6 * min.abs().max(1.0),
                        max + 1e-6 * max.abs().max(1.0),
                    ] {
                        let e = set(ParamValue::Double(bad)).expect_err(info.name);
                        assert!(e.to_string().contains(info.name), "{e}");
                    }
                    for good in [min, max] {
                        // An edge may still break a rule that ties parameters together
                        // (the final point out of reach at the slowest v_max_mps).
                        if let Err(e) = set(ParamValue::Double(good)) {
                            assert!(
                                !e.to_string().contains("must be from"),
                                "{}: {e}",
                                info.name
                            );
                        }
                    }
                }
                Bounds::NonEmpty => assert!(set(ParamValue::String(" ".into())).is_err()),
                Bounds::FiniteOrInfinity => {
                    assert!(set(ParamValue::Double(f64::INFINITY)).is_ok());
                    assert!(set(ParamValue::Double(f64::NAN)).is_err());
                }
                Bounds::Finite => {}
            }
        }
    }

    #[test]
    fn table_get_and_set_agree() {
        let paper = Scenario::paper();
        for p in PARAMETERS {
            let value = get_parameter(&paper, p.name);
            assert!(value.is_some(), "{} has no getter", p.name);
            let mut s = paper.clone();
            if let Some(value) = value {
                assert!(set_parameter(&mut s, p.name, &value).is_ok(), "{}", p.name);
            }
            assert_eq!(s, paper);
        }
    }

    #[test]
    fn doubles_are_written_as_doubles() {
        assert_eq!(format_double(300.0), "300.0");
        assert_eq!(format_double(1e-5), "1.0e-5");
        assert_eq!(format_double(9.26e-4), "0.000926");
        assert_eq!(format_double(1.5e20), "1.5e+20");
        assert_eq!(format_double(-1.0), "-1.0");
        assert_eq!(format_double(f64::INFINITY), ".inf");
    }

    #[test]
    fn suggestions() {
        assert_eq!(suggest("horizon"), Some("horizon_s"));
        assert_eq!(suggest("slot"), Some("slot_s"));
        assert_eq!(suggest("vmax_mps"), Some("v_max_mps"));
        assert_eq!(suggest("completely_different"), None);
    }
}

/// The `use_sim_time` value a parameter file sets for this node, if any (node section over
/// `/**`); `None` when absent or unreadable (`parse_scenario` reports errors).
pub fn use_sim_time_in(yaml: &str) -> Option<bool> {
    match startup_value_in(yaml, USE_SIM_TIME)? {
        Value::Bool(b) => Some(b),
        _ => None,
    }
}

/// The `state_file` a parameter file sets for this node, if any (as [`use_sim_time_in`]).
pub fn state_file_in(yaml: &str) -> Option<String> {
    match startup_value_in(yaml, STATE_FILE)? {
        Value::String(path) => Some(path),
        _ => None,
    }
}

/// The value of a start-up parameter (not part of the scenario) a parameter file sets for
/// this node: the node section's over the `/**` one's.
fn startup_value_in(yaml: &str, wanted: &str) -> Option<Value> {
    let doc: Value = serde_yaml_ng::from_str(yaml).ok()?;
    let Value::Mapping(top) = doc else {
        return None;
    };
    let mut sections = Vec::new();
    collect_sections(&top, "", "<input>", &mut sections).ok()?;
    let mut found = None;
    let (wildcard, node): (Vec<_>, Vec<_>) = sections
        .iter()
        .filter(|(path, _)| is_wildcard(path) || is_this_node(path))
        .partition(|(path, _)| is_wildcard(path));
    for (_, params) in wildcard.into_iter().chain(node) {
        let mut entries = Vec::new();
        flatten(params, "", &mut entries);
        for (name, value) in &entries {
            if name == wanted {
                found = Some(value.clone());
            }
        }
    }
    found
}
