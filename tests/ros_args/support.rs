//! What the argument tests share: parse a list that must be accepted or refused (with the
//! pieces its message must name), and a remap rule that must parse.

use relay_planner::ros_args::{parse, Parsed, Remap, RosArgsError};

pub(crate) fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| (*s).to_owned()).collect()
}

pub(crate) fn ok(list: &[&str]) -> Parsed {
    match parse(&args(list)) {
        Ok(parsed) => parsed,
        Err(e) => panic!("{list:?} was refused: {e}"),
    }
}

/// The error for `list`, whose message must contain every piece of `pieces`.
pub(crate) fn err(list: &[&str], pieces: &[&str]) -> RosArgsError {
    let e = match parse(&args(list)) {
        Ok(parsed) => panic!("{list:?} was accepted: {parsed:?}"),
        Err(e) => e,
    };
    let message = e.to_string();
    for piece in pieces {
        assert!(
            message.contains(piece),
            "message for {list:?} lacks {piece:?}: {message}"
        );
    }
    e
}

pub(crate) fn remap(rule: &str) -> Remap {
    Remap::parse(rule).unwrap_or_else(|e| panic!("{rule}: {e}"))
}
