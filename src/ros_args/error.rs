//! Why a command line, a name or `ROS_DOMAIN_ID` was refused.

use thiserror::Error;

/// Why a command line, a name or `ROS_DOMAIN_ID` was refused. Every message names the
/// offending argument or value and the rule it breaks.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum RosArgsError {
    /// An option that takes a value came last, or was followed by `--` or another option.
    #[error("--ros-args: '{option}' needs {expected} after it")]
    MissingValue {
        /// The option as given (`-p`, `--params-file`, ...).
        option: String,
        /// What should follow it, e.g. "a rule 'name:=value'".
        expected: &'static str,
    },
    /// An option's value breaks a rule.
    #[error("--ros-args: invalid '{option} {value}': {reason}")]
    InvalidValue {
        /// The option as given.
        option: String,
        /// Its value as given.
        value: String,
        /// The rule it breaks.
        reason: String,
    },
    /// An argument in a `--ros-args` section that is no ROS argument.
    #[error("--ros-args: unknown ROS argument '{arg}'{}", unknown_hint(arg, suggestion.as_deref()))]
    UnknownArgument {
        /// The argument as given.
        arg: String,
        /// The known option it most resembles, if any is close.
        suggestion: Option<String>,
    },
    /// A node name, namespace, topic name or enclave that is not a valid ROS name.
    #[error("invalid {kind} '{name}': {reason}")]
    InvalidName {
        /// "node name", "namespace", "topic name" or "enclave".
        kind: &'static str,
        /// The name as given.
        name: String,
        /// The rule it breaks.
        reason: String,
    },
    /// A `ROS_DOMAIN_ID` that is not a domain id.
    #[error("ROS_DOMAIN_ID='{value}': {reason}")]
    InvalidDomainId {
        /// The variable's value as found.
        value: String,
        /// What is wrong with it.
        reason: String,
    },
}

fn unknown_hint(arg: &str, suggestion: Option<&str>) -> String {
    if let Some(s) = suggestion {
        format!(" (did you mean '{s}'?)")
    } else if arg.contains(":=") {
        " (a rule needs '-r' or '-p' before it)".to_owned()
    } else if !arg.starts_with('-') {
        " (end the ROS arguments with '--' before the program's own arguments)".to_owned()
    } else {
        String::new()
    }
}

pub(super) fn invalid_value(option: &str, value: &str, reason: impl Into<String>) -> RosArgsError {
    RosArgsError::InvalidValue {
        option: option.to_owned(),
        value: value.to_owned(),
        reason: reason.into(),
    }
}

pub(super) fn error_reason(e: &RosArgsError) -> String {
    match e {
        RosArgsError::InvalidName { reason, .. }
        | RosArgsError::InvalidValue { reason, .. }
        | RosArgsError::InvalidDomainId { reason, .. } => reason.clone(),
        other => other.to_string(),
    }
}
