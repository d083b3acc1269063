"""Operator tools on the bus: `marvin router` (a Zenoh router for desks and test hosts without the
eclipse/zenoh image) and `marvin mission start|abort|estop|release`.

`marvin mission estop` knows whether it worked: it waits until a gateway subscribes to the e-stop key,
puts the e-stop (the same message again every `_RESEND_S` against loss) until every gateway, those the
lab's settings expect (`gateways`) and any other seen alive, has acknowledged it on `estop/ack/<gateway>`
with each of its drones `confirmed down` by the drone's own state, or `estop_wait_s` has passed. It prints
who acknowledged, which drones got `emergency` and are confirmed down, and names every drone that is not
and every gateway that stayed silent; it exits 0 only when every drone of every gateway is confirmed down.
`marvin mission release` (or `estop --release`) waits for every gateway's acknowledgement of the release.
"""

from __future__ import annotations

import argparse
import getpass
import json
import logging
import os
import socket
import sys
import tempfile
import threading
import time
import uuid
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated

import msgspec
import zenoh
from msgspec import Meta

from schemas.mission import MissionControl, MissionEvent, MissionSummary
from schemas.system import EStop, EStopAck, EStopRelease
from services.common.config import ChunkId, ConfigError, RuntimeConfig, load_config, replace_config
from services.common.service import ServiceContext, install_signal_handlers

log = logging.getLogger("marvin.operator")


def _runtime_config(args: argparse.Namespace, **overrides: object) -> RuntimeConfig:
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin")
    return replace_config(config, **overrides)


class OperatorConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    """`marvin mission estop|release`: which gateways the lab has and how long to wait for them."""

    gateways: dict[ChunkId, list[str]] = {}
    """The lab's gateway boards: instance (each board's MARVIN_INSTANCE) -> its drones, as JSON, e.g.
    `{"gw-a": ["d1", "d2"], "gw-b": ["d3"]}` (or a TOML table). The e-stop waits for every one of them and
    every drone listed, and names the silent; empty: only the gateways seen alive are waited for."""
    estop_wait_s: Annotated[float, Meta(gt=0.0, le=120.0)] = 3.0
    """How long the e-stop waits for every drone to be confirmed down (the release: for every gateway's
    acknowledgement) before it gives up and exits 1 naming who is not; `--timeout` overrides it."""


SECURE_CONFIG = Path(__file__).resolve().parents[2] / "deploy" / "zenoh" / "router.json5"
"""The secure profile's router config in a source checkout (an installed image passes --config)."""
# transport/link/tls/<field> -> the file of a `marvin certs` folder that replaces the config's path.
_SECURE_FILES = {
    "root_ca_certificate": "trusted.pem",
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
        "-e",
        "--connect",
        default=None,
        help="the lab's other router(s) to dial, comma separated, as `zenohd -e`: the second router names the "
        "first (docs/decisions/0016-router-failover.md)",
    )
    parser.add_argument(
        "--secure",
        type=Path,
        default=None,
        metavar="DIR",
        help="mutual TLS and access control: the router's files from DIR (`marvin certs export router --out DIR`)",
    )
    parser.add_argument(
        "-c",
        "--config",
        type=Path,
        default=None,
        help=(
            f"the router's Zenoh JSON5; with --secure its TLS files are DIR's (default "
            f"{SECURE_CONFIG.relative_to(SECURE_CONFIG.parents[2])}), without it served as written, as `zenohd -c`"
        ),
    )
    parser.set_defaults(func=_run_router, runtime_flags=True)


def secure_router_config(certs: Path, config: Path, listen: list[str], connect: Sequence[str] = ()) -> zenoh.Config:
    """`config` with its TLS files taken from `certs` and, if given, its listen endpoints replaced and the
    other routers it dials (`connect`, tls/ ones: the link carries the lab's messages) set.
    ConfigError for a missing file or a listen endpoint that is not tls/: a plain TCP port beside the
    TLS one would take clients with no certificate."""
    if not config.is_file():
        raise ConfigError(f"--config {config}: no such file (the secure profile's is deploy/zenoh/router.json5)")
    missing = [name for name in dict.fromkeys(_SECURE_FILES.values()) if not (certs / name).is_file()]
    if missing:
        raise ConfigError(
            f"--secure {certs}: missing {', '.join(missing)} (write them with `marvin certs export router --out`)"
        )
    plain = [endpoint for endpoint in listen if not endpoint.startswith("tls/")]
    if plain:
        raise ConfigError(f"--listen {','.join(plain)}: the secure router listens on tls/ endpoints only")
    plain = [endpoint for endpoint in connect if not endpoint.startswith("tls/")]
    if plain:
        raise ConfigError(f"--connect {','.join(plain)}: the secure router dials tls/ endpoints only")
    conf = zenoh.Config.from_file(str(config))
    for setting, name in _SECURE_FILES.items():
        conf.insert_json5(f"transport/link/tls/{setting}", json.dumps(str((certs / name).resolve())))
    if listen:
        conf.insert_json5("listen/endpoints", json.dumps(listen))
    if connect:
        conf.insert_json5("connect/endpoints", json.dumps(list(connect)))
    return conf


def _run_router(args: argparse.Namespace) -> int:
    listen = args.listen.split(",") if args.listen else []
    connect = args.connect.split(",") if args.connect else []
    if args.secure is None and args.config is not None:
        # The same files and flag as the official router image's (`zenohd -c FILE`), so a stack swaps one
        # image for the other (MARVIN_ROUTER, deploy/compose/base.yaml) and keeps its command.
        if not args.config.is_file():
            raise ConfigError(f"--config {args.config}: no such file")
        config = _runtime_config(args, instance="router")
        zenoh_settings = msgspec.structs.replace(
            config.zenoh,
            mode="router",
            config=str(args.config),
            listen=listen,
            connect=connect,
            multicast_scouting=False,
        )
        return _serve_router(replace_config(config, zenoh=zenoh_settings), f"{args.config}")
    if args.secure is None:
        config = _runtime_config(args, instance="router")
        zenoh_settings = msgspec.structs.replace(
            config.zenoh, mode="router", listen=listen or ["tcp/0.0.0.0:7447"], connect=connect or config.zenoh.connect
        )
        config = replace_config(config, zenoh=zenoh_settings)
        return _serve_router(config, ", ".join(config.zenoh.listen))
    conf = secure_router_config(args.secure, args.config or SECURE_CONFIG, listen, connect)
    endpoints = json.loads(conf.get_json("listen/endpoints"))
    # The session reads its config from a file: the resolved one lives as long as the router, readable by it only.
    fd, path = tempfile.mkstemp(prefix="marvin-router-", suffix=".json5")
    try:
        with os.fdopen(fd, "w") as handle:
            handle.write(str(conf))
        config = _runtime_config(args, instance="router")
        zenoh_settings = msgspec.structs.replace(
            config.zenoh, mode="router", config=path, listen=[], connect=[], multicast_scouting=False
        )
        config = replace_config(config, zenoh=zenoh_settings)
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
    estop = actions.add_parser("estop", help="emergency: every gateway cuts every drone's motors, and says so")
    estop.add_argument("--reason", default="operator e-stop")
    estop.add_argument("--release", action="store_true", help="release the e-stop instead (`mission release`)")
    release = actions.add_parser("release", help="release the e-stop: the gateways take commands again")
    release.add_argument("--reason", default="operator release")
    for parser_ in (estop, release):
        parser_.add_argument("--sender", default=_who(), help="who is pressing it (default: user@host)")
        parser_.add_argument(
            "--timeout",
            type=float,
            default=None,
            metavar="S",
            help="give up (exit 1) after S seconds (default: the setting estop_wait_s, 3 s)",
        )
    # Each also takes the runtime's flags (--lab, --zenoh.mode, --zenoh.connect, ...), as a service does.
    start.set_defaults(func=_start, runtime_flags=True)
    abort.set_defaults(func=_abort, runtime_flags=True)
    estop.set_defaults(func=_estop, runtime_flags=True)
    release.set_defaults(func=_estop, runtime_flags=True, release=True)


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


_RESEND_S = 0.05
"""The e-stop (or release) is put again this often until every live gateway has acknowledged it, so a lost
put or a lost ack costs at most this long; a gateway answers a repeat without acting twice."""
GATEWAY_SERVICE = "tello_gateway"
"""The service whose liveliness tokens say which gateways should answer."""


def _who() -> str:
    try:
        user = getpass.getuser()
    except (KeyError, OSError):  # no passwd entry and no USER (a bare container)
        user = "operator"
    return f"{user}@{socket.gethostname()}"[:64] or "operator"


@dataclass
class EStopOutcome:
    """What one e-stop (or release) got: whether a gateway subscribed, each gateway's latest ack with when
    its first was heard (monotonic s), when each gateway had every drone confirmed down (monotonic s), the
    gateways seen alive, the gateways expected (instance -> drones), and when the first put went out
    (monotonic ns)."""

    matched: bool
    acks: dict[str, tuple[EStopAck, float]] = field(default_factory=dict)
    alive: set[str] = field(default_factory=set)
    first_put_ns: int = 0
    confirmed: dict[str, float] = field(default_factory=dict)
    expected: dict[str, list[str]] = field(default_factory=dict)

    def unconfirmed(self, instance: str) -> dict[str, str]:
        """Drones of this gateway not confirmed down, each with why (engaged acks only)."""
        ack = self.acks.get(instance)
        listed = self.expected.get(instance, [])
        if ack is None:
            return dict.fromkeys(listed, "no acknowledgement")
        if ack[0].action != "engaged":
            return {}
        drones = {d.drone_id: d for d in ack[0].drones}
        missing = {d: "not reported by its gateway" for d in listed if d not in drones}
        if not drones:  # an older gateway's ack: it says nothing of where the drones are
            return missing or {"(every drone)": "the gateway reports no drone's standing (schema minor < 4)"}
        return missing | {d: f"{s.down}: {s.detail}" for d, s in drones.items() if s.down != "confirmed down"}

    def waiting_for(self) -> set[str]:
        """Every gateway the e-stop waits for: the expected and any other seen alive."""
        return set(self.expected) | self.alive


class EStopSender:
    """E-stops and releases from one open context, each waited for until acknowledged (`send`). The
    publishers live as long as the sender, so every message has a seq of its own and an ack answers one."""

    def __init__(self, ctx: ServiceContext[RuntimeConfig], expected: dict[str, list[str]] | None = None) -> None:
        self.expected = dict(expected or {})
        self._publishers = {
            False: ctx.bus.publisher(ctx.keys.estop(), EStop, block=True, express=True),
            True: ctx.bus.publisher(ctx.keys.estop_release(), EStopRelease, block=True, express=True),
        }
        self.keys = {False: ctx.keys.estop(), True: ctx.keys.estop_release()}
        self._cond = threading.Condition()
        self._acks: dict[tuple[str, int, str], EStopOutcome] = {}
        self._alive: set[str] = set()
        self._session = ctx.session
        self._alive_key = ctx.keys.alive(GATEWAY_SERVICE, "*")
        ctx.bus.subscribe(ctx.keys.estop_ack("*"), self._on_ack, schema=EStopAck)
        ctx.bus.watch_liveliness(self._alive_key, self._on_alive)

    def _on_ack(self, ack: EStopAck, key: str) -> None:
        with self._cond:
            waiting = self._acks.get((ack.answers_source, ack.answers_seq, ack.action))
            if waiting is not None:  # else another operator's e-stop, or one this sender stopped waiting for
                instance, now = key.rsplit("/", 1)[-1], time.monotonic()
                first_heard = waiting.acks.get(instance, (ack, now))[1]
                waiting.acks[instance] = (ack, first_heard)  # the latest says where the drones are now
                if instance not in waiting.confirmed and not waiting.unconfirmed(instance):
                    waiting.confirmed[instance] = now
                self._cond.notify_all()

    def _on_alive(self, key: str, alive: bool) -> None:
        with self._cond:
            (self._alive.add if alive else self._alive.discard)(key.rsplit("/", 1)[-1])
            self._cond.notify_all()

    def _list_alive(self, deadline: float, listed: threading.Event) -> None:
        """Ask for every gateway's liveliness token and wait for the answer: the watcher alone could hear a
        second gateway only after the first one's ack, and the e-stop would end without waiting for it."""
        try:
            for reply in self._session.liveliness().get(self._alive_key, timeout=max(0.1, deadline - time.monotonic())):
                if reply.ok is not None:
                    self._on_alive(str(reply.ok.key_expr), True)
        except zenoh.ZError:
            log.warning("listing the gateways' liveliness tokens failed", exc_info=True)
        finally:
            with self._cond:
                listed.set()
                self._cond.notify_all()

    def send(self, *, release: bool, sender: str, reason: str, timeout_s: float) -> EStopOutcome:
        """Wait until a gateway subscribes, then put the message every `_RESEND_S` until every gateway
        expected or known alive (at least one) has acknowledged it with every drone confirmed down (a
        release: acknowledged), or `timeout_s` has passed."""
        deadline = time.monotonic() + timeout_s
        listed = threading.Event()  # set once the gateways alive now are known (the e-stop does not wait on it)
        threading.Thread(target=self._list_alive, args=(deadline, listed), name="estop-gateways", daemon=True).start()
        publisher = self._publishers[release]
        header = publisher.header()
        message: EStop | EStopRelease = (
            EStopRelease(header=header, sender=sender, reason=reason)
            if release
            else EStop(header=header, engaged=True, sender=sender, reason=reason)
        )
        answer = (header.source, header.seq, "released" if release else "engaged")
        outcome = EStopOutcome(matched=True, expected=dict(self.expected))
        with self._cond:
            self._acks[answer] = outcome
        try:
            if not _wait_matching(publisher.zenoh_publisher, deadline):
                return EStopOutcome(matched=False, expected=dict(self.expected))
            outcome.first_put_ns = time.monotonic_ns()

            def complete() -> bool:
                outcome.alive = set(self._alive)
                gateways = outcome.waiting_for()
                if not listed.is_set() or not outcome.acks or not gateways <= outcome.acks.keys():
                    return False
                return release or all(g in outcome.confirmed for g in gateways)

            while True:
                publisher.put(message)  # not under `_cond`: the ack callback must never wait on a blocked put
                left = deadline - time.monotonic()
                with self._cond:
                    if self._cond.wait_for(complete, timeout=max(0.0, min(_RESEND_S, left))) or left <= 0:
                        outcome.alive = set(self._alive)
                        return _copy(outcome)
        finally:
            with self._cond:
                self._acks.pop(answer, None)


def _copy(outcome: EStopOutcome) -> EStopOutcome:
    """A snapshot: acks heard after the sender stopped waiting change nothing the caller reads."""
    return EStopOutcome(
        outcome.matched,
        dict(outcome.acks),
        set(outcome.alive),
        outcome.first_put_ns,
        dict(outcome.confirmed),
        dict(outcome.expected),
    )


def _wait_matching(publisher: zenoh.Publisher, deadline: float) -> bool:
    matched = threading.Event()
    listener = publisher.declare_matching_listener(lambda status: matched.set() if status.matching else None)
    try:
        return publisher.matching_status.matching or matched.wait(max(0.0, deadline - time.monotonic()))
    finally:
        listener.undeclare()


def _estop(args: argparse.Namespace) -> int:
    release = bool(getattr(args, "release", False))
    what, prog = ("release", "marvin mission release") if release else ("e-stop", "marvin mission estop")
    if (args.timeout is not None and not args.timeout > 0) or not args.reason or not args.sender:
        print(f"{prog}: Expected --timeout > 0 and a non-empty --reason and --sender", file=sys.stderr)
        return 2
    # Its own instance per run: a gateway tells a repeat from a new e-stop by the header, and acks by source.
    config = load_config(OperatorConfig, getattr(args, "settings", []), os.environ, prog="marvin")
    config = replace_config(config, instance=f"operator-{uuid.uuid4().hex[:8]}")
    timeout = args.timeout if args.timeout is not None else config.estop_wait_s
    with ServiceContext.open("operator", config) as ctx:
        sender = EStopSender(ctx, config.gateways)
        outcome = sender.send(release=release, sender=args.sender, reason=args.reason, timeout_s=timeout)
    if not outcome.matched:
        print(
            f"{prog}: no gateway subscribes to {sender.keys[release]} (waited {timeout:g} s): nothing was "
            f"{'released' if release else 'stopped'}",
            file=sys.stderr,
        )
        return 1
    return _report(prog, what, outcome, timeout)


def _report(prog: str, what: str, outcome: EStopOutcome, timeout: float) -> int:
    ok = bool(outcome.acks)
    if not outcome.expected:
        print(f"{prog}: no gateways set (`gateways`): waited only for the gateways seen alive", file=sys.stderr)
    for instance, (ack, heard) in sorted(outcome.acks.items(), key=lambda item: item[0]):
        drones = ", ".join(ack.sent_to) or "no drone"
        done = "emergency sent to" if ack.action == "engaged" else "released"
        took_ms = heard * 1e3 - outcome.first_put_ns * 1e-6
        print(f"{what} acknowledged by {ack.header.source} in {took_ms:.1f} ms: {done} {drones}")
        for failure in ack.failed:
            ok = False
            print(
                f"{prog}: {ack.header.source} could not send emergency to {failure.drone_id}: {failure.detail}",
                file=sys.stderr,
            )
        if ack.action != "engaged":
            continue
        if instance in outcome.confirmed:
            down_ms = outcome.confirmed[instance] * 1e3 - outcome.first_put_ns * 1e-6
            confirmed = ", ".join(d.drone_id for d in ack.drones)
            print(f"{what}: every drone of {ack.header.source} confirmed down in {down_ms:.1f} ms: {confirmed}")
        for drone_id, why in sorted(outcome.unconfirmed(instance).items()):
            ok = False
            print(
                f"{prog}: {ack.header.source}: {drone_id} not confirmed down within {timeout:g} s: {why}",
                file=sys.stderr,
            )
    for instance in sorted(outcome.waiting_for() - outcome.acks.keys()):
        ok = False
        if instance in outcome.alive:
            silent = "is alive but did not acknowledge"
        else:
            silent = "is silent (no acknowledgement, no liveliness token)"
        drones = outcome.expected.get(instance)
        owned = f" (its drones {', '.join(drones)} unconfirmed)" if drones and what == "e-stop" else ""
        print(f"{prog}: gateway {GATEWAY_SERVICE}/{instance} {silent} within {timeout:g} s{owned}", file=sys.stderr)
    if not outcome.acks:
        print(
            f"{prog}: no gateway acknowledged the {what} within {timeout:g} s: assume it did not happen",
            file=sys.stderr,
        )
    return 0 if ok else 1
