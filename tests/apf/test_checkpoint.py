"""The mission checkpoint: snapshot and restore round-trip every field the mission decided, the resume
rule, and a guidance resumed from one carrying on (no takeoff, docked stays docked, the frozen set kept);
then the service's file: written each cycle, resumed by the next run, deleted when stale or over."""

from __future__ import annotations

import dataclasses
import itertools
import math
import threading
import uuid
from pathlib import Path

import msgspec
import numpy as np
import pytest

from schemas.mission import MissionEvent, PhaseChanged
from schemas.tello import Takeoff
from services.apf import checkpoint
from services.apf.checkpoint import ChaserSnapshot, CheckpointSettings
from services.apf.config import ApfConfig
from services.apf.guidance import Guidance
from services.apf.mission import ChaserProgress, MissionSettings
from services.apf.service import ApfService
from services.common.clock import ManualClock
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from tests.apf.scene import chaser_states, mockup_observation, status
from tests.apf.test_mission import FAR, PORT, Script, goes
from tests.waiting import wait_until

NOT_KEPT = {"path"}
"""ChaserProgress fields a checkpoint leaves out (module docstring of services/apf/checkpoint.py)."""


def mid_mission() -> Script:
    """d1 docked at port 0 and told where to land, d2 failed, d3 stuck long enough to orbit."""
    script = Script({**FAR, "d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    script.step(2)
    assert script.phase("d1") == "docked"
    script.guidance.chasers["d2"].fail(script.now, "drone error (error: motor stop)")
    progress = script.guidance.chasers["d3"]
    progress.stuck_anchor, progress.dt_doublings, progress.dt_s = np.array([0.5, -2.0, -1.0]), 2, 1.0
    progress.min_separation_m = 1.25
    script.guidance.mission.frozen_by = "d1"
    return script


def round_trip(script: Script, now_s: float) -> checkpoint.MissionSnapshot:
    g = script.guidance
    saved = checkpoint.snapshot(g.mission, g.settings, g.last_issued_id, lab="lab", instance="0", now_s=now_s)
    return checkpoint.decode(checkpoint.encode(saved))


def test_every_field_of_a_chaser_is_kept_but_its_path() -> None:
    # A field added to ChaserProgress fails here until the checkpoint keeps it (or says why not).
    progress_fields = {f.name for f in dataclasses.fields(ChaserProgress)}
    assert progress_fields - NOT_KEPT == set(ChaserSnapshot.__struct_fields__)


def test_snapshot_and_restore_round_trip_the_mission() -> None:
    script = mid_mission()
    g = script.guidance
    restored = checkpoint.restore(round_trip(script, script.now))
    mission = g.mission
    assert (restored.mission_id, restored.running, restored.started_s) == ("m1", True, 0.0)
    assert (restored.cycle_count, restored.frozen_by, restored.occupied) == (
        mission.cycle_count,
        "d1",
        mission.occupied,
    )
    assert list(restored.chasers) == list(mission.chasers)
    for cid, original in mission.chasers.items():
        back = restored.chasers[cid]
        for field in progress_fields_kept():
            want, got = getattr(original, field), getattr(back, field)
            if field == "pending_id":
                assert got is None, "nothing sent by the previous run is pending in the next"
            elif isinstance(want, np.ndarray):
                np.testing.assert_array_equal(got, want)
            else:
                assert got == want, f"{cid}.{field}: {got!r} != {want!r}"
        assert back.path == []
    assert restored.chasers["d1"].phase == "docked" and restored.chasers["d1"].docked_port == 0
    assert restored.chasers["d2"].phase == "failed" and "motor stop" in restored.chasers["d2"].reason
    assert math.isinf(restored.chasers["d1"].min_separation_m) or restored.chasers["d1"].min_separation_m > 0
    assert set(restored.drift) == set(restored.chasers)


def progress_fields_kept() -> list[str]:
    return [f.name for f in dataclasses.fields(ChaserProgress) if f.name not in NOT_KEPT]


def test_the_mission_settings_travel_with_it() -> None:
    script = Script(mission=MissionSettings(preset="newer", mission_timeout_s=99.0))
    assert round_trip(script, 1.0).settings == script.guidance.settings


def test_a_resumed_guidance_carries_on_without_a_takeoff() -> None:
    script = mid_mission()
    saved = round_trip(script, script.now)
    resumed = Guidance(saved.settings, itertools.count(10_000))
    resumed.resume(checkpoint.restore(saved), saved.last_issued_id)
    assert resumed.running and resumed.frozen_by == "d1" and resumed.mission_id == "m1"
    outputs = []
    now = script.now
    for _ in range(6):
        now += 0.25
        resumed.on_observation(mockup_observation(), now)
        resumed.on_chasers(chaser_states(script.positions), now)
        for cid in script.positions:
            resumed.on_status(status(cid), now)
        outputs.append(resumed.cycle(now))
    commands = [c for out in outputs for c in out.commands]
    assert not any(isinstance(c.action, Takeoff) for c in commands)
    assert all(c.command_id > saved.last_issued_id for c in commands)
    assert resumed.chasers["d1"].phase == "docked" and resumed.chasers["d2"].phase == "failed"
    assert "d3" in {cid for out in outputs for cid in goes(out)}, "the approaching chaser is guided again"


@pytest.mark.parametrize(
    ("change", "now_s", "why"),
    [
        ({}, 105.0, ""),
        ({}, 110.0, ""),
        ({}, 110.5, "10.5 s old, older than 10 s"),
        ({}, 99.0, "another clock"),
        ({"running": False}, 101.0, "was over"),
        ({"lab": "other"}, 101.0, "checkpoint of other/0"),
        ({"instance": "1"}, 101.0, "checkpoint of lab/1"),
        ({"version": 0}, 101.0, "checkpoint format 0"),
    ],
)
def test_only_a_young_checkpoint_of_a_running_mission_here_is_resumed(change: dict, now_s: float, why: str) -> None:
    saved = msgspec.structs.replace(round_trip(Script(), 100.0), **change)
    found = checkpoint.why_not_resume(saved, lab="lab", instance="0", now_s=now_s, resume_s=10.0)
    assert (why in found) if why else found == ""


def test_garbage_is_no_checkpoint() -> None:
    with pytest.raises(ValueError, match="not a mission checkpoint"):
        checkpoint.decode(b"\x93\x01\x02")


# ---- the service's file -------------------------------------------------------------------------


def run_service(config: ApfConfig, clock: ManualClock, body) -> None:
    """The APF in-process with its loop on a thread, `body(service, events)` while it runs; no signal stop."""
    with (
        ServiceContext.open("apf", config, clock=clock) as service_ctx,
        ServiceContext.open("tester", RuntimeConfig(lab=config.lab, instance="x")) as ctx,
    ):
        events: list[MissionEvent] = []
        ctx.bus.subscribe(ctx.keys.events(), lambda m, _k: events.append(m), schema=MissionEvent)
        service = ApfService(service_ctx)
        assert wait_until(lambda: service._events.zenoh_publisher.matching_status.matching), "no event listener"
        loop = threading.Thread(target=service.run, name="apf-loop", daemon=True)
        loop.start()
        try:
            body(service, events)
        finally:
            # As kill -9 would: the loop is left, no abort, the checkpoint stays.
            service.abort = lambda reason: None  # type: ignore[method-assign]
            service_ctx.stop.set()
            clock.advance(1.0)
            loop.join(timeout=10)


def test_the_next_run_resumes_the_checkpointed_mission(tmp_path: Path) -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    clock = ManualClock()
    settings = CheckpointSettings(dir=str(tmp_path), resume_s=10.0)
    config = ApfConfig(lab=lab, instance="t", plot_dir="", chaser_ids=["d1", "d2"], checkpoint=settings)
    path = tmp_path / f"apf-{lab}-t.checkpoint"

    def first(service: ApfService, _events: list) -> None:
        service.start("m7", ["d1", "d2"])
        assert path.exists(), "written at the start"
        for _ in range(8):
            clock.advance(0.25)
        with service.lock:
            service.guidance.chasers["d2"].fail(clock.now_s(), "drone error (error)")
        clock.advance(0.25)
        assert wait_until(lambda: checkpoint.decode(path.read_bytes()).chasers[1].phase == "failed")

    run_service(config, clock, first)
    killed_s = checkpoint.decode(path.read_bytes()).saved_s
    clock.set_ns(round((killed_s + 4.0) * 1e9))

    def second(service: ApfService, events: list) -> None:
        assert wait_until(lambda: service.guidance.running)
        assert service.guidance.mission_id == "m7" and service.guidance.chasers["d2"].phase == "failed"
        assert wait_until(lambda: len(events) >= 2)
        resumed = [e.event for e in events if isinstance(e.event, PhaseChanged)]
        assert {e.chaser_id for e in resumed} == {"d1", "d2"}
        assert all(e.reason.startswith("resumed: mission m7 from a checkpoint 4.") for e in resumed)
        assert service_health(service, "missions_resumed") == 1
        # Nothing is decided before every input has been heard again (t_stale after the resume).
        for _ in range(3):
            clock.advance(0.25)
        assert service_health(service, "commands") == 0 and service_health(service, "cycles") == 0
        clock.advance(0.5)
        assert wait_until(lambda: service_health(service, "cycles") > 0)

    run_service(config, clock, second)


def service_health(service: ApfService, counter: str) -> int:
    return service.ctx.health.snapshot()[2].get(counter, 0)


def test_a_stale_checkpoint_is_deleted_and_the_service_starts_clean(tmp_path: Path) -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    clock = ManualClock(start_ns=50 * 10**9)
    config = ApfConfig(lab=lab, instance="t", plot_dir="", checkpoint=CheckpointSettings(dir=str(tmp_path)))
    path = tmp_path / f"apf-{lab}-t.checkpoint"
    saved = round_trip(Script(), 30.0)
    path.write_bytes(checkpoint.encode(msgspec.structs.replace(saved, lab=lab, instance="t")))

    def body(service: ApfService, _events: list) -> None:
        assert wait_until(lambda: not path.exists())
        assert not service.guidance.running

    run_service(config, clock, body)


def test_a_mission_that_ends_removes_its_checkpoint(tmp_path: Path) -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    clock = ManualClock()
    config = ApfConfig(lab=lab, instance="t", plot_dir="", checkpoint=CheckpointSettings(dir=str(tmp_path)))
    path = tmp_path / f"apf-{lab}-t.checkpoint"

    def body(service: ApfService, _events: list) -> None:
        service.start("m8", ["d1"])
        assert path.exists()
        service.abort("operator")
        assert not path.exists()

    run_service(config, clock, body)
