"""`marvin campaign`'s flags checked and turned into what the run needs: the scenarios and CampaignOptions.

Every function here raises ValueError (ConfigError for the MARVIN_* environment) with a text that names
the flag; the command prints it on one line and exits 2.
"""

from __future__ import annotations

import argparse
import importlib.util
import ipaddress
import os
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from services.common.config import RuntimeConfig, load_config
from sim.campaign.chaos import Chaos, parse_kills
from sim.campaign.labsetup import LabWorld, addresses
from sim.campaign.scenarios import SUITES, Scenario, random_scenario, scenario_for
from sim.campaign.service_plan import CampaignOptions

if TYPE_CHECKING:
    from sim.campaign.parallel import MonteCarloEngine


def selected_scenarios(args: argparse.Namespace) -> list[Scenario]:
    """The scenarios the flags name; ValueError saying which flag is wrong."""
    if not 0.01 <= args.rate <= 1000:
        raise ValueError(f"Expected --rate in [0.01, 1000] simulated seconds per real second, got {args.rate:g}")
    try:
        addresses(args.drone_base, args.natnet_address)  # the lab's own address plan says what is wrong
        ipaddress.IPv4Address(args.gateway_address)
    except ValueError as exc:
        raise ValueError(f"--drone-base, --natnet-address, --gateway-address: {exc}") from None
    if args.monte_carlo < 0:
        raise ValueError(f"Expected --monte-carlo N >= 1 (0: Table 2), got {args.monte_carlo}")
    if not args.monte_carlo and (args.workers is not None or args.scheduler):
        raise ValueError("--workers, --scheduler: only with --monte-carlo (Table 2's tests run one at a time)")
    if args.monte_carlo:
        return _monte_carlo_scenarios(args)
    suite = args.suite
    numbers = _test_numbers(args.tests, suite)
    return [scenario_for(n, faults=args.faults, seed=args.seed, suite=suite) for n in numbers]


def _monte_carlo_scenarios(args: argparse.Namespace) -> list[Scenario]:
    table_2_only = (
        ("--tests", args.tests != "all"),
        ("--faults", args.faults != "paper"),
        ("--chaos", bool(args.chaos)),
        ("--flood", args.flood > 0),
    )
    ignored = [flag for flag, set_ in table_2_only if set_]
    if ignored:
        raise ValueError(f"{', '.join(ignored)}: only for Table 2 tests, not with --monte-carlo (see --mc-faults)")
    rng = np.random.default_rng(args.seed)
    tumble = args.suite == "tumble"
    return [random_scenario(i + 1, rng, with_faults=args.mc_faults, tumble=tumble) for i in range(args.monte_carlo)]


def monte_carlo_engine(args: argparse.Namespace, environ: Mapping[str, str] = os.environ) -> MonteCarloEngine:
    """Where the Monte Carlo's runs are computed: --scheduler's Dask cluster, else --workers processes,
    else the cluster DASK_SCHEDULER_ADDRESS names, else one process per core; ValueError naming the flag."""
    from sim.campaign.parallel import SCHEDULER_ENV, MonteCarloEngine, default_workers

    if args.workers is not None and args.workers < 1:
        cores = default_workers()
        raise ValueError(f"Expected --workers N >= 1 processes (default: this machine's {cores}), got {args.workers}")
    if args.scheduler and args.workers is not None:
        raise ValueError("--workers: not with --scheduler (the cluster's own workers compute the runs)")
    scheduler = args.scheduler or ("" if args.workers is not None else environ.get(SCHEDULER_ENV, ""))
    if scheduler and importlib.util.find_spec("distributed") is None:
        source = "--scheduler" if args.scheduler else SCHEDULER_ENV
        raise ValueError(f"{source}: needs Dask's distributed package (pip install 'marvin-z[cluster]')")
    if scheduler:
        return MonteCarloEngine(scheduler=scheduler)
    return MonteCarloEngine(workers=args.workers if args.workers is not None else default_workers())


def _test_numbers(tests: str, suite: str = "table2") -> list[int]:
    if tests == "all":
        return [s.test for s in SUITES[suite]]
    try:
        numbers = [int(t) for t in tests.split(",") if t.strip()]
    except ValueError:
        raise ValueError(f"Expected --tests like 1,5,11, got {tests!r}") from None
    if not numbers:
        raise ValueError(f"Expected --tests like 1,5,11, got {tests!r}: no test")
    return numbers


def campaign_options(args: argparse.Namespace, out: Path, lab_world: LabWorld) -> CampaignOptions:
    """The options every Table 2 test runs with; ConfigError for the MARVIN_* bus settings, ValueError
    for --chaos."""
    runtime = load_config(RuntimeConfig, [], os.environ, prog="marvin campaign")
    chaos = Chaos(kills=parse_kills(args.chaos), flood_hz=args.flood, seed=args.seed)
    return CampaignOptions(
        out_dir=out,
        rate=args.rate,
        preset=args.preset,
        timeout_sim_s=args.timeout,
        record=not args.no_record,
        external_services=args.external_services,
        runtime=runtime,
        drone_base=args.drone_base,
        natnet_address=args.natnet_address,
        gateway_address=args.gateway_address,
        chaos=chaos if (chaos.kills or chaos.flood_hz) else None,
        lab_world=lab_world,
        guidance=args.guidance,
    )


__all__ = ["campaign_options", "monte_carlo_engine", "selected_scenarios"]
