"""Reliability drills during a real run: kill -9 of each service in turn, and a flood of malformed
messages on every topic. Judged on the recording and the world's truth."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader

from services.apf.mission import MissionSettings
from sim.campaign.chaos import Chaos, Kill
from sim.campaign.runner import run_test
from sim.campaign.scenarios import scenario_for
from sim.campaign.service_plan import CampaignOptions

pytestmark = pytest.mark.slow


def messages(path: Path) -> list[tuple[str, dict]]:
    """The recorded bus messages (JSON channels named by their keys), not the Foxglove scene beside them."""
    with open(path, "rb") as handle:
        return [
            (c.topic.split("/", 2)[2], json.loads(m.data))
            for _s, c, m in make_reader(handle).iter_messages()
            if c.message_encoding == "json" and c.topic.startswith("marvin/")
        ]


def goes_between(recorded: list[tuple[str, dict]], start_s: float, end_s: float) -> list[dict]:
    return [
        m
        for t, m in recorded
        if t.startswith("apf/cmd/")
        and m["action"]["type"] == "go"
        and start_s < m["header"]["stamp_mono_ns"] / 1e9 < end_s
    ]


def held_during(recorded: list[tuple[str, dict]], start_s: float, end_s: float) -> bool:
    """Guidance said it holds at some time in [start, end]: a hold begun in the window, or one still
    in force when it opened (a slow machine can starve guidance of frames just before a kill)."""
    holds = [
        (m["header"]["stamp_mono_ns"] / 1e9, m["event"]["held"])
        for t, m in recorded
        if t == "apf/events" and m["event"]["type"] == "hold"
    ]
    before = [held for stamp_s, held in holds if stamp_s < start_s]
    return bool(before and before[-1]) or any(held and start_s <= stamp_s <= end_s for stamp_s, held in holds)


def test_kill_each_service_in_turn(tmp_path: Path) -> None:
    """Each service killed -9 and restarted 3 s later (a supervisor's restart; with its start-up, an outage
    of about 4 s), one after the other in one mission, with the default settings: every outage is held
    through and the mission carries on to its end, every chaser docked."""
    # Test 5's far starts: the first chaser docks about 15 s into an undisturbed mission, and every outage
    # holds it up for its length, so all four drills land before the mission's end.
    inputs = [Kill("vision", 4.0, 3.0), Kill("tracker_bridge", 9.0, 3.0), Kill("tello_gateway", 14.0, 3.0)]
    apf_kill = Kill("apf", 19.0, 3.0)
    chaos = Chaos(kills=[*inputs, apf_kill])
    # Real time, as a supervisor's restart takes real seconds. Drones and Motive on addresses of their
    # own: a campaign beside it keeps the default ones.
    options = CampaignOptions(
        out_dir=tmp_path,
        rate=1.0,
        timeout_sim_s=150.0,
        chaos=chaos,
        drone_base="127.0.93.1",
        natnet_address="127.0.94.1",
    )
    result = run_test(scenario_for(5, faults="none"), options)
    assert result.service_restarts == {"vision": 1, "tracker_bridge": 1, "tello_gateway": 1, "apf": 1}
    recorded = messages(tmp_path / "test-05" / "bus.mcap")
    events = [(m["header"]["stamp_mono_ns"] / 1e9, m["event"]) for t, m in recorded if t == "apf/events"]
    docked_s = sorted(stamp for stamp, event in events if event["type"] == "docked")
    for kill in [*inputs, apf_kill]:
        assert kill.killed_at_s is not None and kill.restarted_at_s is not None
        assert len([d for d in docked_s if d <= kill.killed_at_s]) < 3, f"mission over before {kill.service} died"
    for kill in inputs:
        # Guidance stops moving the drones within a second of losing an input (stale hold, stale status).
        late = goes_between(recorded, kill.killed_at_s + 1.5, kill.restarted_at_s)
        assert not late, f"{len(late)} moves flown on stale {kill.service} data"
        if kill.service == "vision":  # no target model: guidance says it holds
            assert held_during(recorded, kill.killed_at_s, kill.restarted_at_s + 1), "no hold after vision died"
    # Every restarted service rejoined: its health was heard again after the restart.
    for kill in [*inputs, apf_kill]:
        name = kill.service
        assert any(
            t.startswith(f"health/{name}/") and m["header"]["stamp_mono_ns"] / 1e9 > (kill.restarted_at_s or 1e9)
            for t, m in recorded
        ), f"{name} never came back"
    # The restarted gateway took the drones back in SDK mode: no takeoff but the mission's three.
    takeoffs = [m for t, m in recorded if t.startswith("apf/cmd/") and m["action"]["type"] == "takeoff"]
    assert len(takeoffs) == 3
    # The APF killed: the gateway held the drones hovering (no landing) and the restarted APF resumed.
    gateway = [m["counters"] for t, m in recorded if t.startswith("health/tello_gateway/")]
    assert any(c.get("guidance_lost_holds", 0) > 0 for c in gateway), "the gateway never held for guidance"
    assert not any(c.get("guidance_lost_landings", 0) for c in gateway), "the gateway landed drones"
    resumed = [
        e
        for stamp, e in events
        if e["type"] == "phase_changed" and e["reason"].startswith("resumed: mission test-05")
        if stamp > apf_kill.restarted_at_s
    ]
    assert {e["chaser_id"] for e in resumed} == {"d1", "d2", "d3"}, "the restarted APF did not resume"
    # What is tested is that the mission lives through the outages: guidance's own word (the truth judges
    # the docks in test_judge and the campaign's figures). A crash the lab world's flying causes well after
    # the last service is back (its hover wander, the platform's post) is the figures' business, not the
    # drill's; one during an outage or within t_outage of its end fails the drill.
    back_s = max(k.restarted_at_s or 0.0 for k in [*inputs, apf_kill]) + MissionSettings().t_outage_s
    crash_times = [float(t) for c in result.contacts for t in re.findall(r"t=([0-9.]+) s", c)]
    assert all(t > back_s for t in crash_times), result.contacts
    crashed = {d.id for d in result.drones if d.crash}
    failed = [m for t, m in recorded if t == "apf/events" and m["event"]["type"] == "failed"]
    assert [m for m in failed if m["event"]["chaser_id"] not in crashed] == []
    assert {d.guidance_outcome for d in result.drones if d.id not in crashed} == {"docked"}, result.to_json()


class TimedChaos(Chaos):
    """Chaos that notes, on the lab's own clock, when its flood started and the end of the last step its
    hook sent for, so the flood's count can be checked exactly."""

    start_ns: int = 0
    last_end_ns: int = 0
    period_ns: int = 0

    def _start_flood(self, lab) -> None:
        with lab.lock:  # no step in between: the flood reads the same clock
            self.start_ns = self.last_end_ns = lab.clock.now_ns()
            self.period_ns = round(1e9 / self.flood_hz)
            super()._start_flood(lab)
            inner = lab.step_hooks[-1]

            def noted() -> None:
                inner()
                self.last_end_ns = lab.clock.now_ns() + round(lab.step_s * 1e9)

            lab.step_hooks[-1] = noted
            self._flood_step = noted

    @property
    def flood_span_s(self) -> tuple[float, float]:
        return self.start_ns / 1e9, self.last_end_ns / 1e9


def test_a_flood_of_malformed_messages_changes_no_outcome(tmp_path: Path) -> None:
    hz = 400.0
    chaos = TimedChaos(flood_hz=hz, seed=3)
    result = run_test(
        scenario_for(1, faults="none"), CampaignOptions(out_dir=tmp_path, rate=3.0, timeout_sim_s=240, chaos=chaos)
    )
    # The lab's stepper sends the flood: hz payloads each simulated second the mission ran, to a step.
    start_s, end_s = chaos.flood_span_s
    # The span is the mission's own length (about 20-30 s of flight here, varying with the drones): the
    # flood must have covered a real mission, and its count is checked to the step below.
    assert end_s - start_s > 10.0
    # Exactly every payload due by the end of the last step the flood's hook ran for: one per period.
    expected = (chaos.last_end_ns - chaos.start_ns) // chaos.period_ns
    assert chaos.flood_sent == expected, (chaos.flood_sent, expected, chaos.flood_span_s)
    assert {d.guidance_outcome for d in result.drones} <= {"docked", "inspection_orbit"}, result.to_json()
    assert result.contacts == []
    recorded = messages(tmp_path / "test-01" / "bus.mcap")
    bad = {}
    for t, m in recorded:
        if t.startswith("health/"):
            service = t.split("/")[1]
            bad[service] = max(bad.get(service, 0), m["counters"].get("bad_messages", 0))
    for service in ("apf", "tello_gateway", "vision", "tracker_bridge"):
        assert bad.get(service, 0) > 0, f"{service} counted no malformed messages: {bad}"
    assert np.isfinite([d.min_sep_m or 0 for d in result.drones]).all()
