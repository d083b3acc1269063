"""`marvin ros2-bridge`'s core on one local Zenoh session: bus messages in, and on the ROS side what a
node on rmw_zenoh would get: samples on the rmw_zenoh key of each topic, decoded with rosbags' CDR
deserialiser, their attachments, and the node's and publishers' liveliness tokens."""

from __future__ import annotations

import json
import threading
import uuid
from collections.abc import Iterator

import pytest
import zenoh

from schemas.registry import encode
from schemas.tracker import ChaserStates
from services.common.config import ConfigError
from services.ros2.bridge import Ros2Bridge, jpeg_encoder, publisher_options, ros_config
from services.ros2.convert import offered_qos
from services.ros2.rihs import rihs01
from services.ros2.rmw_zenoh import (
    BEST_EFFORT,
    KEEP_ALL,
    TRANSIENT_LOCAL,
    Qos,
    gid,
    parse_attachment,
    parse_qos_keyexpr,
    qos_keyexpr,
    topic_keyexpr,
)
from services.ros2.typestore import typestore
from tests.ros2.messages import stream, wall_of
from tests.waiting import wait_until

DOMAIN = 7
WALL_NS = 1_800_000_000_000_000_000


@pytest.fixture
def session() -> Iterator[zenoh.Session]:
    conf = zenoh.Config()
    conf.insert_json5("scouting/multicast/enabled", "false")
    conf.insert_json5("listen/endpoints", "[]")
    with zenoh.open(conf) as s:
        yield s


class Samples:
    def __init__(self) -> None:
        self.items: list[tuple[str, bytes, bytes | None]] = []
        self.lock = threading.Lock()

    def __call__(self, sample: zenoh.Sample) -> None:
        with self.lock:
            meta = sample.attachment.to_bytes() if sample.attachment is not None else None
            self.items.append((str(sample.key_expr), sample.payload.to_bytes(), meta))


def test_bridge_puts_cdr_on_rmw_zenoh_keys_with_attachments_and_tokens(session: zenoh.Session) -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    store = typestore()
    messages = stream(lab)
    bridge = Ros2Bridge(session, DOMAIN, node_name="marvin_test", wall_ns=lambda: WALL_NS, encode_jpeg=jpeg_encoder())
    arrays_key = topic_keyexpr(
        DOMAIN, "/marvin/chasers", "geometry_msgs/msg/PoseArray", rihs01(store, "geometry_msgs/msg/PoseArray")
    )
    arrays, everything = Samples(), Samples()
    tokens: list[str] = []
    subs = [
        session.declare_subscriber(arrays_key, arrays),  # what `ros2 topic echo /marvin/chasers` declares
        session.declare_subscriber(f"{DOMAIN}/**", everything),
        session.liveliness().declare_subscriber(
            f"@ros2_lv/{DOMAIN}/**", lambda s: tokens.append(str(s.key_expr)), history=True
        ),  # as a ROS node learns the graph: the tokens declared before it, then each new one
        session.declare_subscriber(f"marvin/{lab}/**", bridge.on_sample),
    ]
    try:
        for key, message in messages:
            session.put(key, encode(message))
        states = [m for _k, m in messages if isinstance(m, ChaserStates)]
        assert wait_until(lambda: len(arrays.items) == len(states)), len(arrays.items)
        assert wait_until(lambda: any("/%marvin%events/" in t for t in tokens))
        for number, (state, (key, payload, meta)) in enumerate(zip(states, arrays.items, strict=True), start=1):
            assert key == arrays_key
            array = store.deserialize_cdr(payload, "geometry_msgs/msg/PoseArray")
            bodies = [b for b in state.chasers if b.tracking_valid and not b.stale]
            assert [(p.position.x, p.position.y, p.position.z) for p in array.poses] == [b.position_m for b in bodies]
            stamp = array.header.stamp.sec * 1_000_000_000 + array.header.stamp.nanosec
            assert stamp == wall_of(state.header, max(b.mocap_stamp_ns for b in bodies))
            assert meta is not None
            sequence, timestamp, _gid = parse_attachment(meta)
            assert (sequence, timestamp) == (number, WALL_NS)
        zid = str(session.zid())
        assert f"@ros2_lv/{DOMAIN}/{zid}/0/0/NN/%/%/marvin_test" in tokens
        publisher = next(t for t in tokens if "/%marvin%chasers/" in t)
        assert publisher.startswith(f"@ros2_lv/{DOMAIN}/{zid}/0/")
        assert publisher.endswith(
            "/MP/%/%/marvin_test/%marvin%chasers/geometry_msgs::msg::dds_::PoseArray_/"
            f"{rihs01(store, 'geometry_msgs/msg/PoseArray')}/"
            "1:2:1,10:9223372036,854775807:9223372036,854775807:1,9223372036,854775807"
        )
        # The GID on every sample is the one rmw_zenoh derives from the token the graph holds for it, so
        # `message_info.publisher_gid` names the publisher `ros2 topic info -v` lists.
        assert {parse_attachment(m)[2] for _k, _p, m in arrays.items if m is not None} == {gid(publisher)}
        for topic in ("/marvin/chasers", "/tf", "/marvin/events"):
            declared = bridge.publisher(topic)
            assert declared is not None and declared.token_key in tokens
            assert declared.qos == offered_qos(topic) == parse_qos_keyexpr(declared.token_key.rsplit("/", 1)[1])
            assert declared.publisher.reliability == zenoh.Reliability.RELIABLE  # as the token says
            assert declared.publisher.congestion_control == zenoh.CongestionControl.DROP
        assert offered_qos("/tf").depth == 100 and offered_qos("/marvin/chasers").depth == 10
        # Every ROS key the bridge put on carries the type hash its token names, and decodes as that type.
        assert wait_until(lambda: any("/marvin/events/" in k for k, _p, _m in everything.items))
        with everything.lock:
            items = list(everything.items)
        for key, payload, _meta in items:
            domain, *topic, dds, type_hash = key.split("/")
            package, kind, _dds, name = dds.split("::")
            msgtype = f"{package}/{kind}/{name.rstrip('_')}"
            assert domain == str(DOMAIN) and type_hash == rihs01(store, msgtype)
            store.deserialize_cdr(payload, msgtype)
            assert any(f"/%{'%'.join(topic)}/{dds}/{type_hash}/" in t for t in tokens)
        assert {"/".join(k.split("/")[1:-2]) for k, _p, _m in items} >= {
            "marvin/chasers",
            "marvin/chasers/d1",
            "marvin/target",
            "marvin/events",
            "tf",
            "marvin/cameras/cam0/detections",
            "marvin/cameras/cam0/image/compressed",
        }
    finally:
        for sub in subs:
            sub.undeclare()
        bridge.close()
    assert bridge.bad_messages == 0


def test_a_best_effort_token_gets_a_best_effort_publisher(session: zenoh.Session) -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    sensor_data = Qos(reliability=BEST_EFFORT, depth=5)
    bridge = Ros2Bridge(session, DOMAIN, wall_ns=lambda: WALL_NS, qos_for=lambda _topic: sensor_data)
    tokens: list[str] = []
    watch = session.liveliness().declare_subscriber(f"@ros2_lv/{DOMAIN}/**", lambda s: tokens.append(str(s.key_expr)))
    bus = session.declare_subscriber(f"marvin/{lab}/**", bridge.on_sample)
    try:
        states = next((k, m) for k, m in stream(lab) if isinstance(m, ChaserStates))
        session.put(states[0], encode(states[1]))
        assert wait_until(lambda: bridge.publisher("/marvin/chasers") is not None)
        declared = bridge.publisher("/marvin/chasers")
        assert declared is not None
        assert declared.token_key.endswith("/" + qos_keyexpr(sensor_data)) and qos_keyexpr(sensor_data).startswith("2:")
        assert wait_until(lambda: declared.token_key in tokens)
        assert declared.publisher.reliability == zenoh.Reliability.BEST_EFFORT
    finally:
        watch.undeclare()
        bus.undeclare()
        bridge.close()


def test_publisher_options_follow_rmw_zenoh() -> None:
    reliable, drop, block = zenoh.Reliability.RELIABLE, zenoh.CongestionControl.DROP, zenoh.CongestionControl.BLOCK
    assert publisher_options(Qos()) == (reliable, drop)
    assert publisher_options(Qos(history=KEEP_ALL)) == (reliable, block)  # reliable keep-all blocks
    assert publisher_options(Qos(reliability=BEST_EFFORT, history=KEEP_ALL)) == (zenoh.Reliability.BEST_EFFORT, drop)
    with pytest.raises(ValueError, match="volatile"):
        publisher_options(Qos(durability=TRANSIENT_LOCAL))  # no publication cache to serve late joiners from
    with pytest.raises(ValueError, match="reliable or best-effort"):
        publisher_options(Qos(reliability=0))


def test_the_ros_session_is_a_peer_or_a_client_of_the_router_without_multicast() -> None:
    for mode in ("peer", "client"):
        conf = ros_config(["tcp/localhost:7447"], mode)
        assert json.loads(conf.get_json("mode")) == mode
        assert json.loads(conf.get_json("connect/endpoints")) == ["tcp/localhost:7447"]
        assert json.loads(conf.get_json("scouting/multicast/enabled")) is False
    with pytest.raises(ConfigError, match="--ros-mode"):
        ros_config(["tcp/localhost:7447"], "router")
    with pytest.raises(ConfigError, match="--ros-connect"):
        ros_config([])
