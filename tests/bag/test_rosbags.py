"""Bags written by an independent implementation (the `rosbags` library) replayed by the
release binary, and its output read back by `rosbags`.

Run after `cargo build --release` and `bash scripts/setup_ros_venv.sh`:

    . build/ros/env.sh && python -m pytest tests/bag -v

The input bags use rosbags' own Jazzy typestore; the output is read with our two message
types registered from msg/*.msg. Values are compared with the binary's `--dump-json`.
"""

import json
import math
import os
import subprocess
from pathlib import Path

import pytest
from rosbags.rosbag2 import Reader, Writer
from rosbags.rosbag2.enums import CompressionFormat, CompressionMode, StoragePlugin
from rosbags.typesys import Stores, get_typestore, get_types_from_msg
from ruamel.yaml import YAML

ROOT = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("RELAY_PLANNER_BIN", ROOT / "target" / "release" / "relay_planner"))
PARAMS = ROOT / "tests" / "bag" / "short.yaml"
START_S = 500  # bag time of the first message, s
EVE_START = (100.0, -200.0)
EVE_SPEED_MPS = 5.0
SLOTS = 40


def typestore():
    ts = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name in ("RelayPlan", "SlotSetpoint"):
        text = (ROOT / "msg" / f"{name}.msg").read_text()
        types.update(get_types_from_msg(text, f"relay_planner/msg/{name}"))
    ts.register(types)
    return ts


TS = typestore()


def write_input(path, storage, compression):
    """S, D and a walking eavesdropper at 1 Hz for 12 s, /clock at 10 Hz."""
    Time = TS.types["builtin_interfaces/msg/Time"]
    Header = TS.types["std_msgs/msg/Header"]
    Point = TS.types["geometry_msgs/msg/Point"]
    PointStamped = TS.types["geometry_msgs/msg/PointStamped"]
    Pose = TS.types["geometry_msgs/msg/Pose"]
    Quaternion = TS.types["geometry_msgs/msg/Quaternion"]
    PoseArray = TS.types["geometry_msgs/msg/PoseArray"]
    Clock = TS.types["rosgraph_msgs/msg/Clock"]

    def stamp(ns):
        return Time(sec=ns // 10**9, nanosec=ns % 10**9)

    writer = Writer(path, version=9, storage_plugin=storage)
    if compression is not None:
        writer.set_compression(compression, CompressionFormat.ZSTD)
    with writer:
        clock = writer.add_connection("/clock", Clock.__msgtype__, typestore=TS)
        src = writer.add_connection("/relay/source", PointStamped.__msgtype__, typestore=TS)
        dst = writer.add_connection("/relay/destination", PointStamped.__msgtype__, typestore=TS)
        eve = writer.add_connection("/relay/eavesdroppers", PoseArray.__msgtype__, typestore=TS)
        for k in range(121):
            ns = START_S * 10**9 + k * 10**8
            writer.write(clock, ns, TS.serialize_cdr(Clock(clock=stamp(ns)), Clock.__msgtype__))
            if k % 10:
                continue
            t = k // 10
            header = Header(stamp=stamp(ns), frame_id="map")
            for conn, (x, y) in ((src, (-300.0, 0.0)), (dst, (300.0, 0.0))):
                msg = PointStamped(header=header, point=Point(x=x, y=y, z=0.0))
                writer.write(conn, ns, TS.serialize_cdr(msg, PointStamped.__msgtype__))
            pose = Pose(
                position=Point(x=EVE_START[0] + EVE_SPEED_MPS * t, y=EVE_START[1], z=0.0),
                orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0),
            )
            msg = PoseArray(header=header, poses=[pose])
            writer.write(eve, ns, TS.serialize_cdr(msg, PoseArray.__msgtype__))


def replay(input_path, tmp_path):
    out = tmp_path / "out"
    dump = tmp_path / "dump.json"
    proc = subprocess.run(
        [str(BINARY), "replay", str(input_path), "--output", str(out), "--params", str(PARAMS),
         "--dump-json", str(dump)],
        capture_output=True, text=True, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    return out, json.loads(dump.read_text()), proc.stderr


def read_output(out):
    with Reader(out) as reader:
        msgs = [(c.topic, t, TS.deserialize_cdr(raw, c.msgtype)) for c, t, raw in reader.messages()]
        counts = {c.topic: c.msgcount for c in reader.connections}
        total = reader.message_count
    return msgs, counts, total


def secs(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def validate_plan(p):
    """The checks of relay_planner::msgs::validate_message, independently."""
    assert p.first_slot >= 1 and p.slot_s > 0
    assert p.see_bits_per_joule > 0 and p.energy_j > 0
    for i, s in enumerate(p.slots):
        assert s.slot == p.first_slot + i
        assert s.plan_id == p.plan_id and s.header.frame_id == p.header.frame_id
        assert abs(secs(s.header.stamp) - (secs(p.mission_start) + (s.slot - 1) * p.slot_s)) < 1e-6
        assert s.source_power_w >= 0 and s.relay_power_w >= 0
        assert 0.0 <= s.receive_fraction <= 1.0
        assert all(math.isfinite(v) for v in (s.position.x, s.position.y, s.velocity.x, s.velocity.y))
    assert p.first_slot + len(p.slots) - 1 == SLOTS


CASES = [
    ("mcap", StoragePlugin.MCAP, None),
    ("sqlite3", StoragePlugin.SQLITE3, None),
    ("sqlite3-file-zstd", StoragePlugin.SQLITE3, CompressionMode.FILE),
    ("mcap-message-zstd", StoragePlugin.MCAP, CompressionMode.MESSAGE),
    ("mcap-chunks-zstd", StoragePlugin.MCAP, CompressionMode.STORAGE),
]


@pytest.mark.skipif(not BINARY.exists(), reason="run `cargo build --release` first")
@pytest.mark.parametrize("name,storage,compression", CASES, ids=[c[0] for c in CASES])
def test_rosbags_bag_replays(tmp_path, name, storage, compression, jazzy_type_hash):
    bag = tmp_path / "in"
    write_input(bag, storage, compression)
    out, dump, stderr = replay(bag, tmp_path)
    assert "read     /relay/eavesdroppers: 13" in stderr, stderr
    msgs, counts, total = read_output(out)

    # Every message rosbags reads is the one the engine produced (the JSON dump).
    assert len(msgs) == len(dump) == total
    for (topic, t, msg), d in zip(msgs, dump):
        assert topic == d["topic"] and t == d["log_time_ns"]
        if topic == "/relay/plan":
            want = d["message"]
            assert (msg.plan_id, msg.first_slot, msg.trigger) == (want["plan_id"], want["first_slot"], want["trigger"])
            assert msg.see_bits_per_joule == want["see_bits_per_joule"]
            for got, exp in zip(msg.slots, want["slots"], strict=True):
                assert (got.slot, got.position.x, got.position.y, got.velocity.x, got.source_power_w,
                        got.relay_power_w, got.receive_fraction) == (
                    exp["slot"], exp["position"]["x"], exp["position"]["y"], exp["velocity"]["x"],
                    exp["source_power_w"], exp["relay_power_w"], exp["receive_fraction"])
        elif topic == "/relay/setpoint":
            assert msg.slot == d["message"]["slot"]
            assert msg.position.x == d["message"]["position"]["x"]

    plans = [m for topic, _, m in msgs if topic == "/relay/plan"]
    for p in plans:
        validate_plan(p)
    # Replans at the right bag times: the mission starts at the first /clock; the
    # eavesdropper has moved more than 10 m first at t = START + 3 s (slot 4), so the first
    # replan flies from slot 5 and is logged at that slot's start (the replay's solves take no
    # time, so the start-up plan is the converged one and no start-up legs follow).
    assert plans[0].trigger == "startup" and secs(plans[0].mission_start) == START_S
    assert plans[1].trigger.startswith("eavesdroppers moved")
    assert plans[1].first_slot == 5
    plan_times = [t for topic, t, _ in msgs if topic == "/relay/plan"]
    assert plan_times[1] == (START_S + 4) * 10**9
    setpoints = [m for topic, _, m in msgs if topic == "/relay/setpoint"]
    assert [s.slot for s in setpoints] == list(range(1, SLOTS + 1))

    # metadata.yaml parses and its counts match what rosbags read.
    meta = YAML(typ="safe").load((out / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap" and meta["ros_distro"] == "jazzy"
    assert meta["message_count"] == total
    assert {t["topic_metadata"]["name"]: t["message_count"] for t in meta["topics_with_message_count"]} == counts
    qos = {t["topic_metadata"]["name"]: t["topic_metadata"]["offered_qos_profiles"][0]
           for t in meta["topics_with_message_count"]}
    assert qos["/relay/plan"]["durability"] == "transient_local" and qos["/relay/plan"]["depth"] == 1
    assert qos["/relay/setpoint"]["durability"] == "volatile"
    assert meta["files"][0]["path"] == meta["relative_file_paths"][0]
    assert (out / meta["relative_file_paths"][0]).exists()
    # Each topic carries its type's RIHS01 hash, as Jazzy's rosidl computed it.
    for t in meta["topics_with_message_count"]:
        tm = t["topic_metadata"]
        assert tm["type_description_hash"] == jazzy_type_hash(tm["type"]), tm["name"]



@pytest.mark.skipif(not BINARY.exists(), reason="run `cargo build --release` first")
def test_wrong_type_is_a_clear_error(tmp_path):
    bag = tmp_path / "in"
    with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        Clock = TS.types["rosgraph_msgs/msg/Clock"]
        conn = writer.add_connection("/relay/source", Clock.__msgtype__, typestore=TS)
        writer.write(conn, 1, TS.serialize_cdr(Clock(clock=TS.types["builtin_interfaces/msg/Time"](sec=0, nanosec=1)), Clock.__msgtype__))
    proc = subprocess.run([str(BINARY), "replay", str(bag), "--output", str(tmp_path / "out")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0
    assert "/relay/source" in proc.stderr and "rosgraph_msgs/msg/Clock" in proc.stderr
    assert not (tmp_path / "out").exists() and not (tmp_path / "out.partial").exists()
