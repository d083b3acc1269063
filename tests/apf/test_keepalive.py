"""A chaser guidance holds (the freeze, an inspection orbit whose field is too weak for a move) hears nothing
from guidance; a Tello that hears nothing for 15 s lands itself ("down on its own"). Guidance sends it a
`stop` after HELD_KEEPALIVE_S, and the gateway sends a `stop` at once even while a timed-out move keeps it
in quarantine, where its own keep-alive waits."""

from __future__ import annotations

from schemas.mission import Failed
from schemas.tello import Go, Stop, Takeoff
from services.apf.guidance import HELD_KEEPALIVE_S
from services.apf.integrate import CommandSettings
from services.apf.mission import MissionSettings
from tests.apf.scene import status
from tests.apf.test_mission import Script
from tests.tello.test_gateway_core import IP, cmd, ready_core, sends, stream

HELD = {"command": CommandSettings(deadband_m=1.0), "mission": MissionSettings(stuck_cycles=10000)}
"""Every move below 1 m is none and no streak of them is an inspection orbit: the field never moves the
chaser, which guidance holds where it is."""


def _stops(script: Script) -> list[float]:
    """When each `stop` guidance sent went out (the cycle's time)."""
    return [out_time for out_time, out in _timed(script) for c in out.commands if isinstance(c.action, Stop)]


def _timed(script: Script) -> list:
    return [(0.25 * (k + 1), out) for k, out in enumerate(script.outputs)]


def test_a_held_chaser_gets_a_stop_before_a_tello_lands_itself() -> None:
    script = Script({"d1": (2.0, 0.0, -0.5)}, **HELD)
    script.step(round(24.0 / 0.25))
    stops = _stops(script)
    assert stops == [HELD_KEEPALIVE_S, 2 * HELD_KEEPALIVE_S]
    assert all(later - earlier < 15.0 for earlier, later in zip([0.0, *stops], [*stops, 24.0], strict=True))
    assert script.events(Failed) == []


def test_a_guided_chaser_gets_no_stop() -> None:
    script = Script({"d1": (2.0, 0.0, -0.5)})
    script.step(round(24.0 / 0.25))
    assert sum(isinstance(c.action, Go) for c in script.all_commands) > 50
    assert _stops(script) == []


def test_a_stop_goes_while_the_gateway_reads_busy() -> None:
    # The gateway's status reads busy while a timed-out move keeps it in quarantine.
    script = Script({"d1": (2.0, 0.0, -0.5)}, **HELD)
    g = script.guidance
    for _ in range(round(HELD_KEEPALIVE_S / 0.25)):
        script.now += 0.25
        script.feed()
        g.on_status(status("d1", flying=True, busy=True), script.now)
        script.outputs.append(g.cycle(script.now))
    assert _stops(script) == [HELD_KEEPALIVE_S]


def test_the_gateway_sends_a_stop_through_a_quarantine_that_holds_its_keep_alive() -> None:
    core = ready_core()
    core.guidance_liveliness("marvin/x/alive/apf/0", True, 0.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.submit(cmd(2, Go(x_cm=20, y_cm=0, z_cm=0, speed_cmps=100)), 3.1)
    # Its `ok` is lost, and the state never reads at rest (a held drone rocking in a neighbour's wake).
    assert "battery?" not in sends(stream(core, 3.2, 3.2 + 15.0, h=80, vgx=1))
    assert core.links["d1"].quarantine_since_s is not None
    assert sends(core.submit(cmd(3, Stop()), 18.3)) == ["stop"]
    assert core.links["d1"].quarantine_since_s is None
