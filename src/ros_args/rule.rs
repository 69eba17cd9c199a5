//! One rule of a command line: a `-p` parameter override or a `-r` remapping rule. Below
//! the files that parse (`rules.rs`), apply (`names.rs`) and collect (`args.rs`) them, so
//! that none of them depends on another for the types.

use std::fmt;

use crate::params::ParamValue;

/// One `-p [node:]name:=value` parameter override.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamOverride {
    /// The node-name prefix (`node` in `node:name:=value`): the override applies only to
    /// the node of that name (after remapping). `None` applies to every node.
    pub node: Option<String>,
    /// The parameter name, e.g. `horizon_s` (dotted names such as `a.b` are kept whole).
    pub name: String,
    /// The value, read as ROS 2 reads it ([`crate::params::parse_param_value`]).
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
