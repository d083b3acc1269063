"""The NatNet client passes on only the configured server's datagrams (real UDP on loopback addresses)."""

from __future__ import annotations

import socket
import threading
import time

import pytest

from services.common.clock import WallClock
from services.tracker_bridge.client import NatNetClient
from tests.tracker.helpers import free_udp_port, loopback_address

pytestmark = pytest.mark.integration


def _client(server_ip: str, *, accept_any_source: bool) -> tuple[NatNetClient, list[bytes], threading.Event]:
    received: list[bytes] = []
    arrived = threading.Event()

    def on_packet(data: bytes, _arrival_ns: int) -> None:
        received.append(data)
        arrived.set()

    client = NatNetClient(
        server_address=server_ip, command_port=free_udp_port(), data_port=free_udp_port(), multicast=False,
        multicast_group="239.255.42.99", local_address="127.0.0.1", clock=WallClock(), on_packet=on_packet,
        accept_any_source=accept_any_source,
    )  # fmt: skip
    return client, received, arrived


def _send_from(address: str, payload: bytes, to: tuple[str, int]) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind((address, 0))
        sock.sendto(payload, to)


@pytest.mark.parametrize("accept_any_source", [False, True])
def test_datagrams_from_another_address_than_the_server_are_dropped_and_counted(accept_any_source: bool) -> None:
    server_ip, stranger_ip = loopback_address(), loopback_address()
    client, received, arrived = _client(server_ip, accept_any_source=accept_any_source)
    client.start()
    try:
        assert client._command is not None
        to = ("127.0.0.1", client._command.getsockname()[1])
        _send_from(stranger_ip, b"forged", to)
        _send_from(stranger_ip, b"forged again", to)
        _send_from(server_ip, b"from motive", to)
        deadline = time.monotonic() + 5.0
        while len(received) < (3 if accept_any_source else 1) and time.monotonic() < deadline:
            arrived.wait(0.05)
        time.sleep(0.1)  # anything more that was going to arrive has
        if accept_any_source:
            assert sorted(received) == [b"forged", b"forged again", b"from motive"]
            assert client.foreign_datagrams == 0
        else:
            assert received == [b"from motive"]
            assert client.foreign_datagrams == 2 and client.foreign_sources == {stranger_ip: 2}
    finally:
        client.close()
