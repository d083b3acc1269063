"""The Monte Carlo's throughput on this machine: runs per wall second in one process (the baseline), then on
N worker processes (or a Dask cluster) over the same seeds, and whether both computed the same results.

    .venv/bin/python bench/montecarlo.py [--runs 16] [--workers N] [--scheduler tcp://host:8786]
        [--world lab] [--timeout 300] [--seed 0]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from sim.campaign.labsetup import LabWorld
from sim.campaign.parallel import ClosedLoopSettings, MonteCarloEngine, default_workers, run_scenarios
from sim.campaign.report import monte_carlo_stats
from sim.campaign.scenarios import random_scenario


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=16)
    parser.add_argument("--workers", type=int, default=default_workers())
    parser.add_argument("--scheduler", default="", help="a Dask scheduler to measure instead of local processes")
    parser.add_argument("--world", choices=("lab", "ideal"), default="lab")
    parser.add_argument("--timeout", type=float, default=300.0, help="simulated seconds per run at most")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    scenarios = [random_scenario(k + 1, rng, with_faults=False) for k in range(args.runs)]
    lab_world = LabWorld(kind=args.world, calibration_seed=args.seed)
    settings = ClosedLoopSettings(lab_world=lab_world, max_s=args.timeout)
    engines = [MonteCarloEngine(workers=1), MonteCarloEngine(workers=args.workers, scheduler=args.scheduler)]
    print(f"{args.runs} runs, {args.world} world, seed {args.seed}, this machine's cores: {default_workers()}")
    print(f"{'engine':>28} {'wall s':>8} {'runs/s':>8} {'speed-up':>9}")
    computed, baseline_s = [], 0.0
    for engine in engines:
        started = time.monotonic()
        results = run_scenarios(scenarios, settings, engine)
        wall_s = time.monotonic() - started
        baseline_s = baseline_s or wall_s
        computed.append([r.to_json() for r in results])
        print(f"{engine.describe():>28} {wall_s:>8.1f} {args.runs / wall_s:>8.2f} {baseline_s / wall_s:>8.2f}x")
    same = computed[0] == computed[1]
    print(
        f"same results as one process: {'yes' if same else 'NO'}; docked {monte_carlo_stats(results)['docking_rate']}"
    )
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
