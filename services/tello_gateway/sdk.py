"""Tello SDK 2.0 / 3.0 text protocol: command text, the 8890 state string, and replies on 8889.

One codec for both ends: the gateway formats commands and parses state and replies; the simulator
(`sim.tello.sdk`) parses commands and formats state with the same `TelloState`, so a round trip
`parse_state(format_state(s)) == s` holds by construction.

The parsers never raise on wire data: garbage comes back as `Malformed(reason)` for the caller to
count and drop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from schemas.tello import Action, Emergency, Go, Land, Stop, Takeoff

MAX_DATAGRAM = 1500
"""Longer than any SDK text; larger datagrams are garbage."""

INT_STATE_FIELDS = ("pitch", "roll", "yaw", "vgx", "vgy", "vgz", "templ", "temph", "tof", "h", "bat")
FLOAT_STATE_FIELDS = ("baro",)
ACCEL_FIELDS = ("agx", "agy", "agz")
# Wider than any real reading, so a parsed value always fits the bus schema's ranges.
_INT_LIMIT = 100_000
_FLOAT_LIMIT = 1e7


@dataclass(frozen=True)
class TelloState:
    """One state datagram. Units as the SDK sends them: cm, cm/s (dm/s on real firmware), deg, %, s, cm/s^2."""

    pitch: int = 0
    roll: int = 0
    yaw: int = 0
    vgx: int = 0
    vgy: int = 0
    vgz: int = 0
    templ: int = 0
    temph: int = 0
    tof: int = 0
    h: int = 0
    bat: int = 0
    baro: float = 0.0
    time: int = 0
    agx: float = 0.0
    agy: float = 0.0
    agz: float = 0.0
    mid: int | None = None
    """SDK 3.0 mission-pad prefix: -2 detection off, -1 no pad; None when the drone sends no prefix (SDK 2.0)."""
    mx: int = -100
    my: int = -100
    mz: int = -100
    mpry: tuple[int, int, int] = (0, 0, 0)


@dataclass(frozen=True)
class Malformed:
    """A datagram that is not what it should be; `reason` says what was expected."""

    reason: str


ReplyKind = Literal["ok", "error", "value"]


@dataclass(frozen=True)
class Reply:
    """A reply on the command port. `error` covers `error ...`, `out of range` and `unknown command: ...`."""

    kind: ReplyKind
    text: str


_ERROR_PREFIXES = ("error", "out of range", "unknown command", "false")


def parse_reply(data: bytes) -> Reply | Malformed:
    """Classify one reply datagram; never raises."""
    if not data:
        return Malformed("Expected a reply, got an empty datagram")
    text = _printable_ascii(data, "a reply")
    if isinstance(text, Malformed):
        return text
    if not text:
        return Malformed("Expected printable text, got ''")
    lower = text.lower()
    if lower == "ok" or lower.endswith(" ok"):
        # `led ok` and friends from the RoboMaster TT expansion board are acknowledgements too.
        return Reply("ok", text)
    if lower.startswith(_ERROR_PREFIXES):
        return Reply("error", text)
    if ":" in text and ";" in text:
        return Malformed("Expected a reply, got a state string on the command port")
    return Reply("value", text)


def _printable_ascii(data: bytes, what: str) -> str | Malformed:
    """The stripped text of a datagram of at most MAX_DATAGRAM printable ASCII bytes."""
    if len(data) > MAX_DATAGRAM:
        return Malformed(f"Expected {what} of at most {MAX_DATAGRAM} bytes, got {len(data)}")
    try:
        text = data.decode("ascii").strip()
    except UnicodeDecodeError:
        return Malformed("Expected ASCII text, got undecodable bytes")
    if not text.isprintable():
        return Malformed(f"Expected printable text, got {text[:40]!r}")
    return text


def _int_field(key: str, raw: str) -> int | Malformed:
    try:
        value = int(raw)
    except ValueError:
        return Malformed(f"Expected an integer for `{key}`, got {raw[:20]!r}")
    if not -_INT_LIMIT <= value <= _INT_LIMIT:
        return Malformed(f"Expected `{key}` within +-{_INT_LIMIT}, got {value}")
    return value


def _float_field(key: str, raw: str) -> float | Malformed:
    try:
        value = float(raw)
    except ValueError:
        return Malformed(f"Expected a number for `{key}`, got {raw[:20]!r}")
    if not math.isfinite(value) or abs(value) > _FLOAT_LIMIT:
        return Malformed(f"Expected a finite `{key}` within +-{_FLOAT_LIMIT:g}, got {raw[:20]!r}")
    return value


def _split_fields(text: str) -> dict[str, str] | Malformed:
    fields: dict[str, str] = {}
    for chunk in text.split(";"):
        if not chunk.strip():
            continue
        key, sep, value = chunk.partition(":")
        key = key.strip()
        if not sep or not key:
            return Malformed(f"Expected `key:value` fields, got {chunk[:30]!r}")
        if key in fields:
            return Malformed(f"Expected each field once, got `{key}` twice")
        fields[key] = value.strip()
    return fields


def parse_state(data: bytes) -> TelloState | Malformed:
    """Parse one 8890 datagram (SDK 2.0, or 3.0 with the mission-pad prefix); never raises.

    Unknown fields are tolerated (firmware adds some); a missing or non-numeric known field is not.
    """
    text = _printable_ascii(data, "a state string")
    if isinstance(text, Malformed):
        return text
    fields = _split_fields(text)
    if isinstance(fields, Malformed):
        return fields
    values: dict[str, object] = {}
    for key in (*INT_STATE_FIELDS, "time"):
        if key not in fields:
            return Malformed(f"Expected field `{key}` in the state string, got none")
        value = _int_field(key, fields[key])
        if isinstance(value, Malformed):
            return value
        values[key] = value
    for key in (*FLOAT_STATE_FIELDS, *ACCEL_FIELDS):
        if key not in fields:
            return Malformed(f"Expected field `{key}` in the state string, got none")
        number = _float_field(key, fields[key])
        if isinstance(number, Malformed):
            return number
        values[key] = number
    if "mid" in fields:
        prefix = _parse_pad_prefix(fields)
        if isinstance(prefix, Malformed):
            return prefix
        values.update(prefix)
    return TelloState(**values)  # type: ignore[arg-type]


def _parse_pad_prefix(fields: dict[str, str]) -> dict[str, object] | Malformed:
    values: dict[str, object] = {}
    for key, name in (("mid", "mid"), ("x", "mx"), ("y", "my"), ("z", "mz")):
        if key not in fields:
            return Malformed(f"Expected field `{key}` with `mid`, got none")
        value = _int_field(key, fields[key])
        if isinstance(value, Malformed):
            return value
        values[name] = value
    parts = fields.get("mpry", "0,0,0").split(",")
    if len(parts) != 3:
        return Malformed(f"Expected `mpry:a,b,c`, got {fields.get('mpry', '')[:30]!r}")
    angles = [_int_field("mpry", p.strip()) for p in parts]
    for angle in angles:
        if isinstance(angle, Malformed):
            return angle
    values["mpry"] = tuple(angles)
    return values


def format_state(state: TelloState) -> bytes:
    """The datagram a Tello sends for `state` (the SDK's printf format, field for field)."""
    prefix = ""
    if state.mid is not None:
        a, b, c = state.mpry
        prefix = f"mid:{state.mid};x:{state.mx};y:{state.my};z:{state.mz};mpry:{a},{b},{c};"
    body = (
        f"pitch:{state.pitch};roll:{state.roll};yaw:{state.yaw};vgx:{state.vgx};vgy:{state.vgy};vgz:{state.vgz};"
        f"templ:{state.templ};temph:{state.temph};tof:{state.tof};h:{state.h};bat:{state.bat};"
        f"baro:{state.baro:.2f};time:{state.time};agx:{state.agx:.2f};agy:{state.agy:.2f};agz:{state.agz:.2f};"
    )
    return (prefix + body + "\r\n").encode("ascii")


def action_text(action: Action) -> str:
    """SDK text of a bus action (the schema has already checked the `go` limits)."""
    if isinstance(action, Go):
        return f"go {action.x_cm} {action.y_cm} {action.z_cm} {action.speed_cmps}"
    if isinstance(action, Takeoff):
        return "takeoff"
    if isinstance(action, Land):
        return "land"
    if isinstance(action, Stop):
        return "stop"
    if isinstance(action, Emergency):
        return "emergency"
    raise TypeError(f"Expected a Tello action, got {type(action).__name__}")
