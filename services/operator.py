"""Operator tools on the bus: `marvin router` (a Zenoh router for desks and test hosts without the
eclipse/zenoh image) and `marvin mission start|abort|estop`."""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import threading
import time
from pathlib import Path

import msgspec
import zenoh

from schemas.mission import MissionControl, MissionEvent, MissionSummary
from schemas.system import EStop
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.service import ServiceContext, install_signal_handlers


def _runtime_config(args: argparse.Namespace, **overrides: object) -> RuntimeConfig:
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin")
    return msgspec.structs.replace(config, **overrides)


SECURE_CONFIG = Path(__file__).resolve().parents[1] / "deploy" / "zenoh" / "router.json5"
"""The secure profile's router config in a source checkout (an installed image passes --config)."""
# transport/link/tls/<field> -> the file of a `marvin certs` folder that replaces the config's path.
_SECURE_FILES = {
    "root_ca_certificate": "ca.pem",
    "listen_certificate": "router.pem",
    "listen_private_key": "router-key.pem",
    "connect_certificate": "router.pem",
    "connect_private_key": "router-key.pem",
}


def register_router(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--listen", default=None, help="endpoint(s), comma separated (default tcp/0.0.0.0:7447; --secure: the config's)"
    )
    parser.add_argument(
        "--secure",
        type=Path,
        default=None,
        metavar="DIR",
        help="mutual TLS and access control: the router's certificates from DIR (`marvin certs --out DIR`)",
    )
    parser.add_argument(
        "--config",
        type=Path,
        default=None,
        help=f"the secure router's Zenoh JSON5 (default {SECURE_CONFIG.relative_to(SECURE_CONFIG.parents[2])})",
    )
    parser.set_defaults(func=_run_router, runtime_flags=True)


def secure_router_config(certs: Path, config: Path, listen: list[str]) -> zenoh.Config:
    """`config` with its TLS files taken from `certs` and, if given, its listen endpoints replaced.
    ConfigError for a missing file or a listen endpoint that is not tls/: a plain TCP port beside the
    TLS one would take clients with no certificate."""
    if not config.is_file():
        raise ConfigError(f"--config {config}: no such file (the secure profile's is deploy/zenoh/router.json5)")
    missing = [name for name in dict.fromkeys(_SECURE_FILES.values()) if not (certs / name).is_file()]
    if missing:
        raise ConfigError(f"--secure {certs}: missing {', '.join(missing)} (write them with `marvin certs --out`)")
    plain = [endpoint for endpoint in listen if not endpoint.startswith("tls/")]
    if plain:
        raise ConfigError(f"--listen {','.join(plain)}: the secure router listens on tls/ endpoints only")
    conf = zenoh.Config.from_file(str(config))
    for field, name in _SECURE_FILES.items():
        conf.insert_json5(f"transport/link/tls/{field}", json.dumps(str((certs / name).resolve())))
    if listen:
        conf.insert_json5("listen/endpoints", json.dumps(listen))
    return conf


def _run_router(args: argparse.Namespace) -> int:
    listen = args.listen.split(",") if args.listen else []
    if args.secure is None:
        config = _runtime_config(
            args, zenoh_mode="router", zenoh_listen=listen or ["tcp/0.0.0.0:7447"], instance="router"
        )
        return _serve_router(config, ", ".join(config.zenoh_listen))
    conf = secure_router_config(args.secure, args.config or SECURE_CONFIG, listen)
    endpoints = json.loads(conf.get_json("listen/endpoints"))
    # The session reads its config from a file: the resolved one lives as long as the router, readable by it only.
    fd, path = tempfile.mkstemp(prefix="marvin-router-", suffix=".json5")
    try:
        with os.fdopen(fd, "w") as handle:
            handle.write(str(conf))
        config = _runtime_config(
            args,
            zenoh_mode="router",
            zenoh_config=path,
            zenoh_listen=[],
            zenoh_connect=[],
            zenoh_multicast_scouting=False,
            instance="router",
        )
        return _serve_router(config, f"{', '.join(endpoints)} (mutual TLS, access control)")
    finally:
        os.unlink(path)


def _serve_router(config: RuntimeConfig, where: str) -> int:
    with ServiceContext.open("router", config) as ctx:
        print(f"zenoh router listening on {where}", flush=True)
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
    # Each also takes the runtime's flags (--lab, --zenoh-mode, --zenoh-connect, ...), as a service does.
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
