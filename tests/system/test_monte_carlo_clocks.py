"""The lab Monte Carlo's clocks: cameras free-running apart from guidance's grid, frames handed over when
their latency has passed, moves reaching the gateway a command latency after their cycle (LabClocks)."""

from __future__ import annotations

import numpy as np
import pytest

import sim.campaign.montecarlo as montecarlo
from services.apf.guidance import Guidance
from sim.campaign.labsetup import DEPTH_HOLE_RATE, LabWorld
from sim.campaign.scenarios import scenario_for
from sim.perception.model import PerceptionModel

CYCLE_S = 0.25


@pytest.fixture
def watched(monkeypatch: pytest.MonkeyPatch) -> dict[str, list]:
    seen: dict[str, list] = {"captures": [], "arrivals": [], "cycles": []}
    observe, on_observation, cycle = montecarlo.observe, Guidance.on_observation, Guidance.cycle

    def observe_watched(*args, **kwargs):
        seen["captures"].append((args[2], kwargs.get("camera_id"), kwargs.get("latency_s"), kwargs.get("hole_rate")))
        return observe(*args, **kwargs)

    def on_observation_watched(self, observation, now_s):
        seen["arrivals"].append((observation, now_s))
        return on_observation(self, observation, now_s)

    monkeypatch.setattr(montecarlo, "observe", observe_watched)
    monkeypatch.setattr(Guidance, "on_observation", on_observation_watched)
    monkeypatch.setattr(Guidance, "cycle", lambda self, now: seen["cycles"].append(now) or cycle(self, now))
    return seen


def test_the_lab_cameras_free_run_off_the_guidance_grid_and_frames_arrive_after_their_latency(watched) -> None:
    result = montecarlo.run_closed_loop(
        scenario_for(1, faults="none"), perception=PerceptionModel(), lab_world=LabWorld(cameras=2), max_s=20.0
    )
    cycles = np.array(watched["cycles"])
    assert len(cycles) > 40
    # Guidance keeps its grid: the live APF's cycles ran on their slots but for one in a hundred 20 ms late.
    slots = (cycles - cycles[0]) / CYCLE_S
    assert np.all(np.abs(slots - np.round(slots)) * CYCLE_S <= 0.02 + montecarlo.STEP_S + 1e-9)
    for camera_id, offset_periods in (("cam0", 0.0), ("cam1", 0.5)):
        times = np.array([t for t, cid, _, _ in watched["captures"] if cid == camera_id])
        # Each camera at its 5 FPS and its own phase (cam1 half a period after cam0), to a world step.
        assert np.all(np.abs(np.diff(times) - 0.2) <= montecarlo.STEP_S + 1e-9)
        first_cam0 = min(t for t, cid, _, _ in watched["captures"] if cid == "cam0")
        assert abs((times[0] - first_cam0) - offset_periods * 0.2) <= montecarlo.STEP_S + 1e-9
    # The frames are not taken at the cycles: most capture times fall between two of them.
    captures = np.array([t for t, *_ in watched["captures"]])
    off_grid = np.min(np.abs(captures[:, None] - cycles[None, :]), axis=1) > 1e-6
    assert off_grid.mean() > 0.5
    # Each frame reaches guidance at the first world step after its capture plus its latency, never before.
    latencies = {round(t, 6): lat for t, _, lat, _ in watched["captures"]}
    assert all(lat is not None and lat > 0 for lat in latencies.values())
    for observation, now_s in watched["arrivals"]:
        captured_s = observation.capture_stamp_ns / 1e9
        due_s = captured_s + observation.latency_ns / 1e9
        assert due_s - 1e-6 <= now_s < due_s + montecarlo.STEP_S + 1e-6
    # The moves carry their inputs' ages as the APF's do, and the gateway reports them: the newest frame is
    # at least one vision latency old.
    timing = PerceptionModel().calibration.timing
    assert timing is not None and result.observation_ages_s and result.mocap_ages_s
    assert min(result.observation_ages_s) >= float(timing.vision_latency_s[0]) - 1e-6
    assert np.median(result.observation_ages_s) > float(timing.vision_latency_s[6])


def test_the_lab_monte_carlo_repeats_itself_on_its_seed() -> None:
    scenario, lab = scenario_for(2, faults="none"), LabWorld()
    first = montecarlo.run_closed_loop(scenario, perception=PerceptionModel(), lab_world=lab, max_s=15.0)
    again = montecarlo.run_closed_loop(scenario, perception=PerceptionModel(), lab_world=lab, max_s=15.0)
    assert first.to_json() == again.to_json()
    assert first.observation_ages_s == again.observation_ages_s


def test_the_realsense_fault_holes_cam0_s_depth_and_no_other_camera_s(watched) -> None:
    montecarlo.run_closed_loop(scenario_for(5), perception=PerceptionModel(), lab_world=LabWorld(cameras=2), max_s=5.0)
    holes = {(cid, rate) for _, cid, _, rate in watched["captures"]}
    assert holes == {("cam0", DEPTH_HOLE_RATE), ("cam1", 0.0)}


def test_the_ideal_world_keeps_a_frame_taken_at_each_cycle(watched) -> None:
    montecarlo.run_closed_loop(scenario_for(1, faults="none"), max_s=10.0)
    cycles = set(np.round(watched["cycles"], 9))
    assert watched["captures"] and all(lat is None for _, _, lat, _ in watched["captures"])
    # Each frame is observed at the world time the next cycle then runs at.
    assert {round(t, 9) for t, *_ in watched["captures"]} <= cycles
