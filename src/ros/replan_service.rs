//! The `~/replan` service's answer (`std_srvs/srv/Trigger`), from what the engine decided.

use crate::engine::{Engine, Output};
use crate::msgs::std_srvs::TriggerResponse;

/// The replan service's answer: success when a solve was requested or is queued, otherwise
/// the reason the engine logged.
pub(super) fn replan_response(engine: &Engine, outputs: &[Output]) -> TriggerResponse {
    let requested = outputs.iter().find_map(|o| match o {
        Output::SolveRequested(r) => Some(r.trigger.clone()),
        _ => None,
    });
    if let Some(trigger) = requested {
        return TriggerResponse {
            success: true,
            message: format!("solving ({trigger})"),
        };
    }
    if engine.replan_wanted() {
        return TriggerResponse {
            success: true,
            message: format!(
                "replan queued behind the running solve or the minimum interval (solver: {})",
                engine.diagnostics().solver_status
            ),
        };
    }
    let reason = outputs
        .iter()
        .rev()
        .find_map(|o| match o {
            Output::Log(_, m) => Some(m.clone()),
            _ => None,
        })
        .unwrap_or_else(|| "nothing to replan".into());
    TriggerResponse {
        success: false,
        message: reason,
    }
}
