"""Failure drills of the lab's bus, in network namespaces with the default settings: two routers (the
router board and the second router board, docs/decisions/0016-router-failover.md), the gateway board as
deploy/compose/gateway.yaml runs it (`marvin-tello-gateway`, its environment as Compose resolves it, both
routers in ROUTER_ENDPOINT), three simulated Tellos on a host of their own, a guidance host and the
operator's.

Guidance here is a driver on the apf board's host: it holds the APF's liveliness token (`alive/apf/0`,
the instance the gateway watches), takes the drones off and then commands each at the APF's cadence (a
`stop` every GUIDANCE_PERIOD_S, what the APF sends a held chaser), over a session opened as every
service opens one. The drills and what each measures (wall clock, one machine):
- the first router killed mid-mission: the gateway's hover (if guidance is lost at all), no drone down,
  guidance heard again through the second router; then the e-stop given while that router is down: every
  drone down, and `marvin mission estop` acknowledged;
- the first router's link cut (its cable, not the process): the same;
- guidance frozen (SIGSTOP, its token held until its lease runs out), and hung with its token alive
  (its loop stopped, its session not): every drone landing within `safety.command_timeout_s` + 2 s.
Each prints its measured times (`pytest -s`); the assertions are the goals.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from dataclasses import dataclass
from pathlib import Path

import pytest

from services.tello_gateway.core import SafetySettings
from tests.deploy.compose import BOARD_DIR, NO_COMPOSE, ROOT, compose_binary, load_compose, read_env_file
from tools.netns import NetLab, unavailable

pytestmark = [
    pytest.mark.netns,
    pytest.mark.slow,
    pytest.mark.skipif(unavailable() is not None, reason=f"{unavailable()}"),
    pytest.mark.skipif(compose_binary() is None, reason=NO_COMPOSE),
]

NET = "10.77.52"
HOSTS = {
    "router": [f"{NET}.10"],
    "second-router": [f"{NET}.11"],
    "drones": [f"{NET}.21", f"{NET}.22", f"{NET}.23"],
    "apf": [f"{NET}.33"],
    "tello-gateway": [f"{NET}.34"],
    "operator": [f"{NET}.40"],
}
FIRST, SECOND = f"tcp/{NET}.10:7447", f"tcp/{NET}.11:7447"
BOTH = f"{FIRST},{SECOND}"
DRONES = ("d1", "d2", "d3")
GUIDANCE_PERIOD_S = 1.0
HOVER_GOAL_S = 2.5
"""The goal: a drone whose guidance is cut off by a router's loss hovers within this long of it."""
LAND_GOAL_S = SafetySettings().command_timeout_s + 2.0

# Guidance (see the module's docstring): one JSON line per event on stdout.
DRIVER = r"""
import json, os, signal, sys, threading, time
import zenoh
from schemas.common import Header
from schemas.registry import encode
from schemas.tello import DroneCommand, Stop, Takeoff
from services.common.bus import retry_connect, zenoh_config
from services.common.config import RuntimeConfig, load_config

config = load_config(RuntimeConfig, [], os.environ, prog="guidance")
session = zenoh.open(retry_connect(zenoh_config(config)))
prefix = f"marvin/{config.lab}"
token = session.liveliness().declare_token(f"{prefix}/alive/apf/0")
pubs = {d: session.declare_publisher(f"{prefix}/apf/cmd/{d}", congestion_control=zenoh.CongestionControl.BLOCK)
        for d in sys.argv[2].split(",")}
hung = threading.Event()  # SIGUSR1: a hung guidance loop, its session (and token) alive
signal.signal(signal.SIGUSR1, lambda *_: hung.set())
seq = 0
def send(drone, action):
    global seq
    seq += 1
    header = Header(stamp_mono_ns=time.monotonic_ns(), stamp_wall_ns=time.time_ns(), seq=seq, source="apf/0")
    pubs[drone].put(encode(DroneCommand(header=header, drone_id=drone, command_id=seq, action=action)))
time.sleep(1.0)
for drone in pubs:
    send(drone, Takeoff())
print(json.dumps({"takeoff": time.time()}), flush=True)
time.sleep(8.0)  # a Tello's takeoff: a `stop` before it ends would cut it short
print(json.dumps({"guiding": time.time()}), flush=True)
while not hung.is_set():
    for drone in pubs:
        send(drone, Stop())
    time.sleep(float(sys.argv[1]))
print(json.dumps({"hung": time.time()}), flush=True)
while True:
    time.sleep(1)
"""

# The operator's view: every DroneStatus and CommandReply, one JSON line each.
OBSERVER = r"""
import json, os, time
import zenoh
from schemas.registry import decode_checked
from schemas.tello import CommandReply, DroneStatus
from services.common.bus import retry_connect, zenoh_config
from services.common.config import RuntimeConfig, load_config

config = load_config(RuntimeConfig, [], os.environ, prog="observer")
session = zenoh.open(retry_connect(zenoh_config(config)))
prefix = f"marvin/{config.lab}"
def status(sample):
    s = decode_checked(sample.payload.to_bytes(), DroneStatus)
    print(json.dumps({"status": s.drone_id, "flying": s.flying, "error": s.last_error, "at": time.time()}), flush=True)
def reply(sample):
    r = decode_checked(sample.payload.to_bytes(), CommandReply)
    print(json.dumps({"reply": r.drone_id, "outcome": r.outcome, "at": time.time()}), flush=True)
keep = [session.declare_subscriber(f"{prefix}/tello/*/status", status),
        session.declare_subscriber(f"{prefix}/tello/*/reply", reply)]
while True:
    time.sleep(1)
"""


@dataclass
class Rig:
    net: NetLab
    tmp: Path
    processes: dict[str, subprocess.Popen[bytes]]
    env: dict[str, str]

    def lines(self, host: str) -> list[dict]:
        found = []
        for line in (self.tmp / f"{host}.log").read_text(errors="replace").splitlines():
            if line.startswith("{"):
                try:
                    found.append(json.loads(line))
                except json.JSONDecodeError:
                    continue
        return found

    def statuses(self, since: float) -> list[dict]:
        return [e for e in self.lines("operator") if "status" in e and e["at"] >= since]

    def flying(self, since: float) -> dict[str, bool]:
        last: dict[str, bool] = {}
        for event in self.statuses(since):
            last[event["status"]] = event["flying"]
        return last

    def wait(self, predicate, timeout_s: float) -> bool:  # type: ignore[no-untyped-def]
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if predicate():
                return True
            time.sleep(0.1)
        return predicate()

    def hovered_at(self, since: float) -> float | None:
        """When the gateway first told a drone to hover after `since` (its log: watchdog or guidance gone)."""
        stamps = [
            e["ts"]
            for e in self.lines("tello-gateway")
            if e.get("ts", 0) >= since and ("hovering" in e.get("msg", "") or "hovers" in e.get("msg", ""))
        ]
        return min(stamps) if stamps else None

    def landed_at(self, since: float) -> dict[str, float]:
        """Per drone, the first status after `since` that shows it on the floor."""
        down: dict[str, float] = {}
        for event in self.statuses(since):
            if not event["flying"]:
                down.setdefault(event["status"], event["at"])
        return down

    def landing_begun_at(self, since: float) -> dict[str, float]:
        begun: dict[str, float] = {}
        for event in self.statuses(since):
            if event["error"].startswith("landing:") or not event["flying"]:
                begun.setdefault(event["status"], event["at"])
        return begun

    def run(self, host: str, argv: list[str], timeout_s: float = 30.0) -> subprocess.CompletedProcess[bytes]:
        return subprocess.run(
            [*self.net.exec_prefix(host), *argv], env=self.env, capture_output=True, timeout=timeout_s, cwd=ROOT
        )


def _gateway_env() -> dict[str, str]:
    variables = {
        "ROUTER_ENDPOINT": BOTH,
        "TELLO_DRONES": ",".join(f"{d}={NET}.{21 + k}" for k, d in enumerate(DRONES)),
        "TELLO_LISTEN_HOST": f"{NET}.34",
        "GATEWAY_INSTANCE": "gw-a",
        "INSECURE_BUS_REASON": "the plain-profile drill (the secure one: test_secure_failover.py)",
        "MARVIN_CLOCK": "wall",
    }
    (service,) = load_compose(BOARD_DIR / "gateway.yaml", variables)
    return service.environment


@contextmanager
def rig(tmp_path: Path) -> Iterator[Rig]:
    bin_dir = Path(sys.executable).parent
    lab = {**read_env_file(ROOT / "deploy" / "lab.env"), "MARVIN_LAB": "drill"}
    base = {**os.environ, **lab, "PYTHONUNBUFFERED": "1", "PYTHONPATH": str(ROOT)}
    client = {**base, "MARVIN_ZENOH_CONNECT": BOTH}
    plan: list[tuple[str, list[str], dict[str, str]]] = [
        ("router", [str(bin_dir / "marvin"), "router", "--listen", FIRST], base),
        (
            "second-router",
            [str(bin_dir / "marvin"), "router", "--listen", SECOND],
            {**base, "MARVIN_ZENOH_CONNECT": FIRST},
        ),
        ("drones", [str(bin_dir / "marvin"), "sim", "tello", "--drones", "3", "--drone-base", f"{NET}.21"], base),
        (
            "tello-gateway",
            [str(bin_dir / "marvin-tello-gateway")],
            # Its state volume (the latched e-stop) is the drill's own, not the board's /var/lib/marvin.
            {**base, **_gateway_env(), "MARVIN_LAB": "drill", "MARVIN_STATE_DIR": str(tmp_path / "gateway-state")},
        ),
        ("operator", [sys.executable, "-c", OBSERVER], client),
    ]
    processes: dict[str, subprocess.Popen[bytes]] = {}
    with NetLab(HOSTS) as net:
        try:
            for host, argv, env in plan:
                with open(tmp_path / f"{host}.log", "wb") as log:
                    processes[host] = subprocess.Popen(
                        [*net.exec_prefix(host), *argv], env=env, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT
                    )
                if host.endswith("router"):
                    time.sleep(1.0)
            made = Rig(net, tmp_path, processes, client)
            assert made.wait(lambda: len(made.flying(0.0)) == 3, 30.0), "the gateway never spoke"
            with open(tmp_path / "apf.log", "wb") as log:
                processes["apf"] = subprocess.Popen(
                    [*net.exec_prefix("apf"), sys.executable, "-c", DRIVER, str(GUIDANCE_PERIOD_S), ",".join(DRONES)],
                    env=client,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    cwd=ROOT,
                )
            started = time.time()
            assert made.wait(lambda: made.flying(started) == dict.fromkeys(DRONES, True), 30.0), "no takeoff"
            assert made.wait(lambda: any("guiding" in e for e in made.lines("apf")), 30.0), "no guidance"
            time.sleep(3.0)  # guided flight at the APF's cadence
            yield made
        finally:
            for process in processes.values():
                if process.poll() is None:
                    with suppress(ProcessLookupError):
                        process.send_signal(signal.SIGCONT)
                    process.terminate()
            for process in processes.values():
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    process.kill()


def _guided_through_the_loss(drill: Rig, lost_at: float, name: str) -> None:
    """After the first router's loss: hover within HOVER_GOAL_S if guidance was cut off at all, no drone
    down, and guidance's commands answered again (through the second router)."""
    answered = lambda: [e for e in drill.lines("operator") if "reply" in e and e["at"] > lost_at + 0.2]  # noqa: E731
    assert drill.wait(lambda: len({e["reply"] for e in answered()}) == 3, 10.0), f"{name}: guidance never back"
    back_s = min(e["at"] for e in answered()) - lost_at
    time.sleep(2.0)
    hovered = drill.hovered_at(lost_at)
    hover_s = None if hovered is None else hovered - lost_at
    print(f"\n{name}: hover {'none needed' if hover_s is None else f'{hover_s:.2f} s'}, guidance back {back_s:.2f} s")
    assert hover_s is None or hover_s <= HOVER_GOAL_S, f"{name}: hovered {hover_s:.2f} s after the loss"
    assert drill.flying(lost_at) == dict.fromkeys(DRONES, True), f"{name}: a drone came down"


def _estop_with_the_first_router_down(drill: Rig, name: str) -> None:
    bin_dir = Path(sys.executable).parent
    pressed = time.time()
    result = drill.run("operator", [str(bin_dir / "marvin"), "mission", "estop", "--reason", "drill", "--timeout", "5"])
    answered_s = time.time() - pressed
    output = result.stdout.decode() + result.stderr.decode()
    assert drill.wait(lambda: len(drill.landed_at(pressed)) == 3, 10.0), f"{name}: not every drone down: {output}"
    down_s = max(drill.landed_at(pressed).values()) - pressed
    print(f"{name}: e-stop with the first router down: answered {answered_s:.2f} s, every drone down {down_s:.2f} s")
    assert result.returncode == 0, output


def test_the_first_router_killed_mid_mission_then_the_estop(tmp_path: Path) -> None:
    with rig(tmp_path) as drill:
        lost_at = time.time()
        drill.processes["router"].kill()
        _guided_through_the_loss(drill, lost_at, "router killed")
        _estop_with_the_first_router_down(drill, "router killed")


def test_the_first_routers_link_cut_mid_mission_then_the_estop(tmp_path: Path) -> None:
    with rig(tmp_path) as drill:
        lost_at = time.time()
        drill.net.set_link("router", False)
        _guided_through_the_loss(drill, lost_at, "router link cut")
        _estop_with_the_first_router_down(drill, "router link cut")


@pytest.mark.parametrize(
    ("how", "sign"),
    [("frozen (SIGSTOP)", signal.SIGSTOP), ("hung, its token alive", signal.SIGUSR1)],
    ids=["sigstop", "token-alive"],
)
def test_stalled_guidance_lands_every_drone(tmp_path: Path, how: str, sign: signal.Signals) -> None:
    """SIGSTOP freezes the whole process, its Zenoh session too: its token goes with its lease. A hung loop
    (SIGUSR1 to the driver) keeps the token: only `safety.command_timeout_s` lands the drones."""
    with rig(tmp_path) as drill:
        frozen_at = time.time()
        os.kill(drill.processes["apf"].pid, sign)
        assert drill.wait(lambda: len(drill.landed_at(frozen_at)) == 3, LAND_GOAL_S + 10.0), "not every drone down"
        begun = drill.landing_begun_at(frozen_at)
        down = drill.landed_at(frozen_at)
        hovered = drill.hovered_at(frozen_at)
        print(
            f"\nguidance {how}: hover {hovered - frozen_at if hovered else float('nan'):.2f} s, landing begun "
            f"{max(begun.values()) - frozen_at:.2f} s, every drone down {max(down.values()) - frozen_at:.2f} s"
        )
        assert max(begun.values()) - frozen_at <= LAND_GOAL_S
        reasons = {e["status"]: e["error"] for e in drill.statuses(frozen_at) if e["error"].startswith("landing:")}
        if sign == signal.SIGUSR1:  # the token is alive: nothing but the silence can have landed them
            assert all(r.startswith("landing: no command from guidance") for r in reasons.values()), reasons
