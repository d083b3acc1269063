"""One entry point: a datagram -> (message id, decoded message), and the reverse; a registry by id."""

from __future__ import annotations

import msgspec

from services.tracker_bridge.natnet import commands, frame, model_def, server_info
from services.tracker_bridge.natnet.commands import Connect
from services.tracker_bridge.natnet.frame import FrameOfData
from services.tracker_bridge.natnet.model_def import ModelDefinitions
from services.tracker_bridge.natnet.packet import MessageId, join, split
from services.tracker_bridge.natnet.server_info import ServerInfo
from services.tracker_bridge.natnet.wire import NatNetDecodeError, Version


class Text(msgspec.Struct, kw_only=True, frozen=True):
    """REQUEST, MESSAGESTRING, and the string form of RESPONSE."""

    text: str = ""


class Response(msgspec.Struct, kw_only=True, frozen=True):
    """NAT_RESPONSE: an int32 result code (4-byte payload) or a string reply."""

    code: int | None = None
    text: str = ""


class Empty(msgspec.Struct, kw_only=True, frozen=True):
    """KEEPALIVE, REQUEST_MODELDEF, REQUEST_FRAMEOFDATA, DISCONNECT, UNRECOGNIZED_REQUEST."""


Message = Connect | ServerInfo | ModelDefinitions | FrameOfData | Text | Response | Empty

_EMPTY_IDS = {
    MessageId.KEEPALIVE,
    MessageId.REQUEST_MODELDEF,
    MessageId.REQUEST_FRAMEOFDATA,
    MessageId.DISCONNECT,
    MessageId.UNRECOGNIZED_REQUEST,
}


def _decode_response(payload: memoryview) -> Response:
    if len(payload) == 4:
        return Response(code=int.from_bytes(payload, "little", signed=True))
    return Response(text=commands.deserialize_text(payload, "response.text"))


def decode(packet: bytes | memoryview, version: Version) -> tuple[int, Message]:
    """`version` is the server's NatNet version (from its ServerInfo), needed for MODELDEF and FRAMEOFDATA."""
    message_id, payload = split(packet)
    if message_id == MessageId.FRAMEOFDATA:
        return message_id, frame.deserialize(payload, version)
    if message_id == MessageId.MODELDEF:
        return message_id, model_def.deserialize(payload, version)
    if message_id == MessageId.SERVERINFO:
        return message_id, server_info.deserialize(payload)
    if message_id == MessageId.CONNECT:
        return message_id, commands.deserialize_connect(payload)
    if message_id == MessageId.RESPONSE:
        return message_id, _decode_response(payload)
    if message_id in (MessageId.REQUEST, MessageId.MESSAGESTRING):
        return message_id, Text(text=commands.deserialize_text(payload, "text"))
    if message_id in _EMPTY_IDS:
        return message_id, Empty()
    raise NatNetDecodeError(f"Expected a known NatNet message id, got {message_id} - at offset 0")


def encode(message_id: int, message: Message, version: Version) -> bytes:
    if isinstance(message, FrameOfData):
        payload = frame.serialize(message, version)
    elif isinstance(message, ModelDefinitions):
        payload = model_def.serialize(message, version)
    elif isinstance(message, ServerInfo):
        payload = server_info.serialize(message)
    elif isinstance(message, Connect):
        payload = commands.serialize_connect(message)
    elif isinstance(message, Response):
        code = message.code
        payload = code.to_bytes(4, "little", signed=True) if code is not None else commands.serialize_text(message.text)
    elif isinstance(message, Text):
        payload = commands.serialize_text(message.text)
    else:
        payload = b""
    return join(message_id, payload)


def to_json(message_id: int, message: Message) -> bytes:
    """Every field, for `marvin tracker decode --json`."""
    name = MessageId(message_id).name if message_id in MessageId._value2member_map_ else str(message_id)
    return msgspec.json.encode({"message_id": message_id, "message": name, "body": message})
