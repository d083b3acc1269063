"""E-stop latency through a router, across network namespaces: from the operator's first put of an EStop
to the `emergency` datagram arriving on each simulated drone's UDP socket, and to the gateway's
acknowledgement that every drone is `confirmed down` (its own state shows it on the floor).

Four namespaces on one bridge (tools/netns.py NetLab): the Zenoh router; the Tello gateway (the real
service, a Zenoh client); the simulated Tellos (sim/tello) on their own addresses; the operator (a Zenoh
client, `services.desk.operator.EStopSender`, as `marvin mission estop` uses it). Each round: a plain put to a
probe subscriber in the gateway's namespace (the baseline: the same router, the same hops), an e-stop
waited for until every drone is acknowledged confirmed down, then a release. The drones stand on the
floor, so the confirmation is the first state packet after the e-stop (the drills in
tests/deploy/test_estop_drills.py e-stop flying drones). Namespaces share the machine's monotonic clock,
so a put's timestamp and a datagram's arrival are compared directly. Needs root and iproute2.

The same roles serve the drills: `drones` takes `loss <p>` on its stdin (that share of the datagrams to
the drones lost) and prints `landed <drone> <ns> <auto-landings>` as each comes down; `guidance` (a
stand-in APF holding a guidance token, as in the lab) takes every drone off, prints `airborne`, and
sends a takeoff to `d1` for each `takeoff` line on its stdin, printing the reply.

    sudo .venv/bin/python bench/estop.py [--rounds 50]
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import threading
import time
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

NET = "10.77.52"
ROUTER = f"tcp/{NET}.10:7447"
DRONE_IPS = {"d1": f"{NET}.21", "d2": f"{NET}.22", "d3": f"{NET}.23"}
HOSTS = {
    "router": [f"{NET}.10"],
    "gateway": [f"{NET}.34"],
    "drones": list(DRONE_IPS.values()),
    "operator": [f"{NET}.40"],
    "apf": [f"{NET}.33"],
}
GATEWAY_INSTANCE = "gw-a"
EXPECTED_GATEWAYS = {GATEWAY_INSTANCE: sorted(DRONE_IPS)}
"""The lab's `gateways` setting for the operator: the one gateway and its drones."""
PING_KEY = "marvin/{lab}/bench/ping"
"""Outside the registry on purpose: the probe reads it raw, so the baseline is Zenoh and the router only."""


def _client_env(lab: str) -> dict[str, str]:
    return {
        "MARVIN_LAB": lab,
        "MARVIN_ZENOH_MODE": "client",
        "MARVIN_ZENOH_CONNECT": ROUTER,
        "MARVIN_ZENOH_MULTICAST_SCOUTING": "false",
        "PYTHONUNBUFFERED": "1",
        "PYTHONPATH": str(ROOT),
    }


def _zenoh_client() -> object:
    import zenoh

    conf = zenoh.Config()
    conf.insert_json5("mode", '"client"')
    conf.insert_json5("connect/endpoints", json.dumps([ROUTER]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    return zenoh.open(conf)


def _until_stdin_closes() -> None:
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    sys.stdin.read()


# --- the processes, each in its namespace -------------------------------------------------------
def run_drones(_args: argparse.Namespace) -> int:
    """The simulated Tellos; prints `emergency <drone> <monotonic ns>` for each one as its socket gets it
    (lost ones are not printed), `autoland <drone> <ns>` as one starts landing itself (15 s without a
    command), and `landed <drone> <ns> <auto-landings>` each time one comes down.
    A `loss <p>` line on stdin loses that share of the datagrams to the drones from then on."""
    import numpy as np

    from services.common.clock import ManualClock
    from sim.lab import run_world
    from sim.tello.simulator import TelloSimulator
    from sim.world import World

    world, lock, clock, stop = World(), threading.RLock(), ManualClock(), threading.Event()
    sim = TelloSimulator(world, lock, clock, {d: (ip, 8889) for d, ip in DRONE_IPS.items()})
    received = sim._on_datagram
    out = threading.Lock()
    loss = {"rate": 0.0}
    rng = np.random.default_rng(1)

    def stamped(drone_id: str, data: bytes, sender: tuple[str, int]) -> None:
        with out:
            if loss["rate"] > 0 and rng.random() < loss["rate"]:
                return
            if data.strip() == b"emergency":
                print(f"emergency {drone_id} {time.monotonic_ns()}", flush=True)
        received(drone_id, data, sender)

    def watch() -> None:
        was = dict.fromkeys(DRONE_IPS, False)
        autos = dict.fromkeys(DRONE_IPS, 0)
        while not stop.wait(0.01):
            with lock:
                now = {d: (sim.drones[d].mode != "landed", sim.drones[d].auto_landings) for d in DRONE_IPS}
            for drone_id, (up, auto) in now.items():
                if auto > autos[drone_id]:
                    with out:
                        print(f"autoland {drone_id} {time.monotonic_ns()}", flush=True)
                    autos[drone_id] = auto
                if was[drone_id] and not up:
                    with out:
                        print(f"landed {drone_id} {time.monotonic_ns()} {auto}", flush=True)
                was[drone_id] = up

    sim._on_datagram = stamped  # type: ignore[method-assign]
    sim.start()
    threading.Thread(target=run_world, args=(world, lock, clock, 0.01, 1.0, stop), daemon=True).start()
    threading.Thread(target=watch, daemon=True).start()
    print("ready", flush=True)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    try:
        for line in sys.stdin:
            words = line.split()
            if words[:1] == ["loss"]:
                with out:
                    loss["rate"] = float(words[1])
    finally:
        stop.set()
        sim.close()
    return 0


def run_guidance(args: argparse.Namespace) -> int:
    """A stand-in APF: holds a guidance token (as the lab's APF does, so the gateway's defaults apply), takes
    every drone off and prints `airborne`; each `takeoff` line on stdin sends d1 a takeoff and prints
    `reply <outcome> <detail>`."""
    from schemas.tello import CommandReply, DroneCommand, DroneStatus, Takeoff
    from services.common.config import RuntimeConfig, ZenohSettings
    from services.common.service import ServiceContext

    config = RuntimeConfig(
        lab=args.lab, instance="standin", zenoh=ZenohSettings(mode="client", connect=[ROUTER], multicast_scouting=False)
    )
    replies: dict[int, CommandReply] = {}
    statuses = dict.fromkeys(DRONE_IPS, 0)
    """DroneStatus messages heard per drone."""
    heard = threading.Condition()

    def on_status(status: DroneStatus, _key: str) -> None:
        with heard:
            statuses[status.drone_id] = statuses.get(status.drone_id, 0) + 1
            heard.notify_all()

    def on_reply(reply: CommandReply, _key: str) -> None:
        with heard:
            replies[reply.command_id] = reply
            heard.notify_all()

    with ServiceContext.open("apf", config) as ctx:
        ctx.announce()
        ctx.bus.subscribe(ctx.keys.reply("*"), on_reply, schema=CommandReply)
        ctx.bus.subscribe(ctx.keys.status("*"), on_status, schema=DroneStatus)
        publishers = {d: ctx.bus.publisher(ctx.keys.command(d), DroneCommand, block=True) for d in DRONE_IPS}
        ids = iter(range(time.time_ns() // 1_000_000, 2**62))

        def send_takeoff(drone_id: str) -> int:
            command_id = next(ids)
            publisher = publishers[drone_id]
            publisher.put(
                DroneCommand(header=publisher.header(), drone_id=drone_id, command_id=command_id, action=Takeoff())
            )
            return command_id

        def wait_reply(command_id: int, timeout_s: float) -> CommandReply | None:
            with heard:
                heard.wait_for(lambda: command_id in replies, timeout=timeout_s)
                return replies.get(command_id)

        time.sleep(1.0)  # the routes are learnt
        pending = set(DRONE_IPS)
        deadline = time.monotonic() + 60.0
        while pending and time.monotonic() < deadline:
            sent = {d: send_takeoff(d) for d in sorted(pending)}  # all at once: they climb together
            for drone_id, command_id in sent.items():
                reply = wait_reply(command_id, 25.0)
                if reply is not None and reply.outcome == "ok":
                    pending.discard(drone_id)
            if pending:
                time.sleep(1.0)  # not up yet (link, handshake): again
        if pending:
            print(f"bench/estop.py guidance: never airborne: {sorted(pending)}", file=sys.stderr)
            return 1
        print("airborne", flush=True)
        for line in sys.stdin:
            if line.strip() == "takeoff":
                # A gateway just (re)started takes commands once it publishes d1's status: sent before, the
                # takeoff would reach no subscriber.
                with heard:
                    seen = statuses["d1"]
                    heard.wait_for(lambda seen=seen: statuses["d1"] > seen, timeout=30.0)
                reply = wait_reply(send_takeoff("d1"), 25.0)
                print("reply " + ("none" if reply is None else f"{reply.outcome} {reply.detail}"), flush=True)
    return 0


def run_probe(args: argparse.Namespace) -> int:
    """The baseline's subscriber: prints `ping <put ns> <arrival ns>` for every plain put it hears."""
    session = _zenoh_client()

    def on_sample(sample: object) -> None:
        now = time.monotonic_ns()
        print(f"ping {int(sample.payload.to_bytes())} {now}", flush=True)  # type: ignore[attr-defined]

    subscriber = session.declare_subscriber(PING_KEY.format(lab=args.lab), on_sample)  # type: ignore[attr-defined]
    print("ready", flush=True)
    try:
        _until_stdin_closes()
    finally:
        subscriber.undeclare()
        session.close()  # type: ignore[attr-defined]
    return 0


def run_operator(args: argparse.Namespace) -> int:
    """`rounds` times: a ping, an e-stop, a release. Prints one JSON line per e-stop and per release."""
    from schemas.tello import DroneStatus
    from services.common.config import RuntimeConfig, ZenohSettings
    from services.common.service import ServiceContext
    from services.desk.operator import EStopSender

    config = RuntimeConfig(
        lab=args.lab,
        instance=f"bench-{uuid.uuid4().hex[:6]}",
        zenoh=ZenohSettings(mode="client", connect=[ROUTER], multicast_scouting=False),
    )
    with ServiceContext.open("operator", config) as ctx:
        # The lab is up once the gateway has every drone in SDK mode: an `emergency` sent before a drone's
        # handshake goes unanswered and is re-sent a second later, into another round's count.
        ready: dict[str, bool] = {}
        up = threading.Event()

        def on_status(status: DroneStatus, _key: str) -> None:
            ready[status.drone_id] = status.link_up and status.sdk_mode
            if len(ready) == len(DRONE_IPS) and all(ready.values()):
                up.set()

        ctx.bus.subscribe(ctx.keys.status("*"), on_status, schema=DroneStatus)
        if not up.wait(60.0):
            print(f"bench/estop.py operator: the drones never came up: {ready}", file=sys.stderr)
            return 1
        sender = EStopSender(ctx, EXPECTED_GATEWAYS)
        ping = ctx.session.declare_publisher(PING_KEY.format(lab=args.lab), express=True)
        for index in range(args.rounds):
            ping.put(str(time.monotonic_ns()).encode())
            for release in (False, True):
                outcome = sender.send(release=release, sender="bench", reason=f"round {index}", timeout_s=5.0)
                line = {
                    "round": index,
                    "action": "release" if release else "estop",
                    "first_put_ns": outcome.first_put_ns,
                    "matched": outcome.matched,
                    "acks": {g: sorted(ack.sent_to) for g, (ack, _t) in outcome.acks.items()},
                    "failed": {g: [f.drone_id for f in ack.failed] for g, (ack, _t) in outcome.acks.items()},
                    "unconfirmed": {g: outcome.unconfirmed(g) for g in outcome.acks} if not release else {},
                    "confirmed_ns": {g: round(at * 1e9) for g, at in outcome.confirmed.items()},
                }
                print(json.dumps(line), flush=True)
        ping.undeclare()
    return 0


# --- the run ---------------------------------------------------------------------------------------
@dataclass
class Result:
    estops: list[dict] = field(default_factory=list)
    releases: list[dict] = field(default_factory=list)
    emergencies: list[tuple[str, int]] = field(default_factory=list)
    """(drone, arrival ns) of every `emergency` datagram the drones received."""
    pings_ms: list[float] = field(default_factory=list)

    def per_estop(self) -> list[dict[str, list[int]]]:
        """For each e-stop, the arrival times of the `emergency` datagrams per drone between its first put
        and the next e-stop's."""
        starts = [e["first_put_ns"] for e in self.estops] + [2**63]
        rounds: list[dict[str, list[int]]] = [{} for _ in self.estops]
        for drone, at in self.emergencies:
            for index in range(len(self.estops)):
                if starts[index] <= at < starts[index + 1]:
                    rounds[index].setdefault(drone, []).append(at)
        return rounds

    def confirmed_ms(self) -> list[float]:
        """Per e-stop: first put -> the ack saying every drone is confirmed down heard by the operator, in ms."""
        return [(max(e["confirmed_ns"].values()) - e["first_put_ns"]) * 1e-6 for e in self.estops if e["confirmed_ns"]]

    def latencies_ms(self) -> tuple[list[float], list[float]]:
        """(every drone's datagram, the last drone of each e-stop), e-stop put -> arrival, in ms."""
        each, last = [], []
        for estop, arrivals in zip(self.estops, self.per_estop(), strict=True):
            times = [(min(a) - estop["first_put_ns"]) * 1e-6 for a in arrivals.values()]
            each += times
            if times:
                last.append(max(times))
        return each, last


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q / 100 * (len(ordered) - 1)))]


@contextmanager
def _started(net: object, host: str, argv: list[str], env: dict[str, str], log: Path) -> Iterator[subprocess.Popen]:
    handle = open(log, "wb")  # noqa: SIM115 - the child writes stderr to it
    process = subprocess.Popen(
        [*net.exec_prefix(host), *argv],  # type: ignore[attr-defined]
        env={**os.environ, **env},
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=handle,
        cwd=ROOT,
    )
    handle.close()
    try:
        yield process
    finally:
        if process.poll() is None:
            process.stdin.close()  # type: ignore[union-attr]
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


def _lines(process: subprocess.Popen, into: list[str]) -> threading.Thread:
    def read() -> None:
        for raw in process.stdout:  # type: ignore[union-attr]
            into.append(raw.decode().strip())

    thread = threading.Thread(target=read, daemon=True)
    thread.start()
    return thread


def _wait_line(lines: list[str], text: str, process: subprocess.Popen, timeout_s: float, what: str) -> None:
    deadline = time.monotonic() + timeout_s
    while text not in lines:
        if process.poll() is not None or time.monotonic() > deadline:
            raise RuntimeError(f"{what} did not start (exit {process.poll()})")
        time.sleep(0.05)


def gateway_environment(env: dict[str, str], state: Path) -> dict[str, str]:
    """The gateway's settings: its drones, its board's instance and its state volume (a folder under `state`)."""
    return {
        **env,
        "MARVIN_DRONES": ",".join(f"{d}={ip}" for d, ip in DRONE_IPS.items()),
        "MARVIN_LISTEN_HOST": HOSTS["gateway"][0],
        "MARVIN_INSTANCE": GATEWAY_INSTANCE,
        "MARVIN_STATE_DIR": str(state / "gateway-state"),
    }


def measure(rounds: int, logs: Path) -> Result:
    """Run the four namespaces and `rounds` e-stops; logs of every process go under `logs`."""
    from tools.netns import NetLab

    logs.mkdir(parents=True, exist_ok=True)
    lab = f"b{uuid.uuid4().hex[:6]}"
    python = sys.executable
    env = _client_env(lab)
    gateway_env = {
        **gateway_environment(env, logs),
        "MARVIN_SAFETY_WATCHDOG_S": "0",
        "MARVIN_SAFETY_ORPHAN_LAND_S": "0",
    }
    me = str(Path(__file__).resolve())
    with NetLab(HOSTS) as net:
        router_argv = [python, "-m", "services.cli", "router", "--listen", ROUTER]
        with (
            _started(net, "router", router_argv, env, logs / "router.log") as router,
            _started(net, "drones", [python, me, "drones"], env, logs / "drones.log") as drones,
        ):
            drone_lines: list[str] = []
            _lines(drones, drone_lines)
            _wait_line(drone_lines, "ready", drones, 30, "the simulated drones")
            gateway_argv = [python, "-m", "services.tello_gateway"]
            with (
                _started(net, "gateway", gateway_argv, gateway_env, logs / "gateway.log") as gateway,
                _started(net, "gateway", [python, me, "probe", "--lab", lab], env, logs / "probe.log") as probe,
            ):
                probe_lines: list[str] = []
                _lines(probe, probe_lines)
                _wait_line(probe_lines, "ready", probe, 30, "the probe")
                operator_argv = [python, me, "operator", "--lab", lab, "--rounds", str(rounds)]
                with _started(net, "operator", operator_argv, env, logs / "operator.log") as operator:
                    operator_lines: list[str] = []
                    reader = _lines(operator, operator_lines)
                    operator.wait(timeout=60 + 2 * rounds)
                    reader.join(timeout=5)
                # The last e-stop's datagrams came before its ack; their lines may still be on their way here.
                deadline = time.monotonic() + 5.0
                while sum(x.startswith("emergency ") for x in drone_lines) < len(DRONE_IPS) * rounds:
                    if time.monotonic() > deadline:
                        break
                    time.sleep(0.05)
                for process, name in ((router, "router"), (gateway, "gateway")):
                    if process.poll() is not None:
                        raise RuntimeError(f"the {name} died; see {logs / (name + '.log')}")
    if operator.returncode != 0:
        raise RuntimeError(f"the operator failed ({operator.returncode}); see {logs / 'operator.log'}")
    result = Result()
    for line in operator_lines:
        entry = json.loads(line)
        (result.estops if entry["action"] == "estop" else result.releases).append(entry)
    for line in drone_lines:
        if line.startswith("emergency "):
            _, drone, at = line.split()
            result.emergencies.append((drone, int(at)))
    for line in probe_lines:
        if line.startswith("ping "):
            _, put_ns, at = line.split()
            result.pings_ms.append((int(at) - int(put_ns)) * 1e-6)
    return result


def summary(result: Result) -> str:
    each, last = result.latencies_ms()

    def row(name: str, values: list[float]) -> str:
        if not values:
            return f"{name:<48} no samples"
        p50, p99 = percentile(values, 50), percentile(values, 99)
        return f"{name:<48} p50 {p50:7.2f} ms  p99 {p99:7.2f} ms  max {max(values):7.2f} ms  n={len(values)}"

    return "\n".join(
        [
            row("e-stop put -> emergency on a drone socket", each),
            row("e-stop put -> emergency on the last drone", last),
            row("e-stop put -> every drone confirmed down (ack)", result.confirmed_ms()),
            row("baseline: plain put -> subscriber (router)", result.pings_ms),
        ]
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bench/estop.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=50)
    parser.add_argument("--logs", default="/tmp/marvin-bench-estop")
    roles = parser.add_subparsers(dest="role")
    roles.add_parser("drones").set_defaults(func=run_drones)
    guidance = roles.add_parser("guidance")
    guidance.add_argument("--lab", required=True)
    guidance.set_defaults(func=run_guidance)
    probe = roles.add_parser("probe")
    probe.add_argument("--lab", required=True)
    probe.set_defaults(func=run_probe)
    operator = roles.add_parser("operator")
    operator.add_argument("--lab", required=True)
    operator.add_argument("--rounds", type=int, default=50)
    operator.set_defaults(func=run_operator)
    args = parser.parse_args(argv)
    if args.role:
        return int(args.func(args))
    from tools.netns import unavailable

    why = unavailable()
    if why:
        print(f"bench/estop.py: {why}", file=sys.stderr)
        return 2
    result = measure(args.rounds, Path(args.logs))
    print(f"{args.rounds} e-stops (release between), 3 simulated Tellos, router in its own namespace")
    print(summary(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
