"""Bounds-checked little-endian reader and writer shared by every NatNet message module.

NatNet is packed little-endian C structs: integers, float32 vectors and NUL-terminated strings. The
reader never indexes past its end: every read first checks the bytes left and raises a
`NatNetDecodeError` naming the field and the offset, so a truncated or lying packet is one clear
error, never an IndexError or a read of stale memory.
"""

from __future__ import annotations

import struct
from typing import NamedTuple

_U8 = struct.Struct("<B")
_U16 = struct.Struct("<H")
_I16 = struct.Struct("<h")
_I32 = struct.Struct("<i")
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")
_F32 = struct.Struct("<f")
_F64 = struct.Struct("<d")
_VEC3 = struct.Struct("<3f")
_QUAT = struct.Struct("<4f")

Vec3f = tuple[float, float, float]
Quat4f = tuple[float, float, float, float]


class NatNetDecodeError(ValueError):
    """A NatNet packet that does not parse. The text says what was expected, what arrived, and where."""


class Version(NamedTuple):
    """NatNet protocol version (major, minor, build, revision); tuples compare in that order."""

    major: int
    minor: int
    build: int = 0
    revision: int = 0

    @classmethod
    def parse(cls, text: str) -> Version:
        """'4.1' or '3.0.0.0' -> Version; ValueError naming the text otherwise."""
        parts = text.strip().split(".")
        if not 1 <= len(parts) <= 4 or not all(p.isdigit() for p in parts):
            raise ValueError(f"Expected a NatNet version like '4.1', got {text!r}")
        numbers = [int(p) for p in parts] + [0] * (4 - len(parts))
        if any(n > 255 for n in numbers):
            raise ValueError(f"Expected version components in 0..255, got {text!r}")
        return cls(*numbers)

    def __str__(self) -> str:
        return f"{self.major}.{self.minor}.{self.build}.{self.revision}"


V3_0 = Version(3, 0)
V4_0 = Version(4, 0)
V4_1 = Version(4, 1)
V4_2 = Version(4, 2)
SUPPORTED_VERSIONS = (Version(3, 0), Version(3, 1), V4_0, V4_1)


def require_supported(version: Version) -> None:
    """The frame layouts this codec speaks: 3.0 up to the 4.1 layout (later 4.x read as 4.1)."""
    if version < V3_0 or version.major > 4:
        raise NatNetDecodeError(f"Expected NatNet version 3.0..4.x, got {version}")


class Reader:
    """Sequential reads over one payload; `offset` is relative to the payload start."""

    __slots__ = ("_data", "end", "offset")

    def __init__(self, data: bytes | memoryview, offset: int = 0, end: int | None = None) -> None:
        self._data = data
        self.offset = offset
        self.end = len(data) if end is None else end

    @property
    def remaining(self) -> int:
        return self.end - self.offset

    def _need(self, size: int, field: str) -> int:
        start = self.offset
        if size > self.end - start:
            raise NatNetDecodeError(
                f"Expected {size} bytes for {field}, got {max(self.end - start, 0)} - at offset {start}"
            )
        self.offset = start + size
        return start

    def _unpack(self, fmt: struct.Struct, field: str) -> tuple:
        return fmt.unpack_from(self._data, self._need(fmt.size, field))

    def unpack(self, fmt: struct.Struct, field: str) -> tuple:
        """A caller's precompiled record (e.g. one rigid body) in one bounds-checked read."""
        return fmt.unpack_from(self._data, self._need(fmt.size, field))

    def u8(self, field: str) -> int:
        return self._unpack(_U8, field)[0]

    def u16(self, field: str) -> int:
        return self._unpack(_U16, field)[0]

    def i16(self, field: str) -> int:
        return self._unpack(_I16, field)[0]

    def i32(self, field: str) -> int:
        return self._unpack(_I32, field)[0]

    def u32(self, field: str) -> int:
        return self._unpack(_U32, field)[0]

    def u64(self, field: str) -> int:
        return self._unpack(_U64, field)[0]

    def f32(self, field: str) -> float:
        return self._unpack(_F32, field)[0]

    def f64(self, field: str) -> float:
        return self._unpack(_F64, field)[0]

    def vec3(self, field: str) -> Vec3f:
        return self._unpack(_VEC3, field)

    def quat(self, field: str) -> Quat4f:
        return self._unpack(_QUAT, field)

    def floats(self, count: int, field: str) -> tuple[float, ...]:
        return struct.unpack_from(f"<{count}f", self._data, self._need(4 * count, field))

    def raw(self, size: int, field: str) -> bytes:
        start = self._need(size, field)
        return bytes(self._data[start : start + size])

    def raw_between(self, start: int, end: int) -> bytes:
        """Bytes already read (start..end within this reader), e.g. to keep a skipped dataset verbatim."""
        return bytes(self._data[start:end])

    def skip(self, size: int, field: str) -> None:
        self._need(size, field)

    def count(self, field: str, min_item_size: int) -> int:
        """An int32 element count that is non-negative and could fit in the bytes left."""
        at = self.offset
        value = self.i32(field)
        if value < 0:
            raise NatNetDecodeError(f"Expected a count >= 0 for {field}, got {value} - at offset {at}")
        if value * min_item_size > self.remaining:
            raise NatNetDecodeError(
                f"Expected {field} = {value} items of >= {min_item_size} bytes to fit in the "
                f"{self.remaining} bytes left - at offset {at}"
            )
        return value

    def cstring(self, field: str) -> str:
        """A NUL-terminated UTF-8 string; the terminator must lie inside the payload."""
        start = self.offset
        end = bytes(self._data[start : self.end]).find(b"\x00")
        if end < 0:
            raise NatNetDecodeError(f"Expected a NUL-terminated string for {field} - at offset {start}")
        self.offset = start + end + 1
        return _utf8(bytes(self._data[start : start + end]), field, start)

    def fixed_string(self, size: int, field: str) -> str:
        """A string in a fixed-size NUL-padded field (e.g. the 256-byte application name)."""
        start = self._need(size, field)
        text = bytes(self._data[start : start + size]).split(b"\x00", 1)[0]
        return _utf8(text, field, start)

    def sub(self, size: int, field: str) -> Reader:
        """A reader limited to the next `size` bytes (a 4.1 byte-counted section); skips them here."""
        start = self._need(size, field)
        return Reader(self._data, start, start + size)

    def finish(self, what: str) -> None:
        """The whole payload was consumed; trailing bytes mean the layout did not match."""
        if self.offset != self.end:
            raise NatNetDecodeError(
                f"Expected {what} to end at offset {self.end}, got {self.end - self.offset} bytes left - "
                f"at offset {self.offset}"
            )


def _utf8(raw: bytes, field: str, offset: int) -> str:
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise NatNetDecodeError(f"Expected UTF-8 text for {field}, got {raw[:32]!r} - at offset {offset}") from exc


class Writer:
    """The mirror of Reader: appends packed values to a bytearray."""

    __slots__ = ("buf",)

    def __init__(self) -> None:
        self.buf = bytearray()

    def u8(self, value: int) -> None:
        self.buf += _U8.pack(value)

    def u16(self, value: int) -> None:
        self.buf += _U16.pack(value)

    def i16(self, value: int) -> None:
        self.buf += _I16.pack(value)

    def i32(self, value: int) -> None:
        self.buf += _I32.pack(value)

    def u32(self, value: int) -> None:
        self.buf += _U32.pack(value)

    def u64(self, value: int) -> None:
        self.buf += _U64.pack(value)

    def f32(self, value: float) -> None:
        self.buf += _F32.pack(value)

    def f64(self, value: float) -> None:
        self.buf += _F64.pack(value)

    def vec3(self, value: Vec3f) -> None:
        self.buf += _VEC3.pack(*value)

    def quat(self, value: Quat4f) -> None:
        self.buf += _QUAT.pack(*value)

    def floats(self, values: tuple[float, ...] | list[float]) -> None:
        self.buf += struct.pack(f"<{len(values)}f", *values)

    def raw(self, data: bytes) -> None:
        self.buf += data

    def pack(self, fmt: struct.Struct, *values: object) -> None:
        self.buf += fmt.pack(*values)

    def cstring(self, text: str) -> None:
        encoded = text.encode("utf-8")
        if b"\x00" in encoded:
            raise ValueError(f"Expected a string without NUL bytes, got {text!r}")
        self.buf += encoded + b"\x00"

    def fixed_string(self, text: str, size: int) -> None:
        encoded = text.encode("utf-8")[: size - 1]
        self.buf += encoded + b"\x00" * (size - len(encoded))

    def begin_section(self) -> int:
        """Reserve an int32 byte count (4.1); returns its position for `end_section`."""
        at = len(self.buf)
        self.buf += b"\x00\x00\x00\x00"
        return at

    def end_section(self, at: int) -> None:
        _I32.pack_into(self.buf, at, len(self.buf) - at - 4)

    def bytes(self) -> bytes:
        return bytes(self.buf)
