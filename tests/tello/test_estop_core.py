"""The e-stop's rules in the gateway's pure core, on simulated time, against the simulated Tello's flight model
(`sim.drone`, `sim.tello.sdk`): `emergency` repeated until the drone's own state shows it down, no keep-alive
and no handshake to an e-stopped drone (so its own 15 s auto-land backs the e-stop up), each drone's
standing as EStopAck says it, and only a release ending it."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from schemas.common import Header
from schemas.tello import DroneCommand, Takeoff
from services.tello_gateway.core import GatewayCore, SafetySettings
from services.tello_gateway.link import LinkSettings, Report, Send
from services.tello_gateway.sdk import format_state
from sim.drone import TelloDrone
from sim.tello.sdk import answer, drone_state, parse_command

HEADER = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, source="apf/0")
DT_S = 0.01
STATE_PERIOD_S = 0.1


@dataclass
class Loop:
    """One gateway core and its simulated drones, datagrams each way through a channel that loses
    `loss_to_drone` of those sent to the drones; `cut` drops everything both ways (the link gone)."""

    drones: dict[str, TelloDrone]
    core: GatewayCore
    loss_to_drone: float = 0.0
    cut: bool = False
    now_s: float = 0.0
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(3))
    heard: dict[str, list[tuple[float, str]]] = field(default_factory=dict)
    """Drone -> (time, text) of every datagram that reached it."""
    reports: list[Report] = field(default_factory=list)

    def ip(self, drone_id: str) -> str:
        return self.core.ip_of[drone_id]

    def deliver(self, effects: list) -> None:
        for effect in effects:
            if isinstance(effect, Report):
                self.reports.append(effect)
            elif isinstance(effect, Send) and not self.cut and self.rng.random() >= self.loss_to_drone:
                drone = self.drones[effect.drone_id]
                self.heard.setdefault(effect.drone_id, []).append((self.now_s, effect.text))
                reply = answer(drone, parse_command(effect.text.encode()))
                if reply is not None:
                    self.deliver(
                        self.core.on_reply(effect.drone_id, self.ip(effect.drone_id), reply.encode(), self.now_s)
                    )

    def run(self, seconds: float, until: object = None) -> float:
        """Advance `seconds` of simulated time (or until `until()` holds); the time it stopped."""
        end = self.now_s + seconds
        while self.now_s < end - 1e-9:
            self.now_s = round(self.now_s + DT_S, 6)
            for drone_id, drone in self.drones.items():
                drone.step(DT_S)
                for text in drone.take_replies():
                    if not self.cut:
                        self.deliver(self.core.on_reply(drone_id, self.ip(drone_id), text.encode(), self.now_s))
                if drone.sdk_mode and not self.cut and round(self.now_s / DT_S) % round(STATE_PERIOD_S / DT_S) == 0:
                    self.core.on_state(self.ip(drone_id), format_state(drone_state(drone)), self.now_s)
            self.deliver(self.core.tick(self.now_s))
            if until is not None and until():  # type: ignore[operator]
                break
        return self.now_s

    def submit(self, drone_id: str, command_id: int, action: object) -> None:
        command = DroneCommand(header=HEADER, drone_id=drone_id, command_id=command_id, action=action)
        self.deliver(self.core.submit(command, self.now_s))

    def estop(self, engaged: bool = True) -> None:
        self.deliver(self.core.estop(engaged, "drill", self.now_s))

    def sent_since(self, drone_id: str, since_s: float) -> list[str]:
        return [text for at, text in self.heard.get(drone_id, []) if at >= since_s]


def flying_lab(count: int = 3, **safety: float) -> Loop:
    """`count` simulated Tellos taken off through the core, hovering with the keep-alive going."""
    ips = {f"d{i + 1}": f"10.0.0.{i + 2}" for i in range(count)}
    drones = {
        d: TelloDrone(d, (0.0, float(i), -1.0), np.random.default_rng(i), floor_z_m=-1.0) for i, d in enumerate(ips)
    }
    core = GatewayCore(
        ips,
        LinkSettings(),
        SafetySettings(**{"watchdog_s": 0.0, "command_timeout_s": 0.0, "orphan_land_s": 0.0, **safety}),
    )
    loop = Loop(drones, core)
    loop.run(0.5)  # handshakes
    for k, drone_id in enumerate(ips):
        loop.submit(drone_id, k + 1, Takeoff())
    loop.run(10.0)
    assert all(d.mode == "hovering" for d in drones.values()), {d: x.mode for d, x in drones.items()}
    return loop


def down(loop: Loop) -> dict[str, str]:
    return {d: standing for d, (standing, _why) in loop.core.estop_standing(loop.now_s).items()}


def test_hovering_drones_stay_up_on_the_keepalive_and_never_land_themselves() -> None:
    loop = flying_lab()
    loop.run(60.0)
    assert all(d.mode == "hovering" and d.auto_landings == 0 for d in loop.drones.values())


def test_with_half_the_emergencies_lost_every_drone_is_confirmed_down_within_2_s() -> None:
    """Over 20 e-stops with 50 % of the datagrams to the drones lost, each drone is down and confirmed
    so by its own state within 2 s: the gateway repeats `emergency` until then, and not after."""
    worst_s = 0.0
    for seed in range(20):
        loop = flying_lab()
        loop.rng = np.random.default_rng(seed)
        loop.loss_to_drone = 0.5
        engaged_at = loop.now_s
        loop.estop()
        done_at = loop.run(5.0, until=lambda: set(down(loop).values()) == {"confirmed down"})  # noqa: B023
        assert set(down(loop).values()) == {"confirmed down"}, loop.core.estop_standing(loop.now_s)
        assert all(d.mode == "landed" for d in loop.drones.values())
        worst_s = max(worst_s, done_at - engaged_at)
        confirmed_at = loop.now_s
        loop.run(30.0)
        for drone_id in loop.drones:
            # Nothing at all once confirmed: no more emergencies, no keep-alive, no handshake.
            assert loop.sent_since(drone_id, confirmed_at + DT_S) == []
    assert worst_s <= 2.0, worst_s


def test_emergency_is_repeated_every_estop_repeat_s_while_the_state_shows_the_drone_airborne() -> None:
    loop = flying_lab(count=1)
    loop.loss_to_drone = 1.0  # nothing reaches it; its state still comes back
    start = loop.now_s
    loop.estop()
    loop.run(1.0)
    link = loop.core.links["d1"]
    assert link.emergencies_sent in (10, 11)  # at once, then every estop_repeat_s (0.1 s) on 10 ms ticks
    standing, why = loop.core.estop_standing(loop.now_s)["d1"]
    assert standing == "unconfirmed" and "still airborne after 1.0 s" in why, why
    assert loop.drones["d1"].mode == "hovering" and loop.now_s - start == 1.0


def test_with_the_link_gone_the_drone_lands_itself_within_16_s_and_stays_unconfirmed_until_heard() -> None:
    loop = flying_lab(count=2)
    loop.run(4.9)  # the last keep-alive was heard up to 5 s before the cut
    loop.cut = True
    cut_at = loop.now_s
    loop.estop()
    landed_at = loop.run(20.0, until=lambda: loop.drones["d1"].mode == "landed" == loop.drones["d2"].mode)
    assert landed_at - cut_at <= 16.0, landed_at - cut_at
    assert all(d.auto_landings == 1 for d in loop.drones.values())
    standing, why = loop.core.estop_standing(loop.now_s)["d1"]
    assert standing == "unconfirmed" and why.startswith("link down: no state for"), why
    loop.cut = False  # the link comes back: the state, now on the floor, confirms it
    loop.run(0.5)
    assert set(down(loop).values()) == {"confirmed down"}


def test_an_estopped_drone_gets_no_keepalive_no_handshake_and_no_command_until_released() -> None:
    loop = flying_lab(count=1)
    loop.cut = True  # its link gone, the gateway would otherwise hand-shake every second
    loop.estop()
    loop.run(10.0)
    loop.cut = False
    since = loop.now_s
    loop.run(10.0)
    assert set(loop.sent_since("d1", since)) <= {"emergency"}
    loop.submit("d1", 9, Takeoff())
    assert [(r.command_id, r.outcome, r.detail) for r in loop.reports[-1:]] == [(9, "rejected", "e-stop engaged")]
    loop.estop(engaged=False)
    released_at = loop.now_s
    loop.run(7.0)
    assert "battery?" in loop.sent_since("d1", released_at)  # keep-alive again
    loop.submit("d1", 10, Takeoff())
    loop.run(10.0)
    assert loop.reports[-1].command_id == 10 and loop.reports[-1].outcome == "ok"
    assert loop.drones["d1"].mode == "hovering"


def test_a_drone_on_the_floor_is_confirmed_down_by_its_first_state_after_the_estop() -> None:
    ips = {"d1": "10.0.0.2"}
    drones = {"d1": TelloDrone("d1", (0.0, 0.0, -1.0), np.random.default_rng(0), floor_z_m=-1.0)}
    loop = Loop(drones, GatewayCore(ips, LinkSettings(), SafetySettings(watchdog_s=0.0)))
    loop.run(1.0)
    loop.estop()
    assert down(loop) == {"d1": "unconfirmed"}  # no state heard since the e-stop yet
    loop.run(0.11)
    assert down(loop) == {"d1": "confirmed down"}


def test_a_drone_never_heard_is_unconfirmed_link_down() -> None:
    core = GatewayCore({"d1": "10.0.0.2"}, LinkSettings(), SafetySettings())
    core.tick(0.0)
    core.estop(True, "drill", 0.5)
    standing, why = core.estop_standing(5.0)["d1"]
    assert standing == "unconfirmed" and why.startswith("link down: never heard from"), why


def test_a_command_for_a_drone_it_does_not_own_gets_no_answer_from_this_gateway() -> None:
    core = GatewayCore({"d1": "10.0.0.2"}, LinkSettings(), SafetySettings())
    command = DroneCommand(header=HEADER, drone_id="d9", command_id=1, action=Takeoff())
    assert core.submit(command, 0.0) == []
    assert core.counters["unknown_drones"] == 1


def test_a_takeoff_in_flight_at_the_estop_is_not_confirmed_down_by_the_floor_it_lifts_off() -> None:
    """The takeoff reached the drone, the e-stop's first `emergency` did not: its state reads the floor while
    its motors spin up, and then it climbs. Only a floor seen NOT_STARTED_S after the takeoff confirms it."""
    ips = {"d1": "10.0.0.2"}
    drones = {"d1": TelloDrone("d1", (0.0, 0.0, -1.0), np.random.default_rng(0), floor_z_m=-1.0)}
    loop = Loop(drones, GatewayCore(ips, LinkSettings(), SafetySettings(watchdog_s=0.0, orphan_land_s=0.0)))
    loop.run(1.0)
    loop.submit("d1", 1, Takeoff())
    takeoff_at = loop.now_s
    loop.loss_to_drone = 1.0  # from here on nothing reaches it: the takeoff did, the emergencies do not
    loop.estop()
    loop.run(0.3)
    assert down(loop) == {"d1": "unconfirmed"} and drones["d1"].flying
    loop.run(2.0)
    assert down(loop) == {"d1": "unconfirmed"}
    loop.loss_to_drone = 0.0
    done_at = loop.run(5.0, until=lambda: down(loop) == {"d1": "confirmed down"})
    assert down(loop) == {"d1": "confirmed down"} and drones["d1"].mode == "landed"
    assert done_at - takeoff_at >= 3.0
