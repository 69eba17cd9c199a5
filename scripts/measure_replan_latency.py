"""Replan latency of the relay_planner node: eavesdropper input sent -> new plan received.

Starts the node on the paper's scenario (or PARAMS_FILE), waits for the start-up plan, then
moves the eavesdropper several times and prints each latency (to the first plan answering
the move, and to the last of its anytime legs) and the median. Between moves it waits until
`/diagnostics` says no plan is on its way (`refining: false`). Needs the ROS 2 environment of scripts/setup_ros_venv.sh:

    . build/ros/env.sh && python scripts/measure_replan_latency.py [PARAMS_FILE] [--moves N]
"""

import argparse
import signal
import statistics
import subprocess
import time
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Pose, PoseArray
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from relay_planner.msg import RelayPlan

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("params", nargs="?", default=str(ROOT / "config" / "paper.yaml"))
    ap.add_argument("--moves", type=int, default=3)
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "relay_planner"))
    args = ap.parse_args()
    proc = subprocess.Popen([args.bin, "--ros-args", "--params-file", args.params, "-p", "min_replan_interval_s:=0.0"])
    rclpy.init()
    node = Node("replan_latency")
    plans = []
    qos = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
    node.create_subscription(RelayPlan, "/relay/plan", lambda m: plans.append((time.time(), m)), qos)
    pub = node.create_publisher(PoseArray, "/relay/eavesdroppers", 10)
    refining = []
    node.create_subscription(
        DiagnosticArray, "/diagnostics",
        lambda m: refining.extend(kv.value == "true" for s in m.status for kv in s.values if kv.key == "refining"),
        10)

    def spin_until(cond, timeout):
        t0 = time.time()
        while time.time() - t0 < timeout and not cond():
            rclpy.spin_once(node, timeout_sec=0.05)
        return cond()

    try:
        t0 = time.time()
        if not spin_until(lambda: plans, 600):
            raise SystemExit("no start-up plan")
        print(f"start-up plan after {time.time() - t0:.2f} s: {len(plans[-1][1].slots)} slots")

        def settle():
            """Spins until the node reports no plan on its way; returns the last plan's time."""
            n = len(refining)
            spin_until(lambda: len(refining) > n and not refining[-1], 600)
            return plans[-1][0]

        last = settle()
        print(f"start-up sequence ended after {last - t0:.2f} s, {len(plans)} plans, "
              f"SEE {plans[-1][1].see_bits_per_joule / 1e3:.3f} kbit/J (its own slots)")
        latencies = []
        for k in range(args.moves):
            before = max(p.plan_id for _, p in plans)
            msg = PoseArray()
            pose = Pose()
            pose.position.x, pose.position.y = 300.0 - 100.0 * (k + 1), -300.0 + 150.0 * (k + 1)
            msg.poses = [pose]
            t_sent = time.time()
            pub.publish(msg)
            answer = lambda: [(t, p) for t, p in plans if p.plan_id > before and p.trigger.startswith("eavesdroppers")]
            if not spin_until(answer, 600):
                raise SystemExit("no replan")
            t_recv, plan = answer()[0]
            latencies.append(t_recv - t_sent)
            t_last = settle()
            legs = len(answer())
            print(f"move {k + 1}: '{plan.trigger}', slots {plan.first_slot}..{plan.first_slot + len(plan.slots) - 1}, "
                  f"solve {plan.solve_time_s:.2f} s, {plan.iterations} iterations, latency {t_recv - t_sent:.2f} s; "
                  f"{legs} legs, the last {t_last - t_sent:.2f} s after the move")
        print(f"median replan latency: {statistics.median(latencies):.2f} s over {len(latencies)} moves")
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=10)
        node.destroy_node()
        rclpy.shutdown()


if __name__ == "__main__":
    main()
