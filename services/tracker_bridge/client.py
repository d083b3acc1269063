"""The only module with NatNet sockets: command channel (1510) and data channel (1511 multicast).

Threads: one receiver per socket (datagrams -> `on_packet(data, arrival_ns)`), and one housekeeping
loop on the injected clock that sends NAT_CONNECT until the server answers, NAT_KEEPALIVE in unicast
mode, and whatever `request_model_definitions` queued. In unicast mode Motive sends frames to the
command socket, so both receivers feed the same callback. Only the server's datagrams are passed on,
unless `accept_any_source`.
"""

from __future__ import annotations

import logging
import socket
import sys
import threading
from collections.abc import Callable

from services.common.clock import Clock
from services.tracker_bridge.natnet.commands import connect_packet, keepalive_packet, request_modeldef_packet

log = logging.getLogger("marvin.tracker_bridge.client")

OnPacket = Callable[[bytes, int], None]
MAX_FOREIGN_SOURCES = 16


class NatNetClient:
    def __init__(
        self,
        *,
        server_address: str,
        command_port: int,
        data_port: int,
        multicast: bool,
        multicast_group: str,
        local_address: str,
        clock: Clock,
        on_packet: OnPacket,
        connect_retry_s: float = 1.0,
        keepalive_period_s: float = 1.0,
        accept_any_source: bool = False,
    ) -> None:
        self.server = (server_address, command_port)
        self.accept_any_source = accept_any_source
        """False: a datagram from any address but the server's is dropped (another host on the
        multicast group, or a forged packet, must not move a chaser's pose)."""
        self.foreign_datagrams = 0
        self.foreign_sources: dict[str, int] = {}
        """Up to MAX_FOREIGN_SOURCES addresses that sent dropped datagrams, with their counts."""
        self._server_ip = server_address
        self.data_port = data_port
        self.multicast = multicast
        self.multicast_group = multicast_group
        self.local_address = local_address
        self.clock = clock
        self.on_packet = on_packet
        self.connect_retry_s = connect_retry_s
        self.keepalive_period_s = keepalive_period_s
        self.connected = threading.Event()
        """Set by the owner once NAT_SERVERINFO arrived; stops the connect retries."""
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._command: socket.socket | None = None
        self._data: socket.socket | None = None
        self.errors = 0

    def start(self) -> NatNetClient:
        try:
            self._server_ip = socket.gethostbyname(self.server[0])
        except OSError as exc:
            # Sends fail the same way and are counted; nothing is accepted until the name resolves.
            log.error("cannot resolve the NatNet server %r: %s", self.server[0], exc)
        command = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        command.bind((self.local_address, 0))
        command.settimeout(0.1)
        self._command = command
        receivers = [command]
        if self.multicast:
            self._data = self._multicast_socket()
            receivers.append(self._data)
        for sock in receivers:
            self._spawn(f"natnet-rx-{sock.getsockname()[1]}", lambda s=sock: self._receive_loop(s))
        self._spawn("natnet-housekeeping", self._housekeeping_loop)
        return self

    def _multicast_socket(self) -> socket.socket:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        # Binding to the group filters other traffic on the port (Linux); elsewhere bind to all.
        sock.bind((self.multicast_group if sys.platform.startswith("linux") else "", self.data_port))
        interface = socket.inet_aton(self.local_address)
        sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, socket.inet_aton(self.multicast_group) + interface)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
        sock.settimeout(0.1)
        return sock

    def _spawn(self, name: str, target: Callable[[], None]) -> None:
        thread = threading.Thread(target=target, name=name, daemon=True)
        thread.start()
        self._threads.append(thread)

    def close(self) -> None:
        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=2.0)
        self._threads.clear()
        for sock in (self._command, self._data):
            if sock is not None:
                sock.close()
        self._command = self._data = None

    def request_model_definitions(self) -> bool:
        """Thread-safe: one NAT_REQUEST_MODELDEF datagram (the caller rate-limits); False if not sent."""
        return self._send(request_modeldef_packet())

    def _send(self, packet: bytes) -> bool:
        sock = self._command
        if sock is None:
            return False
        try:
            sock.sendto(packet, self.server)
        except OSError as exc:
            self.errors += 1
            log.warning("send to %s:%d failed: %s", *self.server, exc)
            return False
        return True

    def _receive_loop(self, sock: socket.socket) -> None:
        while not self._stop.is_set():
            try:
                data, (source, _port) = sock.recvfrom(65535)
            except TimeoutError:
                continue
            except OSError:
                if self._stop.is_set():
                    return
                self.errors += 1
                continue
            if source != self._server_ip and not self.accept_any_source:
                self._foreign(source)
                continue
            try:
                self.on_packet(data, self.clock.now_ns())
            except Exception:
                self.errors += 1
                log.exception("packet handler failed")

    def _foreign(self, source: str) -> None:
        self.foreign_datagrams += 1
        if source in self.foreign_sources:
            self.foreign_sources[source] += 1
        elif len(self.foreign_sources) < MAX_FOREIGN_SOURCES:
            self.foreign_sources[source] = 1
            log.warning(
                "dropping NatNet datagrams from %s: not the server %s (set accept_any_source if Motive "
                "sends from another address)",
                source,
                self._server_ip,
            )

    def _housekeeping_loop(self) -> None:
        next_connect_ns = next_keepalive_ns = 0
        while not self._stop.is_set():
            now = self.clock.now_ns()
            if not self.connected.is_set() and now >= next_connect_ns:
                self._send(connect_packet())
                next_connect_ns = now + round(self.connect_retry_s * 1e9)
            if not self.multicast and now >= next_keepalive_ns:
                self._send(keepalive_packet())
                next_keepalive_ns = now + round(self.keepalive_period_s * 1e9)
            if not self.clock.sleep(min(self.connect_retry_s, self.keepalive_period_s) / 4, self._stop):
                return
