//! `ParamValue`, the ROS 2 parameter kinds, written as YAML that ROS 2 reads back as the same
//! kind.

use std::fmt;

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
pub(super) fn format_double(x: f64) -> String {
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

pub(super) fn format_string(s: &str) -> String {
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
