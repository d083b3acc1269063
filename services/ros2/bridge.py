"""`marvin ros2-bridge`: the bus, live, as ROS 2 topics a node on rmw_zenoh sees (`ros2 topic list`,
`ros2 topic echo /marvin/chasers`), with the types and topics of services/ros2/convert.py.

It subscribes to `marvin/<lab>/**`, converts each message, and puts the CDR payload on the topic's
rmw_zenoh key with rmw_zenoh's attachment; it declares one node's liveliness token and one publisher
token per topic as the topic first carries a message. The ROS side is the bus's own Zenoh network (a
zenohd both share), or, with `--ros-connect`, a second session to another router (rmw_zenohd, the one a
ROS 2 install starts on tcp/localhost:7447). Bus settings (`--lab`, `--zenoh-connect`, ...) are the
runtime's, from flags or MARVIN_* variables.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

import zenoh

from schemas.keys import Keys
from schemas.registry import SchemaError, decode_for_key
from schemas.vision import RgbdFrame
from services.common.bus import zenoh_config
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.service import install_signal_handlers
from services.ros2.convert import Converter, JpegEncoder, RosMessage, offered_qos
from services.ros2.rihs import rihs01
from services.ros2.rmw_zenoh import (
    BEST_EFFORT,
    KEEP_ALL,
    RELIABLE,
    VOLATILE,
    NodeName,
    Qos,
    attachment,
    gid,
    topic_keyexpr,
)
from services.ros2.typestore import typestore

log = logging.getLogger("marvin.ros2")

NODE_NAME = "marvin_bridge"
ROS_MODES = ("peer", "client")
"""The Zenoh modes the ROS-side session may take (rmw_zenoh's nodes are peers of the router)."""
JPEG_QUALITY = 70
"""Colour frames are JPEG-encoded at this quality, as the campaign's recordings are."""


@dataclass
class BridgePublisher:
    """One topic's publisher as the ROS graph sees it: its Zenoh publisher, its liveliness token (key and
    handle), the QoS that token offers and the GID every sample's attachment carries."""

    publisher: zenoh.Publisher
    token_key: str
    token: zenoh.LivelinessToken
    qos: Qos
    gid: bytes
    sequence: int = 0


class Ros2Bridge:
    """Bus samples in (`on_sample`), rmw_zenoh samples out on `ros_session`. Thread-safe."""

    def __init__(
        self,
        ros_session: zenoh.Session,
        domain_id: int,
        *,
        node_name: str = NODE_NAME,
        namespace: str = "/",
        wall_ns: Callable[[], int] = time.time_ns,
        encode_jpeg: JpegEncoder | None = None,
        qos_for: Callable[[str], Qos] = offered_qos,
    ) -> None:
        self._session = ros_session
        self._domain_id = domain_id
        self._store = typestore()
        self._converter = Converter(self._store, encode_jpeg)
        self._wall_ns = wall_ns
        self._qos_for = qos_for
        self.node = NodeName(domain_id=domain_id, zid=str(ros_session.zid()), name=node_name, namespace=namespace)
        self._lock = threading.Lock()
        self._publishers: dict[str, BridgePublisher] = {}
        self._hashes: dict[str, str] = {}
        self._next_entity_id = self.node.node_id + 1
        self._node_token = ros_session.liveliness().declare_token(self.node.node_token())
        self.bad_messages = 0
        self.published = 0
        self._closed = False

    def type_hash(self, msgtype: str) -> str:
        if msgtype not in self._hashes:
            self._hashes[msgtype] = rihs01(self._store, msgtype)
        return self._hashes[msgtype]

    def on_sample(self, sample: zenoh.Sample) -> None:
        """A Zenoh subscriber callback: never raises into Zenoh's thread."""
        try:
            message = decode_for_key(str(sample.key_expr), sample.payload.to_bytes())
        except SchemaError:
            self.bad_messages += 1  # malformed traffic is the services' to report
            return
        try:
            for ros in self._converter.convert(message):
                self.publish(ros)
        except Exception:
            log.exception("bridging %s failed", sample.key_expr)

    def publisher(self, topic: str) -> BridgePublisher | None:
        """The publisher declared for `topic`, None before the topic's first message."""
        with self._lock:
            return self._publishers.get(topic)

    def publish(self, ros: RosMessage) -> None:
        payload = bytes(self._store.serialize_cdr(ros.message, ros.msgtype))
        with self._lock:
            if self._closed:
                return
            entry = self._publishers.get(ros.topic)
            if entry is None:
                entry = self._publishers[ros.topic] = self._declare(ros)
            entry.sequence += 1  # rmw_zenoh numbers each publisher's samples from 1
            meta = attachment(entry.sequence, self._wall_ns(), entry.gid)
            entry.publisher.put(payload, attachment=meta)
            self.published += 1

    def _declare(self, ros: RosMessage) -> BridgePublisher:
        type_hash = self.type_hash(ros.msgtype)
        qos = self._qos_for(ros.topic)
        reliability, congestion_control = publisher_options(qos)
        entity_id = self._next_entity_id
        self._next_entity_id += 1
        token_key = self.node.publisher_token(entity_id, ros.topic, ros.msgtype, type_hash, qos)
        publisher = self._session.declare_publisher(
            topic_keyexpr(self._domain_id, ros.topic, ros.msgtype, type_hash),
            reliability=reliability,
            congestion_control=congestion_control,
        )
        token = self._session.liveliness().declare_token(token_key)
        log.info("publishing %s (%s)", ros.topic, ros.msgtype)
        return BridgePublisher(publisher, token_key, token, qos, gid(token_key))

    def close(self) -> None:
        with self._lock:
            self._closed = True
            publishers = list(self._publishers.values())
            self._publishers.clear()
        for entry in publishers:
            entry.token.undeclare()
            entry.publisher.undeclare()
        self._node_token.undeclare()


def publisher_options(qos: Qos) -> tuple[zenoh.Reliability, zenoh.CongestionControl]:
    """The Zenoh reliability and congestion control rmw_zenoh declares a publisher of `qos` with: reliable
    where the token says reliable, best-effort where it says best-effort; a reliable keep-all publisher
    blocks on congestion, every other one drops. ValueError for a QoS the bridge cannot honour."""
    if qos.durability != VOLATILE:
        # rmw_zenoh serves transient-local from an advanced publisher's cache, which the bridge has not.
        raise ValueError(f"Expected a volatile QoS, got durability {qos.durability}")
    if qos.reliability == RELIABLE:
        block = qos.history == KEEP_ALL
        return zenoh.Reliability.RELIABLE, zenoh.CongestionControl.BLOCK if block else zenoh.CongestionControl.DROP
    if qos.reliability == BEST_EFFORT:
        return zenoh.Reliability.BEST_EFFORT, zenoh.CongestionControl.DROP
    raise ValueError(f"Expected a reliable or best-effort QoS, got reliability {qos.reliability}")


def jpeg_encoder(quality: int = JPEG_QUALITY) -> JpegEncoder | None:
    """OpenCV's JPEG encoder for raw colour frames, or None where OpenCV is not installed (frames are
    then not bridged)."""
    try:
        import cv2
        import numpy as np
    except ImportError:
        return None

    def encode(frame: RgbdFrame) -> bytes | None:
        size = frame.intrinsics
        colour = np.frombuffer(frame.color_bgr8, np.uint8).reshape(size.height, size.width, 3)
        ok, jpeg = cv2.imencode(".jpg", colour, [cv2.IMWRITE_JPEG_QUALITY, quality])
        return jpeg.tobytes() if ok else None

    return encode


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--domain-id",
        type=int,
        default=None,
        help="ROS_DOMAIN_ID of the ROS graph (default: the ROS_DOMAIN_ID variable, else 0)",
    )
    parser.add_argument("--node-name", default=NODE_NAME, help=f"the bridge's ROS node name (default {NODE_NAME})")
    parser.add_argument(
        "--ros-connect",
        default=None,
        metavar="ENDPOINTS",
        help="publish on a second Zenoh session connected to these endpoints (comma separated, e.g. "
        "tcp/localhost:7447 for rmw_zenohd) instead of on the bus's own session",
    )
    parser.add_argument(
        "--ros-mode",
        choices=ROS_MODES,
        default="peer",
        help="the --ros-connect session's Zenoh mode: peer (default), as rmw_zenoh's own nodes, with direct "
        "links to the ROS nodes the router introduces; client, everything through the router (where the "
        "ROS nodes cannot reach the bridge's host directly)",
    )
    parser.set_defaults(func=_run, runtime_flags=True)


def _domain_id(args: argparse.Namespace) -> int:
    if args.domain_id is not None:
        value = args.domain_id
    else:
        text = os.environ.get("ROS_DOMAIN_ID", "0") or "0"
        try:
            value = int(text)
        except ValueError:
            raise ConfigError(f"ROS_DOMAIN_ID: Expected an integer, got {text!r}") from None
    if not 0 <= value <= 232:  # ROS 2's domain ids (rmw_zenoh takes any, DDS stops at 232)
        raise ConfigError(f"--domain-id: Expected 0..232, got {value}")
    return value


def ros_config(endpoints: list[str], mode: str = "peer") -> zenoh.Config:
    """The ROS side's session as rmw_zenoh's nodes open theirs: connected to the router, no multicast
    scouting (the router's gossip introduces the peers), in `mode` (peer or client)."""
    if mode not in ROS_MODES:
        raise ConfigError(f"--ros-mode: Expected one of {', '.join(ROS_MODES)}, got {mode!r}")
    if not endpoints:
        raise ConfigError("--ros-connect: Expected at least one endpoint, e.g. tcp/localhost:7447")
    conf = zenoh.Config()
    conf.insert_json5("mode", json.dumps(mode))
    conf.insert_json5("connect/endpoints", json.dumps(endpoints))
    conf.insert_json5("scouting/multicast/enabled", "false")
    return conf


def _run(args: argparse.Namespace) -> int:
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin ros2-bridge")
    logging.basicConfig(level=config.log.level, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    domain_id = _domain_id(args)
    stop = threading.Event()
    install_signal_handlers(stop)
    try:
        bus = zenoh.open(zenoh_config(config))
    except zenoh.ZError as exc:
        raise ConfigError(f"setting `zenoh_*`: Zenoh cannot open a session with it: {exc}") from None
    ros = bus
    try:
        if args.ros_connect:
            try:
                ros = zenoh.open(ros_config([e for e in args.ros_connect.split(",") if e], args.ros_mode))
            except zenoh.ZError as exc:
                raise ConfigError(f"--ros-connect: Zenoh cannot open a session with it: {exc}") from None
        bridge = Ros2Bridge(ros, domain_id, node_name=args.node_name, encode_jpeg=jpeg_encoder())
        subscriber = bus.declare_subscriber(Keys(config.lab).everything(), bridge.on_sample)
        print(
            f"bridging marvin/{config.lab}/** to ROS 2 domain {domain_id} as node /{args.node_name} "
            f"(rmw_zenoh key space{', session ' + args.ros_connect if args.ros_connect else ''})",
            flush=True,
        )
        try:
            while not stop.wait(0.5):
                pass
        finally:
            subscriber.undeclare()
            bridge.close()
            print(f"{bridge.published} ROS messages published, {bridge.bad_messages} bus messages unreadable")
    finally:
        if ros is not bus:
            ros.close()
        bus.close()
    return 0
