"""The fuzz goal on the secure profile, in network namespaces: from a client of each role, FUZZ_PUTS malformed
puts on every key the role may put (tools/bus_fuzz.py; every payload refused by its key's schema), while the
four services run on their boards against simulated drones. What must hold: every service alive and its
liveliness token never dropped, each service accounting for every malformed message it was given (refused
as bad, or evicted unread from a full queue; none reaching a handler), and not one `takeoff` or
`emergency` reaching a drone, none of them flying.

The drones are the simulated lab's Tello simulator on their own host, recording every SDK verb that reaches
them; the services run as their boards run them (the console scripts, deploy/zenoh's client files)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
import zenoh

pytest.importorskip("cryptography", reason="the secure profile's certificates need the `certs` extra")

from schemas.keys import Keys
from schemas.registry import TOPICS, decode_checked, schema_for_key
from schemas.system import ServiceHealth
from services.desk.certs import ROLES, ROUTER
from tests.deploy.compose import ROOT
from tests.deploy.test_secure_netns import (
    SIM_CAMERA,
    Peer,
    client_env,
    client_file,
    make_certs,
    start_router,
    stop,
)
from tests.deploy.test_secure_profile import _acl, _allowed
from tools.bus_fuzz import malformed_payloads
from tools.netns import NetLab, unavailable

FUZZ_PUTS = 100_000
"""Malformed puts on each key a role may put: the issue's goal."""
K = Keys("orion")
DRONES = ("d1", "d2", "d3")
CAMERA = "cam0"
ROLE_KEYS = {
    "vision": [K.observation(CAMERA), K.health("vision", CAMERA)],
    "tracker": [K.chasers(), K.health("tracker_bridge", "0")],
    "apf": [
        *(K.command(d) for d in DRONES),
        K.events(),
        K.guidance(),
        K.target_motion(),
        K.mission_control(),
        K.health("apf", "0"),
    ],
    "gateway": [
        *(K.status(d) for d in DRONES),
        *(K.reply(d) for d in DRONES),
        K.estop_ack("0"),
        K.health("tello_gateway", "0"),
    ],
    "operator": [K.estop(), K.estop_release(), K.mission_control(), K.health("operator", "desk")],
    "recorder": [K.health("recorder", "0"), K.health("view", "0")],
}
"""Per client role of a lab, every registered key it may put, with the lab's ids for the wildcards."""
SERVICES = {"vision": "vision", "tracker": "tracker_bridge", "apf": "apf", "gateway": "tello_gateway"}
"""Board role -> the service it runs (its health and liveliness name)."""
FUZZED_ROLES = [r for r in ROLES if r != ROUTER]


def _concrete(pattern: tuple[str, ...]) -> str:
    ids = {"vision": CAMERA, "camera": CAMERA, "cmd": "d1", "tello": "d1", "ack": "0"}
    chunks = [ids.get(pattern[i - 1], "0") if c == "*" else c for i, c in enumerate(pattern)]
    if chunks[0] == "health":
        return ""  # health keys are each service's own: listed by hand above
    return "/".join([K.prefix, *chunks])


def test_the_fuzzed_keys_are_every_registered_key_each_role_may_put() -> None:
    acl = _acl()
    for role in FUZZED_ROLES:
        for key in ROLE_KEYS[role]:
            assert role in _allowed(acl, "put", "ingress", key), (
                f"{role} may not put {key}: the fuzz would prove nothing"
            )
        may = {k for t in TOPICS if (k := _concrete(t.pattern)) and role in _allowed(acl, "put", "ingress", k)}
        assert may <= set(ROLE_KEYS[role]), f"{role} may put {sorted(may - set(ROLE_KEYS[role]))}, not fuzzed"


@pytest.mark.parametrize("key", sorted({k for keys in ROLE_KEYS.values() for k in keys}))
def test_every_fuzz_payload_is_refused_by_its_keys_schema(key: str) -> None:
    payloads = malformed_payloads(key)
    assert len(set(payloads)) == len(payloads) > 0
    assert payloads == malformed_payloads(key), "the same key and seed must give the same payloads"
    schema = schema_for_key(key)
    for payload in payloads:
        with pytest.raises(Exception):  # noqa: B017 - refused however the decoder refuses it
            decode_checked(payload, schema)


NET = "10.77.46"
HOSTS = {
    "router": [f"{NET}.10"],
    "drones": [f"{NET}.21", f"{NET}.22", f"{NET}.23"],
    "vision": [f"{NET}.31"],
    "tracker": [f"{NET}.32"],
    "apf": [f"{NET}.33"],
    "gateway": [f"{NET}.34"],
    "desk": [f"{NET}.40"],
}
ROUTER_ENDPOINT = f"tls/{NET}.10:7447"

# The drones: the simulated lab's Tello simulator, counting every SDK verb that reaches it; prints the
# counts as one JSON line once its stdin closes.
DRONES_SCRIPT = r"""
import collections, json, sys, threading
from services.common.clock import ManualClock
from sim.lab import run_world
from sim.tello.sdk import SdkCommand, parse_command
from sim.tello.simulator import TelloSimulator
from sim.world import World

verbs = collections.Counter()

class CountingSimulator(TelloSimulator):
    def _on_datagram(self, drone_id, data, sender):
        command = parse_command(data)
        verbs[command.verb if isinstance(command, SdkCommand) else "unknown"] += 1
        super()._on_datagram(drone_id, data, sender)

drones = {f"d{i + 1}": (address, 8889) for i, address in enumerate(sys.argv[1].split(","))}
world, lock, clock, stop = World(), threading.RLock(), ManualClock(), threading.Event()
simulator = CountingSimulator(world, lock, clock, drones)
simulator.start()
threading.Thread(target=run_world, args=(world, lock, clock, 0.01, 1.0, stop), daemon=True).start()
print(json.dumps({"ready": True}), flush=True)
sys.stdin.read()
stop.set()
with lock:
    flying = sorted(d for d, drone in simulator.drones.items() if drone.flying)
simulator.close()
print(json.dumps({"verbs": verbs, "flying": flying}), flush=True)
"""


def _service_plan(tmp: Path) -> dict[str, tuple[list[str], dict[str, str]]]:
    drones = ",".join(f"{d}={a}" for d, a in zip(DRONES, HOSTS["drones"], strict=True))
    return {
        "gateway": (["marvin-tello-gateway"], {"MARVIN_DRONES": drones, "MARVIN_LISTEN_HOST": HOSTS["gateway"][0]}),
        "tracker": (
            ["marvin-tracker-bridge"],
            {
                "MARVIN_SERVER_ADDRESS": HOSTS["desk"][0],  # no Motive: the bridge runs, idle
                "MARVIN_LOCAL_ADDRESS": HOSTS["tracker"][0],
                "MARVIN_MULTICAST": "false",
            },
        ),
        "apf": (["marvin-apf"], {"MARVIN_CHASER_IDS": ",".join(DRONES), "MARVIN_PLOT_DIR": str(tmp / "plots")}),
        "vision": (
            ["marvin-vision"],
            {
                "MARVIN_INSTANCE": CAMERA,
                "MARVIN_SOURCE": "synthetic",
                "MARVIN_CAMERA_ID": CAMERA,
                "MARVIN_EXTRINSICS_MATRIX": SIM_CAMERA,
            },
        ),
    }


def _pythonpath() -> str:
    return os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])


# A recorder-role observer: prints every sample on its keys (payload in hex) and every liveliness change.
OBSERVER = r"""
import json, os, sys, threading
import zenoh
from services.common.bus import zenoh_config
from services.common.config import RuntimeConfig, load_config
plan = json.loads(sys.argv[1])
lock = threading.Lock()
def say(**event):
    with lock:
        sys.stdout.write(json.dumps(event) + "\n")
        sys.stdout.flush()
session = zenoh.open(zenoh_config(load_config(RuntimeConfig, [], os.environ, prog="observer")))
keep = [session.declare_subscriber(k, lambda s: say(key=str(s.key_expr), hex=s.payload.to_bytes().hex()))
        for k in plan["subscribe"]]
keep += [session.liveliness().declare_subscriber(
    k, lambda s: say(alive=str(s.key_expr), put=s.kind == zenoh.SampleKind.PUT), history=True) for k in plan["watch"]]
say(ready=True)
sys.stdin.read()
session.close()
"""


def _start(prefix: list[str], env: dict[str, str], log: Path, stdout: int | None = None) -> subprocess.Popen[bytes]:
    """A process on a host of the lab, its stderr (and stdout unless piped) in `log`."""
    with open(log, "wb") as handle:
        return subprocess.Popen(
            prefix,
            env={**os.environ, **env, "PYTHONPATH": _pythonpath(), "PYTHONUNBUFFERED": "1"},
            stdout=handle if stdout is None else stdout,
            stderr=handle,
            cwd=ROOT,
        )


def _observer(net: NetLab, certs: Path, tmp: Path, plan: dict[str, list[str]], name: str) -> Peer:
    """A recorder-role peer on the desk, running OBSERVER."""
    env = client_env(client_file("recorder", certs, tmp / "zenoh"), ROUTER_ENDPOINT)
    return Peer(net.exec_prefix("desk"), env, plan, tmp / f"{name}.log", script=OBSERVER)


DRAIN_S = 90.0
"""How long a service may take to drain its queues after the fuzzers end: on a loaded 2-core machine the
gateway was measured still counting (99.8 % of its puts) after 30 s. Waiting stops as soon as the counts
are reached, so the bound costs time only where a service is slow."""


def _accounted(health: ServiceHealth) -> int:
    """Messages a service took and dropped: refused as malformed, or evicted from a full queue unread."""
    return health.counters.get("bad_messages", 0) + health.counters.get("queue_dropped", 0)


def _health_of_every_service(
    net: NetLab, certs: Path, tmp: Path, name: str, until: dict[str, int] | None = None
) -> dict[str, ServiceHealth]:
    """Board role -> its service's latest well-formed health, read by a fresh observer: the first one of
    each, or with `until`, the first whose accounted drops reach `until[role]` (DRAIN_S at most, then the
    latest), since a service may still be draining its queues when the fuzzers end."""
    plan = {"subscribe": [K.health(s, "*") for s in SERVICES.values()], "watch": []}
    observer = _observer(net, certs, tmp, plan, name)
    keys = {K.health(service, CAMERA if role == "vision" else "0"): role for role, service in SERVICES.items()}
    latest: dict[str, ServiceHealth] = {}
    deadline = time.monotonic() + DRAIN_S
    try:
        seen = 0
        while True:
            events = observer.events[seen:]
            seen += len(events)
            for event in events:
                role = keys.get(event.get("key", ""))
                if role is None:
                    continue
                try:
                    latest[role] = decode_checked(bytes.fromhex(event["hex"]), ServiceHealth)
                except Exception:  # a fuzzer's malformed health on the same key
                    continue
            wanted = until or {}
            done = len(latest) == len(SERVICES) and all(_accounted(latest[r]) >= n for r, n in wanted.items())
            if done or (time.monotonic() > deadline and len(latest) == len(SERVICES)):
                return latest
            assert time.monotonic() < deadline + 30, f"no health from {sorted(set(keys.values()) - set(latest))}"
            time.sleep(0.2)
    finally:
        observer.close()


def _given(puts: int) -> dict[str, int]:
    """Board role -> how many malformed messages the fuzzers put on the keys its service subscribes to."""
    reads = {
        "gateway": [K.command("*"), K.estop(), K.estop_release()],
        "apf": [K.observation("*"), K.chasers(), K.status("*"), K.reply("*"), K.mission_control()],
    }
    fuzzed = [k for keys in ROLE_KEYS.values() for k in keys]
    given: dict[str, int] = {}
    for role, patterns in reads.items():
        exprs = [zenoh.KeyExpr(p) for p in patterns]
        given[role] = puts * sum(1 for k in fuzzed if any(e.includes(zenoh.KeyExpr(k)) for e in exprs))
    return given


@pytest.mark.netns
@pytest.mark.slow
def test_malformed_puts_from_every_role_leave_every_service_up_and_no_drone_moved(tmp_path: Path) -> None:
    reason = unavailable()
    if reason is not None:
        pytest.skip(reason)
    certs = make_certs(tmp_path / "certs", [HOSTS["router"][0]])
    shared = {"MARVIN_LAB": "orion", "MARVIN_LOG_FORMAT": "json", "MARVIN_CLOCK": "wall", "MARVIN_INSTANCE": "0"}
    bin_dir = Path(sys.executable).parent
    services: dict[str, subprocess.Popen[bytes]] = {}
    fuzzers: dict[str, subprocess.Popen[bytes]] = {}
    results: dict[str, dict[str, float]] = {}
    with NetLab(HOSTS) as net, open(tmp_path / "drones.log", "wb") as drones_log:
        router = start_router(net.exec_prefix("router"), certs, ROUTER_ENDPOINT, tmp_path / "router.log")
        drones = subprocess.Popen(
            [*net.exec_prefix("drones"), sys.executable, "-c", DRONES_SCRIPT, ",".join(HOSTS["drones"])],
            env={**os.environ, "PYTHONPATH": _pythonpath(), "PYTHONUNBUFFERED": "1"},
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=drones_log,
            cwd=ROOT,
        )
        observer = None
        try:
            assert drones.stdout is not None and json.loads(drones.stdout.readline())["ready"]
            for role, (command, settings) in _service_plan(tmp_path).items():
                config = client_file(role, certs, tmp_path / "zenoh")
                env = {**shared, **client_env(config, ROUTER_ENDPOINT), **settings}
                argv = [*net.exec_prefix(role), str(bin_dir / command[0]), *command[1:]]
                services[role] = _start(argv, env, tmp_path / f"{role}.log")
            watch = [K.alive(service, "*") for service in SERVICES.values()]
            observer = _observer(net, certs, tmp_path, {"subscribe": [], "watch": watch}, "observer")
            for service in SERVICES.values():
                observer.wait_for(lambda e, s=service: e.get("put") and f"/alive/{s}/" in e.get("alive", ""), 60)
            before = _health_of_every_service(net, certs, tmp_path, "health-before")

            started = time.monotonic()
            for role in FUZZED_ROLES:
                env = {**shared, **client_env(client_file(role, certs, tmp_path / "zenoh"), ROUTER_ENDPOINT)}
                argv = [*net.exec_prefix("desk"), sys.executable, "-m", "tools.bus_fuzz", "--puts", str(FUZZ_PUTS)]
                fuzzers[role] = _start([*argv, *ROLE_KEYS[role]], env, tmp_path / f"fuzz-{role}.log", subprocess.PIPE)
            for role, fuzzer in fuzzers.items():
                out, _ = fuzzer.communicate(timeout=600)
                assert fuzzer.returncode == 0, f"{role}'s fuzzer: {(tmp_path / f'fuzz-{role}.log').read_text()[-2000:]}"
                results[role] = json.loads(out.decode().strip().splitlines()[-1])
            fuzz_s = time.monotonic() - started

            for role, process in services.items():
                assert process.poll() is None, f"{role} died: {(tmp_path / f'{role}.log').read_text()[-2000:]}"
            dropped = [e["alive"] for e in observer.events if "alive" in e and not e["put"]]
            assert not dropped, f"liveliness lost under the fuzz: {dropped}"
            given = {role: _accounted(before[role]) + n for role, n in _given(FUZZ_PUTS).items()}
            after = _health_of_every_service(net, certs, tmp_path, "health-after", until=given)
        finally:
            if observer is not None:
                observer.close()
            for process in [*fuzzers.values(), *services.values()]:
                stop(process)
            stop(router)
            assert drones.stdin is not None and drones.stdout is not None
            drones.stdin.close()
            drone_lines = drones.stdout.read().decode().strip().splitlines()
            drones.wait(timeout=10)
    drone_report = json.loads(drone_lines[-1])

    def grew(role: str, counter: str) -> int:
        return after[role].counters.get(counter, 0) - before[role].counters.get(counter, 0)

    bad = {role: grew(role, "bad_messages") for role in SERVICES}
    dropped = {role: grew(role, "queue_dropped") for role in SERVICES}
    report = {"puts": {r: v["puts"] for r, v in results.items()}, "fuzz_s": round(fuzz_s, 1), "bad_counted": bad}
    report["queue_dropped"] = dropped
    report["drone_verbs"] = drone_report["verbs"]
    print(f"\nfuzz report: {json.dumps(report)}")
    for role, result in results.items():
        assert result["puts"] == FUZZ_PUTS * len(ROLE_KEYS[role]), result
    for role, health in after.items():
        assert health.state in ("running", "degraded"), f"{role}: {health}"
    assert "takeoff" not in drone_report["verbs"] and "emergency" not in drone_report["verbs"], drone_report
    assert drone_report["flying"] == [], drone_report
    # Each service was given the malformed puts on the keys it reads and dropped every one: refused as bad,
    # or evicted unread from a full queue; no handler ever saw one.
    for role, count in _given(FUZZ_PUTS).items():
        assert bad[role] > 0 and bad[role] + dropped[role] >= count, f"{role}: {bad[role]} + {dropped[role]} of {count}"
    for role in SERVICES:
        assert grew(role, "handler_errors") == 0, f"{role}: {after[role].counters}"
