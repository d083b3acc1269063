"""Operator tools on the bus: `marvin router` (a Zenoh router for desks and test hosts without the
eclipse/zenoh image) and `marvin mission start|abort|estop`."""

from __future__ import annotations

import argparse
import os
import threading
import time

import msgspec

from schemas.mission import MissionControl, MissionEvent, MissionSummary
from schemas.system import EStop
from services.common.config import RuntimeConfig, load_config, replace_config
from services.common.service import ServiceContext, install_signal_handlers


def _runtime_config(args: argparse.Namespace, **overrides: object) -> RuntimeConfig:
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin")
    return replace_config(config, **overrides)


def register_router(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--listen", default="tcp/0.0.0.0:7447", help="endpoint(s), comma separated")
    parser.set_defaults(func=_run_router, runtime_flags=True)


def _run_router(args: argparse.Namespace) -> int:
    config = _runtime_config(args, instance="router")
    config = replace_config(
        config, zenoh=msgspec.structs.replace(config.zenoh, mode="router", listen=args.listen.split(","))
    )
    with ServiceContext.open("router", config) as ctx:
        print(f"zenoh router listening on {', '.join(config.zenoh.listen)}", flush=True)
        install_signal_handlers(ctx.stop)
        ctx.wait()
    return 0


def register_mission(parser: argparse.ArgumentParser) -> None:
    actions = parser.add_subparsers(dest="action", metavar="ACTION")
    start = actions.add_parser("start", help="start a mission and wait for its summary")
    start.add_argument("--mission-id", default=f"mission-{int(time.time())}")
    start.add_argument("--chasers", default="", help="comma list (default: the APF's chaser_ids)")
    start.add_argument(
        "--preset", choices=("paper", "newer"), default=None, help="default: the APF service's configured preset"
    )
    start.add_argument("--no-wait", action="store_true")
    abort = actions.add_parser("abort", help="land every chaser and end the mission")
    abort.add_argument("--mission-id", default="operator")
    estop = actions.add_parser("estop", help="emergency: every gateway cuts every drone's motors")
    estop.add_argument("--reason", default="operator e-stop")
    # Each also takes the runtime's flags (--lab, --zenoh.mode, --zenoh.connect, ...), as a service does.
    start.set_defaults(func=_start, runtime_flags=True)
    abort.set_defaults(func=_abort, runtime_flags=True)
    estop.set_defaults(func=_estop, runtime_flags=True)


def _settle(ctx: ServiceContext[RuntimeConfig]) -> None:
    # A fresh session needs a moment to learn the routes before its first put reaches anyone.
    time.sleep(1.0)


def _start(args: argparse.Namespace) -> int:
    config = _runtime_config(args, instance="operator")
    summary: list[MissionSummary] = []
    done = threading.Event()

    def on_event(message: MissionEvent, _key: str) -> None:
        print(f"{message.event}", flush=True)
        if isinstance(message.event, MissionSummary) and message.event.mission_id == args.mission_id:
            summary.append(message.event)
            done.set()

    with ServiceContext.open("operator", config) as ctx:
        ctx.bus.subscribe(ctx.keys.events(), on_event, schema=MissionEvent)
        control = ctx.bus.publisher(ctx.keys.mission_control(), MissionControl, block=True)
        _settle(ctx)
        chasers = [c for c in args.chasers.split(",") if c]
        control.put(
            MissionControl(
                header=control.header(),
                mission_id=args.mission_id,
                command="start",
                chaser_ids=chasers,
                preset=msgspec.UNSET if args.preset is None else args.preset,
            )
        )
        if args.no_wait:
            return 0
        while not done.wait(0.5):
            pass
    return 0 if summary else 1


def _abort(args: argparse.Namespace) -> int:
    with ServiceContext.open("operator", _runtime_config(args, instance="operator")) as ctx:
        control = ctx.bus.publisher(ctx.keys.mission_control(), MissionControl, block=True)
        _settle(ctx)
        control.put(MissionControl(header=control.header(), mission_id=args.mission_id, command="abort"))
        time.sleep(0.2)
    return 0


def _estop(args: argparse.Namespace) -> int:
    with ServiceContext.open("operator", _runtime_config(args, instance="operator")) as ctx:
        estop = ctx.bus.publisher(ctx.keys.estop(), EStop, block=True, express=True)
        _settle(ctx)
        for _ in range(3):  # e-stop is idempotent; repeat it against a lost datagram
            estop.put(EStop(header=estop.header(), engaged=True, reason=args.reason))
            time.sleep(0.05)
    return 0
