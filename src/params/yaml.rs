//! ROS 2 parameter files (`<node>:` or `/**:` then `ros__parameters:`) in and out, the
//! start-up parameters a file sets that are not part of the scenario, and the text of a
//! `-p name:=value` override read as ROS 2 reads it.

use std::path::Path;

use serde_yaml_ng::{Mapping, Value};

use super::assign::assign;
use super::error::unsupported;
use super::value::format_string;
use super::{
    get_parameter, validate_scenario, ParamInfo, ParamValue, ParamsError, MANAGED, NODE_NAME,
    PARAMETERS, STATE_FILE, USE_SIM_TIME,
};
use crate::model::{limits, Scenario};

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

/// The `managed` value a parameter file sets for this node, if any (as [`use_sim_time_in`]).
pub fn managed_in(yaml: &str) -> Option<bool> {
    match startup_value_in(yaml, MANAGED)? {
        Value::Bool(b) => Some(b),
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
