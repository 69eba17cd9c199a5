"""Managed mode (`-p managed:=true`) against the real Jazzy stack: the lifecycle protocol as
rclcpp serves it (lifecycle_msgs services and ~/transition_event), setpoints only while
active, a failing configure, and the bond heartbeat nav2's lifecycle manager watches.

bond/msg/Status comes from the test-only package tests/fixtures/bond, which
scripts/setup_ros_venv.sh builds (no bond package is among the Jazzy wheels).
"""

import time

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from lifecycle_msgs.msg import Transition, TransitionEvent
from lifecycle_msgs.srv import ChangeState, GetAvailableStates, GetAvailableTransitions, GetState
from rcl_interfaces.msg import Log, Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import SetParameters
from rclpy.node import Node

from relay_planner.msg import SlotSetpoint
from test_node import Node_, call, spin_until


@pytest.fixture(scope="module")
def ros():
    rclpy.init()
    node = Node("relay_planner_lifecycle_test")
    yield node
    node.destroy_node()
    rclpy.shutdown()


def managed(ns):
    return Node_(extra=["-p", "managed:=true", "-r", f"__ns:={ns}"])


def state(ros, fqn):
    return call(ros, GetState, f"{fqn}/get_state", GetState.Request()).current_state


def change(ros, fqn, label="", id=0):
    req = ChangeState.Request(transition=Transition(id=id, label=label))
    return call(ros, ChangeState, f"{fqn}/change_state", req).success


def labels(ros, fqn, service="get_available_transitions"):
    r = call(ros, GetAvailableTransitions, f"{fqn}/{service}", GetAvailableTransitions.Request())
    return [(t.transition.id, t.transition.label, t.start_state.label, t.goal_state.label)
            for t in r.available_transitions]


def test_every_transition_from_every_state_with_its_events(ros):
    node = managed("/lc1")
    fqn = "/lc1/relay_planner"
    try:
        events = []
        ros.create_subscription(TransitionEvent, f"{fqn}/transition_event", events.append, 10)
        s = state(ros, fqn)
        assert (s.id, s.label) == (1, "unconfigured"), node.text()
        assert labels(ros, fqn) == [(1, "configure", "unconfigured", "configuring"),
                                    (5, "shutdown", "unconfigured", "shuttingdown")]
        graph = labels(ros, fqn, "get_transition_graph")
        assert len(graph) == 25 and graph[1] == (10, "transition_success", "configuring", "inactive")
        r = call(ros, GetAvailableStates, f"{fqn}/get_available_states", GetAvailableStates.Request())
        assert [(x.id, x.label) for x in r.available_states][:5] == [
            (0, "unknown"), (1, "unconfigured"), (2, "inactive"), (3, "active"), (4, "finalized")]
        assert spin_until(ros, lambda: ros.count_publishers(f"{fqn}/transition_event") > 0, 10)
        time.sleep(0.5)
        # Refused: activate from unconfigured; nothing changes and no event.
        assert not change(ros, fqn, "activate")
        assert state(ros, fqn).label == "unconfigured"
        # The label wins over the id (3 = activate).
        assert change(ros, fqn, "configure", id=3)
        for label, goal in (("cleanup", "unconfigured"), ("configure", "inactive"), ("activate", "active"),
                            ("deactivate", "inactive"), ("activate", "active"), ("shutdown", "finalized")):
            assert change(ros, fqn, label), (label, node.text())
            assert state(ros, fqn).label == goal
        assert labels(ros, fqn) == []
        legs = [(e.start_state.label, e.goal_state.label) for e in events]
        spin_until(ros, lambda: len(events) >= 14, 5)
        legs = [(e.start_state.label, e.goal_state.label) for e in events]
        assert legs == [("unconfigured", "configuring"), ("configuring", "inactive"),
                        ("inactive", "cleaningup"), ("cleaningup", "unconfigured"),
                        ("unconfigured", "configuring"), ("configuring", "inactive"),
                        ("inactive", "activating"), ("activating", "active"),
                        ("active", "deactivating"), ("deactivating", "inactive"),
                        ("inactive", "activating"), ("activating", "active"),
                        ("active", "shuttingdown"), ("shuttingdown", "finalized")], legs
    finally:
        node.stop()
    # Shutdown from unconfigured (by id, no label) and from inactive (by label).
    for ns, steps in (("/lc1u", [("", 5)]), ("/lc1i", [("configure", 0), ("shutdown", 0)])):
        node = managed(ns)
        try:
            for label, id in steps:
                assert change(ros, f"{ns}/relay_planner", label, id), node.text()
            assert state(ros, f"{ns}/relay_planner").label == "finalized"
        finally:
            node.stop()


def test_setpoints_only_while_active_and_the_bond(ros):
    from bond.msg import Status

    node = managed("/lc2")
    fqn = "/lc2/relay_planner"
    try:
        setpoints, bonds, rosout, diags, events = [], [], [], [], []
        ros.create_subscription(SlotSetpoint, "/lc2/relay/setpoint", lambda m: setpoints.append((time.time(), m)), 10)
        ros.create_subscription(TransitionEvent, f"{fqn}/transition_event", lambda m: events.append((time.time(), m)), 10)
        ros.create_subscription(Status, "/lc2/bond", lambda m: bonds.append((time.time(), m)), 10)
        ros.create_subscription(Log, "/rosout", rosout.append, 100)
        ros.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 10)
        assert change(ros, fqn, "configure"), node.text()
        spin_until(ros, lambda: False, 2.5)
        assert setpoints == [] and bonds == [], "inactive: no setpoints, no bond"
        t_call = time.time()
        assert change(ros, fqn, "activate")
        assert spin_until(ros, lambda: setpoints, 10), node.text()
        active = lambda: [t for t, e in events if e.goal_state.label == "active"]
        assert spin_until(ros, active, 5), [(e.start_state.label, e.goal_state.label) for _, e in events]
        # From the event that says the node is active (rcl leaves its timestamp 0, so its
        # arrival): the service call itself can stall a few seconds on Fast DDS's first
        # request after discovery.
        t_active = min(active())
        first = setpoints[0][0] - t_active
        # The quick plan fits in a slot (1 s) and slot 1 begins when it is ready.
        assert t_call - 0.1 < t_active and first < 1.5, f"first setpoint {first:.2f} s after activate"
        spin_until(ros, lambda: len(bonds) >= 20, 5)
        beats = [(t, m) for t, m in bonds]
        assert beats and all(m.id == "relay_planner" and m.active for _, m in beats)
        assert len({m.instance_id for _, m in beats}) == 1
        assert abs(beats[0][1].heartbeat_period - 0.1) < 1e-6 and beats[0][1].heartbeat_timeout == 4.0
        gaps = sorted(b[0] - a[0] for a, b in zip(beats, beats[1:]))
        assert 0.07 < gaps[len(gaps) // 2] < 0.15, gaps
        t_deactivate = time.time()
        assert change(ros, fqn, "deactivate")
        spin_until(ros, lambda: False, 3.0)
        # From the event that says the node is inactive again, as for activate: the call
        # can reach the node late.
        inactive_at = [t for t, e in events if e.start_state.label == "deactivating"]
        assert inactive_at, [(e.start_state.label, e.goal_state.label) for _, e in events]
        late = [m.slot for t, m in setpoints if t > min(inactive_at) + 1.2]
        assert late == [], f"setpoints after the next slot boundary: {late}"
        after = [m for t, m in bonds if t > t_deactivate - 0.05]
        inactive = [m for m in after if not m.active]
        assert len(inactive) == 1 and after[-1] is inactive[0], [m.active for m in after]
        said = [m.msg for m in rosout if m.name == "lc2.relay_planner" and "deactivated" in m.msg]
        assert said and "the vehicle was left" in said[0], said
        assert any(s.name == "relay_planner: lifecycle" and "inactive" in s.message
                   for d in diags for s in d.status if s.hardware_id == fqn)
        # Reactivated: a new mission from the current state, setpoints again, a new bond.
        n = len(setpoints)
        assert change(ros, fqn, "activate")
        assert spin_until(ros, lambda: len(setpoints) > n, 10), node.text()
        assert any("from the current state" in m.msg for m in rosout if m.name == "lc2.relay_planner")
        assert len({m.instance_id for _, m in bonds}) == 2
    finally:
        node.stop()
    # SIGINT ran shutdown: one last active: false.
    spin_until(ros, lambda: False, 0.5)
    assert not bonds[-1][1].active


def test_a_failing_configure_stays_unconfigured_with_the_reason(ros):
    node = managed("/lc3")
    fqn = "/lc3/relay_planner"
    try:
        rosout = []
        ros.create_subscription(Log, "/rosout", rosout.append, 100)
        bad = Parameter(name="slot_s", value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=-1.0))
        r = call(ros, SetParameters, f"{fqn}/set_parameters", SetParameters.Request(parameters=[bad]))
        assert r.results[0].successful, "while unconfigured a set is only type-checked"
        assert not change(ros, fqn, "configure")
        assert state(ros, fqn).label == "unconfigured"
        reason = lambda: [m.msg for m in rosout if m.name == "lc3.relay_planner" and "configure failed" in m.msg]
        assert spin_until(ros, reason, 5), node.text()
        assert "slot_s" in reason()[0], reason()
        good = Parameter(name="slot_s", value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=1.0))
        call(ros, SetParameters, f"{fqn}/set_parameters", SetParameters.Request(parameters=[good]))
        assert change(ros, fqn, "configure")
        # Configured: sets are validated with the whole scenario again.
        r = call(ros, SetParameters, f"{fqn}/set_parameters", SetParameters.Request(parameters=[bad]))
        assert not r.results[0].successful and "slot_s" in r.results[0].reason
    finally:
        node.stop()


def test_an_unmanaged_node_serves_no_lifecycle(ros):
    node = Node_(extra=["-r", "__ns:=/lc4"])
    try:
        setpoints = []
        ros.create_subscription(SlotSetpoint, "/lc4/relay/setpoint", setpoints.append, 10)
        assert spin_until(ros, lambda: setpoints, 30), node.text()
        services = dict(ros.get_service_names_and_types())
        assert "/lc4/relay_planner/set_parameters" in services
        assert "/lc4/relay_planner/get_state" not in services
    finally:
        node.stop()
