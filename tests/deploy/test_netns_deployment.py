"""The board files (deploy/compose/), run as the lab would run them, without a Docker engine: every
service on "its own Pi" (a network namespace), plus one for the router and one for the simulated lab,
joined by veth links to a switch. Each runs the exact command and environment Docker Compose resolves
from its board's file. One campaign test runs end to end across those hosts; midway the vision board's
cable is pulled for a few seconds.

Substitutions, each what a container would see: the eclipse/zenoh router image -> `marvin router`
(the same protocol); named volumes -> folders under tmp_path; variables -> this network's addresses;
the hardware -> the development stack's simulated lab, on its own host, dialling the router board.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

from tests.deploy.compose import (
    BOARD_FILES,
    DEV_STACK,
    NO_COMPOSE,
    ROOT,
    ComposeService,
    compose_binary,
    load_compose,
    read_env_file,
)
from tools.netns import NetLab, unavailable

pytestmark = [pytest.mark.netns, pytest.mark.slow]

NET = "10.77.41"
HOSTS = {
    "router": [f"{NET}.10"],
    "sim": [f"{NET}.20", f"{NET}.21", f"{NET}.22", f"{NET}.23"],
    "vision": [f"{NET}.31"],
    "tracker-bridge": [f"{NET}.32"],
    "apf": [f"{NET}.33"],
    "tello-gateway": [f"{NET}.34"],
}
ROUTER = f"tcp/{NET}.10:7447"
VARIABLES = {
    "MARVIN_CLOCK": "bus",
    "ROUTER_ENDPOINT": ROUTER,
    "VISION_SOURCE": "synthetic",
    "MOTIVE_ADDRESS": f"{NET}.20",
    "MOTIVE_LOCAL_ADDRESS": f"{NET}.32",
    "MOTIVE_MULTICAST": "false",
    "TELLO_DRONES": f"d1={NET}.21,d2={NET}.22,d3={NET}.23",
    "GATEWAY_INSTANCE": "gw-a",
    "TELLO_LISTEN_HOST": f"{NET}.34",
    "INSECURE_BUS_REASON": "the plain-profile drill, on the test's own namespaces",
    "SIM_TESTS": "1",
    "SIM_DRONE_BASE": f"{NET}.21",
    "SIM_NATNET_ADDRESS": f"{NET}.20",
    "SIM_RATE": "1",  # real time, so the cable can be pulled mid-mission on a wall-clock schedule
}
CUT_HOST, CUT_AFTER_S, CUT_FOR_S = "vision", 5.0, 4.0


def _lab() -> dict[str, ComposeService]:
    """Every board's service from its own file, and the development stack's simulated lab."""
    dev = {s.name: s for s in load_compose(DEV_STACK, VARIABLES)}
    # The simulated camera's pose, as the development stack gives it, is this lab's measured one.
    variables = {**VARIABLES, "CAMERA_EXTRINSICS": dev["vision"].environment["MARVIN_EXTRINSICS_MATRIX"]}
    # The plain-TCP lab with one router: the secure profile's router board has a test of its own
    # (test_secure_netns.py), and the second router's board its drills (test_router_drills.py).
    tested_elsewhere = {"second-router"}
    boards = [path for path in BOARD_FILES if path.stem not in tested_elsewhere]
    services = {s.name: s for path in boards for s in load_compose(path, variables)}
    lab = dev["sim-lab"]
    lab.environment["MARVIN_ZENOH_CONNECT"] = ROUTER  # on one host it is the loopback router; here, the board
    return {**services, "sim-lab": lab}


def _volume(text: str, root: Path) -> str:
    return text.replace("/var/lib/marvin", str(root))


def _messages(path: Path) -> list[tuple[str, dict]]:
    with open(path, "rb") as handle:
        return [
            (c.topic, json.loads(m.data))
            for _s, c, m in make_reader(handle).iter_messages()
            if c.message_encoding == "json" and c.topic.startswith("marvin/")
        ]


@pytest.mark.skipif(unavailable() is not None, reason=f"{unavailable()}")
@pytest.mark.skipif(compose_binary() is None, reason=NO_COMPOSE)
def test_compose_deployment_across_namespaces_survives_a_pulled_cable(tmp_path: Path) -> None:
    services = _lab()
    assert set(HOSTS) == {*services} - {"sim-lab"} | {"sim"}
    bin_dir = Path(sys.executable).parent
    processes: dict[str, subprocess.Popen[bytes]] = {}
    with NetLab(HOSTS) as net:
        try:
            router_env = read_env_file(ROOT / "deploy" / "lab.env")
            plan = {"router": (["marvin", "router", "--listen", ROUTER], router_env)}
            for name, service in services.items():
                if name != "router":
                    host = "sim" if name == "sim-lab" else name
                    plan[host] = ([_volume(c, tmp_path) for c in service.command], service.environment)
            for host in ["router", "tello-gateway", "tracker-bridge", "apf", "vision", "sim"]:
                command, env = plan[host]
                env = {k: _volume(v, tmp_path) for k, v in env.items()}
                argv = [str(bin_dir / command[0]), *command[1:]]
                log = open(tmp_path / f"{host}.log", "wb")  # noqa: SIM115 - the child owns it
                processes[host] = subprocess.Popen(
                    [*net.exec_prefix(host), *argv],
                    env={**os.environ, **env, "PYTHONUNBUFFERED": "1"},
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    cwd=ROOT,
                )
                log.close()
                if host == "router":
                    time.sleep(1.0)
            sim = processes["sim"]
            started = time.monotonic()
            cut_done = False
            while sim.poll() is None and time.monotonic() - started < 400:
                elapsed = time.monotonic() - started
                if not cut_done and elapsed > CUT_AFTER_S:
                    net.set_link(CUT_HOST, False)
                    time.sleep(CUT_FOR_S)
                    net.set_link(CUT_HOST, True)
                    cut_done = True
                time.sleep(0.2)
            assert sim.poll() is not None, "the campaign did not finish"
            for host, process in processes.items():
                if host != "sim":
                    assert process.poll() is None, f"{host} died; see {tmp_path / (host + '.log')}"
            # Each board's healthcheck, run as its container would: on its host, in its environment.
            for name, service in services.items():
                if service.healthcheck:
                    check = [str(bin_dir / service.healthcheck[1]), *service.healthcheck[2:]]
                    env = {**os.environ, **service.environment}
                    result = subprocess.run([*net.exec_prefix(name), *check], env=env, capture_output=True, timeout=60)
                    assert result.returncode == 0, f"{name}: {result.stdout.decode()}{result.stderr.decode()}"
        finally:
            for process in processes.values():
                if process.poll() is None:
                    process.terminate()
            for process in processes.values():
                try:
                    process.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    process.kill()
    summaries = list((tmp_path / "runs").glob("summary.json"))
    assert summaries, f"no summary; sim log: {(tmp_path / 'sim.log').read_text()[-2000:]}"
    summary = json.loads(summaries[0].read_text())
    test = summary["tests"][0]
    # The deployment is what is tested: guidance's own word says the mission ran (the truth judges elsewhere).
    outcomes = [d["guidance_outcome"] for d in test["drones"]]
    assert all(o in ("docked", "inspection_orbit") for o in outcomes), test
    assert test["contacts"] == []
    # While the camera board was unplugged guidance held (no new moves) and then resumed.
    messages = _messages(tmp_path / "runs" / "test-01" / "bus.mcap")
    holds = [
        (m["header"]["stamp_mono_ns"], m["event"]["held"])
        for t, m in messages
        if t.endswith("apf/events") and m["event"]["type"] == "hold"
    ]
    cut_holds = [i for i, (stamp, held) in enumerate(holds) if held and stamp > 2e9]  # not the start-up wait
    assert cut_holds, f"no hold after the cable was pulled: {holds}"
    start = holds[cut_holds[0]][0]
    ends = [stamp for stamp, held in holds[cut_holds[0] :] if not held]
    assert ends, "guidance never resumed"
    moves_during = [
        m
        for t, m in messages
        if "/apf/cmd/" in t and m["action"]["type"] == "go" and start < m["header"]["stamp_mono_ns"] < ends[0]
    ]
    assert not moves_during, f"{len(moves_during)} moves sent while the camera was gone"
