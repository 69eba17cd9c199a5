//! Whole command lines as `ros2 run` and `ros2 launch` pass them: sections, `--`, the long
//! spellings, and the logging options.

use std::path::PathBuf;

use relay_planner::params::{ParamValue, NODE_NAME};
use relay_planner::ros_args::{LogLevel, Parsed, RemapKind, RemapScope};

use crate::support::ok;

#[test]
fn ros2_run_command_line() {
    let p = ok(&[
        "--ros-args",
        "-r",
        "__node:=planner",
        "-r",
        "__ns:=/uav1",
        "--params-file",
        "/tmp/p.yaml",
        "-p",
        "horizon_s:=150.0",
        "-p",
        "eavesdroppers_xy_m:=[1.0, 2.0, 3.0, 4.0]",
        "-r",
        "/relay/source:=/gs/source",
        "--log-level",
        "debug",
        "--",
        "extra",
    ]);
    assert_eq!(p.user_args, ["extra"]);
    assert_eq!(p.node_name.as_deref(), Some("planner"));
    assert_eq!(p.namespace.as_deref(), Some("/uav1"));
    assert_eq!(p.fully_qualified_name(), "/uav1/planner");
    assert_eq!(p.params_files, [PathBuf::from("/tmp/p.yaml")]);
    assert_eq!(p.log_level, Some(LogLevel::Debug));
    assert_eq!(p.params.len(), 2);
    assert_eq!(p.params[0].node, None);
    assert_eq!(p.params[0].name, "horizon_s");
    assert_eq!(p.params[0].value, ParamValue::Double(150.0));
    assert_eq!(p.params[0].files_before, 1);
    assert_eq!(p.params[1].name, "eavesdroppers_xy_m");
    assert_eq!(
        p.params[1].value,
        ParamValue::DoubleArray(vec![1.0, 2.0, 3.0, 4.0])
    );
    assert_eq!(p.params[1].value_text, "[1.0, 2.0, 3.0, 4.0]");
    assert_eq!(p.remaps.len(), 3);
    assert_eq!(
        p.remaps[2].kind,
        RemapKind::Name {
            scope: RemapScope::All,
            from: "/relay/source".into(),
            to: "/gs/source".into()
        }
    );
    assert_eq!(p.resolve_topic("/relay/source").unwrap(), "/gs/source");
    assert_eq!(p.resolve_topic("plan").unwrap(), "/uav1/plan");
    assert_eq!(p.resolve_topic("~/status").unwrap(), "/uav1/planner/status");
    assert!(p.enclave.is_none() && p.flags.is_empty() && p.logger_levels.is_empty());
}

#[test]
fn ros2_launch_command_line() {
    // launch_ros puts the executable's own `arguments` first, then one `--ros-args`
    // section with the node name, namespace, a parameter file per `parameters` entry and
    // the remappings; `ros_arguments` come first in the section.
    let p = ok(&[
        "--scenario",
        "paper",
        "--ros-args",
        "--log-level",
        "relay_planner:=WARN",
        "--disable-stdout-logs",
        "-r",
        "__node:=planner",
        "-r",
        "__ns:=/fleet/uav2",
        "--params-file",
        "/tmp/launch_params_k3j2",
        "--params-file",
        "/tmp/launch_params_9x1a",
        "-r",
        "relay/plan:=plan_out",
        "-r",
        "~/setpoint:=/uav2/setpoint",
    ]);
    assert_eq!(p.user_args, ["--scenario", "paper"]);
    assert_eq!(p.fully_qualified_name(), "/fleet/uav2/planner");
    assert_eq!(
        p.params_files,
        [
            PathBuf::from("/tmp/launch_params_k3j2"),
            PathBuf::from("/tmp/launch_params_9x1a")
        ]
    );
    assert_eq!(p.log_level, None);
    assert_eq!(
        p.logger_levels,
        [("relay_planner".to_owned(), LogLevel::Warn)]
    );
    assert_eq!(p.flags, ["--disable-stdout-logs"]);
    assert!(!p.stdout_logs() && p.rosout_logs() && p.external_lib_logs());
    assert_eq!(
        p.resolve_topic("relay/plan").unwrap(),
        "/fleet/uav2/plan_out"
    );
    assert_eq!(p.resolve_topic("~/setpoint").unwrap(), "/uav2/setpoint");
    assert_eq!(p.resolve_topic("other").unwrap(), "/fleet/uav2/other");
}

#[test]
fn no_ros_arguments() {
    let p = ok(&["--scenario", "paper.yaml", "-p", "x:=1"]);
    assert_eq!(p.user_args, ["--scenario", "paper.yaml", "-p", "x:=1"]);
    assert!(p.params.is_empty() && p.remaps.is_empty());
    assert_eq!(p.effective_node_name(), NODE_NAME);
    assert_eq!(p.effective_namespace(), "/");
    assert_eq!(p.fully_qualified_name(), format!("/{NODE_NAME}"));
    assert_eq!(ok(&[]), Parsed::default());
}

#[test]
fn several_sections_and_user_args_between_them() {
    let p = ok(&[
        "first",
        "--ros-args",
        "-p",
        "horizon_s:=300",
        "--",
        "second",
        "--",
        "--ros-args",
        "--ros-args",
        "-r",
        "__ns:=/uav3",
        "--",
        "third",
        "--ros-args",
        "-p",
        "multi_start:=false",
    ]);
    // A `--` outside a section is the program's; a `--ros-args` inside one is ignored; the
    // last section runs to the end.
    assert_eq!(p.user_args, ["first", "second", "--", "third"]);
    assert_eq!(p.namespace.as_deref(), Some("/uav3"));
    let names: Vec<&str> = p.params.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(names, ["horizon_s", "multi_start"]);
    assert_eq!(p.params[0].value, ParamValue::Integer(300));
    assert_eq!(p.params[1].value, ParamValue::Bool(false));
}

#[test]
fn empty_sections() {
    assert_eq!(ok(&["--ros-args"]), Parsed::default());
    let p = ok(&["a", "--ros-args", "--", "b", "--ros-args"]);
    assert_eq!(p.user_args, ["a", "b"]);
}

#[test]
fn long_option_spellings() {
    let p = ok(&[
        "--ros-args",
        "--param",
        "slot_s:=0.5",
        "--remap",
        "__name:=planner",
        "--enclave",
        "/relay/planner",
        "--log-config-file",
        "/etc/ros/log.config",
        "--log-file-name",
        "planner_log",
    ]);
    assert_eq!(p.params[0].value, ParamValue::Double(0.5));
    assert_eq!(p.node_name.as_deref(), Some("planner"));
    assert_eq!(p.enclave.as_deref(), Some("/relay/planner"));
    assert_eq!(
        p.log_config_file,
        Some(PathBuf::from("/etc/ros/log.config"))
    );
    assert_eq!(p.log_file_name.as_deref(), Some("planner_log"));
    let p = ok(&["--ros-args", "-e", "/"]);
    assert_eq!(p.enclave.as_deref(), Some("/"));
}

#[test]
fn log_levels() {
    for (text, level) in [
        ("debug", LogLevel::Debug),
        ("INFO", LogLevel::Info),
        ("Warn", LogLevel::Warn),
        ("error", LogLevel::Error),
        ("FATAL", LogLevel::Fatal),
        ("unset", LogLevel::Unset),
    ] {
        assert_eq!(
            ok(&["--ros-args", "--log-level", text]).log_level,
            Some(level)
        );
        assert_eq!(text.parse::<LogLevel>(), Ok(level));
    }
    let p = ok(&[
        "--ros-args",
        "--log-level",
        "info",
        "--log-level",
        "rcl:=error",
        "--log-level",
        "relay_planner.solver:=debug",
        "--log-level",
        "rcl:=fatal",
        "--log-level",
        "warn",
    ]);
    assert_eq!(p.log_level, Some(LogLevel::Warn));
    assert_eq!(
        p.logger_levels,
        [
            ("rcl".to_owned(), LogLevel::Fatal),
            ("relay_planner.solver".to_owned(), LogLevel::Debug)
        ]
    );
    assert_eq!(LogLevel::Warn.to_string(), "WARN");
}

#[test]
fn logging_flags_are_recorded_and_the_last_wins() {
    let p = ok(&[
        "--ros-args",
        "--disable-rosout-logs",
        "--enable-rosout-logs",
        "--disable-rosout-logs",
        "--disable-external-lib-logs",
        "--enable-stdout-logs",
    ]);
    assert_eq!(p.flags.len(), 5);
    assert_eq!(p.flags[0], "--disable-rosout-logs");
    assert!(!p.rosout_logs() && !p.external_lib_logs() && p.stdout_logs());
    let p = ok(&["--ros-args", "--enable-external-lib-logs"]);
    assert!(p.rosout_logs() && p.stdout_logs() && p.external_lib_logs());
}
