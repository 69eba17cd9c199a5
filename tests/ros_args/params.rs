//! Parameter rules (`-p`): values read as ROS reads them, names as rcl allows, node prefixes,
//! their order among parameter files, and rules written back as they were read.

use relay_planner::params::{ParamValue, NODE_NAME};
use relay_planner::ros_args::ParamOverride;

use crate::support::{ok, remap};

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
