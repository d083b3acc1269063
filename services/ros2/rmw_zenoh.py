"""rmw_zenoh's wire format (ros2/rmw_zenoh, docs/design.md and rmw_zenoh_cpp/src/detail/), pure: the key
expression a topic's samples go on, the attachment each sample carries, the liveliness tokens by which
ROS 2 nodes learn the graph (`ros2 topic list` reads those tokens, `ros2 topic echo` subscribes to the key)
and the publisher ids (GIDs) both carry.

- data:   `<domain_id>/<topic without its leading slash>/<DDS type name>/<RIHS01 type hash>`
- tokens: `@ros2_lv/<domain_id>/<session zid>/<node id>/<entity id>/<kind>/<enclave>/<namespace>/<node name>`
          then, for a publisher (`MP`), `/<topic>/<DDS type name>/<type hash>/<qos>`; each name is
          "mangled" (`/` -> `%`), and an empty one becomes `%`.
- qos:    `<reliability>:<durability>:<history>,<depth>:<deadline s>,<ns>:<lifespan s>,<ns>:<liveliness>,<lease
          s>,<ns>` (rmw/types.h's enum values); written here with every field given, as rmw_zenoh's first
          tokens were, so every version reads the same profile: later ones leave a field equal to their
          own default empty and read an empty field as *their* default, and the defaults moved (Jazzy's
          rmw_zenoh up to 0.2.2 takes an empty durability for transient-local, from 0.2.3 for volatile).
- attachment: sequence number (int64 LE), source timestamp (ns since the epoch, int64 LE), the GID's
          length (one byte, 16) and the 16-byte GID, as zenoh's serializer writes them (positional: Jazzy's
          rmw_zenoh from 0.2.4 on, every Kilted release, Rolling from 0.6.0; earlier ones read named fields).
- GID:    XXH3-128 (seed 0) of the entity's whole liveliness token, its low 64 bits then its high 64 bits,
          each little-endian (rmw_zenoh copies the two halves of XXH128_hash_t in that order).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import xxhash

ADMIN_SPACE = "@ros2_lv"
NODE = "NN"
PUBLISHER = "MP"
GID_SIZE = 16

# rmw_qos_profile_t enum values (rmw/types.h).
RELIABLE, BEST_EFFORT = 1, 2
TRANSIENT_LOCAL, VOLATILE = 1, 2
KEEP_LAST, KEEP_ALL = 1, 2
AUTOMATIC = 1
DURATION_INFINITE = (9_223_372_036, 854_775_807)
"""RMW_DURATION_INFINITE as (s, ns): what rmw_zenoh puts for a deadline, lifespan or lease left unset."""


@dataclass(frozen=True)
class Qos:
    """The QoS a publisher offers, every field as rmw_zenoh resolves an rclcpp profile before it writes the
    token (durations left unset become infinite). The defaults are rclcpp's default publisher profile."""

    reliability: int = RELIABLE
    durability: int = VOLATILE
    history: int = KEEP_LAST
    depth: int = 10
    deadline: tuple[int, int] = DURATION_INFINITE
    lifespan: tuple[int, int] = DURATION_INFINITE
    liveliness: int = AUTOMATIC
    liveliness_lease_duration: tuple[int, int] = DURATION_INFINITE


RMW_ZENOH_DEFAULT_QOS = Qos(depth=42)
"""What rmw_zenoh (Jazzy from 0.2.3, Kilted, Rolling) reads for an empty field of a token's QoS."""


def qos_keyexpr(qos: Qos) -> str:
    """A token's QoS chunk with every field written (see the module docstring for why none is left empty)."""
    deadline, lifespan, lease = (f"{s},{ns}" for s, ns in (qos.deadline, qos.lifespan, qos.liveliness_lease_duration))
    return (
        f"{qos.reliability}:{qos.durability}:{qos.history},{qos.depth}:{deadline}:{lifespan}:{qos.liveliness},{lease}"
    )


def parse_qos_keyexpr(text: str, defaults: Qos = RMW_ZENOH_DEFAULT_QOS) -> Qos:
    """A token's QoS chunk as rmw_zenoh's `keyexpr_to_qos` reads it: an empty field takes `defaults`' value.
    ValueError if it is not one."""
    parts = text.split(":")
    if len(parts) != 6:
        raise ValueError(f"Expected 6 `:`-separated QoS fields, got {text!r}")
    reliability, durability = parts[0], parts[1]
    history = parts[2].split(",")
    deadline, lifespan = parts[3].split(","), parts[4].split(",")
    liveliness = parts[5].split(",")
    if len(history) != 2 or len(deadline) != 2 or len(lifespan) != 2 or len(liveliness) != 3:
        raise ValueError(f"Expected history,depth deadline s,ns lifespan s,ns liveliness,s,ns in {text!r}")

    def number(field: str, default: int) -> int:
        if not field:
            return default
        if not field.isdigit():
            raise ValueError(f"Expected a number in the QoS, got {field!r} in {text!r}")
        return int(field)

    def duration(fields: list[str], default: tuple[int, int]) -> tuple[int, int]:
        return (number(fields[0], default[0]), number(fields[1], default[1]))

    return Qos(
        reliability=number(reliability, defaults.reliability),
        durability=number(durability, defaults.durability),
        history=number(history[0], defaults.history),
        depth=number(history[1], defaults.depth),
        deadline=duration(deadline, defaults.deadline),
        lifespan=duration(lifespan, defaults.lifespan),
        liveliness=number(liveliness[0], defaults.liveliness),
        liveliness_lease_duration=duration(liveliness[1:], defaults.liveliness_lease_duration),
    )


def dds_type_name(msgtype: str) -> str:
    """`std_msgs/msg/String` -> `std_msgs::msg::dds_::String_` (the name DDS registers for CDR)."""
    package, kind, name = msgtype.split("/")
    return f"{package}::{kind}::dds_::{name}_"


def mangle(name: str) -> str:
    """A name as one key chunk: `/` -> `%`; empty (no enclave, the root namespace) -> `%`."""
    return name.replace("/", "%") or "%"


def topic_keyexpr(domain_id: int, topic: str, msgtype: str, type_hash: str) -> str:
    return f"{domain_id}/{topic.strip('/')}/{dds_type_name(msgtype)}/{type_hash}"


@dataclass(frozen=True)
class NodeName:
    """Who the bridge is in the ROS graph: one node in one session."""

    domain_id: int
    zid: str
    """The Zenoh session's id as zenoh prints it (str(session.zid()))."""
    name: str
    namespace: str = "/"
    enclave: str = ""
    node_id: int = 0

    def _prefix(self, entity_id: int, kind: str) -> str:
        # rmw_zenoh mangles the namespace as it is, so the root namespace "/" becomes "%".
        return (
            f"{ADMIN_SPACE}/{self.domain_id}/{self.zid}/{self.node_id}/{entity_id}/{kind}/"
            f"{mangle(self.enclave)}/{mangle(self.namespace)}/{mangle(self.name)}"
        )

    def node_token(self) -> str:
        return self._prefix(self.node_id, NODE)

    def publisher_token(self, entity_id: int, topic: str, msgtype: str, type_hash: str, qos: Qos) -> str:
        return (
            f"{self._prefix(entity_id, PUBLISHER)}/{mangle(topic)}/{dds_type_name(msgtype)}/"
            f"{type_hash}/{qos_keyexpr(qos)}"
        )


def gid(token: str) -> bytes:
    """The 16-byte GID of the entity whose liveliness token is `token`, as rmw_zenoh derives it: what
    `ros2 topic info -v` shows for the publisher and what a subscriber's `message_info.publisher_gid` holds."""
    return xxhash.xxh3_128_intdigest(token.encode()).to_bytes(GID_SIZE, "little")


_ATTACHMENT = struct.Struct(f"<qqB{GID_SIZE}s")


def attachment(sequence_number: int, source_timestamp_ns: int, source_gid: bytes) -> bytes:
    if len(source_gid) != GID_SIZE:
        raise ValueError(f"Expected a {GID_SIZE}-byte GID, got {len(source_gid)} bytes")
    return _ATTACHMENT.pack(sequence_number, source_timestamp_ns, GID_SIZE, source_gid)


def parse_attachment(data: bytes) -> tuple[int, int, bytes]:
    """(sequence number, source timestamp ns, GID) of an attachment; ValueError if it is not one."""
    if len(data) != _ATTACHMENT.size:
        raise ValueError(f"Expected a {_ATTACHMENT.size}-byte attachment, got {len(data)} bytes")
    sequence_number, timestamp, length, source_gid = _ATTACHMENT.unpack(data)
    if length != GID_SIZE:
        raise ValueError(f"Expected a GID of {GID_SIZE} bytes, got length {length}")
    return sequence_number, timestamp, source_gid
