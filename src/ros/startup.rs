//! What the node starts from: the scenario and the start-up parameters of its command line
//! and parameter files, the endpoints' type hashes announced before it joins the graph, and
//! the signals that stop it.

use futures::StreamExt;

use super::{lifecycle, NodeError};
use crate::model::Scenario;
use crate::params::{self, ParamValue};
use crate::ros_args::Parsed;

/// Puts `typehash=RIHS01_...;` in the USER_DATA of every endpoint of a type this crate
/// knows, as rmw does, so that `ros2 topic info -v` shows the hashes (with the RustDDS patch
/// `0003-endpoint-user-data`): a topic's message type hash, and for both endpoints of a
/// service the service type's hash.
pub(super) fn announce_type_hashes() {
    use crate::msgs::{dds_type_name, service_types, type_hash};
    let announce = |dds_name: Option<String>, hash: Option<String>| {
        if let (Some(dds_name), Some(hash)) = (dds_name, hash) {
            let user_data = format!("typehash={hash};");
            rustdds::discovery::set_endpoint_user_data(&dds_name, user_data.as_bytes());
        }
    };
    for ros_name in crate::msgs::registered_types().filter(|n| n.contains("/msg/")) {
        announce(dds_type_name(ros_name), type_hash::rihs01(ros_name));
    }
    for ros_name in lifecycle::TOPIC_TYPES {
        announce(dds_type_name(ros_name), type_hash::rihs01(ros_name));
    }
    let lifecycle_services = crate::msgs::lifecycle_msgs::SERVICES.iter();
    for service in service_types::SERVICES.iter().chain(lifecycle_services) {
        let hash = type_hash::rihs01(service);
        for part in ["Request", "Response"] {
            announce(dds_type_name(&format!("{service}_{part}")), hash.clone());
        }
    }
}

/// Resolves when SIGINT or SIGTERM arrives (what `ros2 launch` and systemd send).
pub(super) async fn shutdown_signal() {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{signal, SignalKind};
        match signal(SignalKind::terminate()) {
            Ok(mut term) => {
                tokio::select! {
                    _ = tokio::signal::ctrl_c() => {}
                    _ = term.recv() => {}
                }
            }
            Err(_) => drop(tokio::signal::ctrl_c().await),
        }
    }
    #[cfg(not(unix))]
    drop(tokio::signal::ctrl_c().await);
}

/// The next item of an optional stream; never resolves without one.
pub(super) async fn next_if_some<S: futures::Stream + Unpin>(s: &mut Option<S>) -> Option<S::Item> {
    match s {
        Some(s) => s.next().await,
        None => std::future::pending().await,
    }
}

/// What the node starts with: the scenario from `--params-file` and `-p` arguments, and the
/// start-up parameters beside it.
pub(super) struct Startup {
    pub(super) scenario: Scenario,
    pub(super) use_sim_time: bool,
    /// Empty: no state file.
    pub(super) state_file: String,
    pub(super) managed: bool,
}

pub(super) fn startup_from_args(ros: &Parsed, node_name: &str) -> Result<Startup, NodeError> {
    let mut scenario = Scenario::paper();
    let mut use_sim_time = false;
    let mut state_file = String::new();
    let mut managed = false;
    for file in &ros.params_files {
        let text = params::read_parameter_file(file)?;
        scenario = params::parse_scenario_onto(&scenario, &text, &file.display().to_string())?;
        use_sim_time = params::use_sim_time_in(&text).unwrap_or(use_sim_time);
        state_file = params::state_file_in(&text).unwrap_or(state_file);
        managed = params::managed_in(&text).unwrap_or(managed);
    }
    let overrides: Vec<(String, ParamValue)> = ros
        .params_for(node_name)
        .map(|p| (p.name.clone(), p.value.clone()))
        .collect();
    for (name, value) in &overrides {
        match (name.as_str(), value) {
            ("use_sim_time", v) => use_sim_time = matches!(v, ParamValue::Bool(true)),
            (params::STATE_FILE, ParamValue::String(path)) => state_file = path.clone(),
            (params::MANAGED, v) => managed = matches!(v, ParamValue::Bool(true)),
            _ => {}
        }
    }
    let scenario = params::apply_overrides(&scenario, &overrides)?;
    Ok(Startup {
        scenario,
        use_sim_time,
        state_file,
        managed,
    })
}
