//! The house rules the source tree keeps, read from `src/` as text: no import circle between
//! sibling files (a path through what a directory's `mod.rs` imports counts as one into the
//! file it names), and no source file over 700 lines but the few allowed, the tests' under
//! `tests/` too. The path reader and the import graph are apart from the two rules.

mod circle_rule;
mod files;
mod graph;
mod line_rule;
mod paths;
