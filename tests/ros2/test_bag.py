"""`marvin export ros2bag`: a recording made by the campaign's recorder, exported, then read back by two
other implementations: rosbags' reader with the types it builds from the bag's own schemas (not the
exporter's typestore), and mcap-ros2-support's CDR decoder on the bag's MCAP file."""

from __future__ import annotations

import base64
import json
import uuid
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml
import zenoh
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader

from schemas.common import Message
from schemas.keys import Keys
from schemas.mission import GuidanceRecord, MissionEvent
from schemas.registry import encode
from schemas.tracker import ChaserStates
from schemas.vision import RgbdFrame, TargetObservation
from services.cli import main
from services.common.bus import Bus
from services.common.clock import WallClock
from services.common.health import Health
from services.recording.record import McapRecorder
from services.ros2.bag import export_ros2bag
from services.ros2.convert import offered_qos
from services.ros2.rihs import rihs01
from services.ros2.typestore import typestore
from tests.ros2.messages import stream, wall_of
from tests.waiting import wait_until


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[tuple[str, Message]]]:
    """A bus.mcap the campaign's recorder wrote from the test stream, put on a real Zenoh session."""
    lab = f"t{uuid.uuid4().hex[:8]}"
    messages = stream(lab)
    path = tmp_path_factory.mktemp("rec") / "bus.mcap"
    conf = zenoh.Config()
    conf.insert_json5("scouting/multicast/enabled", "false")
    conf.insert_json5("listen/endpoints", "[]")
    with zenoh.open(conf) as session:
        bus = Bus(session, "test/rec", WallClock(), Health())
        recorder = McapRecorder(path, bus, Keys(lab).everything(), scene=False)
        for key, message in messages:
            session.put(key, encode(message))
        assert wait_until(lambda: recorder.messages == len(messages)), recorder.messages
        recorder.close()
        bus.close()
    return path, messages


@pytest.fixture(scope="module")
def bag(recording: tuple[Path, list[tuple[str, Message]]], tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("bag") / "run"
    assert main(["export", "ros2bag", str(recording[0]), "--out", str(out)]) == 0
    return out


def read_bag(path: Path) -> dict[str, list[tuple[int, object]]]:
    """topic -> [(log time, message)], deserialised by rosbags from the bag's own message definitions."""
    out: dict[str, list[tuple[int, object]]] = {}
    with AnyReader([path]) as reader:
        for connection, timestamp, raw in reader.messages():
            out.setdefault(connection.topic, []).append((timestamp, reader.deserialize(raw, connection.msgtype)))
    return out


def ns(stamp: object) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec  # type: ignore[attr-defined]


def xyz(point: object) -> tuple[float, float, float]:
    return (point.x, point.y, point.z)  # type: ignore[attr-defined]


def xyzw(q: object) -> tuple[float, float, float, float]:
    return (q.x, q.y, q.z, q.w)  # type: ignore[attr-defined]


def of(messages: list[tuple[str, Message]], kind: type) -> list:
    return [m for _key, m in messages if isinstance(m, kind)]


def test_counts_per_topic_follow_the_recording(bag: Path, recording: tuple[Path, list]) -> None:
    messages = recording[1]
    states = of(messages, ChaserStates)
    observations = of(messages, TargetObservation)
    tracked = Counter(b.id for s in states for b in s.chasers if b.tracking_valid and not b.stale)
    expected = {
        "/marvin/chasers": len(states),
        **{f"/marvin/chasers/{cid}": n for cid, n in tracked.items()},
        "/marvin/cameras/cam0/detections": 1,
        "/marvin/cameras/cam1/detections": 1,
        "/marvin/cameras/cam0/image/compressed": len(of(messages, RgbdFrame)),
        "/marvin/target": len(of(messages, GuidanceRecord)),
        "/marvin/events": len(of(messages, MissionEvent)),
        "/tf": len(states) + sum(o.camera_position_m is not None for o in observations),
    }
    assert tracked == {"d1": 3, "d2": 2, "d3": 2}
    assert {topic: len(items) for topic, items in read_bag(bag).items()} == expected
    with (bag / "metadata.yaml").open() as handle:
        assert "storage_identifier: mcap" in handle.read()


def test_chaser_poses_equal_the_source(bag: Path, recording: tuple[Path, list]) -> None:
    topics = read_bag(bag)
    states = of(recording[1], ChaserStates)
    for state, (_t, array) in zip(states, topics["/marvin/chasers"], strict=True):
        bodies = [b for b in state.chasers if b.tracking_valid and not b.stale]
        assert array.header.frame_id == "apf"
        assert ns(array.header.stamp) == wall_of(state.header, max(b.mocap_stamp_ns for b in bodies))
        assert [xyz(p.position) for p in array.poses] == [b.position_m for b in bodies]
        assert [xyzw(p.orientation) for p in array.poses] == [b.orientation_xyzw for b in bodies]
    d2 = [b for s in states for b in s.chasers if b.id == "d2" and not b.stale]
    d2_headers = [s.header for s in states for b in s.chasers if b.id == "d2" and not b.stale]
    for body, header, (_t, pose) in zip(d2, d2_headers, topics["/marvin/chasers/d2"], strict=True):
        assert xyz(pose.pose.position) == body.position_m
        assert ns(pose.header.stamp) == wall_of(header, body.mocap_stamp_ns)


def test_tf_tree_links_world_apf_cameras_and_chasers(bag: Path, recording: tuple[Path, list]) -> None:
    tf = [m for _t, m in read_bag(bag)["/tf"]]
    edges = {(t.header.frame_id, t.child_frame_id) for m in tf for t in m.transforms}
    assert edges == {("world", "apf"), ("apf", "d1"), ("apf", "d2"), ("apf", "d3"), ("apf", "cam0")}
    world_apf = next(t.transform for m in tf for t in m.transforms if t.child_frame_id == "apf")
    # apf is the world turned 180 deg about x: a point (1, 2, 3) in apf is (1, -2, -3) in the world.
    q = np.array(xyzw(world_apf.rotation))
    v = np.array([1.0, 2.0, 3.0])
    u, w = q[:3], q[3]
    rotated = v + 2.0 * np.cross(u, np.cross(u, v) + w * v)
    np.testing.assert_allclose(rotated, [1.0, -2.0, -3.0], atol=1e-12)
    camera = next(t for m in tf for t in m.transforms if t.child_frame_id == "cam0")
    observation = of(recording[1], TargetObservation)[0]
    assert xyz(camera.transform.translation) == observation.camera_position_m


def test_detections_equal_the_source(bag: Path, recording: tuple[Path, list]) -> None:
    topics = read_bag(bag)
    observation = of(recording[1], TargetObservation)[0]
    (_t, array) = topics["/marvin/cameras/cam0/detections"][0]
    assert ns(array.header.stamp) == wall_of(observation.header, observation.capture_stamp_ns)
    # The antenna none of whose points deprojected is left out; the other two keep their order.
    assert [d.results[0].hypothesis.class_id for d in array.detections] == ["solar_panel", "body"]
    panel, body = array.detections
    source = observation.detections[0]
    assert panel.results[0].hypothesis.score == source.confidence
    p1 = source.points[0]
    assert xyz(panel.bbox.center.position) == (p1.x_m, p1.y_m, p1.z_m)
    valid = np.array([(p.x_m, p.y_m, p.z_m) for p in source.points if p.valid])
    np.testing.assert_allclose(xyz(panel.bbox.size), valid.max(0) - valid.min(0))
    # P1 invalid: the box is centred on the mean of the valid corners.
    corners = np.array([(p.x_m, p.y_m, p.z_m) for p in source.points[1:] if p.valid])
    np.testing.assert_allclose(xyz(body.bbox.center.position), corners.mean(0))


def test_target_model_events_and_images_equal_the_source(bag: Path, recording: tuple[Path, list]) -> None:
    topics = read_bag(bag)
    first, _second = of(recording[1], GuidanceRecord)
    markers = {m.ns: m for m in topics["/marvin/target"][0][1].markers}
    assert [xyz(p) for p in markers["attractive"].points] == first.attractive_m
    assert [xyz(p) for p in markers["repulsive"].points] == first.repulsive_m
    assert [xyz(p) for p in markers["ports"].points] == first.ports_m
    assert xyz(markers["centroid"].pose.position) == first.centroid_m
    assert ns(markers["ports"].header.stamp) == first.header.stamp_wall_ns
    later = {m.ns: m for m in topics["/marvin/target"][1][1].markers}
    assert later["centroid"].action == 2  # DELETE: the second cycle has no centroid
    event = of(recording[1], MissionEvent)[0]
    text = json.loads(topics["/marvin/events"][0][1].data)
    assert text["mission_id"] == event.mission_id
    assert text["event"]["type"] == "summary"
    assert text["event"]["chasers"][0]["time_to_dock_s"] == event.event.chasers[0].time_to_dock_s
    frame = of(recording[1], RgbdFrame)[0]
    (_t, image) = topics["/marvin/cameras/cam0/image/compressed"][0]
    assert image.format == "jpeg" and image.header.frame_id == frame.camera_id
    assert ns(image.header.stamp) == frame.header.stamp_wall_ns
    with recording[0].open("rb") as handle:
        recorded = next(
            json.loads(m.data) for _s, c, m in make_reader(handle).iter_messages() if c.topic.endswith("/color")
        )
    assert bytes(image.data) == base64.b64decode(recorded["data"])


def test_bag_decodes_with_mcap_ros2_and_keeps_the_recording_log_times(bag: Path, recording: tuple[Path, list]) -> None:
    with recording[0].open("rb") as handle:
        source_times = sorted(m.log_time for _s, c, m in make_reader(handle).iter_messages() if "tracker" in c.topic)
    files = list(bag.glob("*.mcap"))
    assert len(files) == 1
    decoded: Counter[str] = Counter()
    chaser_times = []
    with files[0].open("rb") as handle:
        for schema, channel, message, ros in make_reader(
            handle, decoder_factories=[DecoderFactory()]
        ).iter_decoded_messages():
            assert schema.encoding == "ros2msg" and channel.message_encoding == "cdr"
            decoded[channel.topic] += 1
            if channel.topic == "/marvin/chasers":
                chaser_times.append(message.log_time)
                assert len(ros.poses) >= 1
    assert sum(decoded.values()) == sum(len(v) for v in read_bag(bag).values())
    assert chaser_times == source_times


def test_a_recording_with_the_foxglove_scene_exports_only_the_bus_messages(tmp_path: Path) -> None:
    """The recorder's scene channels (protobuf, `/marvin/...`) are derived from the bus: the export skips
    them instead of counting them unreadable, and writes the same ROS messages as without them."""
    lab = f"t{uuid.uuid4().hex[:8]}"
    messages = stream(lab)
    path = tmp_path / "bus.mcap"
    conf = zenoh.Config()
    conf.insert_json5("scouting/multicast/enabled", "false")
    conf.insert_json5("listen/endpoints", "[]")
    with zenoh.open(conf) as session:
        bus = Bus(session, "test/rec", WallClock(), Health())
        recorder = McapRecorder(path, bus, Keys(lab).everything(), scene=True)
        for key, message in messages:
            session.put(key, encode(message))
        # The bus channels are named by their keys (a frame's by `<key>/color`); the scene's start with `/`.
        assert wait_until(
            lambda: sum(n for t, n in recorder.summary.messages.items() if t.startswith("marvin/")) >= len(messages)
        )
        summary = recorder.close()
        bus.close()
    assert any(topic.startswith("/marvin/") for topic in summary.messages), "the scene was not recorded"
    exported = export_ros2bag(path, tmp_path / "bag")
    assert sum(exported.bad.values()) == 0, exported.bad
    assert not any(topic.startswith("/marvin/") for topic in exported.source if topic in exported.bad)
    assert sum(exported.written.values()) > 0


def test_a_rotated_recording_is_exported_part_after_part(
    recording: tuple[Path, list[tuple[str, Message]]], tmp_path: Path
) -> None:
    """`marvin record --max-bytes` writes F-0001.mcap, F-0002.mcap, ...: the export of F.mcap reads them all."""
    source, _messages = recording
    for part in ("run-0001.mcap", "run-0002.mcap"):
        (tmp_path / part).write_bytes(source.read_bytes())
    one = export_ros2bag(source, tmp_path / "one")
    both = export_ros2bag(tmp_path / "run.mcap", tmp_path / "both")
    assert sum(both.written.values()) == 2 * sum(one.written.values()) > 0
    assert main(["export", "ros2bag", str(tmp_path / "none.mcap"), "--out", str(tmp_path / "x")]) == 2


STRING_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
"""std_msgs/msg/String's type hash, as rmw_zenoh's design document gives it for `chatter`."""
INFINITE = {"sec": 9223372036, "nsec": 854775807}


def test_each_channel_carries_its_offered_qos_and_type_hash_as_rosbag2_writes_them(bag: Path) -> None:
    store = typestore()
    (mcap_file,) = bag.glob("*.mcap")
    with mcap_file.open("rb") as handle:
        summary = make_reader(handle).get_summary()
    assert summary is not None
    channels = {c.topic: (c, summary.schemas[c.schema_id].name) for c in summary.channels.values()}
    assert len(channels) == 10
    for topic, (channel, msgtype) in channels.items():
        assert set(channel.metadata) == {"offered_qos_profiles", "topic_type_hash"}  # rosbag2's MCAP keys
        assert channel.metadata["topic_type_hash"] == rihs01(store, msgtype)
        (profile,) = yaml.safe_load(channel.metadata["offered_qos_profiles"])
        assert profile == {
            "history": "keep_last",
            "depth": 100 if topic == "/tf" else 10,
            "reliability": "reliable",
            "durability": "volatile",
            "deadline": INFINITE,
            "lifespan": INFINITE,
            "liveliness": "automatic",
            "liveliness_lease_duration": INFINITE,
            "avoid_ros_namespace_conventions": False,
        }
        assert offered_qos(topic).depth == profile["depth"]  # the profile the live bridge offers
    assert channels["/marvin/events"][0].metadata["topic_type_hash"] == STRING_HASH
    # rosbags' reader takes both back, from the channels and from metadata.yaml.
    with AnyReader([bag]) as reader:
        for connection in reader.connections:
            assert connection.digest == channels[connection.topic][0].metadata["topic_type_hash"]
            (qos,) = connection.ext.offered_qos_profiles  # type: ignore[union-attr]
            assert (qos.reliability.name, qos.durability.name, qos.depth) == (
                "RELIABLE",
                "VOLATILE",
                100 if connection.topic == "/tf" else 10,
            )
    metadata = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert metadata["version"] == 9
    for entry in metadata["topics_with_message_count"]:
        topic = entry["topic_metadata"]
        assert topic["type_description_hash"] == channels[topic["name"]][0].metadata["topic_type_hash"]
        assert topic["offered_qos_profiles"][0]["reliability"] == "reliable"
