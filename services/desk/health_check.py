"""`marvin health SERVICE`: is that service up? Asked of the service itself, over the bus.

A container's healthcheck runs it inside the service's own container, so every default is that
service's: the bus settings (lab, mode, router endpoint) and the instance come from the same MARVIN_*
environment the service reads. It exits 0 when the service holds its liveliness token
(`marvin/<lab>/alive/<service>/<instance>`) and its next ServiceHealth says `running` or `degraded`,
1 otherwise, and prints one line saying which.

`degraded` counts as up: a degraded service is alive and says why its output is poor (no mocap frames
yet, a camera read failing). Restarting it does not bring those inputs back, and marking it unhealthy
would hold back whatever waits for it to be healthy, such as the simulated lab whose frames clear it.
`--strict` counts it as down, for a pre-flight check that wants every input flowing.
"""

from __future__ import annotations

import argparse
import os
import threading
import time
from dataclasses import dataclass

import zenoh

from schemas.keys import Keys
from schemas.system import ServiceHealth
from services.common.bus import Bus, zenoh_config
from services.common.clock import WallClock
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.health import Health

EXIT_UP = 0
EXIT_DOWN = 1
UP_STATES = ("running", "degraded")
STRICT_UP_STATES = ("running",)


@dataclass(frozen=True)
class Verdict:
    up: bool
    line: str


def judge(target: str, alive: bool, health: ServiceHealth | None, *, waited_s: float, strict: bool = False) -> Verdict:
    """The answer from what the bus said: its liveliness token, and its latest health message if one came."""
    if not alive:
        return Verdict(False, f"{target}: down (no liveliness token)")
    if health is None:
        return Verdict(False, f"{target}: alive, but no ServiceHealth within {waited_s:g} s")
    detail = f": {health.detail}" if health.detail else ""
    line = f"{target}: {health.state}{detail} (up {health.uptime_s:.0f} s)"
    return Verdict(health.state in (STRICT_UP_STATES if strict else UP_STATES), line)


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("service", help="as its liveliness key names it: apf, vision, tracker_bridge, tello_gateway")
    parser.add_argument("--instance", default=None, help="default: the `instance` setting (MARVIN_INSTANCE)")
    parser.add_argument(
        "--timeout",
        type=float,
        default=5.0,
        help="seconds for the whole check; keep it above the service's health_period_s (default 5)",
    )
    parser.add_argument("--strict", action="store_true", help="count `degraded` as down")
    # Also takes the runtime's flags (--lab, --zenoh.connect, ...), to ask from another host.
    parser.set_defaults(func=_run, runtime_flags=True)


def _run(args: argparse.Namespace) -> int:
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin health")
    service = args.service.replace("-", "_")  # compose's service names use '-', the bus keys '_'
    instance = config.instance if args.instance is None else args.instance
    if args.timeout <= 0:
        raise ConfigError(f"--timeout: expected a positive number of seconds, got {args.timeout:g}")
    target = f"{service}/{instance}"
    try:
        keys = Keys(config.lab)
        alive_key, health_key = keys.alive(service, instance), keys.health(service, instance)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    try:
        alive, health = probe(config, alive_key, health_key, args.timeout)
    except zenoh.ZError as exc:
        reason = str(exc).split(" at /")[0]  # Zenoh appends its Rust source location
        print(f"{target}: down (cannot reach the bus: {reason})", flush=True)
        return EXIT_DOWN
    verdict = judge(target, alive, health, waited_s=args.timeout, strict=args.strict)
    print(verdict.line, flush=True)
    return EXIT_UP if verdict.up else EXIT_DOWN


def probe(
    config: RuntimeConfig, alive_key: str, health_key: str, timeout_s: float
) -> tuple[bool, ServiceHealth | None]:
    """Whether the token is held, and the first ServiceHealth heard within the time left."""
    deadline = time.monotonic() + timeout_s
    conf = zenoh_config(config)
    # A probe answers within its timeout: give up on an unreachable router then, instead of retrying.
    conf.insert_json5("connect/timeout_ms", str(max(1, int(timeout_s * 1000))))
    conf.insert_json5("connect/exit_on_failure", "true")
    heard: list[ServiceHealth] = []
    got = threading.Event()

    def on_health(message: ServiceHealth, _key: str) -> None:
        heard.append(message)
        got.set()

    with zenoh.open(conf) as session:
        bus = Bus(session, "health-check", WallClock(), Health())
        try:
            bus.subscribe(health_key, on_health, schema=ServiceHealth)
            left = max(0.0, deadline - time.monotonic())
            replies = session.liveliness().get(alive_key, timeout=left)
            alive = any(reply.ok is not None for reply in replies)
            if alive:
                got.wait(max(0.0, deadline - time.monotonic()))
        finally:
            bus.close()
    return alive, (heard[-1] if heard else None)
