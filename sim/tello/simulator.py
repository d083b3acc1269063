"""UDP front-end of the simulated Tello drones: one socket per drone on its own address.

    sim = TelloSimulator(world, lock, clock, {"d1": ("127.0.0.2", 8889), "d2": ("127.0.0.3", 8889)})
    sim.start()   # binds the sockets, spawns the receiver and the ticker thread
    ...
    sim.close()   # idempotent; joins the threads, closes the sockets

Drones already in `world.drones` under the same id (each a `sim.drone.TelloDrone`) are used as they
are; missing ones are created on the floor in a row along y and added to the world. The front-end
never steps the world: the lab (or the standalone CLI) does, and `clock` follows its simulated time.

Per drone, as the real one: replies go back to the sender of the command; once a client has sent
`command`, the state string streams at `state_rate_hz` (simulated time) to that client's IP on
`state_port` (8890 unless a test moves it). Faults on `drone.faults` (see `sim.drone`) apply here:
`link_lost` silences the drone both ways, `packet_loss_rate` drops datagrams either way,
`reply_delay_s` holds every reply back. The link's own imperfection (`drone.params.link`, a
`sim.drone.LinkParams`, zero unless the lab world sets it) comes on top: a two-state channel per drone
(`TelloDrone.link_channel`, moved on with the drone's simulated time) gives the chance of losing each
datagram and every reply's random delay, both worse in a burst, on top of the fault's (`loss_rate`,
`reply_delay_s`; the Monte Carlo's radio uses the same two). Replies of one drone never overtake each
other (one Wi-Fi queue per drone).

Counters: `sim.counters` (datagrams in/out, dropped by fault, sent state packets).
"""

from __future__ import annotations

import heapq
import itertools
import logging
import selectors
import socket
import threading
from collections import Counter
from typing import Any

import numpy as np

from services.common.clock import Clock
from services.tello_gateway.sdk import format_state
from sim.drone import TelloDrone
from sim.tello.sdk import answer, drone_state, parse_command
from sim.world import World

log = logging.getLogger("marvin.sim.tello")

Address = tuple[str, int]
TICK_S = 0.01
"""Simulated-time granularity of reply delivery (motion `ok`s, delayed replies)."""


class _Link:
    """Network side of one drone: its socket and who it talks to."""

    def __init__(self, drone: TelloDrone, sock: socket.socket) -> None:
        self.drone = drone
        self.sock = sock
        self.client: Address | None = None
        self.next_state_s = 0.0


class TelloSimulator:
    def __init__(
        self,
        world: World,
        lock: threading.RLock,
        clock: Clock,
        drones: dict[str, Address],
        *,
        state_port: int = 8890,
        state_rate_hz: float = 10.0,
        sdk3_state: bool = True,
        seed: int = 0,
    ) -> None:
        if state_rate_hz <= 0:
            raise ValueError(f"Expected state_rate_hz > 0, got {state_rate_hz}")
        self.world = world
        self.lock = lock
        self.clock = clock
        self.addresses = dict(drones)
        self.state_port = state_port
        self.state_period_s = 1.0 / state_rate_hz
        self.sdk3_state = sdk3_state
        self.counters: Counter[str] = Counter()
        self._rng = np.random.default_rng(seed)
        self._links: dict[str, _Link] = {}
        self._last_due: dict[str, float] = {}
        self._delayed: list[tuple[float, int, str, bytes]] = []
        self._order = itertools.count()
        self._stop = threading.Event()
        self._selector: selectors.BaseSelector | None = None
        self._threads: list[threading.Thread] = []
        self._closed = False
        self.drones = self._ensure_drones()

    def _ensure_drones(self) -> dict[str, TelloDrone]:
        found: dict[str, TelloDrone] = {}
        with self.lock:
            for index, drone_id in enumerate(self.addresses):
                existing = self.world.drones.get(drone_id)
                if existing is None:
                    existing = TelloDrone(
                        drone_id,
                        (-2.0, 0.5 * index, -self.world.floor_depth_m),
                        np.random.default_rng(self._rng.integers(2**32)),
                        floor_z_m=-self.world.floor_depth_m,
                    )
                    self.world.drones[drone_id] = existing
                if not isinstance(existing, TelloDrone):
                    raise TypeError(f"Expected a TelloDrone for {drone_id!r}, got {type(existing).__name__}")
                found[drone_id] = existing
        return found

    def start(self) -> None:
        if self._threads:
            return
        self._selector = selectors.DefaultSelector()
        try:
            for drone_id, address in self.addresses.items():
                sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                self._links[drone_id] = _Link(self.drones[drone_id], sock)
                sock.bind(address)
                sock.setblocking(False)
                self._selector.register(sock, selectors.EVENT_READ, drone_id)
        except OSError:
            self.close()
            raise
        for name, target in (("tello-sim-rx", self._receive_loop), ("tello-sim-tick", self._tick_loop)):
            thread = threading.Thread(target=target, name=name, daemon=True)
            thread.start()
            self._threads.append(thread)

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=2.0)
        for link in self._links.values():
            link.sock.close()
        if self._selector is not None:
            self._selector.close()

    def __enter__(self) -> TelloSimulator:
        self.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    def bound_address(self, drone_id: str) -> Address:
        """The address a drone's socket is bound to (useful with port 0)."""
        host, port = self._links[drone_id].sock.getsockname()[:2]
        return (host, port)

    # --- receive -----------------------------------------------------------------------------
    def _receive_loop(self) -> None:
        selector = self._selector
        if selector is None:
            return
        while not self._stop.is_set():
            try:
                events = selector.select(timeout=0.1)
            except (OSError, ValueError):
                return
            for key, _mask in events:
                self._drain(key.data, key.fileobj)

    def _drain(self, drone_id: str, sock: Any) -> None:
        while True:
            try:
                data, sender = sock.recvfrom(2048)
            except (BlockingIOError, InterruptedError):
                return
            except OSError:
                self.counters["socket_errors"] += 1
                return
            try:
                self._on_datagram(drone_id, data, (sender[0], sender[1]))
            except Exception:  # one bad datagram must never take the drone down
                self.counters["handler_errors"] += 1
                log.exception("tello sim: failed on a datagram for %s", drone_id)

    def _on_datagram(self, drone_id: str, data: bytes, sender: Address) -> None:
        link = self._links[drone_id]
        self.counters["rx"] += 1
        command = parse_command(data)
        with self.lock:
            drone = link.drone
            if drone.faults.link_lost or self._lost(drone):
                self.counters["rx_dropped"] += 1
                return
            was_sdk = drone.sdk_mode
            reply = answer(drone, command)
            if drone.sdk_mode:
                link.client = sender
                if not was_sdk:
                    link.next_state_s = self.clock.now_s()
            delay = self._reply_delay(drone) if reply is not None else 0.0
        if reply is not None:
            self._reply(drone_id, reply, delay)

    def _lost(self, drone: TelloDrone) -> bool:
        rate = loss_rate(drone)
        return rate > 0 and bool(drone.rng.random() < rate)

    def _reply_delay(self, drone: TelloDrone) -> float:
        return reply_delay_s(drone)

    # --- send ----------------------------------------------------------------------------------
    def _reply(self, drone_id: str, text: str, delay_s: float) -> None:
        if delay_s > 0:
            with self.lock:
                due = max(self.clock.now_s() + delay_s, self._last_due.get(drone_id, 0.0))
                self._last_due[drone_id] = due
                heapq.heappush(self._delayed, (due, next(self._order), drone_id, text.encode("ascii")))
            return
        self._send_reply(drone_id, text.encode("ascii"))

    def _send_reply(self, drone_id: str, payload: bytes) -> None:
        link = self._links[drone_id]
        with self.lock:
            if link.client is None or link.drone.faults.link_lost or self._lost(link.drone):
                self.counters["tx_dropped"] += 1
                return
            client = link.client
        self._sendto(link, payload, client)
        self.counters["tx"] += 1

    def _sendto(self, link: _Link, payload: bytes, address: Address) -> None:
        try:
            link.sock.sendto(payload, address)
        except OSError:
            self.counters["socket_errors"] += 1

    # --- periodic: motion replies, delayed replies, state ---------------------------------------
    def _tick_loop(self) -> None:
        while self.clock.sleep(TICK_S, self._stop):
            try:
                self._tick()
            except Exception:
                self.counters["handler_errors"] += 1
                log.exception("tello sim: tick failed")

    def _tick(self) -> None:
        now = self.clock.now_s()
        finished: list[tuple[str, str, float]] = []
        states: list[tuple[_Link, bytes, Address]] = []
        due: list[tuple[str, bytes]] = []
        with self.lock:
            for drone_id, link in self._links.items():
                drone = link.drone
                finished.extend((drone_id, text, self._reply_delay(drone)) for text in drone.take_replies())
                if link.client is not None and drone.sdk_mode and now >= link.next_state_s:
                    # Catch up without bursting if the clock jumped far ahead.
                    link.next_state_s = max(link.next_state_s + self.state_period_s, now)
                    if drone.faults.link_lost or self._lost(drone):
                        self.counters["state_dropped"] += 1
                        continue
                    payload = format_state(drone_state(drone, sdk3=self.sdk3_state))
                    states.append((link, payload, (link.client[0], self.state_port)))
            while self._delayed and self._delayed[0][0] <= now:
                _due, _order, drone_id, payload = heapq.heappop(self._delayed)
                due.append((drone_id, payload))
        for drone_id, text, delay in finished:
            self._reply(drone_id, text, delay)
        for drone_id, payload in due:
            self._send_reply(drone_id, payload)
        for link, payload, address in states:
            self._sendto(link, payload, address)
            self.counters["state_tx"] += 1


def loss_rate(drone: TelloDrone) -> float:
    """Chance that one datagram to or from `drone` is lost now: the fault's and the link's channel's, independent."""
    fault, base = drone.faults.packet_loss_rate, drone.link_loss_rate()
    if base <= 0:
        return fault
    return 1.0 - (1.0 - fault) * (1.0 - base)


def reply_delay_s(drone: TelloDrone) -> float:
    """One reply's delay now: the fault's and the link's channel's."""
    return drone.faults.reply_delay_s + drone.link_reply_delay_s()
