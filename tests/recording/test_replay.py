"""Replay: a recording back onto a bus at its pace and on its clock; and guidance re-run on a recorded
simulated run takes the decisions the lab's APF took."""

from __future__ import annotations

import itertools
import threading
import time
import uuid
from pathlib import Path

import pytest

from schemas import (
    ChaserStates,
    ClockTick,
    CommandReply,
    DroneCommand,
    DroneStatus,
    GuidanceRecord,
    Header,
    MissionControl,
    TargetObservation,
)
from schemas.keys import Keys
from schemas.registry import encode
from services.apf.config import ApfConfig, guidance_settings
from services.apf.guidance import Guidance
from services.common.clock import BusClock, ManualClock
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from services.record import Recording
from services.replay import Recorded, Replayer, read_recording, with_clock, without_clock
from tests.waiting import wait_until


def _status(seq: int) -> DroneStatus:
    header = Header(stamp_mono_ns=seq, stamp_wall_ns=seq, seq=seq, source="tello_gateway/0")
    return DroneStatus(header=header, drone_id="d1", link_up=True)


def _tick(sim_ns: int) -> ClockTick:
    header = Header(stamp_mono_ns=sim_ns, stamp_wall_ns=1, seq=0, source="sim/lab")
    return ClockTick(header=header, sim_time_ns=sim_ns, rate=2.0)


def test_pace_lab_and_clock(tmp_path: Path) -> None:
    recording = Recording(tmp_path / "r.mcap", scene=False)
    for k in range(4):  # one status every 0.5 s of receive time, a tick beside each
        recording.add("marvin/old/clock", _tick(10_000_000_000 + k), 1_000_000_000 + k * 500_000_000)
        recording.add("marvin/old/tello/d1/status", _status(k), 1_000_000_000 + k * 500_000_000 + 1)
    recording.close()

    clock = ManualClock()
    published: list[tuple[float, str, object]] = []

    def sleep(seconds: float, _stop: threading.Event) -> bool:
        clock.advance(seconds)
        return True

    replayer = Replayer(
        lambda key, m: published.append((clock.now_s(), key, m)), Keys("new"), rate=2.0, now_s=clock.now_s, sleep=sleep
    )
    summary = replayer.run(read_recording(tmp_path / "r.mcap"))
    statuses = [(t, m) for t, key, m in published if key == "marvin/new/tello/d1/status"]
    assert [m.header.seq for _t, m in statuses] == [0, 1, 2, 3]  # unchanged, on the new lab
    assert [round(t, 6) for t, _m in statuses] == [0.0, 0.25, 0.5, 0.75]  # 0.5 s apart at 2x
    ticks = [m for _t, key, m in published if key == "marvin/new/clock"]
    assert [t.sim_time_ns for t in ticks] == [10_000_000_000 + k for k in range(4)] and ticks[0].rate == 4.0
    assert summary.messages["marvin/new/tello/d1/status"] == 4

    # Without --clock no tick is put; with it on a recording without ticks, ticks follow the receive time.
    plain = list(without_clock(read_recording(tmp_path / "r.mcap")))
    assert not any(isinstance(r.message, ClockTick) for r in plain)
    made = [r for r in with_clock(plain, recorded_ticks=False, tick_s=0.25, source="replay/0")]
    made_ticks = [r.message.sim_time_ns for r in made if isinstance(r.message, ClockTick)]
    assert made_ticks == [1_000_000_001 + k * 250_000_000 for k in range(7)]  # from the first record on
    assert all(r.key == "marvin/old/clock" for r in made if isinstance(r.message, ClockTick))
    assert list(read_recording(tmp_path / "r.mcap", ["tello/**"])) == [r for r in plain if "tello" in r.key]


def test_replay_onto_zenoh_drives_a_bus_clock() -> None:
    """The records reach a subscriber on another session, and a service's BusClock follows the ticks."""
    lab = f"rp{uuid.uuid4().hex[:8]}"
    records = [Recorded(k * 20_000_000, "marvin/x/clock", _tick(5_000_000_000 + k * 20_000_000)) for k in range(10)]
    records += [Recorded(200_000_000, "marvin/x/tello/d1/status", _status(7))]
    heard: list[DroneStatus] = []
    clock = BusClock()
    with (
        ServiceContext.open("listener", RuntimeConfig(lab=lab, instance="l"), clock=clock) as listener,
        ServiceContext.open("replay", RuntimeConfig(lab=lab, instance="r")) as ctx,
    ):
        listener.bus.subscribe(listener.keys.status("*"), lambda m, _k: heard.append(m), schema=DroneStatus)
        listener.bus.subscribe(listener.keys.clock(), lambda t, _k: clock.update(t.sim_time_ns), schema=ClockTick)
        publishers = {}

        def publish(key: str, message: object) -> None:
            if key not in publishers:
                publishers[key] = ctx.session.declare_publisher(key)
            publishers[key].put(encode(message))

        time.sleep(1.0)  # routes between two fresh sessions
        Replayer(publish, ctx.keys, rate=1.0).run(records)
        assert wait_until(lambda: heard and clock.now_ns() == 5_180_000_000, 5.0)
    assert heard[0] == _status(7)


# ---- guidance re-run on a recorded simulated run ------------------------------------------------


def _action(action: object) -> tuple[str, tuple[int, ...]]:
    fields = ("x_cm", "y_cm", "z_cm", "speed_cmps")
    return type(action).__name__, tuple(getattr(action, f) for f in fields if hasattr(action, f))


def rerun_guidance(records: list[Recorded], config: ApfConfig) -> tuple[list[tuple], list[tuple]]:
    """Feeds the replayed inputs to a fresh Guidance core in recorded order, on the bus clock they were
    received at (the last ClockTick before each), and runs a cycle where the recording has one (at its
    GuidanceRecord's stamp; the cycle number says where one was lost). Returns (recorded, replayed)
    commands as (drone, command id, action)."""
    first_id = next(r.message.command_id for r in records if isinstance(r.message, DroneCommand))
    guidance = Guidance(guidance_settings(config), itertools.count(first_id))
    now_ns = 0
    last_cycle = 0
    recorded: list[tuple] = []
    replayed: list[tuple] = []
    for record in records:
        message, now_s = record.message, now_ns / 1e9
        if isinstance(message, ClockTick):
            now_ns = max(now_ns, message.sim_time_ns)
        elif isinstance(message, TargetObservation):
            guidance.on_observation(message, now_s)
        elif isinstance(message, ChaserStates):
            guidance.on_chasers(message, now_s)
        elif isinstance(message, DroneStatus):
            guidance.on_status(message, now_s)
        elif isinstance(message, CommandReply):
            guidance.on_reply(message, now_s)
        elif isinstance(message, MissionControl) and message.command == "start":
            guidance.settings = guidance_settings(config, message.preset, dict(message.extra))
            out = guidance.start(message.mission_id, list(message.chaser_ids), now_s)
            last_cycle = 0
            replayed += [(c.drone_id, c.command_id, _action(c.action)) for c in out.commands]
        elif isinstance(message, DroneCommand):
            recorded.append((message.drone_id, message.command_id, _action(message.action)))
        elif isinstance(message, GuidanceRecord) and guidance.running:
            # A record lost on the way to the recorder (its publisher drops under congestion) is still a
            # cycle the APF ran: run it too, one cycle_s before the next.
            cycle_s = guidance.settings.mission.cycle_s
            while True:
                missing = message.cycle - last_cycle - 1
                out = guidance.cycle(message.header.stamp_mono_ns / 1e9 - max(0, missing) * cycle_s)
                last_cycle = out.cycle
                replayed += [(c.drone_id, c.command_id, _action(c.action)) for c in out.commands]
                if out.cycle >= message.cycle or not guidance.running:
                    break
            # The re-run may end its mission a cycle before the recording (its last landing decided on a fix
            # a few mm newer); its commands are compared, not the cycles after its end.
            assert out.cycle == message.cycle or not guidance.running
    return recorded, replayed


@pytest.mark.slow
def test_guidance_rerun_on_a_recorded_campaign_test_takes_the_same_decisions(tmp_path: Path) -> None:
    """What "same" tolerates, and why. The APF's cycle reads the newest inputs it holds when the cycle
    starts; the recorder hears the same messages over its own subscription, so an observation or mocap
    frame that reached the APF just after a cycle began can sit before that cycle's GuidanceRecord in the
    recording (or the other way round), and the re-run computes that cycle with a fix a few mm newer.
    Guidance quantises each Go axis (0 or at least the Tello's 20 cm minimum), so a few mm can flip one
    axis by one minimum step. So: the same commands in the same order, by drone, command id and action
    (Takeoff, Go, Land), every Go axis within 20 cm of the recorded one and most Gos identical."""
    from sim.campaign.runner import CampaignOptions, run_test
    from sim.campaign.scenarios import scenario_for

    # Real time: the arrival jitter between the APF's subscription and the recorder's is wall time, so at
    # 4x a millisecond of it is 4 simulated ones and the re-run flips whole decisions (which chaser moves
    # in a cycle, a landing a cycle early), not just a quantised axis. Addresses of its own: the default
    # ones are the end-to-end campaign test's.
    options = CampaignOptions(
        out_dir=tmp_path,
        rate=1.0,
        timeout_sim_s=240,
        drone_base="127.0.92.2",
        natnet_address="127.0.92.1",
        gateway_address="127.0.92.9",
    )
    result = run_test(scenario_for(1, faults="none"), options)
    assert not result.error, result.error
    records = list(read_recording(tmp_path / "test-01" / "bus.mcap"))
    config = ApfConfig(guidance="full", chaser_ids=["d1", "d2", "d3"])
    recorded, replayed = rerun_guidance(records, config)
    assert len(recorded) >= 10 and any(kind == "Go" for _d, _i, (kind, _v) in recorded)
    assert [(d, i, kind) for d, i, (kind, _v) in replayed] == [(d, i, kind) for d, i, (kind, _v) in recorded]
    gos = [(a[1], b[1]) for (_d, _i, a), (_e, _j, b) in zip(recorded, replayed, strict=True) if a[0] == "Go"]
    assert all(abs(p - q) <= 20 for a, b in gos for p, q in zip(a[:3], b[:3], strict=True))
    assert sum(a == b for a, b in gos) >= 0.8 * len(gos)
