"""A timed-out Go is a drone error only when the mocap shows the drone did not fly it: on a lossy link the
`ok` of a move flown is lost now and then, and that is the radio's fault, not the drone's."""

from __future__ import annotations

from schemas.mission import Failed
from tests.apf.scene import flown_apf_m
from tests.apf.test_mission import Script, goes

START = (1.5, 0.0, -0.5)


def _two_timeouts(flies: bool) -> Script:
    """Two Gos in a row, each answered `timeout` after the gateway's wait; the drone flies them or not."""
    script = Script({"d1": START})
    for _ in range(2):
        out = script.step(reply=False)
        go = goes(out)["d1"]
        if flies:
            script.positions["d1"] = script.positions["d1"] + flown_apf_m(0.0, go)
        script.step(reply=False)  # the mocap sees where it is before the gateway gives up on the `ok`
        script.reply(out, "timeout", "no reply within 5.2 s")
    script.step()
    return script


def test_a_go_the_mocap_shows_flown_is_no_drone_error() -> None:
    script = _two_timeouts(flies=True)
    assert script.events(Failed) == []
    assert script.guidance.chasers["d1"].command_errors == 0
    assert script.guidance.timeouts_flown == 2


def test_a_go_the_drone_did_not_fly_is_a_drone_error() -> None:
    script = _two_timeouts(flies=False)
    assert script.events(Failed) == [Failed(chaser_id="d1", reason="drone error (timeout: no reply within 5.2 s)")]
    assert script.guidance.timeouts_flown == 0


def test_a_move_against_the_go_is_not_it_flown() -> None:
    # Pushed as far the other way (downwash, a drift): the drone did not fly this Go.
    script = Script({"d1": START})
    out = script.step(reply=False)
    go = goes(out)["d1"]
    script.positions["d1"] = script.positions["d1"] - flown_apf_m(0.0, go)
    script.step(reply=False)
    script.reply(out, "timeout", "no reply")
    assert script.guidance.chasers["d1"].command_errors == 1
