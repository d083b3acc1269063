"""The NatNet packet: uint16 message id + uint16 payload size, then the payload (little-endian)."""

from __future__ import annotations

import struct
from enum import IntEnum

from services.tracker_bridge.natnet.wire import NatNetDecodeError

_HEADER = struct.Struct("<HH")
HEADER_SIZE = _HEADER.size
MAX_PAYLOAD = 0xFFFF


class MessageId(IntEnum):
    CONNECT = 0
    SERVERINFO = 1
    REQUEST = 2
    RESPONSE = 3
    REQUEST_MODELDEF = 4
    MODELDEF = 5
    REQUEST_FRAMEOFDATA = 6
    FRAMEOFDATA = 7
    MESSAGESTRING = 8
    DISCONNECT = 9
    KEEPALIVE = 10
    UNRECOGNIZED_REQUEST = 100


def split(packet: bytes | memoryview) -> tuple[int, memoryview]:
    """(message id, payload) of one datagram.

    A payload shorter than declared is a truncated packet. Bytes beyond the declared size are
    ignored: OptiTrack's own sample client sends size-0 requests followed by a stray NUL.
    """
    if len(packet) < HEADER_SIZE:
        raise NatNetDecodeError(f"Expected a 4-byte packet header, got {len(packet)} bytes - at offset 0")
    message_id, size = _HEADER.unpack_from(packet, 0)
    actual = len(packet) - HEADER_SIZE
    if size > actual:
        raise NatNetDecodeError(f"Expected a payload of {size} bytes (header), got {actual} - at offset 2")
    return message_id, memoryview(packet)[HEADER_SIZE : HEADER_SIZE + size]


def join(message_id: int, payload: bytes | bytearray) -> bytes:
    """Frame a payload; raises ValueError when it cannot be described by the uint16 size field."""
    if len(payload) > MAX_PAYLOAD:
        raise ValueError(f"Expected a NatNet payload <= {MAX_PAYLOAD} bytes, got {len(payload)}")
    return _HEADER.pack(message_id, len(payload)) + bytes(payload)
