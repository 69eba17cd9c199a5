"""The node's memory ceiling on its DDS door (docs/node.md, "Memory"): CDR whose lengths
claim gigabytes on every input topic, a PoseArray of 16,000 poses, and a 2 MiB sample that
only fragments can carry, sent by real rclpy to a node whose private writable memory is
limited to its declared ceiling (RLIMIT_DATA, 256 MiB). The node refuses each, names the
topic, keeps planning and publishing, and stays within the ceiling.

    source build/ros/env.sh && python -m pytest tests/ros/test_ceiling.py -v
"""

import resource
import struct
import time

from geometry_msgs.msg import PointStamped, PoseArray
from nav_msgs.msg import Odometry
from rclpy.qos import QoSProfile, ReliabilityPolicy

from relay_planner.msg import SlotSetpoint

from test_node import Node_, ros, spin_until  # noqa: F401 (ros: the fixture)

CEILING_BYTES = 256 << 20
HUGE = 0xFFFF_FFF0


def header_claiming(frame_len, tail=b""):
    """CDR (little endian, with its encapsulation) of a std_msgs/Header at 1 s whose frame
    id claims `frame_len` bytes, followed only by `tail`."""
    return b"\x00\x01\x00\x00" + struct.pack("<iII", 1, 0, frame_len) + tail


def header_map():
    return header_claiming(4, b"map\x00")


def limited():
    resource.setrlimit(resource.RLIMIT_DATA, (CEILING_BYTES, CEILING_BYTES))


class Limited(Node_):
    """The node started with its private writable memory limited to the ceiling."""

    def __init__(self, extra=()):
        super().__init__(horizon=60.0, iterations=10, extra=extra, preexec_fn=limited)

    def peak_rss_bytes(self):
        for line in open(f"/proc/{self.proc.pid}/status"):
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
        raise AssertionError("no VmHWM")


def test_bombs_on_every_input_topic_are_refused_within_the_ceiling(ros):
    ns = "/ceiling"
    node = Limited(extra=["-r", "__ns:=" + ns])
    try:
        setpoints = []
        ros.create_subscription(SlotSetpoint, ns + "/relay/setpoint", setpoints.append, 10)
        assert spin_until(ros, lambda: len(setpoints) >= 2, 60), node.text()
        reliable = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        bombs = [
            (PointStamped, "relay/source", header_claiming(HUGE, bytes(24))),
            (PointStamped, "relay/destination", header_claiming(HUGE, bytes(24))),
            (PoseArray, "relay/eavesdroppers", header_map() + struct.pack("<I", HUGE) + bytes(56)),
            (Odometry, "relay/uav/odometry", header_map() + struct.pack("<I", HUGE) + bytes(64)),
            # Every pose present (after the 4 bytes that align them to 8): counted, not kept,
            # and refused by its count.
            (PoseArray, "relay/eavesdroppers", header_map() + struct.pack("<I", 16000) + bytes(4 + 16000 * 56)),
        ]
        for ty, topic, data in bombs:
            pub = ros.create_publisher(ty, ns + "/" + topic, reliable)
            for _ in range(3):
                pub.publish(data)
                spin_until(ros, lambda: False, 0.3)
        # Larger than any sample the node reassembles (1 MiB): dropped by its DDS reader.
        big = ros.create_publisher(PoseArray, ns + "/relay/eavesdroppers", QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT))
        for _ in range(3):
            big.publish(header_map() + struct.pack("<I", 40000) + bytes(4 + 40000 * 56))
            spin_until(ros, lambda: False, 0.3)
        spin_until(ros, lambda: False, 2.0)
        assert node.proc.poll() is None, node.text()
        before = max(s.slot for s in setpoints)
        assert spin_until(ros, lambda: max(s.slot for s in setpoints) >= before + 2, 10), node.text()
        text = node.text()
        for topic in ("relay/source", "relay/destination", "relay/uav/odometry"):
            # Three sent within a second: one line, not three (docs/bad-inputs.md).
            lines = [l for l in text.splitlines() if f"{topic}: a sample that does not decode" in l]
            assert 1 <= len(lines) <= 2, text
        assert "relay/eavesdroppers: a sample that does not decode" in text, text
        assert "16000" in text, text
        assert "panicked" not in text and "memory allocation" not in text, text
        peak = node.peak_rss_bytes()
        print(f"peak resident memory under the bombs: {peak / 2**20:.1f} MiB")
        assert peak < CEILING_BYTES, peak
    finally:
        node.stop()
