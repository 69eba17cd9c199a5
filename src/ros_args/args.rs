//! What a command line's ROS arguments give: log levels and the [`Parsed`] whole (its
//! parameter overrides and remapping rules are in `rule.rs`).

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use super::error::RosArgsError;
use super::names::{apply_remaps, join_namespace, resolve_topic};
use super::rule::{ParamOverride, Remap};
use super::ROOT_NAMESPACE;
use crate::params::NODE_NAME;

/// A logging severity, as `--log-level` takes it (any case).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum LogLevel {
    /// `unset`: fall back to the parent logger's level (for the default: rcutils' default).
    Unset,
    /// `debug`.
    Debug,
    /// `info`.
    Info,
    /// `warn`.
    Warn,
    /// `error`.
    Error,
    /// `fatal`.
    Fatal,
}

impl LogLevel {
    /// The name rcutils uses (`DEBUG`, `INFO`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            LogLevel::Unset => "UNSET",
            LogLevel::Debug => "DEBUG",
            LogLevel::Info => "INFO",
            LogLevel::Warn => "WARN",
            LogLevel::Error => "ERROR",
            LogLevel::Fatal => "FATAL",
        }
    }
}

impl fmt::Display for LogLevel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for LogLevel {
    type Err = String;

    /// Case-insensitive, as `rcutils_logging_severity_level_from_string`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        [
            LogLevel::Unset,
            LogLevel::Debug,
            LogLevel::Info,
            LogLevel::Warn,
            LogLevel::Error,
            LogLevel::Fatal,
        ]
        .into_iter()
        .find(|level| level.as_str().eq_ignore_ascii_case(s))
        .ok_or_else(|| {
            format!("'{s}' is no log level (expected unset, debug, info, warn, error or fatal)")
        })
    }
}

/// A parsed command line.
///
/// Everything is kept in command-line order. [`Parsed::node_name`] and
/// [`Parsed::namespace`] are already resolved for this crate's node ([`NODE_NAME`]) with
/// rcl's rules, from the `__node` / `__ns` rules that are also in [`Parsed::remaps`]; for
/// another node use [`super::remapped_node_name`] and [`super::remapped_namespace`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Parsed {
    /// The program's own arguments: everything outside `--ros-args ... [--]`, in order.
    pub user_args: Vec<String>,
    /// The `-p` / `--param` overrides, node-prefixed ones included; see
    /// [`Parsed::params_for`].
    pub params: Vec<ParamOverride>,
    /// The `--params-file` files, in order (not opened here).
    pub params_files: Vec<PathBuf>,
    /// Every `-r` / `--remap` rule, in order: names, `__node` and `__ns` rules.
    pub remaps: Vec<Remap>,
    /// The node's name if a `__node` rule renames [`NODE_NAME`] (the first rule that
    /// applies wins); `None` keeps [`NODE_NAME`].
    pub node_name: Option<String>,
    /// The node's namespace if a `__ns` rule applies to the (remapped) node (the first
    /// wins); `None` keeps the namespace the node chooses, normally `/`.
    pub namespace: Option<String>,
    /// The default log level: the last `--log-level LEVEL`.
    pub log_level: Option<LogLevel>,
    /// Per-logger levels from `--log-level logger:=LEVEL`, in order of first mention; a
    /// logger given twice keeps its last level.
    pub logger_levels: Vec<(String, LogLevel)>,
    /// `--log-config-file FILE` (the last one).
    pub log_config_file: Option<PathBuf>,
    /// `--log-file-name NAME` (the last one): the log file's name prefix.
    pub log_file_name: Option<String>,
    /// `--enclave` / `-e` (the last one).
    pub enclave: Option<String>,
    /// The logging flags (`--disable-rosout-logs`, ...) as given, in order.
    pub flags: Vec<String>,
}

impl Parsed {
    /// The node's name: [`Parsed::node_name`] or [`NODE_NAME`].
    pub fn effective_node_name(&self) -> &str {
        self.node_name.as_deref().unwrap_or(NODE_NAME)
    }

    /// The node's namespace: [`Parsed::namespace`] or the root `/`.
    pub fn effective_namespace(&self) -> &str {
        self.namespace.as_deref().unwrap_or(ROOT_NAMESPACE)
    }

    /// The node's fully qualified name, e.g. `/uav1/planner`.
    pub fn fully_qualified_name(&self) -> String {
        join_namespace(self.effective_namespace(), self.effective_node_name())
    }

    /// The overrides that apply to the node named `node_name` (after remapping), in
    /// command-line order: apply them in turn, so a later one wins.
    pub fn params_for<'a>(
        &'a self,
        node_name: &'a str,
    ) -> impl Iterator<Item = &'a ParamOverride> + 'a {
        self.params.iter().filter(move |p| p.applies_to(node_name))
    }

    /// [`Parsed::params_for`] this node ([`Parsed::effective_node_name`]).
    pub fn node_params(&self) -> Vec<&ParamOverride> {
        self.params_for(self.effective_node_name()).collect()
    }

    /// A topic name as this node publishes or subscribes it: resolved against the node's
    /// namespace and name ([`resolve_topic`]), then remapped ([`apply_remaps`]).
    pub fn resolve_topic(&self, name: &str) -> Result<String, RosArgsError> {
        let (ns, node) = (self.effective_namespace(), self.effective_node_name());
        let resolved = resolve_topic(name, ns, node)?;
        Ok(apply_remaps(&resolved, &self.remaps, ns, node))
    }

    /// Whether logs go to `/rosout` (`--enable/--disable-rosout-logs`, the last wins).
    pub fn rosout_logs(&self) -> bool {
        self.log_output("rosout-logs")
    }

    /// Whether logs go to the console (`--enable/--disable-stdout-logs`, the last wins).
    pub fn stdout_logs(&self) -> bool {
        self.log_output("stdout-logs")
    }

    /// Whether the external logging library is used (`--enable/--disable-external-lib-logs`).
    pub fn external_lib_logs(&self) -> bool {
        self.log_output("external-lib-logs")
    }

    fn log_output(&self, suffix: &str) -> bool {
        self.flags
            .iter()
            .rev()
            .find_map(|flag| {
                if flag.strip_prefix("--enable-") == Some(suffix) {
                    Some(true)
                } else if flag.strip_prefix("--disable-") == Some(suffix) {
                    Some(false)
                } else {
                    None
                }
            })
            .unwrap_or(true)
    }
}
