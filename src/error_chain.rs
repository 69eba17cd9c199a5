//! An error as the user reads it: its own words, then each cause once, joined by ": ".
//! The house rule (`docs/DESIGN.md`, errors): an error's Display says only what its own
//! layer knows and its cause is its `source()`; whoever prints an error prints [`Chain`].

use std::error::Error;
use std::fmt;

/// Displays an error and every cause in its `source()` chain, each once: a cause whose text
/// is already part of what is printed (a foreign error that writes its cause into its own
/// message) is not printed again.
pub struct Chain<'a>(pub &'a (dyn Error + 'a));

impl fmt::Display for Chain<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&text(self.0))
    }
}

/// The text [`Chain`] displays.
pub fn text(e: &dyn Error) -> String {
    let mut out = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        let t = c.to_string();
        if !t.is_empty() && !out.contains(&t) {
            out.push_str(": ");
            out.push_str(&t);
        }
        cause = c.source();
    }
    out
}

/// The layers of an error's chain whose Display already holds their cause's text (the
/// house rule broken): each as (its text, its cause's text). Empty for a well-made chain.
pub fn repeated_causes(e: &dyn Error) -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut layer = Some(e);
    while let Some(l) = layer {
        if let Some(c) = l.source() {
            let (lt, ct) = (l.to_string(), c.to_string());
            if !ct.is_empty() && lt.contains(&ct) {
                found.push((lt, ct));
            }
        }
        layer = l.source();
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, thiserror::Error)]
    #[error("outer")]
    struct Outer(#[source] Inner);

    #[derive(Debug, thiserror::Error)]
    #[error("inner")]
    struct Inner(#[source] std::io::Error);

    /// A foreign-style error that writes its cause into its own message.
    #[derive(Debug, thiserror::Error)]
    #[error("wrapper: {0}")]
    struct Both(#[source] Inner);

    #[test]
    fn each_cause_is_printed_once_in_order() {
        let e = Outer(Inner(std::io::Error::other("disk on fire")));
        assert_eq!(text(&e), "outer: inner: disk on fire");
        assert_eq!(Chain(&e).to_string(), text(&e));
        assert!(repeated_causes(&e).is_empty());
        let both = Both(Inner(std::io::Error::other("disk on fire")));
        assert_eq!(text(&both), "wrapper: inner: disk on fire");
        assert_eq!(repeated_causes(&both).len(), 1);
    }
}
