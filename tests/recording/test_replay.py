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
from services.recording.record import Recording
from services.recording.replay import Recorded, Replayer, read_recording, with_clock, without_clock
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


_INPUTS = (TargetObservation, ChaserStates, DroneStatus, CommandReply)


def _stream(key: str) -> str:
    """A bus key below `marvin/<lab>/`: how GuidanceRecord.inputs names an input stream."""
    return key.split("/", 2)[2]


def rerun_guidance(records: list[Recorded], config: ApfConfig) -> tuple[list[tuple], list[tuple], int]:
    """Runs a fresh Guidance core over a recording, each cycle on the inputs its GuidanceRecord lists.

    The recorder hears the inputs on a subscription of its own, so the recording's order says nothing of
    which side of a cycle the APF got a message on; the record's `inputs` does: before each cycle, every
    stream listed is fed exactly up to the seq it names (a later message that the recording holds before
    the record is held back, an earlier one it holds after is fed), in recorded order, the newest of each
    at the receive time the APF used (`inputs_received_ns`); the cycle runs at `cycle_ns`. A message the
    APF had been fed before the newest is fed at the bus clock it was recorded at (the last ClockTick
    before it), never later than the newest. Returns (recorded, replayed) commands as (drone, command id,
    action), and how many cycles could not be given the APF's inputs: a record lost on the way to the
    recorder (its publisher drops under congestion; that cycle runs on the messages recorded before the
    next record), or a listed newest message the recording lacks."""
    first_id = next(r.message.command_id for r in records if isinstance(r.message, DroneCommand))
    guidance = Guidance(guidance_settings(config), itertools.count(first_id))
    feed = {
        TargetObservation: guidance.on_observation,
        ChaserStates: guidance.on_chasers,
        DroneStatus: guidance.on_status,
        CommandReply: guidance.on_reply,
    }
    streams: dict[str, list[tuple[int, int, object]]] = {}  # per stream: (record index, bus clock ns, message)
    now_ns = 0
    for index, record in enumerate(records):
        if isinstance(record.message, ClockTick):
            now_ns = max(now_ns, record.message.sim_time_ns)
        elif isinstance(record.message, _INPUTS):
            streams.setdefault(_stream(record.key), []).append((index, now_ns, record.message))
    next_of = dict.fromkeys(streams, 0)  # per stream, its first message not fed yet
    fed_ns = dict.fromkeys(streams, 0)  # per stream, the receive time its last message was fed at

    def feed_up_to(upto: dict[str, int], received_ns: dict[str, int], before_index: int | None) -> bool:
        """Feeds each stream up to its seq in `upto` (and, with `before_index`, only what was recorded
        before it); True if every listed newest message was found."""
        chosen: list[tuple[int, int, str, object]] = []
        complete = True
        for stream, seq in upto.items():
            queue, k = streams.get(stream, []), next_of.get(stream, 0)
            while k < len(queue) and queue[k][2].header.seq <= seq:
                if before_index is not None and queue[k][0] > before_index:
                    break
                index, tick_ns, message = queue[k]
                newest = message.header.seq == seq and stream in received_ns
                at_ns = received_ns[stream] if newest else min(tick_ns, received_ns.get(stream, tick_ns))
                fed_ns[stream] = max(fed_ns[stream], at_ns)
                chosen.append((index, fed_ns[stream], stream, message))
                k += 1
            complete &= k > 0 and queue[k - 1][2].header.seq == seq
            if stream in next_of:
                next_of[stream] = k
        for _index, at_ns, _stream_name, message in sorted(chosen, key=lambda c: c[0]):
            feed[type(message)](message, at_ns * 1e-9)
        return complete

    now_ns = 0
    last_cycle = 0
    inexact = 0
    recorded: list[tuple] = []
    replayed: list[tuple] = []
    for index, record in enumerate(records):
        message = record.message
        if isinstance(message, ClockTick):
            now_ns = max(now_ns, message.sim_time_ns)
        elif isinstance(message, MissionControl) and message.command == "start":
            guidance.settings = guidance_settings(config, message.preset, dict(message.extra))
            out = guidance.start(message.mission_id, list(message.chaser_ids), now_ns * 1e-9)
            last_cycle = 0
            replayed += [(c.drone_id, c.command_id, _action(c.action)) for c in out.commands]
        elif isinstance(message, DroneCommand):
            recorded.append((message.drone_id, message.command_id, _action(message.action)))
        elif isinstance(message, GuidanceRecord) and guidance.running:
            assert message.inputs and message.cycle_ns is not None  # a record of minor 3 or newer
            cycle_s = guidance.settings.mission.cycle_s
            while True:
                missing = message.cycle - last_cycle - 1
                if missing > 0:  # a lost record: what the recording holds before this one, at most its inputs
                    inexact += 1
                    feed_up_to(dict(message.inputs), {}, index)
                    out = guidance.cycle(message.cycle_ns * 1e-9 - missing * cycle_s)
                else:
                    inexact += not feed_up_to(dict(message.inputs), dict(message.inputs_received_ns), None)
                    out = guidance.cycle(message.cycle_ns * 1e-9)
                last_cycle = out.cycle
                replayed += [(c.drone_id, c.command_id, _action(c.action)) for c in out.commands]
                if out.cycle >= message.cycle or not guidance.running:
                    break
            assert out.cycle == message.cycle or not guidance.running
    return recorded, replayed, inexact


@pytest.mark.slow
def test_guidance_rerun_on_a_recorded_campaign_test_takes_the_same_decisions(tmp_path: Path) -> None:
    """The re-run takes the APF's decisions exactly: every command, to the same drone, with the same id
    and action, every Go axis equal. Each cycle is computed from the inputs its record lists, at the
    receive times and the clock the APF used, so nothing of the arrival order the recorder happened to
    see, and so nothing of the machine's load, reaches the comparison."""
    from sim.campaign.runner import run_test
    from sim.campaign.scenarios import scenario_for
    from sim.campaign.service_plan import CampaignOptions

    # Addresses of its own: the default ones are the end-to-end campaign test's.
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
    recorded, replayed, inexact = rerun_guidance(records, config)
    assert len(recorded) >= 10 and any(kind == "Go" for _d, _i, (kind, _v) in recorded)
    assert inexact == 0, f"{inexact} cycles without the APF's inputs in the recording"
    for k, (a, b) in enumerate(itertools.zip_longest(recorded, replayed)):
        assert a == b, f"At command {k}: recorded {a}, replayed {b}"
