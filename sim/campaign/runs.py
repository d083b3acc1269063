"""Running a campaign's tests: Table 2 one test at a time against the services (runner.run_test), under
the live display; or the Monte Carlo's closed loop (montecarlo.run_closed_loop) in this process, over
processes or on a Dask cluster (parallel)."""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING

from sim.campaign.labsetup import LabWorld
from sim.campaign.live import LiveProgress
from sim.campaign.results import TestResult
from sim.campaign.runner import TestRun, run_test
from sim.campaign.scenarios import Scenario
from sim.campaign.service_plan import CampaignOptions

if TYPE_CHECKING:
    from sim.campaign.parallel import MonteCarloEngine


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
    scenarios: list[Scenario],
    lab_world: LabWorld,
    *,
    preset: str,
    timeout_s: float,
    guidance: str,
    quiet: bool,
    engine: MonteCarloEngine | None = None,
) -> tuple[list[TestResult], float]:
    """In-process closed loop (real world, flight model and guidance core; measured camera and mocap),
    each run where `engine` says (default: one after another in this process), under a progress bar
    that counts the runs finished anywhere; (results in the scenarios' order, wall seconds)."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from sim.campaign.parallel import ClosedLoopSettings, MonteCarloEngine, run_scenarios

    engine = engine or MonteCarloEngine()
    settings = ClosedLoopSettings(lab_world=lab_world, preset=preset, max_s=timeout_s, guidance_mode=guidance)
    started = time.monotonic()
    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
    )
    with Progress(*columns, disable=quiet) as progress:
        task = progress.add_task(f"Monte Carlo ({engine.describe()})", total=len(scenarios))
        results = run_scenarios(scenarios, settings, engine, on_finished=lambda: progress.advance(task))
    return results, time.monotonic() - started


__all__ = ["run_monte_carlo", "run_table_2"]
