"""The gateway against three simulated drones over real UDP on loopback, commands over real Zenoh."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from schemas.system import EStop
from schemas.tello import DroneCommand, Go, Land, Takeoff
from tests.tello.conftest import DRONES, Lab
from tests.waiting import wait_until

pytestmark = pytest.mark.integration

_ids = itertools.count(1)


def send(lab: Lab, drone_id: str, action: object) -> int:
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.command(drone_id), DroneCommand)
    command_id = next(_ids)
    publisher.put(DroneCommand(header=publisher.header(), drone_id=drone_id, command_id=command_id, action=action))
    return command_id


def take_off_all(lab: Lab) -> None:
    ids = [send(lab, d, Takeoff()) for d in DRONES]
    for command_id in ids:
        assert lab.wait_reply(command_id).outcome == "ok"


def height(lab: Lab, drone_id: str) -> float:
    with lab.lock:
        return lab.sim.drones[drone_id].height_m


def test_takeoff_then_busy_burst_flies_only_the_newest(lab: Lab) -> None:
    take_off_all(lab)
    assert all(0.7 < height(lab, d) < 0.9 for d in DRONES)
    start = lab.sim.drones["d1"].position_m
    first = send(lab, "d1", Go(x_cm=100, y_cm=0, z_cm=0, speed_cmps=50))
    burst = [send(lab, "d1", Go(x_cm=0, y_cm=50, z_cm=0, speed_cmps=50)) for _ in range(3)]
    newest = send(lab, "d1", Go(x_cm=0, y_cm=-40, z_cm=0, speed_cmps=100))
    assert lab.wait_reply(first).outcome == "ok"
    assert lab.wait_reply(newest).outcome == "ok"
    assert [lab.wait_reply(c).outcome for c in burst] == ["superseded"] * 3
    moved = lab.sim.drones["d1"].position_m - start
    np.testing.assert_allclose(moved, [1.0, -0.4, 0.0], atol=0.02)


def test_refused_commands_are_reported(lab: Lab) -> None:
    # On the floor the drone itself refuses a move; the gateway reports its words.
    reply = lab.wait_reply(send(lab, "d2", Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)))
    assert (reply.outcome, reply.detail) == ("error", "error motor stop")
    # A malformed command on the bus is dropped and counted; the gateway keeps serving.
    lab.ctx.session.put(lab.ctx.keys.command("d2"), b"\x81\xa3bad\xc0")
    assert lab.wait_reply(send(lab, "d2", Takeoff())).outcome == "ok"
    assert wait_until(lambda: lab.ctx.health.count("bad_messages") >= 1)


def test_battery_low_lands_and_refuses_takeoff(lab: Lab) -> None:
    take_off_all(lab)
    with lab.lock:
        lab.sim.drones["d3"].battery_pct = 12
    assert wait_until(lambda: not lab.sim.drones["d3"].flying, 15.0)
    assert wait_until(lambda: "battery 12 % below 15 %" in lab.statuses["d3"].last_error)
    reply = lab.wait_reply(send(lab, "d3", Takeoff()))
    assert reply.outcome == "rejected" and "battery" in reply.detail
    assert lab.sim.drones["d1"].flying and lab.sim.drones["d2"].flying


def test_estop_reaches_every_drone_at_once(lab: Lab) -> None:
    take_off_all(lab)
    start = lab.sim.drones["d1"].position_m
    long_move = send(lab, "d1", Go(x_cm=300, y_cm=0, z_cm=0, speed_cmps=20))
    assert wait_until(lambda: lab.sim.drones["d1"].mode == "moving")
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.estop(), EStop, block=True)
    publisher.put(EStop(header=publisher.header(), engaged=True, sender="test", reason="test"))
    assert wait_until(lambda: all(lab.sim.drones[d].mode in ("falling", "landed") for d in DRONES), 5.0)
    # The 15 s move was cut short (how soon is the gateway bench's to measure, not a test's).
    assert np.linalg.norm(lab.sim.drones["d1"].position_m - start) < 2.5
    assert lab.wait_reply(long_move).outcome == "dropped"
    assert lab.wait_reply(send(lab, "d2", Takeoff())).detail == "e-stop engaged"


def test_lost_link_is_reported_for_that_drone_only(lab: Lab) -> None:
    with lab.lock:
        lab.sim.drones["d2"].faults.link_lost = True
    assert wait_until(lambda: not lab.statuses["d2"].link_up, 10.0)
    assert "link lost" in lab.statuses["d2"].last_error
    assert lab.statuses["d1"].link_up and lab.statuses["d3"].link_up
    assert lab.wait_reply(send(lab, "d2", Takeoff())).outcome == "rejected"
    with lab.lock:
        lab.sim.drones["d2"].faults.link_lost = False
    assert wait_until(lambda: lab.statuses["d2"].link_up and lab.statuses["d2"].sdk_mode, 10.0)


@pytest.mark.parametrize("lab", [{"watchdog_s": 1.0}], indirect=True)
def test_watchdog_hovers_and_keepalive_stops_self_landing(lab: Lab) -> None:
    token = lab.ctx.session.liveliness().declare_token(lab.ctx.keys.alive("apf", "0"))
    take_off_all(lab)
    assert wait_until(lambda: lab.gateway.core.counters["watchdog_stops"] == 3, 5.0)
    # 20 simulated seconds of a live but silent guidance: the Tello would land itself after 15 s,
    # keep-alive prevents it.
    until = lab.clock.now_s() + 20.0
    assert wait_until(lambda: lab.clock.now_s() > until, 15.0)
    assert all(lab.sim.drones[d].flying and lab.sim.drones[d].auto_landings == 0 for d in DRONES)
    assert lab.gateway.core.counters["watchdog_stops"] == 3
    assert lab.gateway.core.counters["guidance_lost_landings"] == 0
    token.undeclare()


@pytest.mark.parametrize("lab", [{"watchdog_s": 1.0, "command_timeout_s": 6.0}], indirect=True)
def test_a_live_but_silent_guidance_keeps_no_drone_up(lab: Lab) -> None:
    # A hung APF holds its token and commands nothing: hover after watchdog_s, landed by the gateway at
    # command_timeout_s of silence, before the Tello would land itself.
    token = lab.ctx.session.liveliness().declare_token(lab.ctx.keys.alive("apf", "0"))
    assert wait_until(lambda: lab.gateway.core.guidance_seen)
    take_off_all(lab)
    last_command_s = max(lab.gateway.core.last_guidance_s.values())
    assert wait_until(lambda: lab.gateway.core.counters["watchdog_stops"] == 3, 5.0)
    assert wait_until(lambda: not any(lab.sim.drones[d].flying for d in DRONES), 15.0)
    landed_s = lab.clock.now_s()
    assert lab.gateway.core.counters["watchdog_landings"] == 3
    assert all(lab.sim.drones[d].auto_landings == 0 for d in DRONES)
    assert last_command_s + 6.0 <= landed_s < last_command_s + 6.0 + 8.0  # a Tello's land takes a few seconds
    token.undeclare()


def test_only_the_named_guidance_instance_counts_as_guidance(lab: Lab) -> None:
    others = [
        lab.ctx.session.liveliness().declare_token(lab.ctx.keys.alive("apf", "1")),
        lab.ctx.session.liveliness().declare_token(lab.ctx.keys.alive("rogue", "0")),
    ]
    named = lab.ctx.session.liveliness().declare_token(lab.ctx.keys.alive("apf", "0"))
    assert wait_until(lambda: lab.gateway.core.guidance_seen)
    assert lab.gateway.core.guidance_tokens == {lab.ctx.keys.alive("apf", "0")}
    for token in [named, *others]:
        token.undeclare()


@pytest.mark.parametrize("lab", [{"watchdog_s": 1.0, "orphan_land_s": 6.0}], indirect=True)
def test_drones_flying_with_no_guidance_at_all_are_landed(lab: Lab) -> None:
    # No guidance token was ever seen (the gateway restarted mid-flight while guidance was down too):
    # hovering is kept only for orphan_land_s of silence, then every drone is landed.
    take_off_all(lab)
    last_command_s = max(lab.gateway.core.last_guidance_s.values())
    assert wait_until(lambda: lab.clock.now_s() > last_command_s + 5.5, 10.0)
    assert all(lab.sim.drones[d].flying for d in DRONES)
    assert wait_until(lambda: not any(lab.sim.drones[d].flying for d in DRONES), 15.0)
    assert lab.gateway.core.counters["guidance_lost_landings"] == 3
    assert all(lab.sim.drones[d].auto_landings == 0 for d in DRONES)


@pytest.mark.parametrize("lab", [{"guidance_grace_s": 0.0}], indirect=True)
def test_guidance_gone_lands_every_drone(lab: Lab) -> None:
    take_off_all(lab)
    token = lab.ctx.session.liveliness().declare_token(lab.ctx.keys.alive("apf", "0"))
    assert wait_until(lambda: lab.gateway.core.guidance_seen)
    send(lab, "d1", Go(x_cm=200, y_cm=0, z_cm=0, speed_cmps=20))
    assert wait_until(lambda: lab.sim.drones["d1"].mode == "moving")
    token.undeclare()
    assert wait_until(lambda: not any(lab.sim.drones[d].flying for d in DRONES), 15.0)
    assert lab.gateway.core.counters["guidance_lost_landings"] == 3


@pytest.mark.parametrize("lab", [{"guidance_grace_s": 4.0}], indirect=True)
def test_guidance_gone_stops_the_move_and_lands_after_the_grace(lab: Lab) -> None:
    take_off_all(lab)
    token = lab.ctx.session.liveliness().declare_token(lab.ctx.keys.alive("apf", "0"))
    assert wait_until(lambda: lab.gateway.core.guidance_seen)
    send(lab, "d1", Go(x_cm=200, y_cm=0, z_cm=0, speed_cmps=20))
    assert wait_until(lambda: lab.sim.drones["d1"].mode == "moving")
    token.undeclare()
    assert wait_until(lambda: lab.gateway.core.guidance_lost_s is not None)
    lost_s = lab.gateway.core.guidance_lost_s
    assert wait_until(lambda: lab.sim.drones["d1"].mode != "moving", 5.0), "the move was not stopped"
    assert lab.clock.now_s() < lost_s + 4.0 and all(lab.sim.drones[d].flying for d in DRONES)
    assert wait_until(lambda: not any(lab.sim.drones[d].flying for d in DRONES), 20.0)
    assert lab.gateway.core.counters["guidance_lost_landings"] == 3


def test_land_answers_ok(lab: Lab) -> None:
    take_off_all(lab)
    assert lab.wait_reply(send(lab, "d1", Land())).outcome == "ok"
    assert not lab.sim.drones["d1"].flying


def test_datagrams_leave_under_the_lock_their_commands_were_decided_under(lab: Lab) -> None:
    # Sent after the lock, a `go` decided first could reach the drone after a `stop` decided next.
    locked_at_send: list[bool] = []
    original = lab.gateway._send

    def send_and_note(effect: object) -> None:
        locked_at_send.append(lab.gateway._lock.locked())
        original(effect)  # type: ignore[arg-type]

    lab.gateway._send = send_and_note  # type: ignore[method-assign]
    take_off_all(lab)  # bus commands, replies, keep-alives: every path that sends
    assert len(locked_at_send) >= len(DRONES) and all(locked_at_send)
