"""NatNetServer: the simulated lab's Motive, streaming real NatNet 4.1 frames over UDP.

    server = NatNetServer(world, lock, clock, command_address=("127.0.1.5", 1510), data_port=1511)
    server.start(); ...; server.faults.ghost_body = True; ...; server.close()

Command socket (default 0.0.0.0:1510): answers NAT_CONNECT with NAT_SERVERINFO, NAT_REQUEST_MODELDEF
with NAT_MODELDEF, NAT_REQUEST_FRAMEOFDATA with the latest frame, NAT_REQUEST strings with a
NAT_RESPONSE, and registers every sender of CONNECT / KEEPALIVE as a unicast client (frames go to the
address it sent from, as Motive does; a client silent for `client_timeout_s` is dropped).
Data: in multicast mode (`multicast=True`, Motive's default) each frame goes to the group on
`data_port`; in unicast mode to every registered client. Frames follow `clock` (simulated
time): one per 1/rate_hz, stamps in clock ticks (1 GHz).
Faults: see NatNetFaults (attribute `faults`). Realism (noise, occlusion, intermittent foil ghost): see
sim.natnet.realism, the `realism` argument. Counters: attribute `stats`.
"""

from __future__ import annotations

import logging
import socket
import threading
from collections import Counter
from dataclasses import dataclass

import numpy as np

from services.common.clock import Clock
from services.tracker_bridge.natnet import codec
from services.tracker_bridge.natnet.codec import Empty, Response, Text
from services.tracker_bridge.natnet.frame import PARAM_MODELS_CHANGED, FrameOfData, FrameSuffix
from services.tracker_bridge.natnet.model_def import ModelDefinitions, RigidBodyDescription
from services.tracker_bridge.natnet.packet import MessageId
from services.tracker_bridge.natnet.server_info import ServerInfo
from services.tracker_bridge.natnet.wire import V4_1, NatNetDecodeError
from sim.natnet.frames import FrameBuilder, NatNetFaults, snapshot, target_part_boxes
from sim.natnet.realism import MocapRealism
from sim.world import World

log = logging.getLogger("marvin.sim.natnet")

CLOCK_FREQUENCY_HZ = 1_000_000_000
"""Suffix stamps are the simulated clock's nanoseconds."""


@dataclass
class _Client:
    address: tuple[str, int]
    last_seen_ns: int


class NatNetServer:
    def __init__(
        self,
        world: World,
        lock: threading.RLock,
        clock: Clock,
        *,
        command_address: tuple[str, int] = ("0.0.0.0", 1510),
        data_port: int = 1511,
        multicast: bool = True,
        multicast_group: str = "239.255.42.99",
        multicast_interface: str = "127.0.0.1",
        rate_hz: float = 120.0,
        include_target: bool = False,
        client_timeout_s: float = 10.0,
        seed: int = 0,
        app_name: str = "Motive (MARVIN-Z simulator)",
        realism: MocapRealism | None = None,
    ) -> None:
        """`realism`: the lab's Motive (sim.natnet.realism.lab_mocap_realism); None streams the ideal world."""
        if not 1.0 <= rate_hz <= 1000.0:
            raise ValueError(f"Expected rate_hz in 1..1000, got {rate_hz}")
        self.world, self.lock, self.clock = world, lock, clock
        self.command_address = command_address
        self.data_port = data_port
        self.multicast = multicast
        self.multicast_group = multicast_group
        self.multicast_interface = multicast_interface
        self.rate_hz = rate_hz
        self.include_target = include_target
        self.client_timeout_s = client_timeout_s
        self.app_name = app_name
        self.faults = NatNetFaults()
        self.stats: Counter[str] = Counter()
        self._builder = FrameBuilder(self.faults, seed, realism=realism, rate_hz=rate_hz)
        self._clients: dict[tuple[str, int], _Client] = {}
        self._clients_lock = threading.Lock()
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._sock: socket.socket | None = None
        self._latest: bytes | None = None
        self._frame_number = 0
        self._start_ns = 0
        self._known_ids: frozenset[int] = frozenset()

    # lifecycle -------------------------------------------------------------------------------
    def start(self) -> NatNetServer:
        if self._sock is not None:
            return self
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.bind(self.command_address)
        sock.settimeout(0.1)  # the receive loop re-checks the stop event this often
        if self.multicast:
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(self.multicast_interface))
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 1)
        self._sock = sock
        self.command_address = sock.getsockname()
        self._start_ns = self.clock.now_ns()
        self._stop.clear()
        for name, target in (("natnet-commands", self._command_loop), ("natnet-stream", self._stream_loop)):
            thread = threading.Thread(target=target, name=name, daemon=True)
            thread.start()
            self._threads.append(thread)
        log.info("NatNet server on %s:%d, data port %d", *self.command_address, self.data_port)
        return self

    def close(self) -> None:
        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=2.0)
        self._threads.clear()
        if self._sock is not None:
            self._sock.close()
            self._sock = None

    def __enter__(self) -> NatNetServer:
        return self.start()

    def __exit__(self, *_exc: object) -> None:
        self.close()

    # messages --------------------------------------------------------------------------------
    def server_info(self) -> ServerInfo:
        return ServerInfo(
            app_name=self.app_name,
            app_version=(3, 1, 0, 0),
            natnet_version=tuple(V4_1),  # type: ignore[arg-type]
            clock_frequency_hz=CLOCK_FREQUENCY_HZ,
            data_port=self.data_port,
            is_multicast=self.multicast,
            multicast_address=self.multicast_group,
            connection_info_valid=True,
        )

    def model_definitions(self) -> ModelDefinitions:
        with self.lock:
            bodies = snapshot(self.world, self.include_target)
        ids = [(self._builder.body_id(b.name), b.name) for b in bodies]
        return ModelDefinitions(datasets=[RigidBodyDescription(name=name, id=i) for i, name in ids])

    def build_frame(self) -> bytes:
        """One NAT_FRAMEOFDATA datagram of the world now (also used by REQUEST_FRAMEOFDATA)."""
        with self.lock:
            # Read the clock under the lock: the lab steps the world and advances time together.
            exposure_ns = self.clock.now_ns()
            bodies = snapshot(self.world, self.include_target)
            foil = np.array(self.world.target.foil_point_world(), dtype=float)
            boxes = target_part_boxes(self.world) if self._builder.realism is not None else None
        rigid_bodies = self._builder.rigid_bodies(bodies, foil, boxes)
        ids = frozenset(b.id for b in rigid_bodies)
        params = PARAM_MODELS_CHANGED if ids != self._known_ids else 0
        self._known_ids = ids
        self._frame_number += 1
        transmit_ns = self.clock.now_ns()
        suffix = FrameSuffix(
            timestamp_s=(exposure_ns - self._start_ns) * 1e-9,
            stamp_mid_exposure=exposure_ns,
            stamp_data_received=exposure_ns,
            stamp_transmit=transmit_ns,
            params=params,
        )
        frame = FrameOfData(frame_number=self._frame_number, rigid_bodies=rigid_bodies, suffix=suffix)
        return codec.encode(MessageId.FRAMEOFDATA, frame, V4_1)

    # loops -----------------------------------------------------------------------------------
    def _stream_loop(self) -> None:
        period = 1.0 / self.rate_hz
        next_ns = self.clock.now_ns()
        while not self._stop.is_set():
            next_ns += round(period * 1e9)
            if not self.clock.sleep(max(0.0, (next_ns - self.clock.now_ns()) * 1e-9), self._stop):
                return
            try:
                packet = self.build_frame()
            except Exception:
                self.stats["build_errors"] += 1
                log.exception("frame build failed")
                continue
            self._latest = packet
            if self._builder.should_drop():
                self.stats["frames_dropped"] += 1
                continue
            self._send_frame(packet)

    def _send_frame(self, packet: bytes) -> None:
        sock = self._sock
        if sock is None:
            return
        # Like Motive's transmission type: the group in multicast mode, else each registered client.
        targets = [(self.multicast_group, self.data_port)] if self.multicast else self._live_clients()
        for address in targets:
            try:
                sock.sendto(packet, address)
            except OSError:
                self.stats["send_errors"] += 1
        self.stats["frames_sent"] += 1

    def _live_clients(self) -> list[tuple[str, int]]:
        horizon = self.clock.now_ns() - round(self.client_timeout_s * 1e9)
        with self._clients_lock:
            for address in [a for a, c in self._clients.items() if c.last_seen_ns < horizon]:
                del self._clients[address]
                self.stats["clients_expired"] += 1
            return list(self._clients)

    def _command_loop(self) -> None:
        while not self._stop.is_set():
            sock = self._sock
            if sock is None:
                return
            try:
                data, address = sock.recvfrom(65535)
            except TimeoutError:
                continue
            except OSError:
                if self._stop.is_set():
                    return
                self.stats["receive_errors"] += 1
                continue
            try:
                self._handle(data, address)
            except NatNetDecodeError as exc:
                self.stats["bad_requests"] += 1
                log.debug("bad request from %s: %s", address, exc)

    def _touch(self, address: tuple[str, int]) -> None:
        with self._clients_lock:
            self._clients[address] = _Client(address, self.clock.now_ns())

    def _reply(self, address: tuple[str, int], message_id: int, message: codec.Message) -> None:
        if self._sock is not None:
            self._sock.sendto(codec.encode(message_id, message, V4_1), address)

    def _handle(self, data: bytes, address: tuple[str, int]) -> None:
        message_id, message = codec.decode(data, V4_1)
        self.stats[f"requests_{message_id}"] += 1
        if message_id == MessageId.CONNECT:
            self._touch(address)
            self._reply(address, MessageId.SERVERINFO, self.server_info())
        elif message_id == MessageId.KEEPALIVE:
            self._touch(address)
        elif message_id == MessageId.REQUEST_MODELDEF:
            self._reply(address, MessageId.MODELDEF, self.model_definitions())
        elif message_id == MessageId.REQUEST_FRAMEOFDATA:
            packet = self._latest or self.build_frame()
            if self._sock is not None:
                self._sock.sendto(packet, address)
        elif message_id == MessageId.DISCONNECT:
            with self._clients_lock:
                self._clients.pop(address, None)
        elif message_id == MessageId.REQUEST and isinstance(message, Text):
            self._reply(address, MessageId.RESPONSE, self._command_response(message.text))
        else:
            self._reply(address, MessageId.UNRECOGNIZED_REQUEST, Empty())

    def _command_response(self, command: str) -> Response:
        if command.startswith("Bitstream"):
            return Response(text=f"Bitstream,{V4_1.major}.{V4_1.minor}")
        # Motive's remote-control commands (TimelinePlay, ...) have no meaning here: refuse them.
        return Response(code=1)
