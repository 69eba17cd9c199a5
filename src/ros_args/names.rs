//! Node names, namespaces and topic names: validation, expansion (`rcl_expand_topic_name`),
//! remapping (`rcl_remap_topic_name`), and `ROS_DOMAIN_ID`.

use super::error::RosArgsError;
use super::rule::{Remap, RemapKind};
use super::{
    MAX_DOMAIN_ID, NAMESPACE_MAX_LENGTH, NODE_NAME_MAX_LENGTH, ROOT_NAMESPACE,
    TOPIC_NAME_MAX_LENGTH,
};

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
pub(super) fn join_namespace(namespace: &str, name: &str) -> String {
    if namespace == ROOT_NAMESPACE {
        format!("/{name}")
    } else {
        format!("{namespace}/{name}")
    }
}

/// What is wrong with an absolute name (namespace, fully qualified topic, enclave): the
/// rules of `rmw_validate_namespace` / `rmw_validate_full_topic_name`. The root `/` alone
/// is refused here ("ends with '/'"); namespaces allow it.
pub(super) fn absolute_name_problem(name: &str, max_length: usize) -> Option<String> {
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
