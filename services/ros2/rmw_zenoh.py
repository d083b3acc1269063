"""rmw_zenoh's wire format (ros2/rmw_zenoh, docs/design.md), pure: the key expression a topic's samples
go on, the attachment each sample carries, and the liveliness tokens by which ROS 2 nodes learn the graph
(`ros2 topic list` reads those tokens, `ros2 topic echo` subscribes to the key).

- data:   `<domain_id>/<topic without its leading slash>/<DDS type name>/<RIHS01 type hash>`
- tokens: `@ros2_lv/<domain_id>/<session zid>/<node id>/<entity id>/<kind>/<enclave>/<namespace>/<node name>`
          then, for a publisher (`MP`), `/<topic>/<DDS type name>/<type hash>/<qos>`; each name is
          "mangled" (`/` -> `%`), and an empty one becomes `%`.
- attachment: sequence number (int64 LE), source timestamp (ns since the epoch, int64 LE), the GID's
          length (one byte, 16) and the 16-byte GID, as zenoh's serializer writes them.
"""

from __future__ import annotations

import hashlib
import struct
from dataclasses import dataclass

ADMIN_SPACE = "@ros2_lv"
NODE = "NN"
PUBLISHER = "MP"
GID_SIZE = 16

# rmw_qos_profile_t enum values (rmw/types.h).
RELIABLE, BEST_EFFORT = 1, 2
TRANSIENT_LOCAL, VOLATILE = 1, 2
KEEP_LAST = 1


@dataclass(frozen=True)
class Qos:
    """The QoS a publisher offers. rmw_zenoh's defaults are reliable, volatile, keep-last 42; its token
    leaves out every value equal to its default (deadline, lifespan and liveliness stay default here)."""

    reliability: int = RELIABLE
    durability: int = VOLATILE
    depth: int = 42


DEFAULT_QOS = Qos()


def qos_keyexpr(qos: Qos) -> str:
    """`<reliability>:<durability>:<history>,<depth>:<deadline s>,<ns>:<lifespan s>,<ns>:<liveliness>,<s>,<ns>`
    with default values left empty, as rmw_zenoh's `qos_to_keyexpr` writes it."""

    def part(value: int, default: int) -> str:
        return "" if value == default else str(value)

    reliability = part(qos.reliability, DEFAULT_QOS.reliability)
    durability = part(qos.durability, DEFAULT_QOS.durability)
    return f"{reliability}:{durability}:,{part(qos.depth, DEFAULT_QOS.depth)}:,:,:,,"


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
    """A publisher's 16-byte GID, derived from its liveliness token so it is unique and stable.

    rmw_zenoh derives its own from the token with XXH3-128; a subscriber takes the GID from each sample's
    attachment, so only a tool that matches a sample's GID to a graph entry would see the difference."""
    return hashlib.sha256(token.encode()).digest()[:GID_SIZE]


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
