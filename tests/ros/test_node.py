"""The relay_planner node against a real ROS 2 Jazzy stack (rclpy over Fast DDS).

Each test starts the node binary it tests (RELAY_PLANNER_BIN, default
target/release/relay_planner) on a short scenario, and talks to it with the calls the
`ros2` CLI makes. Run with the environment of scripts/setup_ros_venv.sh:

    source build/ros/env.sh && python -m pytest tests/ros -v
"""

import math
import os
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import pytest
import rclpy
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Pose, PoseArray
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import GetParameters, ListParameters, SetParameters
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from std_srvs.srv import Trigger

from relay_planner.msg import RelayPlan, SlotSetpoint

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("RELAY_PLANNER_BIN", str(ROOT / "target" / "release" / "relay_planner"))

SHORT = """relay_planner:
  ros__parameters:
    horizon_s: {horizon}
    start_xy_m: [-600.0, -200.0]
    final_xy_m: [600.0, -200.0]
    source_xy_m: [-500.0, 0.0]
    destination_xy_m: [500.0, 0.0]
    eavesdroppers_xy_m: [200.0, -200.0]
    max_iterations: {iterations}
    min_replan_interval_s: 0.0
"""

LATCHED = QoSProfile(
    depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE
)


class Node_:
    """A started relay_planner process and its log."""

    def __init__(self, horizon=60.0, iterations=30, extra=(), preexec_fn=None):
        self.dir = tempfile.TemporaryDirectory()
        params = Path(self.dir.name) / "params.yaml"
        params.write_text(SHORT.format(horizon=horizon, iterations=iterations))
        self.log_path = Path(self.dir.name) / "node.log"
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen(
            [BIN, "--ros-args", "--params-file", str(params), *extra],
            stdout=self.log,
            stderr=subprocess.STDOUT,
            preexec_fn=preexec_fn,
        )

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        self.log.close()

    def text(self):
        return self.log_path.read_text()


@pytest.fixture(scope="module")
def ros():
    rclpy.init()
    node = Node("relay_planner_test")
    yield node
    node.destroy_node()
    rclpy.shutdown()


def spin_until(node, cond, timeout):
    t0 = time.time()
    while time.time() - t0 < timeout:
        rclpy.spin_once(node, timeout_sec=0.05)
        if cond():
            return True
    return cond()


def call(node, srv_type, name, request, timeout=20.0):
    client = node.create_client(srv_type, name)
    try:
        assert client.wait_for_service(timeout_sec=timeout), f"{name} not available"
        future = client.call_async(request)
        # The first call after discovery can stall about 3 s (Fast DDS heartbeat period).
        assert spin_until(node, future.done, timeout), f"{name} did not answer"
        return future.result()
    finally:
        node.destroy_client(client)


def send_until(node, publish, answered, every_s, times):
    """Calls `publish` every `every_s` until `answered()` or `times` sends, and returns the
    send times. The node's reader may match a moment after this side's publisher sees it,
    so a single send can be lost."""
    sent = []
    while not answered() and len(sent) < times:
        sent.append(time.time())
        publish()
        spin_until(node, answered, every_s)
    return sent


def clock_msg(t_s):
    """A rosgraph_msgs/Clock at `t_s` seconds."""
    ns = round(t_s * 1e9)
    return Clock(clock=Time(sec=ns // 10**9, nanosec=ns % 10**9))


def newest(plans):
    return max(plans, key=lambda p: p.plan_id)


def stamp_s(t):
    return t.sec + t.nanosec * 1e-9


def check_plan(msg, v_max=40.0, a_max=5.0, budget_w=0.01, final=(600.0, -200.0), eve=(200.0, -200.0)):
    """(P1)'s constraints checked from the RelayPlan message alone; returns violations."""
    out = []
    dt = msg.slot_s
    s = msg.slots
    for a, b in zip(s, s[1:]):
        ax, ay = b.acceleration.x, b.acceleration.y
        qx = a.position.x + a.velocity.x * dt + 0.5 * ax * dt * dt
        qy = a.position.y + a.velocity.y * dt + 0.5 * ay * dt * dt
        if math.hypot(qx - b.position.x, qy - b.position.y) > 1e-3:
            out.append(f"kinematics q at slot {b.slot}")
        if math.hypot(a.velocity.x + ax * dt - b.velocity.x, a.velocity.y + ay * dt - b.velocity.y) > 1e-3:
            out.append(f"kinematics v at slot {b.slot}")
    for sp in s:
        if math.hypot(sp.velocity.x, sp.velocity.y) > v_max * (1 + 1e-6):
            out.append(f"speed at slot {sp.slot}")
        if math.hypot(sp.acceleration.x, sp.acceleration.y) > a_max * (1 + 1e-6):
            out.append(f"acceleration at slot {sp.slot}")
        if not 0.0 <= sp.receive_fraction <= 1.0:
            out.append(f"lambda at slot {sp.slot}")
        if sp.source_power_w < 0 or sp.relay_power_w < 0:
            out.append(f"negative power at slot {sp.slot}")
    # The budgets are the whole mission's: a replan's slots spend what the flown ones left.
    n, flown = len(s), msg.flown_slots
    for what, p, flown_w in (
        ("source", [x.source_power_w for x in s], msg.flown_mean_source_power_w),
        ("relay", [x.relay_power_w for x in s], msg.flown_mean_relay_power_w),
    ):
        if (sum(p) + flown_w * flown) / (n + flown) > budget_w * (1 + 1e-6):
            out.append(f"{what} budget")
    if math.hypot(s[-1].position.x - final[0], s[-1].position.y - final[1]) > 1e-3:
        out.append("final point")
    for k, sp in enumerate(s):
        if sp.slot != msg.first_slot + k:
            out.append(f"slot numbering at {k}")
        if abs(stamp_s(sp.header.stamp) - (stamp_s(msg.mission_start) + (sp.slot - 1) * dt)) > 1e-6:
            out.append(f"stamp of slot {sp.slot}")
    # Information causality with the model's rates (gamma0 = 1e9 / W, H = 100 m, B = 1 MHz).
    g0, h2, bw = 1e9, 100.0**2, 1e6
    src, dst = (-500.0, 0.0), (500.0, 0.0)
    buffer = msg.buffered_bits_at_start
    for sp in s:
        d2 = lambda w: (sp.position.x - w[0]) ** 2 + (sp.position.y - w[1]) ** 2 + h2
        sr = math.log2(1 + g0 * sp.source_power_w / d2(src))
        d_se = math.dist(src, eve)
        se = math.log2(1 + 1e-3 * 1e-5 * d_se**-3 / 1e-14 * sp.source_power_w)
        rd = math.log2(1 + g0 * sp.relay_power_w / d2(dst))
        lam = sp.receive_fraction
        forwarded = bw * dt * (1 - lam) * rd
        if forwarded > buffer + 1.0:
            out.append(f"causality at slot {sp.slot}")
        buffer += bw * dt * max(lam * (sr - se), 0.0) - forwarded
    return out


@pytest.fixture(scope="module")
def planner(ros):
    node = Node_()
    plans = []
    ros.create_subscription(RelayPlan, "/relay/plan", plans.append, LATCHED)
    assert spin_until(ros, lambda: plans, 60), node.text()
    yield node, plans
    node.stop()


def test_graph_names_and_types(ros, planner):
    # The graph is learnt asynchronously (ros_discovery_info): the quick start-up plan can
    # arrive before it, so wait for the node as `ros2 node list` users do.
    named = lambda: ("relay_planner", "/") in ros.get_node_names_and_namespaces()
    assert spin_until(ros, named, 10), ros.get_node_names_and_namespaces()
    topics = dict(ros.get_topic_names_and_types())
    expected = {
        "/relay/plan": "relay_planner/msg/RelayPlan",
        "/relay/setpoint": "relay_planner/msg/SlotSetpoint",
        "/relay/path": "nav_msgs/msg/Path",
        "/relay/markers": "visualization_msgs/msg/MarkerArray",
        "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
        "/relay/source": "geometry_msgs/msg/PointStamped",
        "/relay/destination": "geometry_msgs/msg/PointStamped",
        "/relay/eavesdroppers": "geometry_msgs/msg/PoseArray",
        "/relay/uav/odometry": "nav_msgs/msg/Odometry",
        "/rosout": "rcl_interfaces/msg/Log",
    }
    present = lambda: all(ty in dict(ros.get_topic_names_and_types()).get(n, []) for n, ty in expected.items())
    spin_until(ros, present, 10)
    topics = dict(ros.get_topic_names_and_types())
    for name, ty in expected.items():
        assert ty in topics.get(name, []), f"{name}: {topics.get(name)}"
    services = dict(ros.get_service_names_and_types())
    assert "std_srvs/srv/Trigger" in services.get("/relay_planner/replan", [])
    assert "rcl_interfaces/srv/SetParameters" in services.get("/relay_planner/set_parameters", [])


def test_late_joiner_gets_the_plan_and_setpoints_come_once_per_slot(ros, planner):
    _, plans = planner
    late = []
    ros.create_subscription(RelayPlan, "/relay/plan", late.append, LATCHED)
    assert spin_until(ros, lambda: late, 20), "a late joiner got no plan"
    plan = newest(late)
    # The quick start-up plan or one of its legs, each to the end of the mission.
    assert plan.trigger.startswith("startup") and plan.first_slot + len(plan.slots) - 1 == 60
    assert check_plan(plan) == []
    setpoints = []
    ros.create_subscription(SlotSetpoint, "/relay/setpoint", setpoints.append, 10)
    assert spin_until(ros, lambda: len(setpoints) >= 4, 10)
    slots = [s.slot for s in setpoints]
    assert all(b - a == 1 for a, b in zip(slots, slots[1:])), slots
    stamps = [stamp_s(s.header.stamp) for s in setpoints]
    assert all(abs(b - a - 1.0) < 1e-6 for a, b in zip(stamps, stamps[1:])), stamps
    assert all(abs(s.position.z - 100.0) < 1e-9 for s in setpoints)


def test_moved_eavesdropper_replans_from_the_current_slot(ros, planner):
    node, plans = planner
    setpoints = []
    ros.create_subscription(SlotSetpoint, "/relay/setpoint", setpoints.append, 10)
    pub = ros.create_publisher(PoseArray, "/relay/eavesdroppers", 10)
    before = newest(plans).plan_id
    msg = PoseArray()
    pose = Pose()
    pose.position.x, pose.position.y = 200.0, 150.0
    msg.poses = [pose]
    spin_until(ros, lambda: setpoints, 5)
    assert spin_until(ros, lambda: pub.get_subscription_count() > 0, 10), node.text()
    # The first plan answering the move (a start-up leg may land first).
    answer = lambda: [p for p in plans if p.plan_id > before and p.trigger.startswith("eavesdroppers moved")]
    # Sent again until a plan answers it (the same position is no further move); the latency
    # counts from the last send.
    sent = send_until(ros, lambda: pub.publish(msg), answer, 5.0, 6)
    assert answer(), node.text()
    latency = time.time() - sent[-1]
    plan = answer()[0]
    assert plan.trigger.startswith("eavesdroppers moved"), plan.trigger
    assert "350.0 m" in plan.trigger
    # Published at the boundary of its first slot: that slot's setpoint comes from it.
    assert spin_until(ros, lambda: any(s.plan_id == plan.plan_id for s in setpoints), 5)
    first = next(s for s in setpoints if s.plan_id == plan.plan_id)
    assert first.slot == plan.first_slot
    violations = check_plan(plan, eve=(200.0, 150.0))
    assert violations == [], violations
    print(f"\nreplan latency (input sent -> plan received), T = 60 s: {latency:.2f} s")


def test_parameters_list_get_set(ros, planner):
    node, plans = planner
    r = call(ros, ListParameters, "/relay_planner/list_parameters", ListParameters.Request())
    names = set(r.result.names)
    for name in ("horizon_s", "eavesdroppers_xy_m", "v_max_mps", "replan_threshold_m", "use_sim_time"):
        assert name in names
    r = call(ros, GetParameters, "/relay_planner/get_parameters", GetParameters.Request(names=["horizon_s", "subslots"]))
    assert r.values[0].type == ParameterType.PARAMETER_DOUBLE and r.values[0].double_value == 60.0
    assert r.values[1].type == ParameterType.PARAMETER_INTEGER and r.values[1].integer_value == 100
    bad = Parameter(name="slot_s", value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=-1.0))
    r = call(ros, SetParameters, "/relay_planner/set_parameters", SetParameters.Request(parameters=[bad]))
    assert not r.results[0].successful and "slot_s" in r.results[0].reason
    r = call(ros, GetParameters, "/relay_planner/get_parameters", GetParameters.Request(names=["slot_s"]))
    assert r.values[0].double_value == 1.0, "an invalid set must change nothing"
    before = newest(plans).plan_id
    good = Parameter(name="c2", value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=2300.0))
    r = call(ros, SetParameters, "/relay_planner/set_parameters", SetParameters.Request(parameters=[good]))
    assert r.results[0].successful, r.results[0].reason
    # The first plan answering the set (an earlier sequence's leg may land first).
    answer = lambda: [p for p in plans if p.plan_id > before and p.trigger.startswith("parameter c2")]
    assert spin_until(ros, answer, 30), node.text()
    assert answer()[0].trigger == "parameter c2"


def test_replan_service_answers(ros, planner):
    node, plans = planner
    before = newest(plans).plan_id
    r = call(ros, Trigger, "/relay_planner/replan", Trigger.Request())
    assert r.success, r.message
    answer = lambda: [p for p in plans if p.plan_id > before and p.trigger.startswith("service")]
    assert spin_until(ros, answer, 30), node.text()
    assert answer()[0].trigger == "service"


def test_sim_time_follows_the_clock(ros):
    node = Node_(extra=["-p", "use_sim_time:=true", "-r", "__node:=relay_planner_sim", "-r", "/relay/plan:=/sim/plan", "-r", "/relay/setpoint:=/sim/setpoint"])
    try:
        clock = ros.create_publisher(Clock, "/clock", 10)
        plans, setpoints = [], []
        ros.create_subscription(RelayPlan, "/sim/plan", plans.append, LATCHED)
        ros.create_subscription(SlotSetpoint, "/sim/setpoint", setpoints.append, 10)
        t_sim = 1000.0

        def tick(dt):
            nonlocal t_sim
            t_sim += dt
            clock.publish(clock_msg(t_sim))

        t0 = time.time()
        while not plans and time.time() - t0 < 60:
            tick(0.0)
            spin_until(ros, lambda: plans, 0.1)
        assert plans, node.text()
        start = stamp_s(newest(plans).mission_start)
        assert 1000.0 <= start < 1001.0, start
        # Five simulated seconds, fast: five more slots, stamped on the simulated clock.
        for _ in range(50):
            tick(0.1)
            spin_until(ros, lambda: False, 0.03)
        spin_until(ros, lambda: len(setpoints) >= 5, 5)
        slots = sorted({s.slot for s in setpoints})
        assert slots[:5] == [1, 2, 3, 4, 5] or slots[-1] >= 5, slots
        for s in setpoints:
            assert abs(stamp_s(s.header.stamp) - (start + (s.slot - 1))) < 1e-6
    finally:
        node.stop()


def test_a_stopped_and_continued_node_keeps_publishing(ros):
    """Ctrl-Z then `fg`, or a debugger attaching, stops the process: on continue epoll_wait
    returns EINTR in RustDDS's two event loops, which took it for a failure and left them
    (patches/rustdds/fixes/0005): the node ran on, counting slots, and sent nothing again."""
    node = Node_(extra=["-r", "__node:=relay_planner_stopped", "-r", "/relay/setpoint:=/stopped/setpoint"])
    try:
        setpoints = []
        ros.create_subscription(SlotSetpoint, "/stopped/setpoint", setpoints.append, 10)
        assert spin_until(ros, lambda: len(setpoints) >= 2, 60), node.text()
        node.proc.send_signal(signal.SIGSTOP)
        time.sleep(1.5)
        node.proc.send_signal(signal.SIGCONT)
        before = max(s.slot for s in setpoints)
        more = lambda: max(s.slot for s in setpoints) >= before + 3
        assert spin_until(ros, more, 10), ([s.slot for s in setpoints], node.text())
        # A subscriber that joins afterwards is discovered and served too.
        late = []
        ros.create_subscription(SlotSetpoint, "/stopped/setpoint", late.append, 10)
        assert spin_until(ros, lambda: len(late) >= 2, 15), node.text()
    finally:
        node.stop()


def test_largest_plan_crosses_the_wire(ros):
    """A 450-slot plan (well over 64 KB) arrives intact."""
    node = Node_(horizon=450.0, iterations=3, extra=["-r", "__node:=relay_planner_big", "-r", "/relay/plan:=/big/plan"])
    try:
        plans = []
        ros.create_subscription(RelayPlan, "/big/plan", plans.append, LATCHED)
        assert spin_until(ros, lambda: plans, 120), node.text()
        plan = newest(plans)
        assert len(plan.slots) == 450
        assert [s.slot for s in plan.slots] == list(range(1, 451))
        assert check_plan(plan) == []
    finally:
        node.stop()


def test_replay_and_live_node_make_the_same_plans(ros, tmp_path):
    """The same inputs through the live node and through `relay_planner replay` (one engine,
    two doors) give the same plans. Live, the start-up plan is the node's first plan; the
    replayed bag holds the same scenario with nothing moving. The replay's solves take no
    time, so its first plan is the whole one: the live node is asked for the same
    (`anytime: false`)."""
    node = Node_(extra=["-p", "anytime:=false", "-r", "__node:=relay_planner_once", "-r", "/relay/plan:=/once/plan"])
    try:
        plans = []
        ros.create_subscription(RelayPlan, "/once/plan", plans.append, LATCHED)
        assert spin_until(ros, lambda: plans, 60), node.text()
    finally:
        node.stop()
    live = min(plans, key=lambda p: p.plan_id)
    assert live.trigger == "startup"
    params = tmp_path / "params.yaml"
    params.write_text(SHORT.format(horizon=60.0, iterations=30))
    bag = tmp_path / "in"
    subprocess.run([BIN, "make-bag", str(bag), "--scenario", "static", "--params", str(params),
                    "--duration-s", "5"], check=True, capture_output=True, timeout=120)
    dump = tmp_path / "dump.json"
    subprocess.run([BIN, "replay", str(bag), "--output", str(tmp_path / "out"), "--params", str(params),
                    "--dump-json", str(dump)], check=True, capture_output=True, timeout=300)
    import json

    replayed = [d["message"] for d in json.loads(dump.read_text()) if d["topic"] == "/relay/plan"]
    assert replayed, "replay made no plan"
    first = replayed[0]
    assert first["trigger"] == "startup" and first["first_slot"] == live.first_slot
    assert len(first["slots"]) == len(live.slots)
    assert abs(first["see_bits_per_joule"] - live.see_bits_per_joule) < 1e-9 * live.see_bits_per_joule
    for got, exp in zip(live.slots, first["slots"], strict=True):
        assert got.slot == exp["slot"]
        for a, b in ((got.position.x, exp["position"]["x"]), (got.position.y, exp["position"]["y"]),
                     (got.velocity.x, exp["velocity"]["x"]), (got.source_power_w, exp["source_power_w"]),
                     (got.relay_power_w, exp["relay_power_w"]), (got.receive_fraction, exp["receive_fraction"])):
            assert a == b, (got.slot, a, b)
