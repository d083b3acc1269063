"""`marvin export ros2bag RUN.mcap --out DIR`: a recording of the bus -> a ROS 2 bag of standard types.

The bag is what `ros2 bag record` writes: a folder with metadata.yaml and one MCAP file, CDR payloads,
`ros2msg` schemas, and for each topic its RIHS01 type hash and the QoS its publisher offers (the ones
services/ros2/convert.py's `offered_qos` gives the live bridge's publishers), in metadata.yaml and on its
MCAP channel as rosbag2's MCAP storage plugin keeps them (`offered_qos_profiles`, `topic_type_hash`), so
`ros2 bag info|play` and Foxglove open it and `ros2 bag play` republishes with the recorded QoS. It is
written with rosbags' Writer, which writes that whole layout (metadata.yaml included; mcap-ros2-support
writes an MCAP file only) but leaves the channel's type hash out; its MCAP storage is extended here to
write it. Messages keep the recording's log time; the ROS stamps inside follow
services/ros2/convert.py.

Input: a recording as sim/campaign/recorder.py writes it, one channel per bus key (JSON, the key's
schema) and colour frames on `<frame key>/color` as foxglove.CompressedImage JSON.
"""

from __future__ import annotations

import argparse
import base64
import json
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any, cast

import msgspec
from mcap.reader import make_reader
from rosbags.interfaces import (
    Connection,
    ConnectionExtRosbag2,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)
from rosbags.interfaces import Qos as Rosbag2Qos
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.storage_mcap import Channel, McapWriter, write_channel, write_string

from schemas.common import Message
from schemas.registry import schema_for_key
from services.common.config import ConfigError
from services.recording.replay import recording_parts
from services.ros2.convert import Converter, RosMessage, offered_qos
from services.ros2.rihs import rihs01
from services.ros2.rmw_zenoh import Qos
from services.ros2.typestore import typestore

COLOR_SUFFIX = "/color"
"""The recorder's channel for a frame key's colour image (foxglove.CompressedImage JSON)."""


OFFERED_QOS_KEY = "offered_qos_profiles"
"""The MCAP channel metadata key rosbag2's MCAP storage plugin keeps a topic's offered QoS (YAML) under."""
TYPE_HASH_KEY = "topic_type_hash"
"""The MCAP channel metadata key rosbag2's MCAP storage plugin keeps a topic's RIHS01 type hash under."""


class _McapStorage(McapWriter):
    """rosbags' MCAP storage, each channel's metadata as rosbag2 writes it: the offered QoS profiles and the
    RIHS01 type hash."""

    def add_connection(self, connection: Connection, offered_qos_profiles: str) -> None:
        metadata = BytesIO()
        for key, value in ((OFFERED_QOS_KEY, offered_qos_profiles), (TYPE_HASH_KEY, connection.digest)):
            write_string(metadata, key)
            write_string(metadata, value)
        encoding = cast("ConnectionExtRosbag2", connection.ext).serialization_format
        channel = Channel(connection.id, connection.msgtype, connection.topic, encoding, metadata.getvalue())
        self.channels.append(channel)
        self.channel_stats[connection.id] = 0
        write_channel(self.chunk.bio, channel, self.schemas)


class _BagWriter(Writer):
    STORAGE_PLUGINS = {**Writer.STORAGE_PLUGINS, StoragePlugin.MCAP: _McapStorage}


def rosbag2_qos(qos: Qos) -> Rosbag2Qos:
    """An offered QoS as rosbag2 records it (ROS's enums, durations as sec/nsec)."""
    return Rosbag2Qos(
        history=QosHistory(qos.history),
        depth=qos.depth,
        reliability=QosReliability(qos.reliability),
        durability=QosDurability(qos.durability),
        deadline=QosTime(*qos.deadline),
        lifespan=QosTime(*qos.lifespan),
        liveliness=QosLiveliness(qos.liveliness),
        liveliness_lease_duration=QosTime(*qos.liveliness_lease_duration),
        avoid_ros_namespace_conventions=False,
    )


@dataclass
class ExportSummary:
    """What an export read and wrote: source messages per channel, ROS messages per topic, and the
    source messages no ROS topic carries or that would not decode."""

    source: Counter[str] = field(default_factory=Counter)
    written: Counter[str] = field(default_factory=Counter)
    skipped: Counter[str] = field(default_factory=Counter)
    bad: Counter[str] = field(default_factory=Counter)


def _records(path: Path) -> Iterator[tuple[Any, Any, Any]]:
    """Every MCAP record of a recording, or of the series the recorder rotated it into, in order."""
    for part in recording_parts(path):
        with part.open("rb") as handle:
            yield from make_reader(handle).iter_messages(log_time_order=True)


def recorded_messages(path: Path, converter: Converter, summary: ExportSummary) -> Iterator[tuple[int, RosMessage]]:
    """(log time ns, ROS message) for every convertible message of a recording, in log-time order."""
    decoders: dict[str, msgspec.json.Decoder] = {}
    # Colour frames carry only their monotonic stamp; the latest bus message before one (in the simulated
    # lab, the only one with frames on the bus, every publisher shares one host and one clock) gives the
    # wall-clock offset that turns it into a ROS stamp.
    wall_offset_ns = 0
    for _schema, channel, record in _records(path):
        topic = channel.topic
        summary.source[topic] += 1
        if channel.message_encoding != "json" or not topic.startswith("marvin/"):
            # The recorder's own Foxglove scene channels (`/marvin/...`, protobuf) are derived, not bus
            # messages: the export builds its markers from the bus messages themselves.
            summary.skipped[topic] += 1
            continue
        if topic.endswith(COLOR_SUFFIX):
            ros = _recorded_image(converter, record.data, wall_offset_ns)
            if ros is None:
                summary.bad[topic] += 1
                continue
            summary.written[ros.topic] += 1
            yield record.log_time, ros
            continue
        try:
            decoder = decoders.get(topic)
            if decoder is None:
                decoder = decoders.setdefault(topic, msgspec.json.Decoder(schema_for_key(topic)))
            message: Message = decoder.decode(record.data)
        except (KeyError, msgspec.DecodeError):
            summary.bad[topic] += 1
            continue
        wall_offset_ns = message.header.stamp_wall_ns - message.header.stamp_mono_ns
        converted = converter.convert(message)
        if not converted:
            summary.skipped[topic] += 1
        for ros in converted:
            summary.written[ros.topic] += 1
            yield record.log_time, ros


def _recorded_image(converter: Converter, data: bytes, wall_offset_ns: int) -> RosMessage | None:
    try:
        image = json.loads(data)
        stamp = int(image["timestamp"]["sec"]) * 1_000_000_000 + int(image["timestamp"]["nsec"])
        return converter.image(
            str(image["frame_id"]),
            max(0, stamp + wall_offset_ns),
            str(image["format"]),
            base64.b64decode(image["data"]),
        )
    except (ValueError, KeyError, TypeError):
        return None


def export_ros2bag(source: Path, out: Path) -> ExportSummary:
    """Writes the bag folder `out` (which must not exist yet) from the recording `source`."""
    store = typestore()
    converter = Converter(store)
    summary = ExportSummary()
    writer = _BagWriter(out, version=Writer.VERSION_LATEST, storage_plugin=StoragePlugin.MCAP)
    connections = {}
    with writer:
        for log_time, ros in recorded_messages(source, converter, summary):
            connection = connections.get(ros.topic)
            if connection is None:
                msgdef, _ = store.generate_msgdef(ros.msgtype, ros_version=2)
                connection = connections[ros.topic] = writer.add_connection(
                    ros.topic,
                    ros.msgtype,
                    msgdef=msgdef,
                    rihs01=rihs01(store, ros.msgtype),
                    offered_qos_profiles=[rosbag2_qos(offered_qos(ros.topic))],
                )
            writer.write(connection, log_time, store.serialize_cdr(ros.message, ros.msgtype))
    return summary


def register(parser: argparse.ArgumentParser) -> None:
    formats = parser.add_subparsers(dest="format", metavar="FORMAT")
    ros2bag = formats.add_parser("ros2bag", help="a ROS 2 bag (MCAP, CDR) of the standard ROS types")
    ros2bag.add_argument("recording", type=Path, metavar="RUN.mcap", help="a recording of the bus (bus.mcap)")
    ros2bag.add_argument("--out", type=Path, required=True, metavar="DIR", help="the bag folder to write (new)")
    ros2bag.set_defaults(func=_run_ros2bag)


def _run_ros2bag(args: argparse.Namespace) -> int:
    try:
        recording_parts(args.recording)
    except ConfigError as exc:
        print(f"marvin export ros2bag: {exc}", flush=True)
        return 2
    if args.out.exists():
        print(f"marvin export ros2bag: {args.out} exists already; name a new folder", flush=True)
        return 2
    summary = export_ros2bag(args.recording, args.out)
    for topic, count in sorted(summary.written.items()):
        print(f"{count:8d}  {topic}")
    written, recorded = sum(summary.written.values()), sum(summary.source.values())
    skipped, unread = sum(summary.skipped.values()), sum(summary.bad.values())
    print(
        f"{written} ROS messages on {len(summary.written)} topics in {args.out} from {recorded} recorded; "
        f"{skipped} with no ROS topic, {unread} unreadable"
    )
    return 0
