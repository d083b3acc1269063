"""The small command-channel messages: CONNECT, KEEPALIVE, REQUEST_MODELDEF, REQUEST/RESPONSE strings.

NAT_CONNECT's payload follows OptiTrack's sample client: 'Ping' in a 270-byte block whose bytes
265..268 carry the NatNet version the client asks for, plus a terminating NUL. Older clients send
just 'Ping\\0'; both decode, the second with no requested version.
"""

from __future__ import annotations

import msgspec

from services.tracker_bridge.natnet.packet import MessageId, join
from services.tracker_bridge.natnet.wire import NatNetDecodeError, Reader, Writer

_CONNECT_BLOCK = 270
_CONNECT_VERSION_AT = 265


class Connect(msgspec.Struct, kw_only=True, frozen=True):
    text: str = "Ping"
    requested_version: tuple[int, int, int, int] | None = None


def serialize_connect(message: Connect) -> bytes:
    if message.requested_version is None:
        w = Writer()
        w.cstring(message.text)
        return w.bytes()
    block = bytearray(_CONNECT_BLOCK)
    text = message.text.encode("utf-8")[: _CONNECT_VERSION_AT - 1]
    block[: len(text)] = text
    block[_CONNECT_VERSION_AT : _CONNECT_VERSION_AT + 4] = bytes(message.requested_version)
    return bytes(block) + b"\x00"


def deserialize_connect(payload: bytes | memoryview) -> Connect:
    data = bytes(payload)
    nul = data.find(b"\x00")
    text_raw = data if nul < 0 else data[:nul]
    try:
        text = text_raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise NatNetDecodeError(f"Expected UTF-8 text for connect.text, got {text_raw[:32]!r} - at offset 0") from exc
    if len(data) >= _CONNECT_VERSION_AT + 4:
        version = tuple(data[_CONNECT_VERSION_AT : _CONNECT_VERSION_AT + 4])
        return Connect(text=text, requested_version=version)  # type: ignore[arg-type]
    return Connect(text=text)


def deserialize_text(payload: bytes | memoryview, field: str) -> str:
    """REQUEST, RESPONSE (string form) and MESSAGESTRING carry one NUL-terminated string."""
    if len(payload) == 0:
        return ""
    return Reader(payload).cstring(field)


def serialize_text(text: str) -> bytes:
    w = Writer()
    w.cstring(text)
    return w.bytes()


def connect_packet(requested_version: tuple[int, int, int, int] | None = (4, 1, 0, 0)) -> bytes:
    return join(MessageId.CONNECT, serialize_connect(Connect(requested_version=requested_version)))


def keepalive_packet() -> bytes:
    return join(MessageId.KEEPALIVE, b"")


def request_modeldef_packet() -> bytes:
    return join(MessageId.REQUEST_MODELDEF, b"")
