"""A third-party client flies the simulator: DJITelloPy 2.5.0 against `marvin sim tello` in its own netns."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from sim.tello import netns

ROOT = Path(__file__).resolve().parents[2]

# Runs in a subprocess: DJITelloPy binds 8889/8890 for the life of its process, with module globals.
CLIENT = r"""
import json, logging, sys
from djitellopy import Tello, TelloException
Tello.LOGGER.setLevel(logging.WARNING)
tello = Tello(host=sys.argv[1])
out = {}
tello.connect()
out["battery"] = tello.get_battery()
tello.takeoff()
out["height_after_takeoff"] = tello.get_height()
tello.go_xyz_speed(50, 0, 0, 50)
try:
    tello.go_xyz_speed(10, 10, 10, 50)
    out["refused"] = None
except TelloException as exc:
    out["refused"] = str(exc)
tello.land()
out["landed_height"] = tello.get_height()
tello.is_flying = False
print(json.dumps(out))
"""


def _host_ports_free() -> str | None:
    for port in (8889, 8890):
        probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            probe.bind(("", port))
        except OSError:
            return f"host UDP port {port} is taken (DJITelloPy needs it)"
        finally:
            probe.close()
    return None


@pytest.mark.netns
@pytest.mark.slow
def test_djitellopy_flies_the_simulator() -> None:
    pytest.importorskip("djitellopy", reason="djitellopy (dev extra) is not installed")
    reason = netns.unavailable() or _host_ports_free()
    if reason:
        pytest.skip(reason)
    with netns.veth_namespace() as ns:
        sim = subprocess.Popen(
            [*ns.exec_prefix, sys.executable, "-m", "services.cli", "sim", "tello",
             "--bind", f"{ns.inner_ip}:8889", "--rate", "4", "--duration", "60"],
            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        )  # fmt: skip
        try:
            client = subprocess.run(
                [sys.executable, "-c", CLIENT, ns.inner_ip], cwd=ROOT, capture_output=True, text=True, timeout=60
            )
        finally:
            sim.terminate()
            sim_output = sim.communicate(timeout=10)[0]
    assert client.returncode == 0, f"client failed:\n{client.stderr[-2000:]}\nsimulator:\n{sim_output[-2000:]}"
    result = json.loads(client.stdout.strip().splitlines()[-1])
    assert result["battery"] > 90
    assert 70 <= result["height_after_takeoff"] <= 90
    assert result["refused"] is not None and "out of range" in result["refused"]
    assert result["landed_height"] == 0
