"""Running a campaign's tests: Table 2 one test at a time against the services (runner.run_test), under
the live display; or the Monte Carlo in process (montecarlo.run_closed_loop)."""

from __future__ import annotations

import time
from pathlib import Path

from sim.campaign.labsetup import LabWorld
from sim.campaign.live import LiveProgress
from sim.campaign.runner import CampaignOptions, TestResult, TestRun, run_test
from sim.campaign.scenarios import Scenario


def run_table_2(
    scenarios: list[Scenario], options: CampaignOptions, *, quiet: bool, log: Path
) -> tuple[list[TestResult], float]:
    """Every scenario in turn; (results, wall seconds). Quiet: one line per test instead of the table.
    A test's error is printed with `log`, where the services' warnings went."""
    runs = [TestRun(s) for s in scenarios]
    results: list[TestResult] = []
    started = time.monotonic()
    with LiveProgress(runs, started, enabled=not quiet) as live:
        for run_state in runs:
            with live.refreshing():
                result = run_test(run_state.scenario, options, run_state)
            results.append(result)
            if quiet:
                outcomes = ", ".join(f"{d.id} {d.outcome}" for d in result.drones)
                print(f"test {run_state.scenario.test}: {outcomes}")
            if result.error:
                print(f"test {run_state.scenario.test}: error: {result.error} (see {log})")
    return results, time.monotonic() - started


def run_monte_carlo(
    scenarios: list[Scenario], lab_world: LabWorld, *, preset: str, timeout_s: float, guidance: str, quiet: bool
) -> tuple[list[TestResult], float]:
    """In-process closed loop (real world, flight model and guidance core; measured camera and mocap);
    (results, wall seconds)."""
    from rich.progress import Progress

    from sim.campaign.montecarlo import run_closed_loop
    from sim.perception.model import PerceptionModel

    # The lab's camera is the model calibrated on the real pipeline; the ideal world's is perfect.
    perception = PerceptionModel() if lab_world.lab else None
    started = time.monotonic()
    results: list[TestResult] = []
    with Progress(disable=quiet) as progress:
        task = progress.add_task("Monte Carlo", total=len(scenarios))
        for scenario in scenarios:
            results.append(
                run_closed_loop(
                    scenario,
                    preset=preset,
                    max_s=timeout_s,
                    perception=perception,
                    lab_world=lab_world,
                    guidance_mode=guidance,
                )
            )
            progress.advance(task)
    return results, time.monotonic() - started


__all__ = ["run_monte_carlo", "run_table_2"]
