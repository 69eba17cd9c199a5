//! The node's parameter reference, the table of `docs/node.md`: built from the descriptors
//! `ros2 param describe` shows and the engine's rule for when a set applies, so the document
//! and the node cannot disagree (`relay_planner params --reference` prints it; a test
//! compares it with the document).

use std::fmt::Write as _;
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};

use super::parameters::{descriptor, Store, MISSION_FIXED, USE_SIM_TIME, WHOLE_SCENARIO};
use crate::engine::{MISSION_PARAMETERS, NODE_PARAMETERS};
use crate::model::Scenario;
use crate::params::{self, MANAGED, STATE_FILE};

/// When a valid set of `name` takes effect on a running node.
fn applies(name: &str) -> &'static str {
    if name == USE_SIM_TIME || name == STATE_FILE || name == MANAGED {
        "start-up (read only)"
    } else if MISSION_PARAMETERS.contains(&name) {
        "between missions"
    } else if NODE_PARAMETERS.contains(&name) {
        "at once"
    } else {
        "replan"
    }
}

/// The parameter table as Markdown, one row per declared parameter in the node's order,
/// with the defaults of the embedded scenario (the paper's).
pub fn parameter_reference() -> String {
    let store = Store {
        scenario: Arc::new(Mutex::new(Scenario::paper())),
        use_sim_time: false,
        state_file: String::new(),
        mission_active: Arc::new(AtomicBool::new(false)),
        managed: None,
    };
    let mut out = String::from(
        "| name | type | unit | default | range and constraints | a set applies | meaning |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for name in store.names() {
        let d = descriptor(&store, &name);
        let value = store.value(&name).expect("every listed name has a value");
        let info = params::PARAMETERS.iter().find(|p| p.name == name);
        let unit = info.map_or("", |p| p.unit);
        let meaning = info.map_or(d.description.as_str(), |p| p.description);
        let constraints = d
            .additional_constraints
            .trim_start_matches(MISSION_FIXED)
            .trim_end_matches(WHOLE_SCENARIO);
        let _ = writeln!(
            out,
            "| `{name}` | {} | {unit} | `{value}` | {constraints} | {} | {meaning} |",
            value.type_name(),
            applies(&name),
        );
    }
    out
}
