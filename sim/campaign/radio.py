"""The Monte Carlo's radio: the Tello gateway's own pure core talking to the simulated Tellos' own SDK side,
with the lab link's losses and delays, and no sockets.

What crosses it is what crosses the campaign's UDP: the gateway core's datagrams (`Send`) reach the drone's
SDK handler (`sim.tello.sdk.answer`) unless lost, its answers and the `ok`s of finished motions come back
after the link's delay unless lost, and the state string streams at the Tello's 10 Hz. The gateway's rules
(one command in flight, timeouts, retries of safe commands, quarantine, strays, keep-alive, watchdog) are
therefore the gateway's, not a copy of them; what guidance hears is the gateway's CommandReply and
DroneStatus. The losses and delays are `sim.tello.simulator`'s (`loss_rate`, `reply_delay_s`): the same
two-state channel per drone, moved on with the drone's simulated time, as the campaign's UDP link.
"""

from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass, field

from schemas.common import Header
from schemas.tello import CommandReply, DroneCommand, DroneStatus
from services.tello_gateway.config import GatewayConfig
from services.tello_gateway.core import GatewayCore
from services.tello_gateway.link import Report, Send
from services.tello_gateway.sdk import format_state
from sim.drone import TelloDrone
from sim.tello.sdk import answer, drone_state, parse_command
from sim.tello.simulator import loss_rate, reply_delay_s

STATE_PERIOD_S = 0.1
"""The Tello streams its state at 10 Hz."""
GUIDANCE_TOKEN = "marvin/mc/alive/apf/0"


def _header(now_s: float, source: str) -> Header:
    stamp = int(now_s * 1e9)
    return Header(stamp_mono_ns=stamp, stamp_wall_ns=stamp, seq=0, frame_id="drone", source=source)


@dataclass
class Radio:
    """Advance with `step(now_s)` after every world step; `submit` guidance's commands; read its inbox."""

    drones: dict[str, TelloDrone]
    config: GatewayConfig = field(default_factory=GatewayConfig)
    status_period_s: float = 0.1

    def __post_init__(self) -> None:
        self.ips = {drone_id: f"10.0.0.{k + 2}" for k, drone_id in enumerate(self.drones)}
        self.core = GatewayCore(self.ips, self.config.link, self.config.safety)
        self.core.guidance_liveliness(GUIDANCE_TOKEN, True, 0.0)
        self._in_air: list[tuple[float, int, str, bytes]] = []
        self._order = itertools.count()
        self._last_due: dict[str, float] = {}
        self._next_state_s = dict.fromkeys(self.drones, 0.0)
        self._next_status_s = 0.0
        self.replies: list[CommandReply] = []
        """CommandReplies since the last `take_replies`, oldest first."""
        self.statuses: list[DroneStatus] = []
        """DroneStatuses since the last `take_statuses`."""
        self.counters = {"lost_to_drone": 0, "lost_from_drone": 0}

    def submit(self, command: DroneCommand, now_s: float) -> None:
        self._apply(self.core.submit(command, now_s), now_s)

    def step(self, now_s: float) -> None:
        while self._in_air and self._in_air[0][0] <= now_s:
            _due, _order, drone_id, payload = heapq.heappop(self._in_air)
            self._apply(self.core.on_reply(drone_id, self.ips[drone_id], payload, now_s), now_s)
        for drone_id, drone in self.drones.items():
            for text in drone.take_replies():
                self._answer(drone_id, text, now_s)
            if drone.sdk_mode and now_s >= self._next_state_s[drone_id]:
                self._next_state_s[drone_id] = max(self._next_state_s[drone_id] + STATE_PERIOD_S, now_s)
                if not drone.faults.link_lost and not self._lost(drone):
                    self.core.on_state(self.ips[drone_id], format_state(drone_state(drone)), now_s)
                else:
                    self.counters["lost_from_drone"] += 1
        self._apply(self.core.tick(now_s), now_s)
        if now_s >= self._next_status_s:
            self._next_status_s = max(self._next_status_s + self.status_period_s, now_s)
            for drone_id in self.drones:
                fields = self.core.status_fields(drone_id)
                self.statuses.append(DroneStatus(header=_header(now_s, "tello_gateway/mc"), **fields))  # type: ignore[arg-type]

    def take_replies(self) -> list[CommandReply]:
        replies, self.replies = self.replies, []
        return replies

    def take_statuses(self) -> list[DroneStatus]:
        statuses, self.statuses = self.statuses, []
        return statuses

    def _apply(self, effects: list, now_s: float) -> None:
        for effect in effects:
            if isinstance(effect, Send):
                self._to_drone(effect.drone_id, effect.text, now_s)
            elif isinstance(effect, Report):
                self.replies.append(effect.reply(_header(now_s, "tello_gateway/mc")))

    def _to_drone(self, drone_id: str, text: str, now_s: float) -> None:
        drone = self.drones[drone_id]
        if drone.faults.link_lost or self._lost(drone):
            self.counters["lost_to_drone"] += 1
            return
        reply = answer(drone, parse_command(text.encode("ascii")))
        if reply is not None:
            self._answer(drone_id, reply, now_s)

    def _answer(self, drone_id: str, text: str, now_s: float) -> None:
        drone = self.drones[drone_id]
        delay_s = reply_delay_s(drone)
        # A drone's replies leave in order: a late one holds back those behind it.
        due = max(now_s + delay_s, self._last_due.get(drone_id, 0.0))
        self._last_due[drone_id] = due
        if drone.faults.link_lost or self._lost(drone):
            self.counters["lost_from_drone"] += 1
            return
        heapq.heappush(self._in_air, (due, next(self._order), drone_id, text.encode("ascii")))

    @staticmethod
    def _lost(drone: TelloDrone) -> bool:
        rate = loss_rate(drone)
        return rate > 0 and bool(drone.rng.random() < rate)
