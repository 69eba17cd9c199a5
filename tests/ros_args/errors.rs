//! Refused command lines: missing values, bad parameter and remap rules, other bad values and
//! unknown arguments, each with a message that names the argument and the problem.

use relay_planner::ros_args::RosArgsError;

use crate::support::err;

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
