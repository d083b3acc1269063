"""E-stop drills with the default settings, each party on its own host (network namespaces), every bus message
through the router: the simulated Tellos, the real gateway service, a stand-in APF that holds a guidance
token and takes the drones off, and `marvin mission estop` / `release` run as an operator would, with the
lab's `gateways` setting naming the one gateway and its drones. Bench roles and addresses: bench/estop.py.

- 50 % of the datagrams to the drones lost: every drone confirmed down within 2 s, the command exits 0;
- the drones' link gone: the e-stop is reported unconfirmed (exit 1, each drone named) and every drone lands
  itself 15 s after the last command it heard (down one landing later); with the link back, the e-stop
  confirms them down;
- the gateway killed and restarted while e-stopped: still e-stopped (a takeoff refused) until a release.

Each measured time is printed (`pytest -s`)."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
import uuid
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

from bench.estop import (
    DRONE_IPS,
    EXPECTED_GATEWAYS,
    HOSTS,
    ROOT,
    ROUTER,
    _client_env,
    _lines,
    _started,
    _wait_line,
    gateway_environment,
)
from sim.drone import DroneParams, TelloDrone
from tools.netns import NetLab, unavailable

pytestmark = [pytest.mark.netns, pytest.mark.slow]

BENCH = str(ROOT / "bench" / "estop.py")
CONFIRMED = re.compile(r"every drone of tello_gateway/\S+ confirmed down in ([0-9.]+) ms")


@dataclass
class DrillLab:
    net: NetLab
    lab: str
    logs: Path
    env: dict[str, str]
    drones: subprocess.Popen
    guidance: subprocess.Popen
    drone_lines: list[str] = field(default_factory=list)
    guidance_lines: list[str] = field(default_factory=list)
    gateway: subprocess.Popen | None = None

    def marvin(self, *args: str, timeout_s: float = 60.0) -> subprocess.CompletedProcess[str]:
        """`marvin ARGS` on the operator's host, with the lab's expected gateways."""
        env = {**os.environ, **self.env, "MARVIN_GATEWAYS": json.dumps(EXPECTED_GATEWAYS)}
        return subprocess.run(
            [*self.net.exec_prefix("operator"), sys.executable, "-m", "services.cli", *args],
            env=env,
            cwd=ROOT,
            capture_output=True,
            text=True,
            timeout=timeout_s,
        )

    def drones_say(self, line: str) -> None:
        assert self.drones.stdin is not None
        self.drones.stdin.write(f"{line}\n".encode())
        self.drones.stdin.flush()

    def landed(self) -> dict[str, tuple[int, int]]:
        """Drone -> (when it came down, monotonic ns; its auto-landings then), the first time each did."""
        found: dict[str, tuple[int, int]] = {}
        for line in list(self.drone_lines):
            if line.startswith("landed "):
                _, drone, at, auto = line.split()
                found.setdefault(drone, (int(at), int(auto)))
        return found

    def takeoff_reply(self) -> str:
        """A takeoff to d1 from the stand-in APF: `reply <outcome> <detail>`."""
        before = len(self.guidance_lines)
        assert self.guidance.stdin is not None
        self.guidance.stdin.write(b"takeoff\n")
        self.guidance.stdin.flush()
        deadline = time.monotonic() + 40.0
        while time.monotonic() < deadline:
            answers = [x for x in self.guidance_lines[before:] if x.startswith("reply ")]
            if answers:
                return answers[0]
            time.sleep(0.05)
        raise AssertionError("the stand-in APF got no reply to its takeoff")

    def start_gateway(self) -> subprocess.Popen:
        log = open(self.logs / "gateway.log", "ab")  # noqa: SIM115 - the child owns it
        self.gateway = subprocess.Popen(
            [*self.net.exec_prefix("gateway"), sys.executable, "-m", "services.tello_gateway"],
            env={**os.environ, **gateway_environment(self.env, self.logs)},
            stdout=log,
            stderr=subprocess.STDOUT,
            cwd=ROOT,
        )
        log.close()
        return self.gateway


@contextmanager
def drill_lab(tmp_path: Path) -> Iterator[DrillLab]:
    """Router, drones, gateway and the stand-in APF up, every drone airborne."""
    lab = f"d{uuid.uuid4().hex[:6]}"
    env = _client_env(lab)
    with NetLab(HOSTS) as net, ExitStack() as stack:
        router_argv = [sys.executable, "-m", "services.cli", "router", "--listen", ROUTER]
        router = stack.enter_context(_started(net, "router", router_argv, env, tmp_path / "router.log"))
        router_lines: list[str] = []
        _lines(router, router_lines)
        deadline = time.monotonic() + 30.0
        while not any(x.startswith("zenoh router listening") for x in router_lines):
            assert router.poll() is None and time.monotonic() < deadline, "the router did not start"
            time.sleep(0.05)
        drones = stack.enter_context(
            _started(net, "drones", [sys.executable, BENCH, "drones"], env, tmp_path / "drones.log")
        )
        drone_lines: list[str] = []
        _lines(drones, drone_lines)
        _wait_line(drone_lines, "ready", drones, 30, "the simulated drones")
        guidance_argv = [sys.executable, BENCH, "guidance", "--lab", lab]
        guidance = stack.enter_context(_started(net, "apf", guidance_argv, env, tmp_path / "guidance.log"))
        drill = DrillLab(net, lab, tmp_path, env, drones, guidance, drone_lines)
        _lines(guidance, drill.guidance_lines)
        drill.start_gateway()
        try:
            _wait_line(drill.guidance_lines, "airborne", guidance, 90, "the drones' takeoff")
            yield drill
        finally:
            if drill.gateway is not None and drill.gateway.poll() is None:
                drill.gateway.send_signal(signal.SIGTERM)
                try:
                    drill.gateway.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    drill.gateway.kill()


def _wait_landed(drill: DrillLab, timeout_s: float) -> dict[str, tuple[int, int]]:
    deadline = time.monotonic() + timeout_s
    while len(drill.landed()) < len(DRONE_IPS) and time.monotonic() < deadline:
        time.sleep(0.05)
    return drill.landed()


skip_without_netns = pytest.mark.skipif(unavailable() is not None, reason=f"{unavailable()}")


@skip_without_netns
def test_with_half_the_datagrams_to_the_drones_lost_every_drone_is_confirmed_down_within_2_s(tmp_path: Path) -> None:
    with drill_lab(tmp_path) as drill:
        drill.drones_say("loss 0.5")
        started = time.monotonic_ns()
        done = drill.marvin("mission", "estop", "--reason", "drill: half lost", "--sender", "drill")
        landed = _wait_landed(drill, 10.0)
    assert done.returncode == 0, done.stdout + done.stderr
    confirmed = CONFIRMED.search(done.stdout)
    assert confirmed is not None, done.stdout
    confirmed_s = float(confirmed.group(1)) / 1e3
    assert sorted(landed) == sorted(DRONE_IPS) and all(auto == 0 for _at, auto in landed.values())
    print(
        f"\ndrill 50 % loss: every drone confirmed down {confirmed_s:.2f} s after the first e-stop put; "
        f"down {max(at for at, _a in landed.values()) * 1e-9 - started * 1e-9:.2f} s after the command started"
    )
    assert confirmed_s <= 2.0, done.stdout


def model_landing_s() -> float:
    """How long the simulated Tello takes to land from its takeoff height (its own auto-land flies the same
    descent): the part of "down" that no e-stop can shorten."""
    drone = TelloDrone("d1", (0.0, 0.0, -1.0), np.random.default_rng(0), floor_z_m=-1.0)
    drone.sdk_mode = True
    drone.takeoff()
    while drone.busy:
        drone.step(0.01)
    drone.land()
    steps = 0
    while drone.mode != "landed":
        drone.step(0.01)
        steps += 1
    return steps * 0.01


AUTO_LAND_S = DroneParams().auto_land_s
"""The Tello lands itself after this long without a command (the SDK 2.0 user guide's 15 s)."""
SCHEDULING_S = 0.3
"""The drone process's 10 ms world step and 10 ms watcher, on a loaded machine: what a time read off its
output may lag the model's own."""


@skip_without_netns
def test_with_the_drones_link_gone_the_estop_is_unconfirmed_and_each_drone_lands_itself(tmp_path: Path) -> None:
    """Cut right after the takeoffs, the last command each drone heard is the cut's moment: each starts
    landing itself 15 s later and is down one landing later. Nothing the gateway sends reaches it, so the
    issue's "down within 16 s" holds only for a drone whose landing takes under 1 s; the model's takes
    `model_landing_s()` (about 2.1 s at 0.5 m/s from 80 cm), and the printed times say where it stands."""
    with drill_lab(tmp_path) as drill:
        drill.net.set_link("drones", False)
        cut_ns = time.monotonic_ns()
        done = drill.marvin("mission", "estop", "--timeout", "5", "--reason", "drill: link gone", "--sender", "drill")
        landed = _wait_landed(drill, 30.0)
        drill.net.set_link("drones", True)
        again = drill.marvin("mission", "estop", "--reason", "drill: link back", "--sender", "drill")
    assert done.returncode == 1, done.stdout + done.stderr
    for drone_id in DRONE_IPS:
        assert f"{drone_id} not confirmed down within 5 s" in done.stderr, done.stderr
    assert "link down" in done.stderr, done.stderr
    assert sorted(landed) == sorted(DRONE_IPS), landed
    assert all(auto == 1 for _at, auto in landed.values()), landed  # by their own auto-land, nothing else
    autoland = {line.split()[1]: int(line.split()[2]) for line in drill.drone_lines if line.startswith("autoland ")}
    started_s = max(autoland.values()) * 1e-9 - cut_ns * 1e-9
    down_s = max(at for at, _a in landed.values()) * 1e-9 - cut_ns * 1e-9
    landing_s = model_landing_s()
    print(
        f"\ndrill link gone: every drone landing itself {started_s:.2f} s after the cut, down {down_s:.2f} s after "
        f"it (the model's landing: {landing_s:.2f} s); the e-stop reported unconfirmed, exit 1"
    )
    assert started_s <= AUTO_LAND_S + SCHEDULING_S
    assert down_s <= AUTO_LAND_S + landing_s + SCHEDULING_S
    # The link back, the drones' own state (on the floor) confirms the e-stop.
    assert again.returncode == 0, again.stdout + again.stderr


@skip_without_netns
def test_a_gateway_restarted_while_estopped_is_still_estopped_until_released(tmp_path: Path) -> None:
    with drill_lab(tmp_path) as drill:
        done = drill.marvin("mission", "estop", "--reason", "drill: restart", "--sender", "drill")
        assert done.returncode == 0, done.stdout + done.stderr
        assert drill.gateway is not None
        drill.gateway.kill()  # a crash: compose restarts it
        drill.gateway.wait(timeout=10)
        restarted_ns = time.monotonic_ns()
        drill.start_gateway()
        refused = drill.takeoff_reply()
        refused_s = time.monotonic_ns() * 1e-9 - restarted_ns * 1e-9
        landed_before = len(drill.landed())
        released = drill.marvin("mission", "release", "--reason", "drill over", "--sender", "drill")
        flown = drill.takeoff_reply()
    assert refused == "reply rejected e-stop engaged", refused
    assert landed_before == len(DRONE_IPS)
    assert released.returncode == 0, released.stdout + released.stderr
    assert flown.startswith("reply ok"), flown
    print(f"\ndrill gateway restart: e-stopped again, a takeoff refused {refused_s:.2f} s after the restart")
