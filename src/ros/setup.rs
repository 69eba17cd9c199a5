//! Why a part of the node could not be made: ros2-client and RustDDS give their errors'
//! detail as Debug text only, so the detail is that text, beside what was being made.

use thiserror::Error;

/// A participant, node, topic, endpoint or service that could not be made.
#[derive(Debug, Error)]
#[error("ROS 2 setup failed ({what}): {detail}")]
pub struct SetupError {
    /// What was being made, e.g. "publisher relay/plan".
    pub what: String,
    /// The library's error, as its Debug text.
    pub detail: String,
}

/// The error of making `what`, from the library's error.
pub(super) fn setup<E: std::fmt::Debug>(what: impl Into<String>) -> impl FnOnce(E) -> SetupError {
    let what = what.into();
    move |e| SetupError {
        what,
        detail: format!("{e:?}"),
    }
}
