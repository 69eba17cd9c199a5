//! Remap rules (`-r`) applied to resolved names: the first match wins, node prefixes and
//! topic or service scopes.

use relay_planner::ros_args::{apply_remaps, resolve_topic, Remap, RemapKind, RemapScope};

use crate::support::remap;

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
