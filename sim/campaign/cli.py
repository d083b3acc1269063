"""`marvin campaign`: the paper's Table 2 (or the tumble suite, or a Monte Carlo set) in the simulated lab.

Its flags and the order of a run: the flags checked (options), the tests run under the live display
(runs, live) and the summary written (summary).
"""

from __future__ import annotations

import argparse
import logging
import signal
import threading
from datetime import datetime
from pathlib import Path

from sim.campaign.labsetup import (
    MAX_CAMERAS,
    PI_NCS2_EXTRA_LATENCY_S,
    VISION_BOARD_EXTRA_LATENCY_S,
    WORLDS,
    LabWorld,
    parse_target_at,
)
from sim.campaign.options import campaign_options, monte_carlo_engine, selected_scenarios
from sim.campaign.parallel import SchedulerUnreachableError
from sim.campaign.runs import run_monte_carlo, run_table_2
from sim.campaign.scenarios import SUITES
from sim.campaign.summary import report_monte_carlo, report_table_2


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--suite",
        choices=tuple(SUITES),
        default="table2",
        help="table2: the paper's Table 2 (13 tests, yaw only); tumble: 8 tests in its layouts with the target "
        "pitching and rolling as well (sim/campaign/scenarios.py TUMBLE); with --monte-carlo, tumble draws "
        "pitch and roll rates too",
    )
    parser.add_argument("--tests", default="all", help="comma list of the suite's tests, e.g. 1,5,11 (default all)")
    parser.add_argument(
        "--faults", default="paper", help="paper (Table 2's failures) | none | list: imu:d3,depth,ghost:d3,link:d2"
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None, help="output folder (default runs/<timestamp>)")
    parser.add_argument("--preset", choices=("paper", "newer"), default="paper", help="docking 0.5 m/2 or 0.3 m/10")
    parser.add_argument(
        "--rate",
        type=float,
        default=1.0,
        help="simulated seconds per real second; 1 = real time, as every reported figure is (faster rates may "
        "slow or hold the lab's clock for late services: development only)",
    )
    add_world_arguments(parser)
    parser.add_argument(
        "--guidance",
        choices=GUIDANCES,
        default="full",
        help="full: MARVIN-Z (panel guard, chaser filter, drift monitor, departure before landing); "
        "paper: the paper's Eq. 1-3 with its target model, docking check, landing and inspection orbit only",
    )
    parser.add_argument("--timeout", type=float, default=300.0, help="simulated seconds before a test is aborted")
    parser.add_argument("--monte-carlo", type=int, default=0, metavar="N", help="N randomised runs instead of Table 2")
    parser.add_argument("--mc-faults", action="store_true", help="Monte Carlo: inject random faults in half the runs")
    parser.add_argument(
        "--workers",
        type=int,
        default=None,
        metavar="N",
        help="Monte Carlo: runs in N processes on this machine (default: its cores; 1: in this process); "
        "the summary is the same for any N",
    )
    parser.add_argument(
        "--scheduler",
        default="",
        metavar="ADDRESS",
        help="Monte Carlo: send the runs to the Dask cluster whose scheduler is at ADDRESS (tcp://host:8786; "
        "default: DASK_SCHEDULER_ADDRESS when --workers is not given either), docs/decisions/0009",
    )
    parser.add_argument("--no-record", action="store_true", help="skip the MCAP recording")
    parser.add_argument("--quiet", action="store_true", help="no live progress display")
    parser.add_argument(
        "--external-services",
        action="store_true",
        help="the four services already run (compose, other hosts): use MARVIN_* bus settings and wait for them",
    )
    parser.add_argument(
        "--chaos", default="", help="reliability drill: kill:<service>@<t>[+<down>],... (simulated seconds)"
    )
    parser.add_argument("--flood", type=float, default=0.0, metavar="HZ", help="malformed payloads per second")
    add_address_arguments(parser)
    parser.add_argument(
        "--gateway-address",
        default="127.0.0.1",
        help="the gateway's own address (its Tello state port 8890 and command sockets); another loopback "
        "address lets two campaigns run side by side",
    )
    parser.set_defaults(func=run)


GUIDANCES = ("full", "paper")


def add_world_arguments(parser: argparse.ArgumentParser) -> None:
    """The world flags `marvin campaign` and `marvin sim lab` share."""
    parser.add_argument(
        "--world",
        choices=WORLDS,
        default="lab",
        help="lab: the real lab's imperfect drones, mocap and camera (sim/README.md); ideal: exact ones, for debugging",
    )
    parser.add_argument(
        "--target-at",
        default="0,0,0",
        metavar="X,Y,Z",
        help="where the target's centroid stands, world metres (guidance finds it by vision)",
    )
    parser.add_argument(
        "--camera-fps", type=float, default=LabWorld.camera_fps, help="synthetic camera frame rate (the paper's: 2)"
    )
    parser.add_argument(
        "--vision-board",
        choices=tuple(VISION_BOARD_EXTRA_LATENCY_S),
        default=LabWorld.vision_board,
        help="what runs the detector: x86 (this machine) or pi (the paper's Raspberry Pi 4 + NCS2: every "
        f"observation {PI_NCS2_EXTRA_LATENCY_S * 1000:.0f} ms older; the paper's row: --camera-fps 2 "
        "--vision-board pi)",
    )
    parser.add_argument(
        "--cameras",
        type=int,
        default=LabWorld.cameras,
        metavar="N",
        help=f"synthetic D435i cameras around the target, each with its own vision service (1..{MAX_CAMERAS}; "
        "3: 120 deg apart at three heights, sim/camera/geometry.py CAMERA_RING)",
    )


def add_address_arguments(parser: argparse.ArgumentParser) -> None:
    """Where the simulated lab's devices listen, flags `marvin campaign` and `marvin sim lab` share."""
    parser.add_argument(
        "--drone-base", default="127.0.0.2", help="first simulated drone's address (one each, counting up)"
    )
    parser.add_argument(
        "--natnet-address", default="127.0.0.1", help="simulated Motive's address (NatNet ports 1510/1511)"
    )


def lab_world_from(args: argparse.Namespace) -> LabWorld:
    """The world the flags describe; ValueError naming the flag."""
    return LabWorld(
        kind=args.world,
        target_at_m=parse_target_at(args.target_at),
        camera_fps=args.camera_fps,
        calibration_seed=args.seed,
        cameras=args.cameras,
        vision_board=args.vision_board,
    )


def _interrupt(_signum: int, _frame: object) -> None:
    # SIGTERM (a supervisor, `timeout`, a cancelled CI job) stops the campaign as Ctrl-C does, so every
    # test's `finally` stops its service processes instead of leaving them to init.
    raise KeyboardInterrupt


def run(args: argparse.Namespace) -> int:
    """Check the flags (a bad one: one line and exit 2, before any output folder but for the MARVIN_*
    settings and --chaos, read once the folder has its log), then run Table 2 or the Monte Carlo and
    write the summary; exit 1 if a Table 2 test had an error."""
    try:
        scenarios = selected_scenarios(args)
        lab_world = lab_world_from(args)
        engine = monte_carlo_engine(args) if args.monte_carlo else None
    except ValueError as exc:
        return _usage_error(exc)
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _interrupt)
    out = _output_folder(args.out)
    try:
        options = campaign_options(args, out, lab_world)
    except ValueError as exc:  # a ConfigError of the MARVIN_* settings, or --chaos
        return _usage_error(exc)
    if args.monte_carlo:
        try:
            results, wall_s = run_monte_carlo(
                scenarios,
                lab_world,
                preset=args.preset,
                timeout_s=args.timeout,
                guidance=args.guidance,
                quiet=args.quiet,
                engine=engine,
            )
        except SchedulerUnreachableError as exc:
            return _usage_error(exc)
        report_monte_carlo(
            results, lab_world, out, guidance=args.guidance, preset=args.preset, seed=args.seed, wall_s=wall_s
        )
        return 0
    results, wall_s = run_table_2(scenarios, options, quiet=args.quiet, log=out / "campaign.log")
    report_table_2(
        results,
        lab_world,
        out,
        guidance=args.guidance,
        rate=args.rate,
        preset=args.preset,
        seed=args.seed,
        wall_s=wall_s,
    )
    return 0 if all(not r.error for r in results) else 1


def _usage_error(exc: Exception) -> int:
    print(f"marvin campaign: {exc}")
    return 2


def _output_folder(out: Path | None) -> Path:
    """The output folder (default runs/<timestamp>), made, with campaign.log taking the warnings."""
    out = out or Path("runs") / datetime.now().strftime("%Y%m%d-%H%M%S")
    out.mkdir(parents=True, exist_ok=True)
    logging.basicConfig(
        level=logging.WARNING,
        filename=out / "campaign.log",
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
    return out
