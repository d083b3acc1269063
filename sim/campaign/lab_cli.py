"""`marvin sim lab`: one test's simulated lab (world, drones, mocap, camera, clock) set up as the campaign sets
it up, running until Ctrl-C for services started by hand."""

from __future__ import annotations

import argparse
import signal
import sys
import time

import msgspec

from services.common.config import RuntimeConfig
from sim.campaign.cli import add_address_arguments, add_world_arguments, lab_world_from
from sim.campaign.labsetup import build_lab
from sim.campaign.scenarios import scenario_for


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--lab", default="lab", help="key-expression prefix (MARVIN_LAB of the services)")
    parser.add_argument("--rate", type=float, default=1.0, help="simulated seconds per real second")
    parser.add_argument("--test", type=int, default=1, help="the suite's test whose layout and spin to set up")
    parser.add_argument("--suite", choices=("table2", "tumble"), default="table2", help="see marvin campaign --suite")
    parser.add_argument("--faults", default="none", help="paper | none | comma list (see marvin campaign)")
    parser.add_argument("--seed", type=int, default=0)
    add_address_arguments(parser)
    add_world_arguments(parser)
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    try:
        scenario = scenario_for(args.test, faults=args.faults, seed=args.seed, suite=args.suite)
        config = msgspec.convert({"lab": args.lab, "instance": "lab"}, RuntimeConfig)
        lab = build_lab(
            scenario,
            config,
            rate=args.rate,
            drone_base=args.drone_base,
            natnet_address=args.natnet_address,
            lab_world=lab_world_from(args),
        )
    except (ValueError, msgspec.ValidationError) as exc:
        print(f"marvin sim lab: {exc}", file=sys.stderr)
        return 2
    try:
        lab.start()
    except OSError as exc:  # an address in use or not on this host
        lab.close()
        print(f"marvin sim lab: cannot start the lab's sockets: {exc}", file=sys.stderr)
        return 2
    # Ctrl-C stops the lab even when this process was started with SIGINT ignored (a background job of a
    # non-interactive shell, a supervisor): SIGINT and SIGTERM both end the loop below.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    try:
        lab.resume()
        print(
            f"simulated lab running {args.suite} test {args.test} ({scenario.layout}, yaw/pitch/roll "
            f"{scenario.rates_label()} deg/s); Ctrl-C stops",
            flush=True,
        )
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
    finally:
        lab.close()
    return 0
