//! rustdds 0.15.1 with relay_planner's fixes (`../fixes/*.patch`), which `build.rs` applies
//! to the registry's crate in `OUT_DIR`. See `../../README.md`.
#![allow(warnings, clippy::all, clippy::pedantic)]
// `include!` makes every `#[macro_export]` macro "macro-expanded"; rustdds names them by path.
#![allow(macro_expanded_macro_exports_accessed_by_absolute_paths)]

include!(concat!(env!("OUT_DIR"), "/rustdds/src/lib.rs"));
