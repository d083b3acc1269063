"""NAT_SERVERINFO (1): the server's answer to NAT_CONNECT (sSender_Server, packed)."""

from __future__ import annotations

import socket

import msgspec

from services.tracker_bridge.natnet.wire import NatNetDecodeError, Reader, Version, Writer

NAME_SIZE = 256
_SENDER_SIZE = NAME_SIZE + 4 + 4
_CONNECTION_SIZE = 8 + 2 + 1 + 4


class ServerInfo(msgspec.Struct, kw_only=True, frozen=True):
    app_name: str
    app_version: tuple[int, int, int, int]
    natnet_version: tuple[int, int, int, int]
    clock_frequency_hz: int = 0
    """Ticks per second of the suffix's high-resolution stamps (3.0+ servers; 0 when absent)."""
    data_port: int = 0
    is_multicast: bool = False
    multicast_address: str = ""
    connection_info_valid: bool = False
    """False for a pre-3.0 server that sends only the 264-byte sender block."""

    @property
    def version(self) -> Version:
        return Version(*self.natnet_version)


def serialize(info: ServerInfo) -> bytes:
    w = Writer()
    w.fixed_string(info.app_name, NAME_SIZE)
    w.raw(bytes(info.app_version))
    w.raw(bytes(info.natnet_version))
    if info.connection_info_valid:
        w.u64(info.clock_frequency_hz)
        w.u16(info.data_port)
        w.u8(1 if info.is_multicast else 0)
        w.raw(socket.inet_aton(info.multicast_address or "0.0.0.0"))
    return w.bytes()


def deserialize(payload: bytes | memoryview) -> ServerInfo:
    """Version-blind by design: a client reads this before it knows the server's version."""
    r = Reader(payload)
    name = r.fixed_string(NAME_SIZE, "server_info.app_name")
    app_version = tuple(r.raw(4, "server_info.app_version"))
    natnet_version = tuple(r.raw(4, "server_info.natnet_version"))
    if r.remaining == 0:
        return ServerInfo(app_name=name, app_version=app_version, natnet_version=natnet_version)  # type: ignore[arg-type]
    if r.remaining < _CONNECTION_SIZE:
        raise NatNetDecodeError(
            f"Expected {_CONNECTION_SIZE} bytes of connection info after the sender block, got {r.remaining} - "
            f"at offset {_SENDER_SIZE}"
        )
    frequency = r.u64("server_info.clock_frequency_hz")
    data_port = r.u16("server_info.data_port")
    is_multicast = r.u8("server_info.is_multicast") != 0
    group = socket.inet_ntoa(r.raw(4, "server_info.multicast_address"))
    # Newer servers may append fields; the known block is what a client relies on.
    return ServerInfo(
        app_name=name,
        app_version=app_version,  # type: ignore[arg-type]
        natnet_version=natnet_version,  # type: ignore[arg-type]
        clock_frequency_hz=frequency,
        data_port=data_port,
        is_multicast=is_multicast,
        multicast_address=group,
        connection_info_valid=True,
    )
