//! Why a parameter, a scenario or a parameter file was rejected, and the constructors the
//! other files of the module build their errors with.

use std::path::PathBuf;

use thiserror::Error;

use super::value::format_double;
use super::ParamValue;

/// Why a parameter, a scenario or a parameter file was rejected.
///
/// The messages are meant for the user as they are: they name the file (when there is
/// one), the parameter, the offending value and the rule it breaks. A variant with a cause
/// (a file's I/O or YAML error, the error located in a file) says only its own part; the
/// cause is its `source()`, printed after it by [`crate::error_chain::Chain`].
#[derive(Debug, Error)]
pub enum ParamsError {
    /// The parameter file could not be read.
    #[error("{}: cannot read parameter file", path.display())]
    Io {
        /// The file as given.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        error: std::io::Error,
    },
    /// The parameter file is larger than any parameter file.
    #[error("{}: a parameter file of {bytes} bytes, more than the limit of {limit} bytes", path.display())]
    TooLarge {
        /// The file as given.
        path: PathBuf,
        /// Its size.
        bytes: u64,
        /// [`crate::model::limits::MAX_TEXT_FILE_BYTES`].
        limit: u64,
    },
    /// The text is not valid YAML (syntax error, duplicate key, ...).
    #[error("{origin}: invalid YAML")]
    Yaml {
        /// The file name or other origin of the text.
        origin: String,
        /// The parser's error, with line and column.
        #[source]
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
    /// A value outside the physics range of its parameter
    /// ([`crate::model::limits::PHYSICS_RANGES`]).
    #[error(
        "parameter '{name}' = {}: must be from {} to {}",
        format_double(*value),
        format_double(*min),
        format_double(*max)
    )]
    OutOfRange {
        /// The parameter.
        name: String,
        /// The offending value.
        value: f64,
        /// The range, inclusive.
        min: f64,
        max: f64,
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
    #[error("{origin}")]
    InFile {
        /// The file name or other origin of the text.
        origin: String,
        /// The error itself.
        #[source]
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
    pub(super) fn in_file(self, origin: &str) -> Self {
        ParamsError::InFile {
            origin: origin.to_owned(),
            error: Box::new(self),
        }
    }
}

pub(super) fn wrong_type(name: &str, expected: &'static str, value: &ParamValue) -> ParamsError {
    ParamsError::WrongType {
        name: name.to_owned(),
        expected,
        value: value.clone(),
    }
}

pub(super) fn invalid(name: &str, value: ParamValue, reason: impl Into<String>) -> ParamsError {
    ParamsError::Invalid {
        name: name.to_owned(),
        value,
        reason: reason.into(),
    }
}

pub(super) fn unsupported(name: &str, reason: impl Into<String>) -> ParamsError {
    ParamsError::Unsupported {
        name: name.to_owned(),
        reason: reason.into(),
    }
}
