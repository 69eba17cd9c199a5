#!/usr/bin/env python3
"""Smoke test of the ROS 2 environment made by scripts/setup_ros_venv.sh.

Run with the environment file sourced:

    source build/ros/env.sh
    python tests/ros/test_smoke_msgs.py

Checks that
  * relay_planner.msg (generated from msg/ by rosidl) imports, builds, and round-trips
    through rclpy.serialization;
  * an rclpy node receives, in the same process, a geometry_msgs/msg/PointStamped it
    publishes on /relay/source, and a relay_planner/msg/RelayPlan on /relay/plan;
  * a subscriber receives a PointStamped published by another process (the way the Rust
    node and a Python test talk: over Fast DDS, not intra-process).

Every wait is bounded; exits non-zero on any failure and ends with 'N passed, N failed'.
The test functions also run under pytest.
"""

import math
import os
import subprocess
import sys
import time
import traceback

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile, ReliabilityPolicy, HistoryPolicy, DurabilityPolicy
from rclpy.serialization import deserialize_message, serialize_message

from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point, PointStamped, Vector3
from std_msgs.msg import Header

from relay_planner.msg import RelayPlan, SlotSetpoint

TIMEOUT_S = float(os.environ.get("RELAY_PLANNER_SMOKE_TIMEOUT_S", "20"))
QOS = QoSProfile(
    depth=10,
    history=HistoryPolicy.KEEP_LAST,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)


def make_plan():
    slots = []
    for k in range(1, 4):
        slots.append(
            SlotSetpoint(
                header=Header(stamp=Time(sec=100 + k, nanosec=250_000_000), frame_id="map"),
                plan_id=7,
                slot=k,
                position=Point(x=10.0 * k, y=-5.5 * k, z=100.0),
                velocity=Vector3(x=1.5, y=-0.25, z=0.0),
                acceleration=Vector3(x=0.125, y=0.0, z=-0.5),
                source_power_w=0.01 * k,
                relay_power_w=0.02 * k,
                receive_fraction=0.5 + 0.1 * k,
            )
        )
    return RelayPlan(
        header=Header(stamp=Time(sec=100, nanosec=1), frame_id="map"),
        plan_id=7,
        mission_start=Time(sec=99, nanosec=0),
        slot_s=1.0,
        first_slot=1,
        slots=slots,
        see_bits_per_joule=12_270.5,
        secrecy_bits=1.0e6,
        energy_j=81.5,
        buffered_bits_at_start=0.0,
        iterations=12,
        solve_time_s=0.042,
        trigger="startup",
        status="ok",
    )


def check_plan(got, want):
    assert got == want, f"round trip changed the message:\n{got}\n!=\n{want}"
    assert len(got.slots) == 3
    assert got.slots[2].slot == 3 and got.slots[2].position.x == 30.0
    assert math.isclose(got.slots[1].receive_fraction, 0.7)
    assert got.slots[0].header.frame_id == "map" and got.slots[0].header.stamp.sec == 101
    assert got.trigger == "startup" and got.status == "ok" and got.iterations == 12
    assert got.mission_start.sec == 99 and got.see_bits_per_joule == 12_270.5


def test_messages_round_trip():
    plan = make_plan()
    data = serialize_message(plan)
    assert isinstance(data, bytes) and len(data) > 0
    check_plan(deserialize_message(data, RelayPlan), plan)
    one = plan.slots[0]
    assert deserialize_message(serialize_message(one), SlotSetpoint) == one
    assert deserialize_message(serialize_message(RelayPlan()), RelayPlan) == RelayPlan()
    # Jazzy checks field types/ranges only with check_fields=True or ROS_PYTHON_CHECK_FIELDS=1.
    if __debug__:  # the generated checks are asserts: gone under python -O
        try:
            SlotSetpoint(check_fields=True, slot=-1)
        except AssertionError:
            pass
        else:
            raise AssertionError("uint32 field accepted -1 with check_fields=True")


def _spin_until(node, context, done, timeout_s, on_tick=None):
    """spin_once until done() or timeout_s; on_tick() runs every ~0.1 s (e.g. publish)."""
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        deadline = time.monotonic() + timeout_s
        while not done() and time.monotonic() < deadline:
            if on_tick is not None:
                on_tick()
            executor.spin_once(timeout_sec=0.1)
        return bool(done())
    finally:
        executor.remove_node(node)
        executor.shutdown(timeout_sec=1.0)


def test_pub_sub_same_process():
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = rclpy.create_node("relay_planner_smoke", context=context)
        points, plans = [], []
        node.create_subscription(PointStamped, "/relay/source", points.append, QOS)
        node.create_subscription(RelayPlan, "/relay/plan", plans.append, QOS)
        pub_point = node.create_publisher(PointStamped, "/relay/source", QOS)
        pub_plan = node.create_publisher(RelayPlan, "/relay/plan", QOS)
        msg = PointStamped(header=Header(frame_id="map"), point=Point(x=1.0, y=2.0, z=3.0))
        plan = make_plan()

        def tick():
            if not points:
                msg.header.stamp = node.get_clock().now().to_msg()
                pub_point.publish(msg)
            if not plans:
                pub_plan.publish(plan)

        ok = _spin_until(node, context, lambda: points and plans, TIMEOUT_S, tick)
        assert ok, f"no message within {TIMEOUT_S} s (points: {len(points)}, plans: {len(plans)})"
        got = points[0]
        assert (got.point.x, got.point.y, got.point.z) == (1.0, 2.0, 3.0), got
        assert got.header.frame_id == "map"
        check_plan(plans[0], plan)
        node.destroy_node()
    finally:
        rclpy.shutdown(context=context)


PUBLISHER_CHILD = r"""
import sys, time, rclpy
from geometry_msgs.msg import PointStamped
from rclpy.executors import ExternalShutdownException
from rclpy.qos import QoSProfile, ReliabilityPolicy
rclpy.init()
node = rclpy.create_node("relay_planner_smoke_child")
pub = node.create_publisher(PointStamped, "/relay/source", QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
deadline = time.monotonic() + float(sys.argv[1])
msg = PointStamped()
msg.header.frame_id = "child"
msg.point.x = 42.0
try:
    while time.monotonic() < deadline:
        msg.header.stamp = node.get_clock().now().to_msg()
        pub.publish(msg)
        rclpy.spin_once(node, timeout_sec=0.1)
except (KeyboardInterrupt, ExternalShutdownException):
    pass  # terminated by the parent once it has the message
finally:
    rclpy.try_shutdown()
"""


def test_pub_sub_other_process():
    context = rclpy.Context()
    rclpy.init(context=context)
    child = subprocess.Popen([sys.executable, "-c", PUBLISHER_CHILD, str(TIMEOUT_S + 5)])
    try:
        node = rclpy.create_node("relay_planner_smoke_listener", context=context)
        points = []
        node.create_subscription(PointStamped, "/relay/source", points.append, QOS)
        ok = _spin_until(node, context, lambda: points or child.poll() is not None, TIMEOUT_S)
        assert ok and points, (
            f"no PointStamped from the child process within {TIMEOUT_S} s "
            f"(child exit code: {child.poll()})"
        )
        assert points[0].header.frame_id == "child" and points[0].point.x == 42.0
        node.destroy_node()
    finally:
        child.terminate()
        try:
            child.wait(timeout=10)
        except subprocess.TimeoutExpired:
            child.kill()
            child.wait()
        rclpy.shutdown(context=context)


def describe_environment():
    from importlib.metadata import PackageNotFoundError, version
    from rclpy.utilities import get_rmw_implementation_identifier

    try:
        rclpy_version = version("ros-rclpy")
    except PackageNotFoundError:
        rclpy_version = "unknown"
    print(f"rclpy {rclpy_version} from {os.path.dirname(rclpy.__file__)}")
    print(f"RMW in use: {get_rmw_implementation_identifier()} "
          f"(RMW_IMPLEMENTATION={os.environ.get('RMW_IMPLEMENTATION', '<unset>')})")
    for var in ("ROS_DOMAIN_ID", "ROS_AUTOMATIC_DISCOVERY_RANGE", "FASTDDS_BUILTIN_TRANSPORTS"):
        print(f"{var}={os.environ.get(var, '<unset>')}")
    import relay_planner.msg

    print(f"relay_planner.msg from {os.path.dirname(relay_planner.msg.__file__)}")


def main():
    describe_environment()
    if os.environ.get("ROS_DOMAIN_ID", "0") in ("", "0"):
        print("warning: ROS_DOMAIN_ID is 0/unset: tests may cross-talk (source build/ros/env.sh)")
    tests = [test_messages_round_trip, test_pub_sub_same_process, test_pub_sub_other_process]
    passed = failed = 0
    for test in tests:
        t0 = time.monotonic()
        try:
            test()
        except Exception:  # noqa: BLE001 - report every failure, keep going
            failed += 1
            print(f"FAIL {test.__name__} ({time.monotonic() - t0:.2f} s)")
            traceback.print_exc()
        else:
            passed += 1
            print(f"ok   {test.__name__} ({time.monotonic() - t0:.2f} s)")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
