"""One registry: key-expression pattern -> Struct, and the codec every publisher and subscriber uses."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, TypeVar

import msgspec

from schemas.common import SCHEMA_MAJOR, Message
from schemas.mission import GuidanceRecord, MissionControl, MissionEvent, TargetMotion
from schemas.system import ClockTick, EStop, EStopAck, EStopRelease, ServiceHealth
from schemas.tello import CommandReply, DroneCommand, DroneStatus
from schemas.tracker import ChaserStates
from schemas.vision import RgbdFrame, TargetObservation

M = TypeVar("M", bound=Message)


class SchemaError(ValueError):
    """A payload that is not a valid message for its key. The text names the field."""


class SchemaVersionError(SchemaError):
    """A message of a major version this consumer does not understand."""


@dataclass(frozen=True)
class Topic:
    """A key pattern below `marvin/<lab>/` and the Struct carried on it."""

    pattern: tuple[str, ...]
    schema: type[Message]

    def matches(self, chunks: list[str]) -> bool:
        if len(chunks) != len(self.pattern):
            return False
        return all(p == "*" or p == c for p, c in zip(self.pattern, chunks, strict=True))


def _topic(pattern: str, schema: type[Message]) -> Topic:
    return Topic(tuple(pattern.split("/")), schema)


TOPICS: tuple[Topic, ...] = (
    _topic("vision/*/observation", TargetObservation),
    _topic("sim/camera/*/frame", RgbdFrame),
    _topic("tracker/chasers", ChaserStates),
    _topic("apf/cmd/*", DroneCommand),
    _topic("apf/events", MissionEvent),
    _topic("apf/guidance", GuidanceRecord),
    _topic("apf/target_motion", TargetMotion),
    _topic("mission/control", MissionControl),
    _topic("tello/*/status", DroneStatus),
    _topic("tello/*/reply", CommandReply),
    _topic("estop", EStop),
    _topic("estop/release", EStopRelease),
    _topic("estop/ack/*", EStopAck),
    _topic("health/*/*", ServiceHealth),
    _topic("clock", ClockTick),
)

SCHEMAS: tuple[type[Message], ...] = tuple(t.schema for t in TOPICS)


def schema_for_key(key: str) -> type[Message]:
    """The Struct of a concrete key `marvin/<lab>/...`; KeyError naming the key when none is registered."""
    chunks = key.split("/")
    if len(chunks) < 3 or chunks[0] != "marvin":
        raise KeyError(f"Expected a key under marvin/<lab>/, got {key!r}")
    rest = chunks[2:]
    for topic in TOPICS:
        if topic.matches(rest):
            return topic.schema
    raise KeyError(f"No schema registered for key {key!r}")


_encoder = msgspec.msgpack.Encoder()
_decoders: dict[type, msgspec.msgpack.Decoder[Any]] = {}


class _HeaderOnly(msgspec.Struct, frozen=True):
    major: int = -1


class _Envelope(msgspec.Struct):
    header: _HeaderOnly = _HeaderOnly()


_envelope_decoder = msgspec.msgpack.Decoder(_Envelope)


def encode(message: Message) -> bytes:
    return _encoder.encode(message)


def decode(payload: bytes | memoryview, schema: type[M]) -> M:
    """Decode and validate one payload; raises SchemaError (or SchemaVersionError) naming the field."""
    decoder = _decoders.get(schema)
    if decoder is None:
        decoder = _decoders.setdefault(schema, msgspec.msgpack.Decoder(schema))
    try:
        return decoder.decode(payload)
    except msgspec.DecodeError as exc:
        _raise_version_error_first(payload, schema)
        raise SchemaError(f"{schema.__name__}: {exc}") from None
    except RecursionError:
        # msgspec recurses on nesting (e.g. inside an unknown field it skips): no message is that deep.
        raise SchemaError(f"{schema.__name__}: Expected a message, got msgpack nested too deep to read") from None


def _raise_version_error_first(payload: bytes | memoryview, schema: type) -> None:
    # A message from a newer major may fail field validation; say what really went wrong.
    try:
        major = _envelope_decoder.decode(payload).header.major
    except (msgspec.DecodeError, RecursionError):
        return
    if major != SCHEMA_MAJOR and major != -1:
        raise SchemaVersionError(
            f"{schema.__name__}: Expected schema major {SCHEMA_MAJOR}, got {major} - at `$.header.major`"
        ) from None


def check_version(message: Message) -> None:
    if message.header.major != SCHEMA_MAJOR:
        raise SchemaVersionError(
            f"{type(message).__name__}: Expected schema major {SCHEMA_MAJOR}, "
            f"got {message.header.major} - at `$.header.major`"
        )


def decode_checked(payload: bytes | memoryview, schema: type[M]) -> M:
    """`decode` plus the major-version rule: what every subscriber uses."""
    message = decode(payload, schema)
    check_version(message)
    return message


def decode_for_key(key: str, payload: bytes | memoryview) -> Message:
    try:
        schema = schema_for_key(key)
    except KeyError as exc:
        raise SchemaError(str(exc.args[0])) from None
    return decode_checked(payload, schema)
