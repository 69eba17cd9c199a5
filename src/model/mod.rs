//! The physics of (P1): gains, rates, propulsion energy, SEE, and the independent judge of a
//! plan (`evaluate`, `validate`), written from the paper's equations with no solver slack.

pub mod channel;
pub mod energy;
pub mod evaluate;
pub mod limits;
pub mod plan;
pub mod scenario;
mod tolerance;
pub mod validate;

pub use evaluate::{evaluate, Evaluation, SlotFigures};
pub use plan::Plan;
pub use scenario::Scenario;
pub use validate::{validate, Violation};
