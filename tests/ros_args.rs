//! The ROS 2 command-line arguments: command lines as `ros2 run` and `ros2 launch` pass
//! them, every error case, topic resolution and remapping, and `ROS_DOMAIN_ID`.

use std::path::PathBuf;

use proptest::prelude::*;
use relay_planner::params::{ParamValue, NODE_NAME};
use relay_planner::ros_args::{
    apply_remaps, domain_id_from_env, parse, remapped_namespace, remapped_node_name, resolve_topic,
    validate_namespace, validate_node_name, LogLevel, ParamOverride, Parsed, Remap, RemapKind,
    RemapScope, RosArgsError,
};

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| (*s).to_owned()).collect()
}

fn ok(list: &[&str]) -> Parsed {
    match parse(&args(list)) {
        Ok(parsed) => parsed,
        Err(e) => panic!("{list:?} was refused: {e}"),
    }
}

/// The error for `list`, whose message must contain every piece of `pieces`.
fn err(list: &[&str], pieces: &[&str]) -> RosArgsError {
    let e = match parse(&args(list)) {
        Ok(parsed) => panic!("{list:?} was accepted: {parsed:?}"),
        Err(e) => e,
    };
    let message = e.to_string();
    for piece in pieces {
        assert!(
            message.contains(piece),
            "message for {list:?} lacks {piece:?}: {message}"
        );
    }
    e
}

fn remap(rule: &str) -> Remap {
    Remap::parse(rule).unwrap_or_else(|e| panic!("{rule}: {e}"))
}

// --- command lines ---------------------------------------------------------------------------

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

// --- parameters ------------------------------------------------------------------------------

#[test]
fn parameter_values_are_read_as_ros_reads_them() {
    let cases: &[(&str, ParamValue)] = &[
        ("a:=300", ParamValue::Integer(300)),
        ("a:=300.0", ParamValue::Double(300.0)),
        ("a:=-1e-3", ParamValue::Double(-1e-3)),
        ("a:=true", ParamValue::Bool(true)),
        ("a:=yes", ParamValue::Bool(true)),
        ("a:='300'", ParamValue::String("300".into())),
        ("a:=hello world", ParamValue::String("hello world".into())),
        ("a:=''", ParamValue::String(String::new())),
        ("a:=[1, 2]", ParamValue::IntegerArray(vec![1, 2])),
        ("a:=[1.0, 2]", ParamValue::DoubleArray(vec![1.0, 2.0])),
        (
            "a:=[ab, cd]",
            ParamValue::StringArray(vec!["ab".into(), "cd".into()]),
        ),
        // The value is everything after the first ':='.
        ("a:=b:=c", ParamValue::String("b:=c".into())),
    ];
    for (rule, value) in cases {
        let p = ok(&["--ros-args", "-p", rule]);
        assert_eq!(&p.params[0].value, value, "{rule}");
        assert_eq!(p.params[0].name, "a");
    }
}

#[test]
fn parameter_names_follow_rcl() {
    for (rule, name) in [
        ("qos.depth:=5", "qos.depth"),
        ("a/b:=1", "a/b"),
        ("/a:=1", "/a"),
        ("use__sim:=1", "use__sim"),
        ("_private:=1", "_private"),
        ("v2:=1", "v2"),
    ] {
        assert_eq!(
            ok(&["--ros-args", "-p", rule]).params[0].name,
            name,
            "{rule}"
        );
    }
}

#[test]
fn node_prefixed_parameters_apply_to_the_node_after_remapping() {
    let p = ok(&[
        "--ros-args",
        "-p",
        "horizon_s:=100.0",
        "-p",
        "planner:horizon_s:=200.0",
        "-p",
        "relay_planner:subslots:=8",
        "-p",
        "other_node:horizon_s:=300.0",
        "-r",
        "__node:=planner",
    ]);
    assert_eq!(p.params[1].node.as_deref(), Some("planner"));
    assert_eq!(p.params[1].name, "horizon_s");
    let mine: Vec<String> = p.node_params().iter().map(|o| o.to_string()).collect();
    assert_eq!(mine, ["horizon_s:=100.0", "planner:horizon_s:=200.0"]);
    // The original name no longer matches once the node is renamed.
    let original: Vec<&str> = p.params_for(NODE_NAME).map(|o| o.name.as_str()).collect();
    assert_eq!(original, ["horizon_s", "subslots"]);
    assert!(p.params[3].applies_to("other_node") && !p.params[3].applies_to("planner"));
    assert!(p.params[0].applies_to("anything"));
}

#[test]
fn files_before_orders_files_and_overrides() {
    let p = ok(&[
        "--ros-args",
        "-p",
        "a:=1",
        "--params-file",
        "one.yaml",
        "-p",
        "b:=2",
        "--params-file",
        "two.yaml",
        "-p",
        "c:=3",
    ]);
    let order: Vec<usize> = p.params.iter().map(|o| o.files_before).collect();
    assert_eq!(order, [0, 1, 2]);
    assert_eq!(p.params_files.len(), 2);
}

#[test]
fn rules_round_trip_through_display() {
    for rule in [
        "horizon_s:=150.0",
        "planner:eavesdroppers_xy_m:=[1.0, 2.0]",
        "a.b:=x",
    ] {
        assert_eq!(ParamOverride::parse(rule).unwrap().to_string(), rule);
    }
    for rule in [
        "/relay/source:=/gs/source",
        "planner:plan:=~/plan",
        "rostopic://a:=b",
        "rosservice://srv:=/other/srv",
        "planner:__node:=p2",
        "__ns:=/",
        "__ns:=/uav1",
    ] {
        let parsed = remap(rule);
        assert_eq!(parsed.to_string(), rule);
        assert_eq!(remap(&parsed.to_string()), parsed);
    }
    // `__name` is an alias, written back as `__node`.
    assert_eq!(remap("__name:=p").to_string(), "__node:=p");
}

// --- node name and namespace -----------------------------------------------------------------

#[test]
fn node_name_and_namespace_use_the_first_rule_that_applies() {
    let p = ok(&[
        "--ros-args",
        "-r",
        "other:__node:=not_me",
        "-r",
        "relay_planner:__node:=first",
        "-r",
        "__node:=second",
        "-r",
        "relay_planner:__ns:=/not_me",
        "-r",
        "first:__ns:=/ns_first",
        "-r",
        "__ns:=/ns_second",
    ]);
    // __node rules compare their prefix with the original name, __ns rules with the
    // remapped one (rcl_node_init).
    assert_eq!(p.node_name.as_deref(), Some("first"));
    assert_eq!(p.namespace.as_deref(), Some("/ns_first"));
    assert_eq!(remapped_node_name(&p.remaps, "other"), Some("not_me"));
    assert_eq!(remapped_node_name(&p.remaps, "x"), Some("second"));
    assert_eq!(remapped_namespace(&p.remaps, "x"), Some("/ns_second"));
    assert_eq!(
        remapped_namespace(&p.remaps, "relay_planner"),
        Some("/not_me")
    );
    assert_eq!(remapped_node_name(&[], "x"), None);

    let p = ok(&["--ros-args", "-r", "__ns:=/"]);
    assert_eq!(p.namespace.as_deref(), Some("/"));
    assert_eq!(p.fully_qualified_name(), format!("/{NODE_NAME}"));
}

#[test]
fn name_validation_helpers() {
    for good in ["planner", "_p", "p2", "a_b_c"] {
        assert!(validate_node_name(good).is_ok(), "{good}");
    }
    for (bad, why) in [
        ("", "empty"),
        ("a/b", "base name"),
        ("2p", "digit"),
        ("a-b", "'-'"),
    ] {
        let e = validate_node_name(bad).unwrap_err().to_string();
        assert!(e.contains(why) && e.contains("node name"), "{bad}: {e}");
    }
    assert!(validate_node_name(&"a".repeat(255)).is_ok());
    assert!(validate_node_name(&"a".repeat(256)).is_err());
    for good in ["/", "/uav1", "/a/b_c"] {
        assert!(validate_namespace(good).is_ok(), "{good}");
    }
    for (bad, why) in [
        ("", "empty"),
        ("uav1", "absolute"),
        ("/a/", "end with '/'"),
        ("//a", "'//'"),
        ("/a/1b", "digit"),
        ("/a b", "' '"),
    ] {
        let e = validate_namespace(bad).unwrap_err().to_string();
        assert!(e.contains(why) && e.contains("namespace"), "{bad}: {e}");
    }
}

// --- logging ---------------------------------------------------------------------------------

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

// --- errors ----------------------------------------------------------------------------------

#[test]
fn missing_values() {
    for option in [
        "-p",
        "--param",
        "-r",
        "--remap",
        "--params-file",
        "--log-level",
        "--log-config-file",
        "--log-file-name",
        "-e",
        "--enclave",
    ] {
        for tail in [
            &[][..],
            &["--"][..],
            &["--ros-args"][..],
            &["-p", "a:=1"][..],
        ] {
            let mut list = vec!["--ros-args", option];
            list.extend_from_slice(tail);
            let e = err(&list, &[option, "needs"]);
            assert!(
                matches!(e, RosArgsError::MissingValue { .. }),
                "{list:?}: {e:?}"
            );
        }
    }
    err(&["--ros-args", "-p"], &["'-p' needs a rule 'name:=value'"]);
    err(
        &["--ros-args", "--params-file", "--"],
        &["a parameter file"],
    );
}

#[test]
fn parameter_rule_errors() {
    let cases: &[(&str, &str)] = &[
        ("horizon_s", "expected a rule 'name:=value'"),
        ("horizon_s=150", "expected a rule 'name:=value'"),
        (":=1", "parameter name is empty"),
        ("planner::=1", "parameter name is empty"),
        (":horizon_s:=1", "node name before ':' is empty"),
        ("horizon_s:=", "no value"),
        ("1abc:=1", "must not start with a digit"),
        ("a.:=1", "must not end with '.'"),
        ("a..b:=1", "empty part"),
        (".a:=1", "empty part"),
        ("a-b:=1", "'-' is not allowed"),
        ("a b:=1", "whitespace"),
        ("a:b:c:=1", "only one node name prefix"),
        ("*:=1", "wildcard '*'"),
        ("**:a:=1", "wildcard '**'"),
        ("__node:=x", "reserved"),
        ("__x:=1", "'__' is reserved"),
        ("rostopic://a:=1", "rostopic://"),
    ];
    for (rule, why) in cases {
        let e = err(&["--ros-args", "-p", rule], &[why, rule, "-p"]);
        assert!(
            matches!(e, RosArgsError::InvalidValue { .. }),
            "{rule}: {e:?}"
        );
    }
    // The long form is named as given.
    err(&["--ros-args", "--param", "x"], &["'--param x'"]);
}

#[test]
fn remap_rule_errors() {
    let cases: &[(&str, &str)] = &[
        ("/relay/source", "expected a rule 'from:=to'"),
        (":=/gs/source", "nothing to remap before ':='"),
        (
            "planner::=/x",
            "nothing to remap after the node name prefix",
        ),
        (":a:=b", "node name before ':' is empty"),
        ("a:=", "the replacement is empty"),
        ("/a/:=b", "the name to remap must not end with '/'"),
        ("a:=b/", "the replacement must not end with '/'"),
        ("/:=b", "'/' is the root"),
        ("a//b:=c", "'//'"),
        ("a:=b//c", "'//'"),
        ("1a:=b", "must not start with a digit"),
        ("a:=/x/2y", "must not start with a digit"),
        ("a__b:=c", "'__' is not allowed inside a name"),
        ("a:=b-c", "'-' is not allowed"),
        ("a:=b:=c", "':=' may appear only once"),
        ("a:b:c:=d", "':' is allowed only after a node name prefix"),
        ("~a:=b", "'~' is allowed only at the start"),
        ("a:=~", "'~'"),
        ("a/~/b:=c", "'~/' is allowed only at the start"),
        ("{node}/a:=b", "substitutions"),
        ("/a/*:=b", "wildcard '*' is not implemented"),
        ("/**/a:=b", "wildcard '**' is not implemented"),
        ("a:=\\1", "backreferences are not implemented"),
        (
            "a:=rostopic://b",
            "only at the start of the name being remapped",
        ),
        ("a.b:=c", "'.' is not allowed"),
        ("__nodes:=x", "must be followed directly by ':='"),
        ("__node:=", "new node name is empty"),
        ("__node:=a/b", "base name"),
        ("__node:=/a", "base name"),
        ("__node:=2a", "must not start with a digit"),
        ("__node:=a__b", "'__' is not allowed"),
        ("__node:=a-b", "'-' is not allowed"),
        ("__ns:=", "new namespace is empty"),
        ("__ns:=uav1", "must be absolute"),
        ("__ns:=~/uav1", "must be absolute"),
        ("__ns:=/uav1/", "must not end with '/'"),
        ("__ns:=//uav1", "'//'"),
        ("__ns:=/uav1//a", "'//'"),
        ("__ns:=/1uav", "must not start with a digit"),
        ("__ns:=/uav 1", "whitespace"),
        ("__ns:=/uav-1", "'-' is not allowed"),
        ("rostopic://__node:=x", "reserved"),
        ("rostopic://:=x", "the name to remap is empty"),
    ];
    for (rule, why) in cases {
        let e = err(&["--ros-args", "-r", rule], &[why, "-r"]);
        assert!(
            matches!(e, RosArgsError::InvalidValue { ref value, .. } if value == rule),
            "{rule}: {e:?}"
        );
    }
    err(&["--ros-args", "--remap", "x"], &["'--remap x'"]);
    let long_ns = format!("__ns:=/{}", "a".repeat(245));
    err(&["--ros-args", "-r", &long_ns], &["longer than 245"]);
    let long_node = format!("__node:={}", "a".repeat(256));
    err(&["--ros-args", "-r", &long_node], &["longer than 255"]);
}

#[test]
fn other_value_errors() {
    err(
        &["--ros-args", "--log-level", "verbose"],
        &["'--log-level verbose'", "'verbose' is no log level"],
    );
    err(&["--ros-args", "--log-level", "warning"], &["no log level"]);
    err(&["--ros-args", "--log-level", ":=debug"], &["logger name"]);
    err(
        &["--ros-args", "--log-level", "rcl:=loud"],
        &["'loud' is no log level"],
    );
    err(
        &["--ros-args", "--log-level", "rcl:debug"],
        &["no log level"],
    );
    err(
        &["--ros-args", "--params-file", ""],
        &["file name is empty"],
    );
    err(
        &["--ros-args", "--log-config-file", ""],
        &["file name is empty"],
    );
    err(
        &["--ros-args", "--log-file-name", ""],
        &["log file name is empty"],
    );
    err(&["--ros-args", "-e", "relay"], &["'-e relay'", "absolute"]);
    err(&["--ros-args", "--enclave", "/relay/"], &["end with '/'"]);
}

#[test]
fn unknown_ros_arguments_are_named() {
    err(
        &["--ros-args", "--param-file", "p.yaml"],
        &[
            "unknown ROS argument '--param-file'",
            "did you mean '--params-file'?",
        ],
    );
    err(
        &["--ros-args", "--remapp", "a:=b"],
        &["'--remapp'", "did you mean '--remap'?"],
    );
    err(
        &["--ros-args", "--log_level", "debug"],
        &["did you mean '--log-level'?"],
    );
    err(&["--ros-args", "-x"], &["unknown ROS argument '-x'"]);
    err(
        &["--ros-args", "/a:=/b"],
        &["'/a:=/b'", "a rule needs '-r' or '-p' before it"],
    );
    err(
        &["--ros-args", "-p", "a:=1", "extra"],
        &["'extra'", "end the ROS arguments with '--'"],
    );
    err(&["--ros-args", "--frobnicate"], &["'--frobnicate'"]);
    // A value that fails leaves the rest unread: the first bad argument is reported.
    let e = err(&["--ros-args", "-r", "bad", "--nope"], &["'-r bad'"]);
    assert!(matches!(e, RosArgsError::InvalidValue { .. }));
}

// --- topic names -----------------------------------------------------------------------------

#[test]
fn topic_resolution() {
    let cases = [
        ("plan", "/uav1", "planner", "/uav1/plan"),
        ("relay/plan", "/uav1", "planner", "/uav1/relay/plan"),
        ("/gs/source", "/uav1", "planner", "/gs/source"),
        ("~/status", "/uav1", "planner", "/uav1/planner/status"),
        ("~", "/uav1", "planner", "/uav1/planner"),
        ("plan", "/", "planner", "/plan"),
        ("~/status", "/", "planner", "/planner/status"),
        ("/a/b/c", "/", "planner", "/a/b/c"),
        ("{node}/plan", "/uav1", "planner", "/uav1/planner/plan"),
        ("{ns}/plan", "/uav1", "planner", "/uav1/plan"),
        ("/x/{node}", "/uav1", "planner", "/x/planner"),
        ("{namespace}/{node}", "/a/b", "n", "/a/b/n"),
    ];
    for (name, ns, node, expected) in cases {
        assert_eq!(
            resolve_topic(name, ns, node).unwrap(),
            expected,
            "{name} in {ns} for {node}"
        );
    }
}

#[test]
fn topic_resolution_errors() {
    let cases: &[(&str, &str, &str, &str)] = &[
        ("", "/uav1", "p", "must not be empty"),
        ("/", "/uav1", "p", "must not end with '/'"),
        ("plan/", "/uav1", "p", "must not end with '/'"),
        ("2plan", "/uav1", "p", "must not start with a digit"),
        ("a/2b", "/uav1", "p", "starts with a digit"),
        ("a b", "/uav1", "p", "' '"),
        ("a-b", "/uav1", "p", "'-'"),
        ("~plan", "/uav1", "p", "'~' must be followed by '/'"),
        (
            "a/~/b",
            "/uav1",
            "p",
            "'~' is allowed only as the first character",
        ),
        ("{bogus}/a", "/uav1", "p", "unknown substitution '{bogus}'"),
        ("{node", "/uav1", "p", "unmatched '{'"),
        ("node}", "/uav1", "p", "unmatched '}'"),
        (
            "{1x}",
            "/uav1",
            "p",
            "substitution must not start with a digit",
        ),
        ("a//b", "/uav1", "p", "'//'"),
        ("{ns}/a", "/", "p", "resolves to '//a'"),
        ("plan", "uav1", "p", "invalid namespace 'uav1'"),
        ("plan", "/uav1/", "p", "invalid namespace"),
        ("plan", "/uav1", "a/b", "invalid node name 'a/b'"),
        ("plan", "/uav1", "", "invalid node name ''"),
    ];
    for (name, ns, node, why) in cases {
        let e = resolve_topic(name, ns, node).unwrap_err().to_string();
        assert!(e.contains(why), "{name} in {ns} for {node}: {e}");
    }
    let long = format!("/{}", "a".repeat(247));
    let e = resolve_topic(&long, "/", "p").unwrap_err().to_string();
    assert!(e.contains("longer than 247"), "{e}");
}

#[test]
fn remaps_match_resolved_names_and_the_first_match_wins() {
    let remaps = [
        remap("rosservice://plan:=/services/plan"),
        remap("other_node:plan:=/not/for/me"),
        remap("plan:=plan_out"),
        remap("/uav1/plan:=/second/match"),
        remap("planner:~/status:=/fleet/status"),
        remap("rostopic:///gs/source:=~/source"),
        remap("__node:=ignored"),
        remap("__ns:=/ignored"),
    ];
    let (ns, node) = ("/uav1", "planner");
    let check = |topic: &str, expected: &str| {
        let resolved = resolve_topic(topic, ns, node).unwrap();
        assert_eq!(
            apply_remaps(&resolved, &remaps, ns, node),
            expected,
            "{topic}"
        );
    };
    // `plan:=plan_out` is resolved to `/uav1/plan:=/uav1/plan_out` before matching, and the
    // service-only and other-node rules before it are skipped.
    check("plan", "/uav1/plan_out");
    check("/uav1/plan", "/uav1/plan_out");
    check("~/status", "/fleet/status");
    check("/uav1/planner/status", "/fleet/status");
    check("/gs/source", "/uav1/planner/source");
    check("unmapped", "/uav1/unmapped");
    // Another node: the node-prefixed rules change sides.
    let resolved = resolve_topic("plan", ns, "other_node").unwrap();
    assert_eq!(
        apply_remaps(&resolved, &remaps, ns, "other_node"),
        "/not/for/me"
    );
    let resolved = resolve_topic("~/status", ns, "other_node").unwrap();
    assert_eq!(
        apply_remaps(&resolved, &remaps, ns, "other_node"),
        "/uav1/other_node/status"
    );
    // Relative rules follow the namespace they are matched in.
    assert_eq!(apply_remaps("/plan", &remaps, "/", node), "/plan_out");
    assert_eq!(
        apply_remaps("/uav1/plan", &remaps, "/", node),
        "/second/match"
    );
    // An invalid node leaves every name alone.
    assert_eq!(
        apply_remaps("/uav1/plan", &remaps, "bad", node),
        "/uav1/plan"
    );
    assert_eq!(apply_remaps("/x", &[], ns, node), "/x");
}

#[test]
fn remap_scopes() {
    let topic = remap("rostopic://a:=b");
    let service = remap("rosservice://a:=b");
    let both = remap("a:=b");
    let scope = |r: &Remap| match r.kind {
        RemapKind::Name { scope, .. } => scope,
        _ => panic!("not a name remap"),
    };
    assert_eq!(scope(&topic), RemapScope::Topics);
    assert_eq!(scope(&service), RemapScope::Services);
    assert_eq!(scope(&both), RemapScope::All);
    assert!(RemapScope::All.includes_topics() && RemapScope::All.includes_services());
    assert!(!RemapScope::Services.includes_topics() && !RemapScope::Topics.includes_services());
    assert_eq!(
        remap("planner:rostopic://a:=b").node.as_deref(),
        Some("planner")
    );
    // `rostopic` without `://` is an ordinary node prefix.
    assert_eq!(remap("rostopic:/a:=b").node.as_deref(), Some("rostopic"));
}

// --- ROS_DOMAIN_ID ---------------------------------------------------------------------------

#[test]
fn domain_ids() {
    for (value, id) in [
        (None, 0),
        (Some(""), 0),
        (Some("  "), 0),
        (Some("0"), 0),
        (Some("7"), 7),
        (Some("101"), 101),
        (Some("232"), 232),
        (Some(" 42\n"), 42),
    ] {
        assert_eq!(domain_id_from_env(value), Ok(id), "{value:?}");
    }
    for (value, why) in [
        ("233", "out of range"),
        ("65535", "out of range"),
        ("99999999999999999999", "out of range"),
        ("-1", "decimal integer"),
        ("+5", "decimal integer"),
        ("0x10", "decimal integer"),
        ("12abc", "decimal integer"),
        ("one", "decimal integer"),
        ("4 2", "decimal integer"),
        ("010", "leading zeros"),
    ] {
        let e = domain_id_from_env(Some(value)).unwrap_err().to_string();
        assert!(
            e.contains("ROS_DOMAIN_ID") && e.contains(value) && e.contains(why),
            "{value}: {e}"
        );
    }
}

// --- no panics -------------------------------------------------------------------------------

/// Pieces that make up odd argument vectors: every option, rules good and bad, and text that
/// trips up lexers (multi-byte characters, lone colons, backslashes).
const VOCABULARY: &[&str] = &[
    "--ros-args",
    "--",
    "-p",
    "--param",
    "-r",
    "--remap",
    "--params-file",
    "--log-level",
    "--log-config-file",
    "--log-file-name",
    "-e",
    "--enclave",
    "--disable-rosout-logs",
    "--enable-stdout-logs",
    "",
    ":",
    ":=",
    "::=",
    "a:=",
    ":=a",
    "a:=b",
    "__node:=x",
    "__ns:=/",
    "__ns:=",
    "__name:=é",
    "n:__ns:=/a",
    "~",
    "~/",
    "~/:=~",
    "rostopic://",
    "rosservice://:=",
    "r:rostopic://a:=b",
    "\\",
    "\\1:=\\9",
    "*",
    "**:=*",
    "{node}",
    "é:=ü",
    "ünï:cödé:=ß",
    "a.b.:=.",
    "/",
    "//",
    "debug",
    "x:=DEBUG",
    "horizon_s:=[1, [2]]",
    "\u{0}",
    "a\u{0}:=b",
    "-",
    "---ros-args",
];

fn check_no_panic(list: &[String]) {
    if let Ok(parsed) = parse(list) {
        // Whatever parses resolves without panicking too.
        let _ = parsed.resolve_topic("plan");
        let _ = parsed.node_params();
        let _ = parsed.fully_qualified_name();
        for arg in list {
            let _ = parsed.resolve_topic(arg);
        }
    }
    for arg in list {
        let _ = Remap::parse(arg);
        let _ = ParamOverride::parse(arg);
        let _ = resolve_topic(arg, "/uav1", "planner");
        let _ = resolve_topic("plan", arg, "planner");
        let _ = resolve_topic("plan", "/uav1", arg);
        let _ = apply_remaps(arg, &[remap("a:=b"), remap("~/x:=/y")], "/uav1", "planner");
        let _ = domain_id_from_env(Some(arg));
        let _ = validate_namespace(arg);
        let _ = validate_node_name(arg);
    }
}

#[test]
fn odd_argument_vectors_never_panic() {
    let n = VOCABULARY.len();
    // Every pair and a spread of triples of vocabulary words, with and without a section.
    for (a, first) in VOCABULARY.iter().enumerate() {
        for (b, second) in VOCABULARY.iter().enumerate() {
            check_no_panic(&args(&[first, second]));
            check_no_panic(&args(&["--ros-args", first, second]));
            let third = VOCABULARY[(a * 7 + b * 13) % n];
            check_no_panic(&args(&["--ros-args", first, second, third]));
        }
    }
}

fn odd_word() -> impl Strategy<Value = String> {
    prop_oneof![
        proptest::sample::select(VOCABULARY).prop_map(str::to_owned),
        "[-_:=/~{}.*\\\\a-c0-2 é]{0,12}",
        any::<String>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn random_argument_vectors_never_panic(words in proptest::collection::vec(odd_word(), 0..10)) {
        check_no_panic(&words);
        let mut sectioned = vec!["--ros-args".to_owned()];
        sectioned.extend(words.iter().cloned());
        check_no_panic(&sectioned);
    }

    #[test]
    fn user_arguments_pass_through_unchanged(
        words in proptest::collection::vec("[a-z0-9=:./-]{0,8}", 0..8)
    ) {
        // Without --ros-args every word is the program's, in order.
        let words: Vec<String> = words.into_iter().filter(|w| w != "--ros-args").collect();
        let parsed = parse(&words).unwrap();
        prop_assert_eq!(parsed.user_args, words);
    }

    #[test]
    fn accepted_remaps_round_trip_and_resolve(rule in "[a-c_/~:=]{1,10}") {
        if let Ok(r) = Remap::parse(&rule) {
            prop_assert_eq!(Remap::parse(&r.to_string()), Ok(r.clone()));
            if let RemapKind::Name { from, to, .. } = &r.kind {
                // Every accepted rule resolves against a valid node.
                prop_assert!(resolve_topic(from, "/uav1", "planner").is_ok(), "{}", from);
                prop_assert!(resolve_topic(to, "/uav1", "planner").is_ok(), "{}", to);
            }
        }
    }
}
