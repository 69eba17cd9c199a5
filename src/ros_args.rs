//! The ROS 2 command-line arguments (`--ros-args ... [--]`), parsed the way rcl parses them,
//! and the name resolution that rcl does with them: the node's name and namespace, topic
//! names (`foo`, `/foo`, `~/foo`) and remapping rules.
//!
//! ros2-client parses none of this, and `ros2 run` / `ros2 launch` pass it all on the
//! command line, e.g.
//!
//! ```text
//! relay_planner --ros-args -r __node:=planner -r __ns:=/uav1 --params-file /tmp/p.yaml \
//!     -p horizon_s:=150.0 -r /relay/source:=/gs/source --log-level debug -- extra
//! ```
//!
//! [`parse`] splits such a command line into the program's own arguments
//! ([`Parsed::user_args`]) and the ROS arguments, validated as rcl validates them (the
//! remapping and parameter rules follow rcl's lexer grammar), with errors that name the
//! offending argument and the rule it breaks. [`resolve_topic`] and [`apply_remaps`] are
//! `rcl_expand_topic_name` and `rcl_remap_topic_name`; [`domain_id_from_env`] reads
//! `ROS_DOMAIN_ID`.
//!
//! # The grammar
//!
//! Everything outside `--ros-args` sections is a user argument, kept in order. A section
//! starts at `--ros-args` and ends at `--` or at the end of the command line; there may be
//! several, and a `--ros-args` inside a section is ignored. Inside a section:
//!
//! | argument | meaning |
//! | --- | --- |
//! | `-p`/`--param [node:]name:=value` | parameter override; `value` is YAML ([`parse_param_value`]) |
//! | `--params-file FILE` | parameter file, repeatable, kept in order |
//! | `-r`/`--remap [node:]from:=to` | topic/service remap; `from` may start `rostopic://` or `rosservice://` |
//! | `-r [node:]__node:=name` (or `__name`) | node name |
//! | `-r [node:]__ns:=/ns` | node namespace |
//! | `--log-level LEVEL` / `--log-level logger:=LEVEL` | `unset`, `debug`, `info`, `warn`, `error`, `fatal`, any case |
//! | `--log-config-file FILE`, `--log-file-name NAME` | logging configuration |
//! | `-e`/`--enclave /enclave` | security enclave |
//! | `--{enable,disable}-{rosout,stdout,external-lib}-logs` | flags, recorded in order |
//!
//! Anything else in a section is an error (rclcpp and rclpy refuse unknown ROS arguments).
//! When rules conflict, rcl's choices hold: the first matching `__node`/`__ns`/topic remap
//! wins, the last default log level wins, and parameter overrides are applied in order so
//! the last one wins.
//!
//! # Where this differs from rcl, and why
//!
//! - A bare `from:=to` outside any section is a user argument here; rcl still reads it as
//!   a remapping in its long-deprecated pre-Foxy form.
//! - Parameter files are not opened here (this module is pure); [`crate::params`] reads
//!   them. rcl opens them while parsing the arguments.
//! - `-p` values are read by [`parse_param_value`], so text that is no ROS parameter value
//!   (a YAML mapping, say) becomes a string where rcl would refuse it.
//! - `__ns:=/ns/` (trailing `/`) is refused here; rcl's parser accepts it and node
//!   creation then fails on it.
//! - `ROS_DOMAIN_ID` must be plain decimal; rcl's `strtoul(.., 0)` would also read hex,
//!   octal (`010` is 8) and trailing junk (`12abc` is 12).
//! - A node-prefixed override `node:name:=value` applies to the node named `node` after
//!   remapping, whatever its namespace (as [`crate::params`] treats file sections); rclcpp
//!   compares the prefix with the fully qualified name `/node`.

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use thiserror::Error;

use crate::params::{parse_param_value, ParamValue, NODE_NAME};

/// The argument that starts a section of ROS arguments.
pub const ROS_ARGS_FLAG: &str = "--ros-args";
/// The argument that ends a section of ROS arguments.
pub const ROS_ARGS_END: &str = "--";
/// The root namespace, the namespace of a node that is given none.
pub const ROOT_NAMESPACE: &str = "/";
/// The largest ROS domain id accepted: DDS port numbers overflow 16 bits above it.
pub const MAX_DOMAIN_ID: u16 = 232;

/// rmw's limit on a node name.
const NODE_NAME_MAX_LENGTH: usize = 255;
/// rmw's limit on a fully qualified topic name (255 less 8 reserved for DDS prefixes).
const TOPIC_NAME_MAX_LENGTH: usize = 247;
/// rmw's limit on a namespace (room is left for the shortest topic, `/X`).
const NAMESPACE_MAX_LENGTH: usize = TOPIC_NAME_MAX_LENGTH - 2;
/// rcl's limit on an enclave name.
const ENCLAVE_MAX_LENGTH: usize = 255;

/// The logging flags that take no value.
const LOG_FLAGS: &[&str] = &[
    "--enable-rosout-logs",
    "--disable-rosout-logs",
    "--enable-stdout-logs",
    "--disable-stdout-logs",
    "--enable-external-lib-logs",
    "--disable-external-lib-logs",
];

/// Every option a section knows, for "did you mean" and for spotting a missing value.
const KNOWN_OPTIONS: &[&str] = &[
    ROS_ARGS_FLAG,
    ROS_ARGS_END,
    "-p",
    "--param",
    "--params-file",
    "-r",
    "--remap",
    "--log-level",
    "--log-config-file",
    "--log-file-name",
    "-e",
    "--enclave",
    "--enable-rosout-logs",
    "--disable-rosout-logs",
    "--enable-stdout-logs",
    "--disable-stdout-logs",
    "--enable-external-lib-logs",
    "--disable-external-lib-logs",
];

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

/// One `-p [node:]name:=value` parameter override.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamOverride {
    /// The node-name prefix (`node` in `node:name:=value`): the override applies only to
    /// the node of that name (after remapping). `None` applies to every node.
    pub node: Option<String>,
    /// The parameter name, e.g. `horizon_s` (dotted names such as `a.b` are kept whole).
    pub name: String,
    /// The value, read as ROS 2 reads it ([`parse_param_value`]).
    pub value: ParamValue,
    /// The value's text as given, for messages.
    pub value_text: String,
    /// How many `--params-file` arguments came before this override. rcl applies files and
    /// overrides in command-line order: a node applies `params_files[..files_before]`, then
    /// this override, and so on. The usual reading (all files, then all overrides) agrees
    /// whenever every `-p` follows every `--params-file`.
    pub files_before: usize,
}

impl ParamOverride {
    /// Parse the rule that follows `-p` (`[node:]name:=value`).
    pub fn parse(rule: &str) -> Result<Self, RosArgsError> {
        parse_param_rule("-p", rule, 0)
    }

    /// Whether the override applies to the node named `node_name` (after remapping).
    pub fn applies_to(&self, node_name: &str) -> bool {
        self.node.as_deref().is_none_or(|n| n == node_name)
    }
}

impl fmt::Display for ParamOverride {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(node) = &self.node {
            write!(f, "{node}:")?;
        }
        write!(f, "{}:={}", self.name, self.value_text)
    }
}

/// Which names a name remap applies to (`rostopic://` / `rosservice://` in the rule).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RemapScope {
    /// No scheme: topics and services.
    All,
    /// `rostopic://from:=to`.
    Topics,
    /// `rosservice://from:=to`.
    Services,
}

impl RemapScope {
    /// Whether the scope takes in topic names.
    pub fn includes_topics(self) -> bool {
        matches!(self, RemapScope::All | RemapScope::Topics)
    }

    /// Whether the scope takes in service names.
    pub fn includes_services(self) -> bool {
        matches!(self, RemapScope::All | RemapScope::Services)
    }
}

/// What a remapping rule does.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum RemapKind {
    /// `from:=to`: a topic or service name. Both sides are kept as written (relative,
    /// absolute or private `~/...`) and resolved against the node when matching.
    Name {
        /// Topics, services or both.
        scope: RemapScope,
        /// The name to match, without the scheme.
        from: String,
        /// Its replacement.
        to: String,
    },
    /// `__node:=name` (or `__name:=name`): the node's name.
    NodeName(String),
    /// `__ns:=/ns`: the node's namespace.
    Namespace(String),
}

/// One `-r [node:]rule` remapping rule.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Remap {
    /// The node-name prefix (`node` in `node:from:=to`): the rule applies only to that
    /// node. Name and namespace rules compare it with the node's original name and its
    /// remapped name respectively, topic rules with the remapped name (as rcl does).
    pub node: Option<String>,
    /// The rule.
    pub kind: RemapKind,
}

impl Remap {
    /// Parse the rule that follows `-r` (`[node:]from:=to`, `__node:=name`, `__ns:=/ns`).
    pub fn parse(rule: &str) -> Result<Self, RosArgsError> {
        parse_remap_rule("-r", rule)
    }

    /// Whether a rule with this prefix applies to the node named `node_name`.
    pub fn applies_to(&self, node_name: &str) -> bool {
        self.node.as_deref().is_none_or(|n| n == node_name)
    }
}

impl fmt::Display for Remap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(node) = &self.node {
            write!(f, "{node}:")?;
        }
        match &self.kind {
            RemapKind::Name { scope, from, to } => {
                let scheme = match scope {
                    RemapScope::All => "",
                    RemapScope::Topics => "rostopic://",
                    RemapScope::Services => "rosservice://",
                };
                write!(f, "{scheme}{from}:={to}")
            }
            RemapKind::NodeName(name) => write!(f, "__node:={name}"),
            RemapKind::Namespace(ns) => write!(f, "__ns:={ns}"),
        }
    }
}

/// A parsed command line.
///
/// Everything is kept in command-line order. [`Parsed::node_name`] and
/// [`Parsed::namespace`] are already resolved for this crate's node ([`NODE_NAME`]) with
/// rcl's rules, from the `__node` / `__ns` rules that are also in [`Parsed::remaps`]; for
/// another node use [`remapped_node_name`] and [`remapped_namespace`].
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

/// Split a command line (without argv\[0\]) into the program's own arguments and the ROS
/// arguments, validating the latter; see the module docs for the grammar.
pub fn parse(args: &[String]) -> Result<Parsed, RosArgsError> {
    let mut parsed = Parsed::default();
    let mut in_section = false;
    let mut i = 0;
    while i < args.len() {
        let arg = args[i].as_str();
        i += 1;
        if !in_section {
            if arg == ROS_ARGS_FLAG {
                in_section = true;
            } else {
                parsed.user_args.push(arg.to_owned());
            }
            continue;
        }
        let mut value = |expected| take_value(args, &mut i, arg, expected);
        match arg {
            ROS_ARGS_FLAG => {}
            ROS_ARGS_END => in_section = false,
            "-p" | "--param" => {
                let rule = value("a rule 'name:=value'")?;
                let files = parsed.params_files.len();
                parsed.params.push(parse_param_rule(arg, rule, files)?);
            }
            "-r" | "--remap" => {
                let rule = value("a rule 'from:=to'")?;
                parsed.remaps.push(parse_remap_rule(arg, rule)?);
            }
            "--params-file" => {
                let file = value("a parameter file")?;
                parsed.params_files.push(non_empty_path(arg, file)?);
            }
            "--log-level" => {
                let rule = value("a level or a rule 'logger:=level'")?;
                parse_log_level(arg, rule, &mut parsed)?;
            }
            "--log-config-file" => {
                let file = value("a logging configuration file")?;
                parsed.log_config_file = Some(non_empty_path(arg, file)?);
            }
            "--log-file-name" => {
                let name = value("a log file name")?;
                if name.is_empty() {
                    return Err(invalid_value(arg, name, "the log file name is empty"));
                }
                parsed.log_file_name = Some(name.to_owned());
            }
            "-e" | "--enclave" => {
                let enclave = value("an enclave name")?;
                // rcl_validate_enclave_name: the rules of a namespace; the root is the default.
                if enclave != ROOT_NAMESPACE {
                    if let Some(reason) = absolute_name_problem(enclave, ENCLAVE_MAX_LENGTH) {
                        return Err(invalid_value(arg, enclave, reason));
                    }
                }
                parsed.enclave = Some(enclave.to_owned());
            }
            flag if LOG_FLAGS.contains(&flag) => parsed.flags.push(flag.to_owned()),
            _ => {
                return Err(RosArgsError::UnknownArgument {
                    arg: arg.to_owned(),
                    suggestion: suggest(arg).map(str::to_owned),
                })
            }
        }
    }
    parsed.node_name = remapped_node_name(&parsed.remaps, NODE_NAME).map(str::to_owned);
    let node = parsed.effective_node_name().to_owned();
    parsed.namespace = remapped_namespace(&parsed.remaps, &node).map(str::to_owned);
    Ok(parsed)
}

/// The value after the option `option`, at `args[*i]`, moving `*i` past it. A missing
/// value is one that is absent, `--`, or another option.
fn take_value<'a>(
    args: &'a [String],
    i: &mut usize,
    option: &str,
    expected: &'static str,
) -> Result<&'a str, RosArgsError> {
    match args.get(*i).map(String::as_str) {
        Some(v) if !KNOWN_OPTIONS.contains(&v) => {
            *i += 1;
            Ok(v)
        }
        _ => Err(RosArgsError::MissingValue {
            option: option.to_owned(),
            expected,
        }),
    }
}

/// The name given to the node originally named `original` by the first `__node` rule that
/// applies to it (`rcl_remap_node_name`), or `None`.
pub fn remapped_node_name<'a>(remaps: &'a [Remap], original: &str) -> Option<&'a str> {
    remaps.iter().find_map(|r| match &r.kind {
        RemapKind::NodeName(name) if r.applies_to(original) => Some(name.as_str()),
        _ => None,
    })
}

/// The namespace given to the node named `node_name` (its remapped name, as rcl compares
/// it) by the first `__ns` rule that applies to it (`rcl_remap_node_namespace`), or `None`.
pub fn remapped_namespace<'a>(remaps: &'a [Remap], node_name: &str) -> Option<&'a str> {
    remaps.iter().find_map(|r| match &r.kind {
        RemapKind::Namespace(ns) if r.applies_to(node_name) => Some(ns.as_str()),
        _ => None,
    })
}

/// Resolve a topic name against a node, as `rcl_expand_topic_name`: absolute `/foo` stays,
/// relative `foo` becomes `/ns/foo`, private `~/foo` becomes `/ns/node/foo` (and `~` alone
/// `/ns/node`); the substitutions `{node}`, `{ns}` and `{namespace}` are replaced. The
/// name, the namespace, the node name and the result must all be valid ROS names.
pub fn resolve_topic(name: &str, namespace: &str, node_name: &str) -> Result<String, RosArgsError> {
    let invalid = |reason: String| RosArgsError::InvalidName {
        kind: "topic name",
        name: name.to_owned(),
        reason,
    };
    if let Some(reason) = topic_name_problem(name) {
        return Err(invalid(reason));
    }
    validate_node_name(node_name)?;
    validate_namespace(namespace)?;

    let mut expanded = match name.strip_prefix('~') {
        Some(rest) => format!("{}{rest}", join_namespace(namespace, node_name)),
        None => name.to_owned(),
    };
    if expanded.contains('{') {
        expanded = substitute(&expanded, namespace, node_name).map_err(invalid)?;
    }
    if !expanded.starts_with('/') {
        expanded = join_namespace(namespace, &expanded);
    }
    if let Some(reason) = absolute_name_problem(&expanded, TOPIC_NAME_MAX_LENGTH) {
        let reason = if expanded == name {
            reason
        } else {
            format!("it resolves to '{expanded}', which {reason}")
        };
        return Err(invalid(reason));
    }
    Ok(expanded)
}

/// Apply the first remapping rule that matches a resolved topic name, as
/// `rcl_remap_topic_name`: only topic rules (no scheme or `rostopic://`), only those without
/// a node prefix or with this node's name; each rule's `from` is resolved against the
/// node ([`resolve_topic`]) and compared with `resolved_topic`, and the first match returns
/// its resolved `to`. Without a match the name comes back unchanged.
pub fn apply_remaps(
    resolved_topic: &str,
    remaps: &[Remap],
    namespace: &str,
    node_name: &str,
) -> String {
    for remap in remaps {
        let RemapKind::Name { scope, from, to } = &remap.kind else {
            continue;
        };
        if !scope.includes_topics() || !remap.applies_to(node_name) {
            continue;
        }
        let Ok(from) = resolve_topic(from, namespace, node_name) else {
            continue;
        };
        if from == resolved_topic {
            // A parsed rule's `to` always resolves against a valid node; rcl would report
            // the error, and the name is left alone here.
            return resolve_topic(to, namespace, node_name)
                .unwrap_or_else(|_| resolved_topic.to_owned());
        }
    }
    resolved_topic.to_owned()
}

/// The ROS domain id from the value of `ROS_DOMAIN_ID` (pass `std::env::var("ROS_DOMAIN_ID")
/// .ok().as_deref()`): unset or empty is 0; otherwise a decimal integer from 0 to
/// [`MAX_DOMAIN_ID`], surrounding whitespace allowed.
pub fn domain_id_from_env(value: Option<&str>) -> Result<u16, RosArgsError> {
    let Some(raw) = value else { return Ok(0) };
    let text = raw.trim();
    if text.is_empty() {
        return Ok(0);
    }
    let invalid = |reason: String| RosArgsError::InvalidDomainId {
        value: raw.to_owned(),
        reason,
    };
    let range = format!("0 to {MAX_DOMAIN_ID}");
    if !text.bytes().all(|b| b.is_ascii_digit()) {
        return Err(invalid(format!(
            "not a domain id: expected a decimal integer from {range}"
        )));
    }
    if text.len() > 1 && text.starts_with('0') {
        return Err(invalid(format!(
            "leading zeros are ambiguous (rcl reads them as octal): write a decimal \
             integer from {range} without them"
        )));
    }
    match text.parse::<u16>() {
        Ok(id) if id <= MAX_DOMAIN_ID => Ok(id),
        _ => Err(invalid(format!(
            "domain id out of range: expected {range} (DDS ports overflow above \
             {MAX_DOMAIN_ID}; 0 to 101 is the safe range on Linux)"
        ))),
    }
}

/// Check a node name (`rmw_validate_node_name`): letters, digits and `_`, not starting
/// with a digit, at most 255 characters, no `/`.
pub fn validate_node_name(name: &str) -> Result<(), RosArgsError> {
    let reason = if name.is_empty() {
        Some("must not be empty".to_owned())
    } else if name.contains('/') {
        Some("must be a base name, without '/' (the namespace is set with __ns)".to_owned())
    } else if let Some(c) = name
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || *c == '_'))
    {
        Some(format!(
            "must contain only letters, digits and '_', found {c:?}"
        ))
    } else if name.starts_with(|c: char| c.is_ascii_digit()) {
        Some("must not start with a digit".to_owned())
    } else if name.len() > NODE_NAME_MAX_LENGTH {
        Some(format!(
            "is {} characters long, longer than {NODE_NAME_MAX_LENGTH}",
            name.len()
        ))
    } else {
        None
    };
    match reason {
        None => Ok(()),
        Some(reason) => Err(RosArgsError::InvalidName {
            kind: "node name",
            name: name.to_owned(),
            reason,
        }),
    }
}

/// Check a namespace (`rmw_validate_namespace`): absolute, `/`-separated tokens of letters,
/// digits and `_` that do not start with a digit, no `//`, no trailing `/` except the root
/// `/` itself, at most 245 characters.
pub fn validate_namespace(namespace: &str) -> Result<(), RosArgsError> {
    match absolute_name_problem(namespace, NAMESPACE_MAX_LENGTH) {
        Some(reason) if namespace != ROOT_NAMESPACE => Err(RosArgsError::InvalidName {
            kind: "namespace",
            name: namespace.to_owned(),
            reason,
        }),
        _ => Ok(()),
    }
}

/// `namespace` joined with a relative name: `/` + `a` is `/a`, `/ns` + `a` is `/ns/a`.
fn join_namespace(namespace: &str, name: &str) -> String {
    if namespace == ROOT_NAMESPACE {
        format!("/{name}")
    } else {
        format!("{namespace}/{name}")
    }
}

/// What is wrong with an absolute name (namespace, fully qualified topic, enclave): the
/// rules of `rmw_validate_namespace` / `rmw_validate_full_topic_name`. The root `/` alone
/// is refused here ("ends with '/'"); namespaces allow it.
fn absolute_name_problem(name: &str, max_length: usize) -> Option<String> {
    if name.is_empty() {
        return Some("must not be empty".to_owned());
    }
    if !name.starts_with('/') {
        return Some("must be absolute, starting with '/'".to_owned());
    }
    if name == ROOT_NAMESPACE {
        return Some("must name something below the root '/'".to_owned());
    }
    if let Some(c) = name
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || *c == '_' || *c == '/'))
    {
        return Some(format!(
            "must contain only letters, digits, '_' and '/' separators, found {c:?}"
        ));
    }
    if name.contains("//") {
        return Some("must not contain '//' (an empty token)".to_owned());
    }
    if name.ends_with('/') {
        return Some("must not end with '/' (only the root '/' does)".to_owned());
    }
    if let Some(token) = name
        .split('/')
        .find(|t| t.starts_with(|c: char| c.is_ascii_digit()))
    {
        return Some(format!("has a token that starts with a digit ('{token}')"));
    }
    if name.len() > max_length {
        return Some(format!(
            "is {} characters long, longer than {max_length}",
            name.len()
        ));
    }
    None
}

/// What is wrong with a topic name before expansion (`rcl_validate_topic_name`).
fn topic_name_problem(name: &str) -> Option<String> {
    if name.is_empty() {
        return Some("must not be empty".to_owned());
    }
    if name.starts_with(|c: char| c.is_ascii_digit()) {
        return Some("must not start with a digit".to_owned());
    }
    if name.ends_with('/') {
        return Some("must not end with '/'".to_owned());
    }
    let mut open_brace: Option<usize> = None;
    for (i, c) in name.char_indices() {
        match c {
            c if c.is_ascii_alphanumeric() => {
                if c.is_ascii_digit() && open_brace.is_some_and(|b| b + 1 == i) {
                    return Some("a substitution must not start with a digit".to_owned());
                }
            }
            '_' => {}
            '/' if open_brace.is_some() => {
                return Some("a substitution must contain only letters, digits and '_'".to_owned())
            }
            '/' => {}
            '~' if i != 0 => return Some("'~' is allowed only as the first character".to_owned()),
            '~' => {}
            '{' if open_brace.is_some() => return Some("substitutions must not nest".to_owned()),
            '{' => open_brace = Some(i),
            '}' if open_brace.is_none() => return Some("has an unmatched '}'".to_owned()),
            '}' => open_brace = None,
            c if open_brace.is_some() => {
                return Some(format!(
                    "a substitution must contain only letters, digits and '_', found {c:?}"
                ))
            }
            c => {
                return Some(format!(
                    "must contain only letters, digits, '_', '/', '~', '{{' and '}}', found {c:?}"
                ))
            }
        }
    }
    if open_brace.is_some() {
        return Some("has an unmatched '{'".to_owned());
    }
    if name.starts_with('~') && name.len() > 1 && !name.starts_with("~/") {
        return Some("'~' must be followed by '/'".to_owned());
    }
    if let Some(token) = name
        .split('/')
        .skip(1)
        .find(|t| t.starts_with(|c: char| c.is_ascii_digit()))
    {
        return Some(format!("has a token that starts with a digit ('{token}')"));
    }
    None
}

/// Replace `{node}`, `{ns}` and `{namespace}` in a validated topic name.
fn substitute(name: &str, namespace: &str, node_name: &str) -> Result<String, String> {
    let mut out = String::with_capacity(name.len());
    let mut rest = name;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let Some(close) = after.find('}') else {
            return Err("has an unmatched '{'".to_owned());
        };
        match &after[..close] {
            "node" => out.push_str(node_name),
            "ns" | "namespace" => out.push_str(namespace),
            other => {
                return Err(format!(
                    "unknown substitution '{{{other}}}' (known: {{node}}, {{ns}}, {{namespace}})"
                ))
            }
        }
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    Ok(out)
}

fn invalid_value(option: &str, value: &str, reason: impl Into<String>) -> RosArgsError {
    RosArgsError::InvalidValue {
        option: option.to_owned(),
        value: value.to_owned(),
        reason: reason.into(),
    }
}

fn non_empty_path(option: &str, path: &str) -> Result<PathBuf, RosArgsError> {
    if path.is_empty() {
        Err(invalid_value(option, path, "the file name is empty"))
    } else {
        Ok(PathBuf::from(path))
    }
}

/// `--log-level LEVEL` or `--log-level logger:=LEVEL`, into `parsed`.
fn parse_log_level(option: &str, rule: &str, parsed: &mut Parsed) -> Result<(), RosArgsError> {
    let invalid = |reason: String| invalid_value(option, rule, reason);
    match rule.split_once(":=") {
        None => parsed.log_level = Some(rule.parse().map_err(invalid)?),
        Some(("", _)) => return Err(invalid("the logger name before ':=' is empty".to_owned())),
        Some((logger, level)) => {
            let level: LogLevel = level.parse().map_err(invalid)?;
            match parsed.logger_levels.iter_mut().find(|(l, _)| l == logger) {
                Some(entry) => entry.1 = level,
                None => parsed.logger_levels.push((logger.to_owned(), level)),
            }
        }
    }
    Ok(())
}

// --- rcl's lexer for remapping and parameter rules -----------------------------------------

/// The lexemes of rcl's rule lexer (`rcl/lexer.h`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Lex {
    /// `~/`
    TildeSlash,
    /// `rosservice://`
    UrlService,
    /// `rostopic://`
    UrlTopic,
    /// `:` not followed by `=`
    Colon,
    /// `__node` or `__name`
    Node,
    /// `__ns`
    Ns,
    /// `:=`
    Separator,
    /// `\1` .. `\9`
    Backref,
    /// A name token: a letter or `_`, then letters, digits and single `_`s.
    Token,
    /// `/`
    Slash,
    /// `*`
    WildOne,
    /// `**`
    WildMulti,
    /// `.`
    Dot,
    /// Anything else (one character).
    Unknown,
}

#[derive(Debug, Clone, Copy)]
struct Lexeme<'a> {
    kind: Lex,
    text: &'a str,
}

/// Split `text` into lexemes the way rcl's state machine does. Every lexeme is at least one
/// character long and ends on a character boundary.
fn lex(text: &str) -> Vec<Lexeme<'_>> {
    let mut out = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        let (kind, len) = next_lexeme(rest);
        let (lexeme, tail) = rest.split_at(len);
        out.push(Lexeme { kind, text: lexeme });
        rest = tail;
    }
    out
}

fn next_lexeme(s: &str) -> (Lex, usize) {
    let b = s.as_bytes();
    let next = b.get(1).copied();
    match b[0] {
        b'/' => (Lex::Slash, 1),
        b'.' => (Lex::Dot, 1),
        b'\\' if matches!(next, Some(b'1'..=b'9')) => (Lex::Backref, 2),
        b'~' if next == Some(b'/') => (Lex::TildeSlash, 2),
        b':' if next == Some(b'=') => (Lex::Separator, 2),
        b':' => (Lex::Colon, 1),
        b'*' if next == Some(b'*') => (Lex::WildMulti, 2),
        b'*' => (Lex::WildOne, 1),
        b'_' if next == Some(b'_') => {
            if s.starts_with("__ns") {
                (Lex::Ns, 4)
            } else if s.starts_with("__node") || s.starts_with("__name") {
                (Lex::Node, 6)
            } else {
                (Lex::Unknown, 1)
            }
        }
        c if c == b'_' || c.is_ascii_alphabetic() => {
            if s.starts_with("rostopic://") {
                (Lex::UrlTopic, 11)
            } else if s.starts_with("rosservice://") {
                (Lex::UrlService, 13)
            } else {
                (Lex::Token, token_length(b))
            }
        }
        _ => (Lex::Unknown, s.chars().next().map_or(1, char::len_utf8)),
    }
}

/// The length of the token at the start of `b` (which starts with a letter, or with `_`
/// not followed by `_`): letters and digits, and `_` only when not after another `_`.
fn token_length(b: &[u8]) -> usize {
    let mut after_underscore = b[0] == b'_';
    let mut len = 1;
    while let Some(&c) = b.get(len) {
        if c.is_ascii_alphanumeric() {
            after_underscore = false;
        } else if c == b'_' && !after_underscore {
            after_underscore = true;
        } else {
            break;
        }
        len += 1;
    }
    len
}

/// Why `lexeme` cannot stand where a name token (or separator) was expected.
fn unexpected(lexeme: &Lexeme<'_>) -> String {
    match lexeme.kind {
        Lex::Unknown => match lexeme.text.chars().next() {
            Some(c) if c.is_ascii_digit() => "a name token must not start with a digit".to_owned(),
            Some('_') => "'__' is reserved for '__node', '__name' and '__ns'".to_owned(),
            Some('~') => "'~' is allowed only at the start, as '~/'".to_owned(),
            Some('{' | '}') => "substitutions such as '{node}' are not allowed in rules".to_owned(),
            Some('\\') => "'\\' is allowed only in backreferences '\\1'..'\\9'".to_owned(),
            Some(c) if c.is_whitespace() => "whitespace is not allowed".to_owned(),
            Some(c) => {
                format!("{c:?} is not allowed (names use letters, digits, '_' and '/' separators)")
            }
            None => "unexpected end".to_owned(),
        },
        Lex::Token => "'__' is not allowed inside a name".to_owned(),
        Lex::Node | Lex::Ns => {
            format!("'{}' is reserved and cannot be part of a name", lexeme.text)
        }
        Lex::WildOne | Lex::WildMulti => {
            format!("wildcard '{}' is not implemented by ROS 2", lexeme.text)
        }
        Lex::Backref => "backreferences are not implemented by ROS 2".to_owned(),
        Lex::Slash => "a name must not contain '//' (an empty token)".to_owned(),
        Lex::TildeSlash => "'~/' is allowed only at the start of a name".to_owned(),
        Lex::UrlTopic | Lex::UrlService => format!(
            "'{}' is allowed only at the start of the name being remapped",
            lexeme.text
        ),
        Lex::Colon => "':' is allowed only after a node name prefix ('node:...')".to_owned(),
        Lex::Separator => "':=' may appear only once".to_owned(),
        Lex::Dot => "'.' is not allowed in a topic or service name".to_owned(),
    }
}

/// A node-name prefix `TOKEN ':'` at the start of `lexemes`, if any, and the rest.
fn node_prefix<'a, 'b>(
    lexemes: &'b [Lexeme<'a>],
) -> Result<(Option<&'a str>, &'b [Lexeme<'a>]), String> {
    match lexemes {
        [first, second, rest @ ..] if first.kind == Lex::Token && second.kind == Lex::Colon => {
            Ok((Some(first.text), rest))
        }
        [first, ..] if first.kind == Lex::Colon => {
            Err("the node name before ':' is empty".to_owned())
        }
        _ => Ok((None, lexemes)),
    }
}

/// Check a topic or service name in a rule: `['/' | '~/'] TOKEN ('/' TOKEN)*`.
fn check_rule_name(lexemes: &[Lexeme<'_>], what: &str) -> Result<(), String> {
    let mut i = usize::from(matches!(
        lexemes.first().map(|l| l.kind),
        Some(Lex::Slash | Lex::TildeSlash)
    ));
    if lexemes.len() == 1 && lexemes[0].kind == Lex::Slash {
        return Err(format!("{what} '/' is the root, not a name"));
    }
    loop {
        match lexemes.get(i) {
            None if i == 0 => return Err(format!("{what} is empty")),
            None => return Err(format!("{what} must not end with '/'")),
            Some(l) if l.kind == Lex::Token => i += 1,
            Some(l) => return Err(unexpected(l)),
        }
        match lexemes.get(i) {
            None => return Ok(()),
            Some(l) if l.kind == Lex::Slash => i += 1,
            Some(l) => return Err(unexpected(l)),
        }
    }
}

/// The rule after `-r` / `--remap`.
fn parse_remap_rule(option: &str, rule: &str) -> Result<Remap, RosArgsError> {
    let invalid = |reason: String| invalid_value(option, rule, reason);
    let Some((lhs, rhs)) = rule.split_once(":=") else {
        return Err(invalid(
            "expected a rule 'from:=to', '__node:=name' or '__ns:=/namespace'".to_owned(),
        ));
    };
    let lexemes = lex(lhs);
    let (node, rest) = node_prefix(&lexemes).map_err(invalid)?;
    let node = node.map(str::to_owned);
    let kind = match rest {
        [] if node.is_some() => {
            return Err(invalid(
                "nothing to remap after the node name prefix".to_owned(),
            ))
        }
        [] => return Err(invalid("nothing to remap before ':='".to_owned())),
        [first] if first.kind == Lex::Node => {
            node_name_replacement(rhs).map_err(invalid)?;
            RemapKind::NodeName(rhs.to_owned())
        }
        [first] if first.kind == Lex::Ns => {
            namespace_replacement(rhs).map_err(invalid)?;
            RemapKind::Namespace(rhs.to_owned())
        }
        [first, second, ..] if matches!(first.kind, Lex::Node | Lex::Ns) => {
            return Err(invalid(format!(
                "'{}' must be followed directly by ':=', found '{}'",
                first.text, second.text
            )))
        }
        _ => {
            let (scope, from) = match rest[0].kind {
                Lex::UrlTopic => (RemapScope::Topics, &rest[1..]),
                Lex::UrlService => (RemapScope::Services, &rest[1..]),
                _ => (RemapScope::All, rest),
            };
            check_rule_name(from, "the name to remap").map_err(invalid)?;
            check_rule_name(&lex(rhs), "the replacement").map_err(invalid)?;
            let from_text: String = from.iter().map(|l| l.text).collect();
            RemapKind::Name {
                scope,
                from: from_text,
                to: rhs.to_owned(),
            }
        }
    };
    Ok(Remap { node, kind })
}

/// The replacement in `__node:=name`: a single token.
fn node_name_replacement(name: &str) -> Result<(), String> {
    match lex(name).as_slice() {
        [] => Err("the new node name is empty".to_owned()),
        [token] if token.kind == Lex::Token => match validate_node_name(name) {
            Ok(()) => Ok(()),
            Err(e) => Err(format!("the node name {}", error_reason(&e))),
        },
        lexemes => {
            if lexemes
                .iter()
                .any(|l| matches!(l.kind, Lex::Slash | Lex::TildeSlash))
            {
                return Err(
                    "a node name must be a base name, without '/' (set the namespace \
                            with __ns:=/namespace)"
                        .to_owned(),
                );
            }
            // The first lexeme that is not a lone leading token; two tokens in a row come
            // from a '__' inside the name.
            let skip = usize::from(lexemes[0].kind == Lex::Token);
            Err(lexemes
                .get(skip)
                .map_or_else(|| "invalid node name".to_owned(), unexpected))
        }
    }
}

/// The replacement in `__ns:=/namespace`: `/` or `'/' TOKEN ('/' TOKEN)*`.
fn namespace_replacement(namespace: &str) -> Result<(), String> {
    if namespace.is_empty() {
        return Err("the new namespace is empty (the root namespace is '/')".to_owned());
    }
    if namespace == ROOT_NAMESPACE {
        return Ok(());
    }
    if !namespace.starts_with('/') {
        return Err(format!(
            "a namespace must be absolute, starting with '/' (e.g. '/{}')",
            namespace.trim_start_matches('~').trim_start_matches('/')
        ));
    }
    if namespace.len() > 1 && namespace.ends_with('/') {
        return Err("a namespace must not end with '/' (only the root '/' does)".to_owned());
    }
    check_rule_name(&lex(namespace), "the namespace")?;
    match validate_namespace(namespace) {
        Ok(()) => Ok(()),
        Err(e) => Err(format!("the namespace {}", error_reason(&e))),
    }
}

fn error_reason(e: &RosArgsError) -> String {
    match e {
        RosArgsError::InvalidName { reason, .. }
        | RosArgsError::InvalidValue { reason, .. }
        | RosArgsError::InvalidDomainId { reason, .. } => reason.clone(),
        other => other.to_string(),
    }
}

/// The rule after `-p` / `--param`: `[node:]name:=value`, the name being dot-separated
/// parts of tokens and `/`.
fn parse_param_rule(
    option: &str,
    rule: &str,
    files_before: usize,
) -> Result<ParamOverride, RosArgsError> {
    let invalid = |reason: String| invalid_value(option, rule, reason);
    let Some((lhs, value_text)) = rule.split_once(":=") else {
        return Err(invalid(
            "expected a rule 'name:=value' (or 'node_name:name:=value')".to_owned(),
        ));
    };
    let lexemes = lex(lhs);
    let (node, name_lexemes) = node_prefix(&lexemes).map_err(invalid)?;
    let name: String = name_lexemes.iter().map(|l| l.text).collect();
    let mut i = 0;
    loop {
        let start = i;
        while name_lexemes
            .get(i)
            .is_some_and(|l| matches!(l.kind, Lex::Token | Lex::Slash))
        {
            i += 1;
        }
        if i == start {
            let reason = match name_lexemes.get(i) {
                None if start == 0 => "the parameter name is empty".to_owned(),
                None => "the parameter name must not end with '.'".to_owned(),
                Some(l) if l.kind == Lex::Dot => {
                    "the parameter name has an empty part ('..' or a leading '.')".to_owned()
                }
                Some(l) => unexpected(l),
            };
            return Err(invalid(reason));
        }
        match name_lexemes.get(i) {
            None => break,
            Some(l) if l.kind == Lex::Dot => i += 1,
            Some(l) if l.kind == Lex::Colon => {
                return Err(invalid(
                    "only one node name prefix ('node:') is allowed, and it must be a plain \
                     node name"
                        .to_owned(),
                ))
            }
            Some(l) => return Err(invalid(unexpected(l))),
        }
    }
    if value_text.is_empty() {
        return Err(invalid(format!(
            "no value after ':=' (for an empty string write {name}:=\"''\")"
        )));
    }
    Ok(ParamOverride {
        node: node.map(str::to_owned),
        name,
        value: parse_param_value(value_text),
        value_text: value_text.to_owned(),
        files_before,
    })
}

/// The known option closest to `arg`, if it is close (a typo or a wrong dash count).
fn suggest(arg: &str) -> Option<&'static str> {
    if !arg.starts_with('-') || arg.len() > 64 {
        return None;
    }
    KNOWN_OPTIONS
        .iter()
        .filter(|o| o.len() > 2)
        .map(|o| (strsim::levenshtein(arg, o), *o))
        .filter(|(d, o)| *d <= 2.max(o.len() / 5))
        .min_by_key(|(d, _)| *d)
        .map(|(_, o)| o)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<Lex> {
        lex(text).iter().map(|l| l.kind).collect()
    }

    #[test]
    fn lexer_follows_rcl() {
        use Lex::*;
        assert_eq!(kinds("/relay/source"), [Slash, Token, Slash, Token]);
        assert_eq!(kinds("~/a"), [TildeSlash, Token]);
        assert_eq!(kinds("rostopic://a"), [UrlTopic, Token]);
        assert_eq!(kinds("rostopic:a"), [Token, Colon, Token]);
        assert_eq!(kinds("rosservice://a"), [UrlService, Token]);
        assert_eq!(kinds("__node"), [Node]);
        assert_eq!(kinds("__name"), [Node]);
        assert_eq!(kinds("__nsx"), [Ns, Token]);
        assert_eq!(kinds("__x"), [Unknown, Token]);
        assert_eq!(kinds("a__b"), [Token, Token]);
        assert_eq!(kinds("a_"), [Token]);
        assert_eq!(kinds("_"), [Token]);
        assert_eq!(kinds("_1"), [Token]);
        assert_eq!(kinds("1a"), [Unknown, Token]);
        assert_eq!(kinds("a.b:=c"), [Token, Dot, Token, Separator, Token]);
        assert_eq!(kinds("**"), [WildMulti]);
        assert_eq!(kinds("\\1"), [Backref]);
        assert_eq!(kinds("é"), [Unknown]);
    }

    #[test]
    fn suggestions() {
        assert_eq!(suggest("--param-file"), Some("--params-file"));
        assert_eq!(suggest("--remapp"), Some("--remap"));
        assert_eq!(suggest("--log_level"), Some("--log-level"));
        assert_eq!(suggest("--frobnicate"), None);
    }
}
