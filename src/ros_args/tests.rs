//! Unit tests of the module's private parts.

use super::parse::suggest;
use super::rules::{lex, Lex};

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
