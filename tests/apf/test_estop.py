"""The APF under the e-stop: the running mission ends at once with its MissionSummary and no command (the
gateways refuse every command while e-stopped, and a landing must not fly after the release); a `start`
is refused until the release; the release resumes nothing."""

from __future__ import annotations

from schemas.mission import MissionControl, MissionEvent, MissionSummary
from schemas.system import EStop, EStopRelease
from schemas.tello import DroneCommand, Takeoff
from services.common.clock import ManualClock
from tests.apf.scene import header
from tests.apf.test_service import _shell, _WireBus


def _commands(bus: _WireBus) -> list[DroneCommand]:
    return [m for _k, m in bus.wire if isinstance(m, DroneCommand)]


def test_an_estop_ends_the_mission_with_a_summary_and_sends_no_command() -> None:
    bus, clock = _WireBus(), ManualClock()
    service = _shell(bus, clock)
    service.start("m1", ["d2"])
    assert [type(c.action) for c in _commands(bus)] == [Takeoff]
    before = len(bus.wire)
    clock.advance(0.5)
    service._on_estop(EStop(header=header(), engaged=True, sender="alice", reason="drill"), "")
    after = [m for _k, m in bus.wire[before:]]
    assert not service.guidance.running
    assert not [m for m in after if isinstance(m, DroneCommand)]
    summaries = [m for m in after if isinstance(m, MissionEvent) and isinstance(m.event, MissionSummary)]
    assert [s.mission_id for s in summaries] == ["m1"]
    clock.advance(1.0)
    service.cycle()  # nothing runs any more
    assert len(_commands(bus)) == 1


def test_no_mission_starts_while_estopped_and_the_release_resumes_nothing() -> None:
    bus, clock = _WireBus(), ManualClock()
    service = _shell(bus, clock)
    start = MissionControl(header=header(), mission_id="m2", command="start", chaser_ids=["d2"])
    service._on_estop(EStop(header=header(), engaged=True, sender="alice", reason="drill"), "")
    service._on_control(start, "")
    assert not service.guidance.running and service.ctx.health.count("starts_refused_estopped") == 1
    service._on_estop_release(EStopRelease(header=header(), sender="alice", reason="clear"), "")
    assert not service.guidance.running and _commands(bus) == []
    service._on_control(start, "")  # a new start after the release flies again
    assert service.guidance.running and [type(c.action) for c in _commands(bus)] == [Takeoff]
    service.abort("test over")
