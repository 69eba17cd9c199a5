//! Names: the node's name and namespace after remapping, their validation, topic resolution
//! and its errors, and `ROS_DOMAIN_ID`.

use relay_planner::params::NODE_NAME;
use relay_planner::ros_args::{
    domain_id_from_env, remapped_namespace, remapped_node_name, resolve_topic, validate_namespace,
    validate_node_name,
};

use crate::support::ok;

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
