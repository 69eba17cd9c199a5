//! The replanning engine driven by a scripted clock, with solves run inline: one file per
//! job (start-up, the lead, triggers, the fallback, the ledger, clocks, anytime legs, the
//! state file, refused inputs), the shared drivers in `support`.

mod anytime;
mod clocks;
mod fallback;
mod lead;
mod ledger;
mod refusals;
mod resume;
mod startup;
mod support;
mod triggers;
