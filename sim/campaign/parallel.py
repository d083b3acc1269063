"""The Monte Carlo's runs spread out: over processes on this machine (`--workers N`) or over a Dask cluster
(`--scheduler ADDRESS`, docs/decisions/0009-distributed-monte-carlo.md).

A run depends on its scenario (its seed) and on what every run of the Monte Carlo shares (ClosedLoopSettings)
alone: montecarlo.run_closed_loop draws from generators seeded by the scenario and the campaign's
calibration seed, and the camera model it reads is pure. So where a run is computed does not change its
result, and the results, put back in the scenarios' order, give the summary one process gives.
"""

from __future__ import annotations

import copy
import functools
import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass

from services.apf.guard import GuardSettings
from sim.campaign.labsetup import LabWorld
from sim.campaign.montecarlo import run_closed_loop
from sim.campaign.results import TestResult
from sim.campaign.scenarios import Scenario
from sim.perception.model import PerceptionModel

SCHEDULER_ENV = "DASK_SCHEDULER_ADDRESS"
"""Dask's own setting for the scheduler a client connects to (dask.config's `scheduler-address`): honoured
when neither --scheduler nor --workers is given."""
SCHEDULER_CONNECT_TIMEOUT_S = 20.0
"""How long a Dask client keeps trying a scheduler that does not answer before the command gives up."""
WALL_CLOCK_FIELDS = (("monte_carlo", "wall_s"),)
"""summary.json's fields (as key paths) that depend on how fast the runs were computed, not on what they
computed: the only ones in which one worker's summary and N workers' (or a cluster's) may differ."""


def default_workers() -> int:
    """The cores this process may run on (its affinity mask where the platform has one, as a container's
    CPU set or `taskset` narrows it)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # macOS and Windows have no affinity mask
        return os.cpu_count() or 1


@dataclass(frozen=True)
class ClosedLoopSettings:
    """What every run of one Monte Carlo shares: montecarlo.run_closed_loop's keywords but the camera
    model, which each process builds once for itself (worker_perception)."""

    lab_world: LabWorld
    """The world every run flies in (its kind, cameras, calibration seed)."""
    preset: str = "paper"
    """The docking check (`--preset`): paper or newer."""
    max_s: float = 300.0
    """Simulated seconds before a run is cut off (`--timeout`)."""
    guidance_mode: str = "full"
    """MARVIN-Z's guidance or the paper's (`--guidance`)."""
    guard: GuardSettings | None = None
    """The panel guard's settings (None: its defaults): what a sweep of clearances varies from one batch of
    the same seeds to the next."""


@dataclass(frozen=True)
class MonteCarloEngine:
    """Where the runs are computed."""

    workers: int = 1
    """Processes on this machine; 1 computes every run in this process, one after another."""
    scheduler: str = ""
    """A Dask scheduler's address (tcp://host:8786): its workers compute the runs and `workers` is unused."""

    def describe(self) -> str:
        if self.scheduler:
            return f"Dask cluster at {self.scheduler}"
        return "1 process" if self.workers == 1 else f"{self.workers} processes"


class SchedulerUnreachableError(ConnectionError):
    """The Dask scheduler named by --scheduler (or DASK_SCHEDULER_ADDRESS) did not answer."""


@functools.cache
def worker_perception(lab: bool) -> PerceptionModel | None:
    """The camera model of this process, built on its first run: the lab's is calibrated on the real
    pipeline, the ideal world's camera is perfect (None)."""
    return PerceptionModel() if lab else None


def run_one(scenario: Scenario, settings: ClosedLoopSettings) -> TestResult:
    """One scenario in closed loop, wherever it is called (this process, a pool's worker, a Dask worker)."""
    return run_closed_loop(
        scenario,
        preset=settings.preset,
        max_s=settings.max_s,
        perception=worker_perception(settings.lab_world.lab),
        lab_world=settings.lab_world,
        guidance_mode=settings.guidance_mode,
        guard=settings.guard,
    )


def run_scenarios(
    scenarios: Sequence[Scenario],
    settings: ClosedLoopSettings,
    engine: MonteCarloEngine,
    on_finished: Callable[[], None] = lambda: None,
) -> list[TestResult]:
    """Every scenario's result, in the scenarios' order whatever order they finished in; `on_finished`
    is called once per finished run (a progress bar's advance). A run's error is raised here."""
    if engine.scheduler:
        return _on_dask(scenarios, settings, engine.scheduler, on_finished)
    if engine.workers == 1 or len(scenarios) <= 1:
        results = []
        for scenario in scenarios:
            results.append(run_one(scenario, settings))
            on_finished()
        return results
    return _on_processes(scenarios, settings, min(engine.workers, len(scenarios)), on_finished)


def _process_context() -> multiprocessing.context.BaseContext:
    """forkserver where the platform has it, else spawn: never a plain fork of a process that may hold
    threads (the progress bar's, a BLAS pool's) and their locks. The forkserver imports the closed loop
    once, so each worker forks with numpy and the simulation already imported."""
    if "forkserver" in multiprocessing.get_all_start_methods():
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload([__name__])
        return context
    return multiprocessing.get_context("spawn")


def _on_processes(
    scenarios: Sequence[Scenario], settings: ClosedLoopSettings, workers: int, on_finished: Callable[[], None]
) -> list[TestResult]:
    results: list[TestResult | None] = [None] * len(scenarios)
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=_process_context())
    try:
        index = {pool.submit(run_one, scenario, settings): k for k, scenario in enumerate(scenarios)}
        for future in as_completed(index):
            results[index[future]] = future.result()
            on_finished()
    except BaseException:
        # A failed run or Ctrl-C: the runs not started are dropped rather than waited for.
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()
    return results  # type: ignore[return-value]


def _on_dask(
    scenarios: Sequence[Scenario], settings: ClosedLoopSettings, address: str, on_finished: Callable[[], None]
) -> list[TestResult]:
    from distributed import Client
    from distributed import as_completed as dask_as_completed

    try:
        client = Client(address, timeout=f"{SCHEDULER_CONNECT_TIMEOUT_S}s")
    except OSError as exc:
        raise SchedulerUnreachableError(f"--scheduler {address}: {exc}") from None
    results: list[TestResult | None] = [None] * len(scenarios)
    with client:
        # pure=False: two runs of one scenario are two tasks, and no argument is hashed for a key.
        futures = client.map(run_one, scenarios, settings=settings, pure=False)
        index = {future.key: k for k, future in enumerate(futures)}
        finished = dask_as_completed(futures)
        del futures  # each result leaves the cluster's memory once read
        for future in finished:
            results[index[future.key]] = future.result()
            future.release()
            on_finished()
    return results  # type: ignore[return-value]


def without_wall_clock(summary: dict) -> dict:
    """summary.json less WALL_CLOCK_FIELDS: what must be identical however the runs were computed."""
    out = copy.deepcopy(summary)
    for path in WALL_CLOCK_FIELDS:
        holder = out
        for key in path[:-1]:
            holder = holder.get(key, {})
        holder.pop(path[-1], None)
    return out


__all__ = [
    "SCHEDULER_ENV",
    "WALL_CLOCK_FIELDS",
    "ClosedLoopSettings",
    "MonteCarloEngine",
    "SchedulerUnreachableError",
    "default_workers",
    "run_one",
    "run_scenarios",
    "without_wall_clock",
]
