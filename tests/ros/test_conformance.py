"""The node as the `ros2` CLI, a late joiner and a fleet see it (ROS 2 Jazzy conformance).

Each test starts its own node in its own namespace and talks to it with the calls the real
CLI makes. Run with the environment of scripts/setup_ros_venv.sh:

    source build/ros/env.sh && python -m pytest tests/ros -v
"""

import json
import math
import re
import signal
import time

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import Log, Parameter, ParameterEvent, ParameterType, ParameterValue
from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters, SetParameters
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from std_srvs.srv import Trigger

from relay_planner.msg import RelayPlan, SlotSetpoint
from test_node import LATCHED, Node_, call, clock_msg, send_until, spin_until

VOLATILE = QoSProfile(depth=10, durability=DurabilityPolicy.VOLATILE, reliability=ReliabilityPolicy.RELIABLE)
ROSOUT = QoSProfile(depth=1000, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)


@pytest.fixture(scope="module")
def ros():
    rclpy.init()
    node = Node("relay_planner_conformance")
    yield node
    node.destroy_node()
    rclpy.shutdown()


def in_ns(ns, **kw):
    return Node_(extra=["-r", f"__ns:={ns}"], **kw)


def diagnostics_of(ros, hardware_id):
    """A list that fills with the planner statuses of one node on /diagnostics."""
    got = []

    def keep(msg):
        for s in msg.status:
            if s.hardware_id == hardware_id:
                got.append((time.time(), s))

    ros.create_subscription(DiagnosticArray, "/diagnostics", keep, VOLATILE)
    return got


def value(status, key):
    return next(kv.value for kv in status.values if kv.key == key)


def test_every_parameter_in_one_get_and_one_describe(ros):
    """What `ros2 param dump` and `ros2 param list --param-type` send: all names at once.
    The replies are several kilobytes, so they cross the wire in fragments."""
    node = in_ns("/dump")
    try:
        names = call(ros, ListParameters, "/dump/relay_planner/list_parameters", ListParameters.Request()).result.names
        assert len(names) >= 26, names
        got = call(ros, GetParameters, "/dump/relay_planner/get_parameters", GetParameters.Request(names=names), timeout=10)
        assert len(got.values) == len(names)
        assert all(v.type != 0 for v in got.values), "every declared parameter has a value"
        described = call(
            ros, DescribeParameters, "/dump/relay_planner/describe_parameters", DescribeParameters.Request(names=names), timeout=10
        )
        assert [d.name for d in described.descriptors] == list(names)
        by_name = {d.name: d for d in described.descriptors}
        assert all(d.description and "not implemented" not in d.description for d in described.descriptors)
        assert "[s]" in by_name["horizon_s"].description
        assert by_name["max_iterations"].integer_range[0].from_value == 1
        assert by_name["replan_threshold_m"].floating_point_range[0].from_value == 0.0
        assert by_name["use_sim_time"].read_only
        # The same client keeps getting answers after a large reply.
        again = call(ros, GetParameters, "/dump/relay_planner/get_parameters", GetParameters.Request(names=["horizon_s"]))
        assert again.values[0].double_value == 60.0
        # A set is announced on /parameter_events (volatile, as rclcpp's).
        events = []
        ros.create_subscription(ParameterEvent, "/parameter_events", events.append, VOLATILE)
        spin_until(ros, lambda: False, 1.0)
        c2 = Parameter(name="c2", value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=2300.0))
        r = call(ros, SetParameters, "/dump/relay_planner/set_parameters", SetParameters.Request(parameters=[c2]))
        assert r.results[0].successful, r.results[0].reason
        mine = lambda: [e for e in events if e.node == "/dump/relay_planner"]
        assert spin_until(ros, mine, 5)
        writers = [i for i in ros.get_publishers_info_by_topic("/parameter_events") if i.node_namespace == "/dump"]
        assert writers and all(w.qos_profile.durability == DurabilityPolicy.VOLATILE for w in writers)
        assert [(p.name, p.value.double_value) for p in mine()[0].changed_parameters] == [("c2", 2300.0)]
    finally:
        node.stop()


def test_late_joiners_get_the_newest_plan_only(ros):
    """Plans made while nobody listens: a late transient-local subscriber gets exactly the
    newest one, a late volatile one none of the old ones."""
    node = in_ns("/late", iterations=3)
    try:
        diags = diagnostics_of(ros, "/late/relay_planner")
        assert spin_until(ros, lambda: diags and int(value(diags[-1][1], "plans_published")) >= 1, 60), node.text()
        for _ in range(4):
            before = int(value(diags[-1][1], "plans_published"))
            assert call(ros, Trigger, "/late/relay_planner/replan", Trigger.Request()).success
            assert spin_until(ros, lambda: int(value(diags[-1][1], "plans_published")) > before, 30), node.text()
        # Anytime legs follow each replan: wait until no plan has come for 3 s.
        published = lambda: int(value(diags[-1][1], "plans_published"))
        settled_at, count = time.time(), published()
        while time.time() - settled_at < 3.0:
            spin_until(ros, lambda: False, 0.5)
            if published() != count:
                settled_at, count = time.time(), published()
        newest_id = int(value(diags[-1][1], "current_plan_id"))
        assert newest_id >= 5
        durable, volatile = [], []
        ros.create_subscription(RelayPlan, "/late/relay/plan", durable.append, LATCHED)
        ros.create_subscription(RelayPlan, "/late/relay/plan", volatile.append, VOLATILE)
        spin_until(ros, lambda: False, 5.0)
        assert [p.plan_id for p in durable] == [newest_id]
        assert volatile == []
    finally:
        node.stop()


def test_a_fleet_is_one_namespace_per_uav(ros):
    """Two planners, no remaps: each in its namespace, topics and /rosout name included."""
    logs = []
    ros.create_subscription(Log, "/rosout", logs.append, ROSOUT)
    uav1, uav2 = in_ns("/uav1"), in_ns("/uav2")
    try:
        plans = {"/uav1": [], "/uav2": []}
        for ns, got in plans.items():
            ros.create_subscription(RelayPlan, f"{ns}/relay/plan", got.append, LATCHED)
        assert spin_until(ros, lambda: all(plans.values()), 60), uav1.text() + uav2.text()
        topics = dict(ros.get_topic_names_and_types())
        for ns in plans:
            for t in ("relay/plan", "relay/setpoint", "relay/path", "relay/markers", "relay/source", "relay/eavesdroppers"):
                assert f"{ns}/{t}" in topics, f"{ns}/{t} missing: {sorted(topics)}"
        assert "/relay/plan" not in topics
        # The node graph is eventually consistent (ros_discovery_info may land after the plan), as
        # `ros2 node list` sees it: both names within seconds, not necessarily at the first plan.
        fleet = {("relay_planner", "/uav1"), ("relay_planner", "/uav2")}
        named = lambda: fleet <= set(ros.get_node_names_and_namespaces())
        assert spin_until(ros, named, 10), ros.get_node_names_and_namespaces()
        assert spin_until(ros, lambda: {"uav1.relay_planner", "uav2.relay_planner"} <= {m.name for m in logs}, 10)
    finally:
        uav1.stop()
        uav2.stop()
    assert "uav1.relay_planner" in uav1.text(), "console lines carry the logger name"


def test_a_killed_node_resumes_its_mission_from_the_state_file(ros, tmp_path):
    """With state_file, a node killed without a chance to clean up (SIGKILL) and started
    again flies the same mission on from the current slot, with the saved plan, instead of a
    new mission from slot 1; a second node on the same file, or a file that is not a mission
    state, is stopped with the reason."""
    state = tmp_path / "mission.json"
    args = ["-r", "__ns:=/resume", "-p", f"state_file:={state}"]
    setpoints, plans = [], []
    ros.create_subscription(SlotSetpoint, "/resume/relay/setpoint", setpoints.append, VOLATILE)
    ros.create_subscription(RelayPlan, "/resume/relay/plan", plans.append, LATCHED)
    first = Node_(horizon=60.0, extra=args)
    try:
        assert spin_until(ros, lambda: len(setpoints) >= 3, 60), first.text()
        first.proc.kill()
        first.proc.wait(timeout=5)
    finally:
        first.stop()
    saved = json.loads(state.read_text())
    assert saved["format"] == "relay_planner mission state", saved.keys()
    assert saved["node"] == "/resume/relay_planner"
    killed_in = max(sp.slot for sp in setpoints)
    start = plans[-1].mission_start
    time.sleep(2.0)
    setpoints.clear()
    plans.clear()
    second = Node_(horizon=60.0, extra=args)
    try:
        assert spin_until(ros, lambda: setpoints and plans, 30), second.text()
        log = second.text()
        assert "planning the start-up mission" not in log, log
        resumed = re.search(r"resumed the saved mission at slot (\d+) of 60 with plan (\d+)", log)
        assert resumed, log
        assert int(resumed.group(1)) >= killed_in + 2, (killed_in, log)
        assert int(resumed.group(2)) == saved["plan"]["plan_id"], log
        assert min(sp.slot for sp in setpoints) >= killed_in + 2, [sp.slot for sp in setpoints]
        assert (plans[0].mission_start.sec, plans[0].mission_start.nanosec) == (start.sec, start.nanosec)
        # A second node given the same file while this one runs is refused.
        twin = Node_(horizon=60.0, extra=args)
        try:
            assert twin.proc.wait(timeout=20) != 0, twin.text()
            assert "in use by another running node" in twin.text(), twin.text()
        finally:
            twin.stop()
    finally:
        second.stop()
    state.write_text("not a state")
    third = Node_(horizon=60.0, extra=args)
    try:
        assert third.proc.wait(timeout=20) != 0, third.text()
        assert f"state file {state}: not a relay_planner mission state" in third.text(), third.text()
    finally:
        third.stop()


def test_sigterm_leaves_the_graph_within_two_seconds(ros):
    node = in_ns("/term")
    try:
        assert spin_until(ros, lambda: ("relay_planner", "/term") in ros.get_node_names_and_namespaces(), 30)
        t0 = time.time()
        node.proc.send_signal(signal.SIGTERM)
        node.proc.wait(timeout=5)
        gone = spin_until(ros, lambda: ("relay_planner", "/term") not in ros.get_node_names_and_namespaces(), 5)
        elapsed = time.time() - t0
        assert node.proc.returncode == 0, node.text()
        assert gone and elapsed < 2.0, f"still in the graph {elapsed:.2f} s after SIGTERM"
        assert "shutting down" in node.text()
    finally:
        node.stop()


def test_sigterm_during_a_long_solve_stops_at_once(ros):
    node = Node_(horizon=450.0, iterations=200, extra=["-r", "__ns:=/busy"])
    try:
        time.sleep(3.0)  # the start-up solve of 450 slots is running
        t0 = time.time()
        node.proc.send_signal(signal.SIGTERM)
        node.proc.wait(timeout=5)
        assert time.time() - t0 < 2.0
    finally:
        node.stop()


def test_diagnostics_every_second_with_what_was_rejected(ros):
    from geometry_msgs.msg import PointStamped

    node = in_ns("/diag")
    try:
        diags = diagnostics_of(ros, "/diag/relay_planner")
        assert spin_until(ros, lambda: diags, 30), node.text()
        t0 = time.time()
        spin_until(ros, lambda: False, 5.0)
        stamps = [t for t, _ in diags if t >= t0 - 1.5]
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        assert len(stamps) >= 4 and max(gaps) < 1.5, gaps
        bad = PointStamped()
        bad.point.x = float("nan")
        pub = ros.create_publisher(PointStamped, "/diag/relay/source", 10)
        assert spin_until(ros, lambda: pub.get_subscription_count() > 0, 10)
        n = len(diags)
        rejected = lambda: any(value(s, "inputs_rejected") != "0" for _, s in diags[n:])
        # Sent again until one arrives; the latency counts from the last send.
        sent = send_until(ros, lambda: pub.publish(bad), rejected, 0.3, 15)
        assert rejected(), "no rejection on /diagnostics"
        t_seen, status = next((t, s) for t, s in diags[n:] if value(s, "inputs_rejected") != "0")
        t_sent = max(t for t in sent if t <= t_seen)
        assert t_seen - t_sent < 1.0, "a rejection is reported at once, not with the next plan"
        assert value(status, "last_rejected_input") == "source"
        assert "non-finite" in value(status, "last_rejected_reason")
    finally:
        node.stop()


def test_clock_is_read_only_with_sim_time_and_has_one_type(ros):
    """A node on wall time reads no /clock; one on simulated time reads it as
    rosgraph_msgs/msg/Clock, the only type /clock then has."""
    wall = in_ns("/wall")
    sim = Node_(extra=["-r", "__ns:=/sim", "-p", "use_sim_time:=true"])
    try:
        def clock_readers():
            return [(e.node_namespace, e.topic_type) for e in ros.get_subscriptions_info_by_topic("/clock")]

        nodes = lambda: ros.get_node_names_and_namespaces()
        assert spin_until(ros, lambda: {("relay_planner", "/wall"), ("relay_planner", "/sim")} <= set(nodes()), 30)
        assert spin_until(ros, lambda: ("/sim", "rosgraph_msgs/msg/Clock") in clock_readers(), 10), clock_readers()
        spin_until(ros, lambda: False, 2.0)
        readers = clock_readers()
        assert [r for r in readers if r[0] == "/wall"] == [], readers
        assert {t for _, t in readers} == {"rosgraph_msgs/msg/Clock"}, readers
        assert dict(ros.get_topic_names_and_types())["/clock"] == ["rosgraph_msgs/msg/Clock"]
    finally:
        wall.stop()
        sim.stop()


def test_a_whole_mission_with_a_walking_eavesdropper_keeps_its_promises(ros):
    """From the setpoints alone: one per slot, the average powers within the budgets over
    many replans, the limits, and the final point. 40 slots of 1 s.

    The node runs on simulated time and the test drives /clock, so the mission starts only
    once every endpoint has matched: on wall time its first setpoints could go out before
    the setpoint subscription had matched, and be lost to the count."""
    from geometry_msgs.msg import Pose, PoseArray
    from relay_planner.msg import SlotSetpoint

    node = Node_(
        horizon=40.0,
        iterations=10,
        extra=[
            "-r", "__ns:=/walk",
            "-p", "use_sim_time:=true",
            "-p", "replan_threshold_m:=5.0",
            "-p", "replan_max_iterations:=3",
        ],
    )
    try:
        setpoints, plans = [], []
        sub = ros.create_subscription(SlotSetpoint, "/walk/relay/setpoint", setpoints.append, VOLATILE)
        ros.create_subscription(RelayPlan, "/walk/relay/plan", plans.append, LATCHED)
        pub = ros.create_publisher(PoseArray, "/walk/relay/eavesdroppers", 10)
        clock = ros.create_publisher(Clock, "/clock", 10)
        matched = lambda: sub.get_publisher_count() > 0 and pub.get_subscription_count() > 0 and clock.get_subscription_count() > 0
        assert spin_until(ros, matched, 60), node.text()
        # Matching is seen from this side first; give the node's side a moment to match too.
        spin_until(ros, lambda: False, 1.0)
        assert not plans and not setpoints, "the node planned before the clock started"
        start_s, t_s = 1000.0, 1000.0
        t0 = time.time()
        while time.time() - t0 < 90.0 and not (setpoints and setpoints[-1].slot == 40):
            clock.publish(clock_msg(t_s))
            pose = Pose()
            walked_s = t_s - start_s
            pose.position.x, pose.position.y = 200.0 + 5.0 * walked_s, -200.0 + 5.0 * walked_s
            pub.publish(PoseArray(poses=[pose]))
            spin_until(ros, lambda: False, 0.25)
            # The clock holds until the start-up plan is out, then runs at the wall's pace.
            if plans:
                t_s += 0.25
        slots = [s.slot for s in setpoints]
        assert slots == list(range(1, 41)), slots
        assert len({s.plan_id for s in setpoints}) >= 3, "replanned while flying"
        n = 40
        source = sum(s.source_power_w for s in setpoints) / n
        relay = sum(s.relay_power_w for s in setpoints) / n
        assert source <= 0.01 * (1 + 1e-6), f"source averaged {source * 1e3:.3f} mW"
        assert relay <= 0.01 * (1 + 1e-6), f"relay averaged {relay * 1e3:.3f} mW"
        for s in setpoints:
            assert math.hypot(s.velocity.x, s.velocity.y) <= 40.0 * (1 + 1e-6)
            assert math.hypot(s.acceleration.x, s.acceleration.y) <= 5.0 * (1 + 1e-6)
        last = setpoints[-1]
        assert math.hypot(last.position.x - 600.0, last.position.y + 200.0) < 1e-3
        newest = max(plans, key=lambda p: p.plan_id)
        assert newest.flown_slots == newest.first_slot - 1
        assert newest.flown_mean_source_power_w <= 0.01 * (1 + 1e-6)
        print(f"\nflown: {len(set(s.plan_id for s in setpoints))} plans, source {source * 1e3:.3f} mW, relay {relay * 1e3:.3f} mW")
    finally:
        node.stop()


def test_endpoints_announce_their_type_hashes(ros, jazzy_type_hash):
    """`ros2 topic info -v` shows each endpoint's RIHS01 type hash, as for an rclcpp node."""
    node = in_ns("/hash")
    try:
        topics = {
            "/hash/relay/plan": ("publishers", "relay_planner/msg/RelayPlan"),
            "/hash/relay/setpoint": ("publishers", "relay_planner/msg/SlotSetpoint"),
            "/hash/relay/markers": ("publishers", "visualization_msgs/msg/MarkerArray"),
            "/hash/relay/eavesdroppers": ("subscriptions", "geometry_msgs/msg/PoseArray"),
            "/hash/relay/uav/odometry": ("subscriptions", "nav_msgs/msg/Odometry"),
        }

        def hashes(topic, kind):
            get = ros.get_publishers_info_by_topic if kind == "publishers" else ros.get_subscriptions_info_by_topic
            return [str(i.topic_type_hash) for i in get(topic) if i.node_namespace == "/hash"]

        assert spin_until(ros, lambda: all(hashes(t, k) for t, (k, _) in topics.items()), 30), node.text()
        for topic, (kind, type_name) in topics.items():
            assert hashes(topic, kind) == [jazzy_type_hash(type_name)], topic
    finally:
        node.stop()


def test_get_type_description_serves_what_the_node_publishes(ros):
    from type_description_interfaces.srv import GetTypeDescription

    node = in_ns("/types")
    try:
        ask = lambda name, h="": call(
            ros,
            GetTypeDescription,
            "/types/relay_planner/get_type_description",
            GetTypeDescription.Request(type_name=name, type_hash=h, include_type_sources=True),
        )
        plan_hash = [str(i.topic_type_hash) for i in ros.get_publishers_info_by_topic("/types/relay/plan")]
        r = ask("relay_planner/msg/RelayPlan")
        assert r.successful, r.failure_reason
        d = r.type_description
        assert d.type_description.type_name == "relay_planner/msg/RelayPlan"
        assert [f.name for f in d.type_description.fields][:3] == ["header", "plan_id", "mission_start"]
        names = {t.type_name for t in d.referenced_type_descriptions}
        assert {"relay_planner/msg/SlotSetpoint", "std_msgs/msg/Header", "builtin_interfaces/msg/Time"} <= names
        assert any("uint32 plan_id" in s.raw_file_contents for s in r.type_sources)
        if plan_hash:
            assert ask("relay_planner/msg/RelayPlan", plan_hash[0]).successful
        wrong = ask("relay_planner/msg/RelayPlan", "RIHS01_" + "0" * 64)
        assert not wrong.successful and "RIHS01_" in wrong.failure_reason
        assert not ask("no_pkg/msg/Nothing").successful
    finally:
        node.stop()


def test_service_endpoints_announce_the_service_hash(ros, jazzy_type_hash):
    node = in_ns("/srvhash")
    try:
        services = {
            "replan": "std_srvs/srv/Trigger",
            "get_parameters": "rcl_interfaces/srv/GetParameters",
            "describe_parameters": "rcl_interfaces/srv/DescribeParameters",
            "get_type_description": "type_description_interfaces/srv/GetTypeDescription",
        }

        def hashes(service):
            topic = f"rq/srvhash/relay_planner/{service}Request"
            return [str(i.topic_type_hash) for i in ros.get_subscriptions_info_by_topic(topic, no_mangle=True)]

        assert spin_until(ros, lambda: all(hashes(s) for s in services), 30), node.text()
        for service, type_name in services.items():
            assert hashes(service) == [jazzy_type_hash(type_name)], service
    finally:
        node.stop()


def test_anytime_a_plan_within_a_slot_of_start_up_then_better_legs(ros):
    """T = 300 s: the quick plan is published within a slot of start-up, so a late joiner
    after the first second gets a plan at once; better plans follow, each from a later slot,
    until the node reports that none is on its way."""
    t0 = time.time()
    node = in_ns("/any", horizon=300.0, iterations=200)
    try:
        diags = diagnostics_of(ros, "/any/relay_planner")
        spin_until(ros, lambda: False, 1.5)
        late = []
        ros.create_subscription(RelayPlan, "/any/relay/plan", late.append, LATCHED)
        # How soon it arrives is discovery's matching time, not the node's: the plan's own
        # times below say it was out within the first slot.
        assert spin_until(ros, lambda: late, 10.0), node.text()
        first = late[0]
        assert first.trigger == "startup" and first.first_slot == 1, first.trigger
        assert first.solve_time_s < 1.0
        # The mission started with it, under a second after the process (its start included).
        assert first.mission_start.sec + first.mission_start.nanosec * 1e-9 - t0 < 1.5
        done = lambda: len(late) >= 2 and diags and value(diags[-1][1], "refining") == "false"
        assert spin_until(ros, done, 120), node.text()
        for a, b in zip(late, late[1:]):
            assert b.plan_id > a.plan_id and b.first_slot > a.first_slot
            assert b.trigger.startswith("startup, leg "), b.trigger
            assert b.first_slot + len(b.slots) - 1 == 300
        assert late[-1].see_bits_per_joule > first.see_bits_per_joule
    finally:
        node.stop()
