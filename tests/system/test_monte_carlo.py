"""`marvin campaign --monte-carlo N`: the in-process closed loop and its report."""

from __future__ import annotations

import json
from pathlib import Path

from services.cli import main
from sim.campaign.montecarlo import run_closed_loop
from sim.campaign.scenarios import scenario_for


def test_monte_carlo_reports_rates_separations_and_the_time_to_dock_plot(tmp_path: Path) -> None:
    assert main(["campaign", "--monte-carlo", "6", "--seed", "4", "--out", str(tmp_path), "--quiet"]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    stats = summary["monte_carlo"]
    assert stats["runs"] == 6 and stats["chasers"] == 18
    rates = stats["docking_rate"] + stats["inspection_orbit_rate"] + stats["failure_rate"]
    assert abs(rates - 1.0) < 1e-6
    assert stats["docking_rate"] > 0.5
    assert stats["min_chaser_separation_m"] > 0.25
    assert stats["time_to_dock_s"]["median"] > 0
    assert (tmp_path / "time_to_dock.png").stat().st_size > 5_000
    assert len({t["layout"] for t in summary["tests"]}) == 1 and len(summary["tests"]) == 6


def test_paper_faults_are_detected_and_named_in_the_closed_loop() -> None:
    imu = run_closed_loop(scenario_for(3))
    outcomes = {d.id: (d.outcome, d.reason) for d in imu.drones}
    assert outcomes["d3"][0] == "failed" and outcomes["d3"][1].startswith("IMU drift")
    assert outcomes["d1"][0] == outcomes["d2"][0] == "docked"
    clean = run_closed_loop(scenario_for(3, faults="none"))
    assert {d.outcome for d in clean.drones} == {"docked"} and clean.contacts == []
