"""A small pcap / pcapng reader (and a pcap writer for tests and tools): UDP datagrams over IPv4.

Link types: Ethernet (with 802.1Q tags), Linux cooked v1/v2, BSD loopback, raw IPv4. IPv4
fragments are reassembled (a NatNet frame with many markers is larger than one Ethernet MTU).
Written here rather than pulled from PyPI: about 150 lines cover what a NatNet capture holds, and
the bridge stays free of a heavy packet library on a Pi.
"""

from __future__ import annotations

import socket
import struct
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path


class PcapError(ValueError):
    """A capture file that cannot be read; the text names the offset."""


@dataclass(frozen=True)
class Datagram:
    time_ns: int
    src: tuple[str, int]
    dst: tuple[str, int]
    payload: bytes


_ETHERNET, _NULL, _RAW, _LOOP, _SLL, _IPV4, _SLL2 = 1, 0, 101, 108, 113, 228, 276


def _ip(raw: bytes) -> str:
    return ".".join(str(b) for b in raw)


class _Reassembler:
    def __init__(self) -> None:
        self._parts: dict[tuple[bytes, bytes, int], dict[int, bytes]] = {}
        self._total: dict[tuple[bytes, bytes, int], int] = {}

    def ipv4(self, packet: bytes) -> tuple[bytes, bytes, bytes] | None:
        """(src, dst, UDP segment) of a complete IPv4/UDP packet, None otherwise."""
        if len(packet) < 20 or packet[0] >> 4 != 4:
            return None
        header = (packet[0] & 0x0F) * 4
        total = struct.unpack_from(">H", packet, 2)[0]
        ident, flags = struct.unpack_from(">HH", packet, 4)
        if packet[9] != 17 or total < header or len(packet) < header:
            return None
        body = packet[header:total]
        src, dst = packet[12:16], packet[16:20]
        more, offset = bool(flags & 0x2000), (flags & 0x1FFF) * 8
        if not more and offset == 0:
            return src, dst, body
        key = (src, dst, ident)
        self._parts.setdefault(key, {})[offset] = body
        if not more:
            self._total[key] = offset + len(body)
        size = self._total.get(key)
        parts = self._parts[key]
        if size is None or sum(len(p) for p in parts.values()) < size:
            return None
        joined = b"".join(parts[o] for o in sorted(parts))
        del self._parts[key], self._total[key]
        return src, dst, joined[:size]


def _network(link: int, frame: bytes) -> bytes | None:
    """The IPv4 packet inside a link-layer frame, or None for anything else."""
    if link == _ETHERNET:
        at, ethertype = 14, struct.unpack_from(">H", frame, 12)[0] if len(frame) >= 14 else 0
        while ethertype == 0x8100 and len(frame) >= at + 4:
            ethertype = struct.unpack_from(">H", frame, at + 2)[0]
            at += 4
        return frame[at:] if ethertype == 0x0800 else None
    if link == _SLL:
        return frame[16:] if len(frame) >= 16 and struct.unpack_from(">H", frame, 14)[0] == 0x0800 else None
    if link == _SLL2:
        return frame[20:] if len(frame) >= 20 and struct.unpack_from(">H", frame, 0)[0] == 0x0800 else None
    if link in (_NULL, _LOOP):
        return frame[4:]
    if link in (_RAW, _IPV4):
        return frame
    return None


def _udp(link: int, time_ns: int, frame: bytes, reassembler: _Reassembler) -> Datagram | None:
    packet = _network(link, frame)
    if packet is None:
        return None
    parts = reassembler.ipv4(packet)
    if parts is None or len(parts[2]) < 8:
        return None
    src, dst, segment = parts
    sport, dport, length = struct.unpack_from(">HHH", segment, 0)
    return Datagram(time_ns, (_ip(src), sport), (_ip(dst), dport), segment[8 : max(8, length)])


def read(path: str | Path) -> Iterator[Datagram]:
    data = Path(path).read_bytes()
    if len(data) < 24:
        raise PcapError(f"Expected a pcap or pcapng header, got {len(data)} bytes - at offset 0")
    if data[:4] == b"\x0a\x0d\x0d\x0a":
        yield from _read_pcapng(data)
    else:
        yield from _read_pcap(data)


def _read_pcap(data: bytes) -> Iterator[Datagram]:
    magic = data[:4]
    formats = {b"\xd4\xc3\xb2\xa1": ("<", 1000), b"\xa1\xb2\xc3\xd4": (">", 1000),
               b"\x4d\x3c\xb2\xa1": ("<", 1), b"\xa1\xb2\x3c\x4d": (">", 1)}  # fmt: skip
    if magic not in formats:
        raise PcapError(f"Expected a pcap magic number, got {magic.hex()} - at offset 0")
    order, to_ns = formats[magic]
    link = struct.unpack_from(order + "I", data, 20)[0] & 0x0FFFFFFF
    at, reassembler = 24, _Reassembler()
    while at + 16 <= len(data):
        seconds, fraction, captured, _original = struct.unpack_from(order + "IIII", data, at)
        if at + 16 + captured > len(data):
            raise PcapError(f"Expected a {captured}-byte packet record, got {len(data) - at - 16} - at offset {at}")
        datagram = _udp(link, seconds * 1_000_000_000 + fraction * to_ns, data[at + 16 : at + 16 + captured],
                        reassembler)  # fmt: skip
        if datagram is not None:
            yield datagram
        at += 16 + captured


def _read_pcapng(data: bytes) -> Iterator[Datagram]:
    order, at = "<", 0
    links: list[tuple[int, int]] = []  # (link type, ns per timestamp unit)
    reassembler = _Reassembler()
    while at + 12 <= len(data):
        if data[at : at + 4] == b"\x0a\x0d\x0d\x0a":
            order = "<" if data[at + 8 : at + 12] == b"\x4d\x3c\x2b\x1a" else ">"
            links = []
        kind, length = struct.unpack_from(order + "II", data, at)
        if length < 12 or at + length > len(data):
            raise PcapError(f"Expected a pcapng block of {length} bytes, got {len(data) - at} - at offset {at}")
        body = data[at + 8 : at + length - 4]
        if kind == 1:
            links.append((struct.unpack_from(order + "H", body, 0)[0], _idb_units(body, order)))
        elif kind == 6 and len(body) >= 20:
            interface, high, low, captured = struct.unpack_from(order + "IIII", body, 0)
            if interface < len(links):
                link, unit_ns = links[interface]
                datagram = _udp(link, ((high << 32) | low) * unit_ns, body[20 : 20 + captured], reassembler)
                if datagram is not None:
                    yield datagram
        elif kind == 3 and links:
            yield from filter(None, [_udp(links[0][0], 0, body[4:], reassembler)])
        at += length


def _idb_units(body: bytes, order: str) -> int:
    """ns per timestamp unit from the if_tsresol option (default microseconds)."""
    at = 8
    while at + 4 <= len(body):
        code, size = struct.unpack_from(order + "HH", body, at)
        if code == 0:
            break
        if code == 9 and size >= 1:
            value = body[at + 4]
            return max(1, 10 ** (9 - value)) if not value & 0x80 else max(1, round(1e9 / (1 << (value & 0x7F))))
        at += 4 + ((size + 3) & ~3)
    return 1000


def write(path: str | Path, datagrams: list[Datagram]) -> None:
    """Classic little-endian pcap, Ethernet + IPv4 + UDP, one record per datagram (no fragmentation)."""
    out = bytearray(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, _ETHERNET))
    for d in datagrams:
        udp = struct.pack(">HHHH", d.src[1], d.dst[1], 8 + len(d.payload), 0) + d.payload
        src, dst = socket.inet_aton(d.src[0]), socket.inet_aton(d.dst[0])
        ip = struct.pack(">BBHHHBBH4s4s", 0x45, 0, 20 + len(udp), 0, 0, 64, 17, 0, src, dst)
        frame = b"\x00" * 12 + b"\x08\x00" + ip + udp
        out += struct.pack("<IIII", d.time_ns // 1_000_000_000, (d.time_ns % 1_000_000_000) // 1000, len(frame),
                           len(frame)) + frame  # fmt: skip
    Path(path).write_bytes(bytes(out))
