//! The node's log lines, as rcl writes them: to the console as
//! `[LEVEL] [seconds.nanoseconds] [logger]: message` and to `/rosout` under the same logger
//! name (`uav1.relay_planner` for `/uav1/relay_planner`).

use ros2_client::builtin_interfaces::Time;
use ros2_client::log::LogLevel;
use ros2_client::rosout::RosoutRaw;
use ros2_client::Node;

use crate::engine::Level;

/// rcl's logger name of a node: the namespace's segments and the node name, joined by dots.
pub fn logger_name(namespace: &str, node_name: &str) -> String {
    namespace
        .split('/')
        .filter(|s| !s.is_empty())
        .chain(std::iter::once(node_name))
        .collect::<Vec<_>>()
        .join(".")
}

/// Where the node's lines go (`--disable-stdout-logs`, `--disable-rosout-logs`).
pub struct Logger {
    pub name: String,
    pub console: bool,
    pub rosout: bool,
}

impl Logger {
    /// Logs `msg` at `level`, stamped with the wall clock (as rcl's console output is).
    pub fn log(&self, node: &Node, level: Level, msg: &str) {
        let stamp = Time::now();
        if self.console {
            let nanos = stamp.to_nanos();
            let (secs, sub) = (
                nanos.div_euclid(1_000_000_000),
                nanos.rem_euclid(1_000_000_000),
            );
            let tag = match level {
                Level::Info => "INFO",
                Level::Warn => "WARN",
                Level::Error => "ERROR",
            };
            // A closed stderr (`... 2>&1 | head -1`) must not stop the node: the line is lost.
            use std::io::Write;
            let _ = writeln!(
                std::io::stderr(),
                "[{tag}] [{secs}.{sub:09}] [{}]: {msg}",
                self.name
            );
        }
        if self.rosout {
            let lvl = match level {
                Level::Info => LogLevel::Info,
                Level::Warn => LogLevel::Warn,
                Level::Error => LogLevel::Error,
            };
            node.rosout_raw(
                stamp,
                lvl,
                &self.name,
                msg,
                file!(),
                "relay_planner",
                line!(),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::logger_name;

    #[test]
    fn logger_names_are_dotted_as_rcl_makes_them() {
        assert_eq!(logger_name("/", "relay_planner"), "relay_planner");
        assert_eq!(logger_name("/uav1", "relay_planner"), "uav1.relay_planner");
        assert_eq!(logger_name("/fleet/uav1", "p"), "fleet.uav1.p");
    }
}
