"""The truth judge: a dock counts when the world agrees with guidance, not because guidance says so."""

from __future__ import annotations

import json
import threading
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

from schemas.mission import ChaserOutcome, Docked, MissionEvent, MissionSummary
from sim.campaign import runner
from sim.campaign.judge import DockingJudge
from sim.campaign.report import format_table, monte_carlo_stats, write_summary
from sim.campaign.results import build_result
from sim.campaign.scenarios import scenario_for
from sim.campaign.truth import TruthRecorder
from sim.collision import Crash as WorldCrash
from sim.world import Target, World

FACE_X_M = 0.25
"""The default mock-up's +x body face: half its 0.5 m length from the centroid."""


@dataclass
class Body:
    """A drone body that flies at a constant velocity (the world's DroneBody, nothing else)."""

    drone_id: str
    position: np.ndarray
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))

    @property
    def position_m(self) -> np.ndarray:
        return self.position

    @property
    def velocity_mps(self) -> np.ndarray:
        return self.velocity

    @property
    def orientation_xyzw(self) -> tuple[float, float, float, float]:
        return (0.0, 0.0, 0.0, 1.0)

    def step(self, dt_s: float) -> None:
        self.position = self.position + self.velocity * dt_s


@dataclass(frozen=True)
class Crash:
    drone_id: str
    what: str
    time_s: float


def _world(target: Target | None = None, **at: tuple[float, float, float]) -> World:
    world = World(target=target or Target())
    for drone_id, where in at.items():
        world.drones[drone_id] = Body(drone_id, np.asarray(where, dtype=float))
    return world


def _fly(world: World, judge: DockingJudge, seconds: float, dt_s: float = 0.02) -> None:
    for _ in range(round(seconds / dt_s)):
        world.step(dt_s)
        judge.sample()


def test_a_chaser_guidance_calls_docked_0_6_m_from_the_face_is_not_docked() -> None:
    world = _world(d1=(FACE_X_M + 0.6, 0.0, 0.0))
    judge = DockingJudge(world)
    _fly(world, judge, 3.0)
    dock = judge.on_docked("d1", "newer")
    assert dock.face == "+x" and dock.distance_m == pytest.approx(0.6) and dock.standoff_m == pytest.approx(0.6)
    assert not dock.docked and dock.reason() == "truth: 0.60 m from the port (range 0.3 m)"
    # Even the paper's wider checker does not take 0.6 m.
    assert not judge.on_docked("d1", "paper").docked


def test_a_chaser_0_2_m_from_a_turned_target_s_face_and_held_there_is_docked() -> None:
    # Yawed 90 deg, the +x face looks along the world's +y: the port moves with the body as built.
    world = _world(Target(yaw_rad=np.pi / 2), d1=(0.0, FACE_X_M + 0.2, 0.0))
    judge = DockingJudge(world)
    _fly(world, judge, 3.0)
    dock = judge.on_docked("d1", "newer")
    assert dock.face == "+x" and dock.standoff_m == pytest.approx(0.2) and dock.hold_s == pytest.approx(2.25)
    assert dock.docked and dock.reason() == "" and dock.hold_max_distance_m == pytest.approx(0.2)
    assert judge.docks["d1"] is dock


def test_a_chaser_that_was_out_of_range_during_the_hold_is_not_docked() -> None:
    # Closing on the -x face at 0.2 m/s: 0.1 m from it at the event, 0.55 m at the start of newer's 2.25 s
    # hold (its ten checks span nine cycles).
    world = _world(d1=(-FACE_X_M - 0.7, 0.0, 0.0))
    world.drones["d1"].velocity = np.array([0.2, 0.0, 0.0])  # type: ignore[attr-defined]
    judge = DockingJudge(world)
    _fly(world, judge, 3.0)
    newer = judge.on_docked("d1", "newer")
    assert newer.face == "-x" and newer.in_range and not newer.held and not newer.docked
    assert newer.hold_max_distance_m == pytest.approx(0.55, abs=0.06)
    assert newer.reason().startswith("truth: 0.5") and "during the 2.25 s hold (range 0.3 m)" in newer.reason()
    assert newer.closing_speed_mps == pytest.approx(0.2) and newer.speed_mps == pytest.approx(0.2)
    # The paper's 0.25 s hold began 0.15 m from the face: that one holds.
    assert judge.on_docked("d1", "paper").docked


def _summary(*chasers: str) -> MissionSummary:
    return MissionSummary(
        mission_id="t",
        duration_s=30.0,
        chasers=[ChaserOutcome(chaser_id=c, outcome="docked", reason="port 0", time_to_dock_s=20.0) for c in chasers],
    )


def _three_docks() -> tuple[World, TruthRecorder, DockingJudge]:
    """d1 held 0.2 m off the +x face, d2 0.6 m off it, d3 0.2 m off the -x face; guidance docks all three."""
    world = _world(d1=(FACE_X_M + 0.2, 0.0, 0.0), d2=(FACE_X_M + 0.6, 0.0, 0.3), d3=(-FACE_X_M - 0.2, 0.0, 0.0))
    judge = DockingJudge(world)
    _fly(world, judge, 3.0)
    for drone_id in ("d1", "d2", "d3"):
        judge.on_docked(drone_id, "newer")
    return world, TruthRecorder(world), judge


def test_the_result_takes_the_truth_s_outcome_and_keeps_guidance_s_word_beside_it() -> None:
    world, truth, judge = _three_docks()
    crashes = [Crash("d3", "solar_panel", 1.0), Crash("d1", "chaser", world.time_s + 4.0)]
    result = build_result(
        scenario_for(1), _summary("d1", "d2", "d3"), truth, judge=judge, crashes=crashes, sim_duration_s=9.0, wall_s=0.0
    )
    d1, d2, d3 = result.drones
    # A crash after its dock leaves the dock standing; one before it fails the chaser.
    assert (d1.outcome, d1.reason, d1.crash, d1.time_to_dock_s) == ("docked", "port 0", "chaser", 20.0)
    assert (d2.outcome, d2.guidance_outcome, d2.time_to_dock_s) == ("failed", "docked", None)
    assert d2.reason == "truth: 0.67 m from the port (range 0.3 m)"
    assert (d3.outcome, d3.reason, d3.guidance_reason) == ("failed", "crash: solar_panel", "port 0")
    assert [(x["drone"], x["reason"]) for x in result.disagreements()] == [("d2", d2.reason), ("d3", d3.reason)]
    written = result.to_json()
    assert written["drones"][0]["truth"]["docked"] is True and written["drones"][1]["truth"]["distance_m"] == 0.671
    assert written["disagreements"] == result.disagreements()


def test_a_crash_fails_a_chaser_guidance_never_docked_and_one_without_a_dock_record() -> None:
    world, truth, _ = _three_docks()
    unseen = DockingJudge(world)  # guidance's Docked never reached this judge
    summary = MissionSummary(
        mission_id="t",
        duration_s=30.0,
        chasers=[
            ChaserOutcome(chaser_id="d1", outcome="docked", time_to_dock_s=20.0),
            ChaserOutcome(chaser_id="d2", outcome="inspection_orbit"),
            ChaserOutcome(chaser_id="d3", outcome="failed", reason="IMU drift: 0.6 m"),
        ],
    )
    crashes = [Crash("d2", "thruster", 5.0)]
    result = build_result(scenario_for(1), summary, truth, judge=unseen, crashes=crashes, sim_duration_s=9, wall_s=0)
    assert [(d.outcome, d.reason) for d in result.drones] == [
        ("failed", "truth: no record of the dock"),
        ("failed", "crash: thruster"),
        ("failed", "IMU drift: 0.6 m"),
    ]
    # Both are disagreements: a dock the truth has no record of, and a crash guidance took for an orbit.
    assert [d["drone"] for d in result.disagreements()] == ["d1", "d2"]


def test_the_summary_s_truth_block_counts_guidance_against_the_truth(tmp_path: Path) -> None:
    _, truth, judge = _three_docks()
    crashes = [Crash("d3", "solar_panel", 1.0)]
    result = build_result(
        scenario_for(1), _summary("d1", "d2", "d3"), truth, judge=judge, crashes=crashes, sim_duration_s=9, wall_s=0
    )
    summary = write_summary(tmp_path / "summary.json", [result])
    assert json.loads((tmp_path / "summary.json").read_text())["truth"] == summary["truth"]
    block = summary["truth"]
    assert (block["docked_by_guidance"], block["docked_by_truth"], block["crashes"]) == (3, 1, 1)
    assert block["disagreements"]["count"] == 2 and list(block["disagreements"]["per_test"]) == ["1"]
    assert block["standoff_m"] == {"p50": 0.2, "p95": 0.6, "max": 0.6}
    assert block["distance_to_port_m"] == {"p50": 0.2, "p95": 0.671, "max": 0.671}
    assert block["approach_speed_mps"]["max"] == 0.0
    assert summary["docking_rate"] == round(1 / 3, 4)
    assert monte_carlo_stats([result])["truth"] == block
    assert monte_carlo_stats([result])["failure_reasons"] == {"truth": 1, "crash": 1}
    table = format_table([result])
    assert "Failed (truth: 0.67 m from the port (range 0.3 m))" in table and "Failed (crash: solar_panel)" in table
    assert "outcomes judged by the truth: 1 docked by the truth, 3 by guidance, 2 disagreements, 1 crashes" in table


def test_the_live_campaign_judges_each_docked_event_under_the_lab_s_lock() -> None:
    world = _world(d1=(FACE_X_M + 0.2, 0.0, 0.0))
    judge = DockingJudge(world)
    _fly(world, judge, 3.0)

    class Lab:
        lock = threading.RLock()

    held: list[bool] = []
    on_docked = judge.on_docked

    def observed(drone_id: str, preset: str):
        # The lab's stepping thread must not get the world while the judge reads it.
        other = threading.Thread(target=lambda: held.append(not Lab.lock.acquire(blocking=False)))
        other.start()
        other.join()
        return on_docked(drone_id, preset)

    judge.on_docked = observed  # type: ignore[method-assign]
    run = runner.TestRun(scenario_for(1))
    run.lab, run.judge, run.preset = Lab(), judge, "newer"
    event = Docked(chaser_id="d1", port=0, distance_m=0.1, time_to_dock_s=12.0)
    run.on_event(MissionEvent(header=_header(), mission_id="t", event=event), "")
    assert held == [True] and judge.docks["d1"].preset == "newer" and judge.docks["d1"].docked


def _header():
    from schemas.common import Header

    return Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, source="apf/0")


def test_the_monte_carlo_judges_every_dock_guidance_reports() -> None:
    from sim.campaign.montecarlo import run_closed_loop

    result = run_closed_loop(scenario_for(1, faults="none"), preset="newer")
    said = [d for d in result.drones if d.guidance_outcome == "docked"]
    assert said and all(d.truth is not None and d.truth.preset == "newer" for d in said)
    assert all((d.outcome == "docked") == d.truth.docked for d in said)  # type: ignore[union-attr]
    assert all(d.truth is None for d in result.drones if d.guidance_outcome != "docked")


def test_without_crash_records_the_result_reads_the_world_s_own() -> None:
    # The campaign and the Monte Carlo pass none: a crash the world recorded must still fail the chaser.
    world, truth, judge = _three_docks()
    world.crashes.append(WorldCrash(time_s=1.0, drone_id="d3", what="solar_panel", speed_mps=0.4))
    result = build_result(scenario_for(1), _summary("d1", "d2", "d3"), truth, judge=judge, sim_duration_s=9, wall_s=0)
    assert (result.drones[2].outcome, result.drones[2].reason) == ("failed", "crash: solar_panel")
