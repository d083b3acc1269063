"""`marvin campaign --monte-carlo N --workers W` and `--scheduler ADDRESS`: the runs computed elsewhere give
the summary one process gives."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pytest

from services.cli import main
from sim.campaign import parallel
from sim.campaign.cli import register
from sim.campaign.labsetup import LabWorld
from sim.campaign.options import monte_carlo_engine
from sim.campaign.parallel import (
    SCHEDULER_ENV,
    ClosedLoopSettings,
    MonteCarloEngine,
    default_workers,
    run_scenarios,
    without_wall_clock,
)
from sim.campaign.runs import run_monte_carlo
from sim.campaign.scenarios import random_scenario

# Short runs keep the suite quick; the lab world exercises every generator a run draws from (its camera
# model, mocap, radio, drones); in 40 s most of these seeds' chasers dock.
SHORT = ["--timeout", "40", "--seed", "11", "--quiet"]


RUNS = 3


def _campaign(out: Path, *flags: str) -> dict:
    assert main(["campaign", "--monte-carlo", str(RUNS), *SHORT, "--out", str(out), *flags]) == 0
    return json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="module")
def serial(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """The short Monte Carlo computed in this process, one run after another: what every engine must match."""
    return _campaign(tmp_path_factory.mktemp("serial"), "--workers", "1")


def _args(*flags: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    register(parser)
    return parser.parse_args(list(flags))


def test_a_run_depends_on_its_scenario_alone_not_on_the_runs_before_it_in_the_process() -> None:
    rng = np.random.default_rng(21)
    first, second = (random_scenario(k + 1, rng, with_faults=False) for k in range(2))
    settings = ClosedLoopSettings(lab_world=LabWorld(kind="ideal"), max_s=20.0)
    forward = run_scenarios([first, second], settings, MonteCarloEngine(workers=1))
    backward = run_scenarios([second, first], settings, MonteCarloEngine(workers=1))
    assert [r.to_json() for r in forward] == [r.to_json() for r in reversed(backward)]
    assert forward[0].to_json() != forward[1].to_json()


def test_two_worker_processes_write_one_process_s_summary_but_its_wall_time(
    serial: dict, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    pools: list[int] = []
    real = parallel._on_processes

    def watched(scenarios, settings, workers, on_finished):
        pools.append(workers)
        return real(scenarios, settings, workers, on_finished)

    monkeypatch.setattr(parallel, "_on_processes", watched)
    _campaign(tmp_path / "one", "--workers", "1", "--timeout", "1")
    assert pools == []  # one worker: every run in this process
    spread = _campaign(tmp_path / "two", "--workers", "2")
    assert pools == [2]
    assert [t["test"] for t in spread["tests"]] == list(range(1, RUNS + 1))
    # Every run's chasers fly their own way: a run put in another's place would show.
    assert len({json.dumps(t["drones"]) for t in serial["tests"]}) == RUNS
    assert "docked" in {d["outcome"] for t in serial["tests"] for d in t["drones"]}
    assert without_wall_clock(spread) == without_wall_clock(serial)
    assert "wall_s" in spread["monte_carlo"] and "wall_s" not in without_wall_clock(spread)["monte_carlo"]


def test_a_local_dask_cluster_writes_one_process_s_summary(serial: dict, tmp_path: Path) -> None:
    import distributed

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        clustered = _campaign(tmp_path / "dask", "--scheduler", cluster.scheduler_address)
    assert without_wall_clock(clustered) == without_wall_clock(serial)


def test_every_finished_run_advances_the_progress_once_and_quiet_prints_nothing(
    capsys: pytest.CaptureFixture[str],
) -> None:
    rng = np.random.default_rng(3)
    scenarios = [random_scenario(k + 1, rng, with_faults=False) for k in range(3)]
    finished: list[int] = []
    settings = ClosedLoopSettings(lab_world=LabWorld(kind="ideal"), max_s=5.0)
    run_scenarios(scenarios, settings, MonteCarloEngine(workers=2), on_finished=lambda: finished.append(1))
    assert len(finished) == 3
    capsys.readouterr()
    run_monte_carlo(scenarios, LabWorld(kind="ideal"), preset="paper", timeout_s=5.0, guidance="full", quiet=True)
    assert capsys.readouterr().out == ""
    run_monte_carlo(scenarios, LabWorld(kind="ideal"), preset="paper", timeout_s=5.0, guidance="full", quiet=False)
    shown = capsys.readouterr().out
    assert "Monte Carlo (1 process)" in shown and "3/3" in shown and "ETA" in shown


@pytest.mark.parametrize(
    ("flags", "needle"),
    [
        (["--monte-carlo", "2", "--workers", "0"], "Expected --workers N >= 1"),
        (["--monte-carlo", "2", "--workers", "-3"], "Expected --workers N >= 1"),
        (["--workers", "2"], "only with --monte-carlo"),
        (["--scheduler", "tcp://127.0.0.1:8786"], "only with --monte-carlo"),
        (["--monte-carlo", "2", "--workers", "2", "--scheduler", "tcp://127.0.0.1:8786"], "not with --scheduler"),
    ],
)
def test_a_bad_workers_or_scheduler_flag_is_one_line_and_exit_2_before_any_output_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], flags: list[str], needle: str
) -> None:
    out = tmp_path / "out"
    assert main(["campaign", *flags, "--quiet", "--out", str(out)]) == 2
    printed = capsys.readouterr().out
    assert needle in printed and len(printed.strip().splitlines()) == 1 and not out.exists()


def test_the_engine_is_the_flags_then_dask_s_own_variable_then_every_core() -> None:
    address = "tcp://10.0.0.9:8786"
    assert monte_carlo_engine(_args("--monte-carlo", "3"), {}) == MonteCarloEngine(workers=default_workers())
    assert monte_carlo_engine(_args("--monte-carlo", "3", "--workers", "5"), {}) == MonteCarloEngine(workers=5)
    assert monte_carlo_engine(_args("--monte-carlo", "3"), {SCHEDULER_ENV: address}).scheduler == address
    # Asking for local processes keeps the runs here whatever the environment names.
    by_flag = monte_carlo_engine(_args("--monte-carlo", "3", "--workers", "2"), {SCHEDULER_ENV: address})
    assert by_flag == MonteCarloEngine(workers=2)
    named = monte_carlo_engine(_args("--monte-carlo", "3", "--scheduler", "tcp://h:1"), {SCHEDULER_ENV: address})
    assert named.scheduler == "tcp://h:1"


def test_a_scheduler_that_does_not_answer_is_one_line_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(parallel, "SCHEDULER_CONNECT_TIMEOUT_S", 1.0)
    flags = ["--monte-carlo", "2", "--scheduler", "tcp://127.0.0.1:9", "--quiet", "--out", str(tmp_path)]
    assert main(["campaign", *flags]) == 2
    printed = capsys.readouterr().out
    assert "--scheduler tcp://127.0.0.1:9" in printed and not (tmp_path / "summary.json").exists()


def test_a_sweep_s_guard_settings_reach_the_runs_in_the_worker_processes() -> None:
    from services.apf.guard import GuardSettings
    from sim.campaign.montecarlo import run_closed_loop

    rng = np.random.default_rng(8)
    scenarios = [random_scenario(k + 1, rng, with_faults=False) for k in range(2)]
    unguarded = GuardSettings(enabled=False)
    settings = ClosedLoopSettings(lab_world=LabWorld(kind="ideal"), max_s=20.0, guard=unguarded)
    swept = run_scenarios(scenarios, settings, MonteCarloEngine(workers=2))
    alone = [run_closed_loop(s, max_s=20.0, guard=unguarded) for s in scenarios]
    guarded = [run_closed_loop(s, max_s=20.0) for s in scenarios]
    assert [r.to_json() for r in swept] == [r.to_json() for r in alone]
    assert [r.to_json() for r in swept] != [r.to_json() for r in guarded]
