//! The memory ceiling (docs/bad-inputs.md, "Memory"), held by the real binary: each door is
//! fed a bomb (compressed data that inflates to gigabytes, records and CDR lengths that
//! claim more than is there, text files at and past their limits) with the process's
//! address space limited as `prlimit --as` would, and must answer with a clear error and
//! exit code, or within bounds: never abort, panic or be killed.

mod bombs;
mod files;
mod replay;
mod run;
