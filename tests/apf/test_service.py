"""marvin-apf over real Zenoh: inputs in, commands, events, guidance records and the plot out.

The service runs in-process (ServiceContext on a ManualClock, unique lab); a second context plays the
vision service, the tracker bridge, the gateway and the orchestrator.
"""

from __future__ import annotations

import threading
import time
import uuid
from collections.abc import Callable
from pathlib import Path

import pytest

from schemas.common import Header
from schemas.mission import (
    Docked,
    Frozen,
    GuidanceRecord,
    MissionControl,
    MissionEvent,
    MissionSummary,
    TargetMotion,
)
from schemas.system import ServiceHealth
from schemas.tello import CommandReply, DroneCommand, DroneStatus, Go, Land, Takeoff, go_refusal
from schemas.tracker import ChaserStates
from schemas.vision import TargetObservation
from services.apf.config import ApfConfig
from services.apf.service import ApfService
from services.common.clock import ManualClock
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from tests.apf.scene import chaser_states, mockup_observation, status
from tests.waiting import wait_until

pytestmark = pytest.mark.integration

WAIT_S = 20.0


def wait_for(condition: Callable[[], bool], what: str) -> None:
    deadline = time.monotonic() + WAIT_S
    while not condition():
        if time.monotonic() > deadline:
            pytest.fail(f"gave up waiting for {what}")
        time.sleep(0.01)


class Recorder:
    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.commands: list[DroneCommand] = []
        self.events: list[MissionEvent] = []
        self.records: list[GuidanceRecord] = []
        self.motions: list[TargetMotion] = []
        self.health = 0

    def on(self, message: object, _key: str) -> None:
        with self.lock:
            if isinstance(message, DroneCommand):
                self.commands.append(message)
            elif isinstance(message, MissionEvent):
                self.events.append(message)
            elif isinstance(message, GuidanceRecord):
                self.records.append(message)
            elif isinstance(message, TargetMotion):
                self.motions.append(message)
            elif isinstance(message, ServiceHealth):
                self.health += 1

    def actions(self, kind: type) -> list[DroneCommand]:
        with self.lock:
            return [c for c in self.commands if isinstance(c.action, kind)]

    def event(self, kind: type) -> list:
        with self.lock:
            return [e.event for e in self.events if isinstance(e.event, kind)]


def test_service_turns_inputs_into_commands_events_records_and_a_plot(tmp_path: Path) -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    clock = ManualClock()
    config = ApfConfig(lab=lab, instance="t", plot_dir=str(tmp_path), chaser_ids=["d1", "d2"], health_period_s=0.2)
    near_port = {"d1": (0.6, 0.0, 0.0), "d2": (-1.8, 0.4, -0.5)}
    with (
        ServiceContext.open("apf", config, clock=clock) as service_ctx,
        ServiceContext.open("tester", RuntimeConfig(lab=lab, instance="x")) as ctx,
    ):
        service = ApfService(service_ctx)
        loop = threading.Thread(target=service.run, name="apf-loop")
        loop.start()
        try:
            seen = Recorder()
            keys = ctx.keys
            for key in (
                keys.command("*"),
                keys.events(),
                keys.guidance(),
                keys.target_motion(),
                keys.health("apf", "t"),
            ):
                ctx.bus.subscribe(key, seen.on)
            pubs = {
                "obs": ctx.bus.publisher(keys.observation("cam0"), TargetObservation),
                "chasers": ctx.bus.publisher(keys.chasers(), ChaserStates),
                "control": ctx.bus.publisher(keys.mission_control(), MissionControl),
                "d1": ctx.bus.publisher(keys.status("d1"), DroneStatus),
                "d2": ctx.bus.publisher(keys.status("d2"), DroneStatus),
                "reply:d1": ctx.bus.publisher(keys.reply("d1"), CommandReply),
                "reply:d2": ctx.bus.publisher(keys.reply("d2"), CommandReply),
            }

            def feed(flying: bool = True) -> None:
                pubs["obs"].put(mockup_observation())
                pubs["chasers"].put(chaser_states(near_port))
                for cid in ("d1", "d2"):
                    pubs[cid].put(status(cid, flying=flying))

            def fed() -> bool:
                with service.lock:
                    g = service.guidance
                    return {"d1", "d2"} <= set(g.statuses) and bool(g.tracks) and bool(g.observations)

            # Discovery both ways: the service hears our statuses, we hear its health.
            wait_for(lambda: (feed(flying=False), fed())[1] and seen.health > 0, "Zenoh discovery")
            pubs["control"].put(MissionControl(header=pubs["control"].header(), mission_id="m1", command="start"))
            wait_for(lambda: len(seen.actions(Takeoff)) == 2, "two takeoffs")
            assert sorted(c.drone_id for c in seen.actions(Takeoff)) == ["d1", "d2"]
            for command in seen.actions(Takeoff):
                pubs[f"reply:{command.drone_id}"].put(
                    CommandReply(
                        header=pubs[f"reply:{command.drone_id}"].header(),
                        drone_id=command.drone_id,
                        command_id=command.command_id,
                        outcome="ok",
                    )
                )
            with service.lock:
                service.guidance.statuses.clear()
            feed()
            wait_for(lambda: fed() and all(p.pending_id is None for p in service.guidance.chasers.values()), "inputs")

            clock.advance(0.25)  # cycle 1: d1 is within r_dock of the +x port -> docking, d2 frozen
            wait_for(lambda: len(seen.records) >= 1, "a guidance record")
            wait_for(lambda: bool(seen.event(Frozen)), "the freeze event")
            assert seen.event(Frozen)[0] == Frozen(by="d1", chaser_ids=["d2"])
            assert not seen.actions(Go)
            record = seen.records[0]
            assert record.mission_id == "m1" and len(record.ports_m) == 2
            # The motion estimate's first frame: published with the cycle, not yet valid (one frame).
            wait_for(lambda: len(seen.motions) >= 1, "a target motion")
            motion = seen.motions[0]
            assert not motion.valid and motion.cameras == ["cam0"] and motion.header.frame_id == "apf"
            assert {c.chaser_id: c.phase for c in record.chasers} == {"d1": "docking", "d2": "frozen"}

            feed()
            fed_at_s = clock.now_s()
            # Wait for this feed to arrive: the ages below count from it, not from the feed before.
            wait_for(lambda: service.guidance.observations["cam0"][1] == fed_at_s, "the second feed")
            wait_for(lambda: service.guidance.tracks["d2"].received_s == fed_at_s, "the second feed's mocap")
            clock.advance(0.25)  # cycle 2: docked -> d1 flies out of the target's way to land; d2 moves again
            wait_for(lambda: bool(seen.event(Docked)) and len(seen.actions(Go)) == 2, "docked and two goes")
            assert not seen.actions(Land)
            goes = {c.drone_id: c.action for c in seen.actions(Go)}
            assert goes["d1"].x_cm > 0 and goes["d1"].y_cm == goes["d1"].z_cm == 0, "out along the port's +x"
            for go in goes.values():
                assert go_refusal(go.x_cm, go.y_cm, go.z_cm, go.speed_cmps) is None
            # A move says how old its inputs were: fed one cycle (0.25 s) before it; a takeoff none.
            for command in seen.actions(Go):
                assert command.observation_age_s == pytest.approx(0.25) and command.mocap_age_s == pytest.approx(0.25)
            assert all(c.observation_age_s is None and c.mocap_age_s is None for c in seen.actions(Takeoff))

            pubs["control"].put(MissionControl(header=pubs["control"].header(), mission_id="m1", command="abort"))
            wait_for(lambda: bool(seen.event(MissionSummary)), "the summary")
            summary = seen.event(MissionSummary)[0]
            assert {c.chaser_id: c.outcome for c in summary.chasers} == {"d1": "docked", "d2": "unfinished"}
            # Commands and events are different keys: their order of arrival is not guaranteed.
            wait_for(lambda: len(seen.actions(Land)) >= 2, "the abort's landings")
            assert sorted(c.drone_id for c in seen.actions(Land)) == ["d1", "d2"]
            wait_for(lambda: (tmp_path / "m1.png").exists(), "the Figure 9 plot")
            assert (tmp_path / "m1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
            ids = [c.command_id for c in seen.commands]
            assert ids == sorted(set(ids)), "command ids are unique and increasing"
        finally:
            service_ctx.stop.set()
            loop.join(timeout=10)
    assert not loop.is_alive()


def test_a_mission_start_naming_a_chaser_id_that_is_no_key_chunk_is_refused_and_counted() -> None:
    config = ApfConfig(lab=f"t{uuid.uuid4().hex[:8]}", instance="t", chaser_ids=["d1"])
    with ServiceContext.open("apf", config, clock=ManualClock()) as ctx:
        service = ApfService(ctx)
        header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, source="operator/0")
        service._on_control(MissionControl(header=header, mission_id="m1", command="start", chaser_ids=["*"]), "")
        assert ctx.health.count("bad_control") == 1 and not service.guidance.running
        service._on_control(MissionControl(header=header, mission_id="m2", command="start", chaser_ids=["d1"]), "")
        assert service.guidance.running and service.guidance.mission_id == "m2"
        service.abort("test over")


class _WireBus:
    """The Bus interface the service shell uses, keeping every put in order (as a gateway receives them)."""

    def __init__(self) -> None:
        self.wire: list[tuple[str, object]] = []
        self.landed = threading.Event()

    def publisher(self, key: str, _schema: type, **_kwargs: object) -> object:
        bus = self

        class Publisher:
            def header(self, frame_id: str = "") -> Header:
                return Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, frame_id=frame_id, source="apf/t")

            def put(self, message: object) -> None:
                bus.wire.append((key, message))
                if isinstance(getattr(message, "action", None), Land):
                    bus.landed.set()

        return Publisher()

    def subscribe(self, *_args: object, **_kwargs: object) -> None:
        return None


def _shell(bus: _WireBus, clock: ManualClock) -> ApfService:
    from schemas.keys import Keys
    from services.common.health import Health

    ctx = type(
        "Ctx",
        (),
        {
            "config": ApfConfig(lab="x", instance="t", chaser_ids=["d2"], plot_dir=""),
            "clock": clock,
            "stop": threading.Event(),
            "bus": bus,
            "keys": Keys("x"),
            "health": Health(),
            "log": __import__("logging").getLogger("apf-test"),
        },
    )()
    return ApfService(ctx)  # type: ignore[arg-type]


def test_an_abort_decided_while_a_cycle_publishes_lands_after_that_cycle_s_go() -> None:
    import numpy as np

    from tests.apf.scene import header

    bus, clock = _WireBus(), ManualClock()
    service = _shell(bus, clock)
    service.start("m1", ["d2"])
    takeoff = next(m for _k, m in bus.wire if isinstance(getattr(m, "action", None), Takeoff))
    reply = CommandReply(header=header(), drone_id="d2", command_id=takeoff.command_id, outcome="ok")
    service._on_reply(reply, service.ctx.keys.reply("d2"))
    service._on_observation(mockup_observation(), "")
    service._on_chasers(chaser_states({"d2": np.array([-1.8, 0.4, -0.5])}), "")
    service._on_status(status("d2"), service.ctx.keys.status("d2"))
    publish = service._publish
    abort = threading.Thread(
        target=service._on_control, args=(MissionControl(header=header(), mission_id="m1", command="abort"), "")
    )

    def publish_with_an_abort_meanwhile(out, mission_id, *ages):  # type: ignore[no-untyped-def]
        if out.cycle and not abort.is_alive() and not bus.landed.is_set():
            abort.start()
            bus.landed.wait(1.0)  # an abort free to publish now would land d2 here, before the go
        publish(out, mission_id, *ages)

    service._publish = publish_with_an_abort_meanwhile  # type: ignore[method-assign]
    clock.advance(0.25)
    service.cycle()
    abort.join(5.0)
    actions = [type(m.action).__name__ for _k, m in bus.wire if hasattr(m, "action")]
    assert actions == ["Takeoff", "Go", "Land"]


def test_a_cycle_loop_woken_late_skips_the_missed_cycles_instead_of_running_two_at_one_reading() -> None:
    bus, clock = _WireBus(), ManualClock(start_ns=710_000_000)  # not a binary fraction: rounding shows
    service = _shell(bus, clock)
    readings: list[float] = []
    service.cycle = lambda: readings.append(clock.now_s())  # type: ignore[method-assign]
    loop = threading.Thread(target=service.run)
    loop.start()
    try:
        for step, count in ((0.5, 1), (0.25, 2), (1.0, 3), (0.25, 4)):
            assert wait_until(lambda: bool(clock._deadlines), 5.0)  # the loop sleeps on the clock
            clock.advance(step)
            assert wait_until(lambda count=count: len(readings) >= count, 5.0)
    finally:
        service.ctx.stop.set()
        loop.join(5.0)
    assert [round(r - 0.71, 9) for r in readings[:4]] == [0.5, 0.75, 1.75, 2.0]


def test_a_status_or_reply_on_another_drone_s_key_is_dropped_and_counted() -> None:
    from tests.apf.scene import header

    service = _shell(_WireBus(), ManualClock())
    service._on_status(status("d3"), "marvin/x/tello/d1/status")
    reply = CommandReply(header=header(), drone_id="d3", command_id=1, outcome="ok")
    service._on_reply(reply, "marvin/x/tello/d1/reply")
    assert "d3" not in service.guidance.statuses and service.ctx.health.count("drone_key_mismatch") == 2
    service._on_status(status("d3"), "marvin/x/tello/d3/status")
    assert "d3" in service.guidance.statuses
