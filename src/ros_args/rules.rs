//! rcl's lexer for remapping and parameter rules, and the two rule parsers built on it (with
//! [`Remap::parse`] and [`ParamOverride::parse`], their faces on the types).

use super::error::{error_reason, invalid_value, RosArgsError};
use super::names::{validate_namespace, validate_node_name};
use super::rule::{ParamOverride, Remap, RemapKind, RemapScope};
use super::ROOT_NAMESPACE;
use crate::params::parse_param_value;

/// The lexemes of rcl's rule lexer (`rcl/lexer.h`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Lex {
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
pub(super) struct Lexeme<'a> {
    pub(super) kind: Lex,
    text: &'a str,
}

/// Split `text` into lexemes the way rcl's state machine does. Every lexeme is at least one
/// character long and ends on a character boundary.
pub(super) fn lex(text: &str) -> Vec<Lexeme<'_>> {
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
pub(super) fn parse_remap_rule(option: &str, rule: &str) -> Result<Remap, RosArgsError> {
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

/// The rule after `-p` / `--param`: `[node:]name:=value`, the name being dot-separated
/// parts of tokens and `/`.
pub(super) fn parse_param_rule(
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

impl ParamOverride {
    /// Parse the rule that follows `-p` (`[node:]name:=value`).
    pub fn parse(rule: &str) -> Result<Self, RosArgsError> {
        parse_param_rule("-p", rule, 0)
    }
}

impl Remap {
    /// Parse the rule that follows `-r` (`[node:]from:=to`, `__node:=name`, `__ns:=/ns`).
    pub fn parse(rule: &str) -> Result<Self, RosArgsError> {
        parse_remap_rule("-r", rule)
    }
}
