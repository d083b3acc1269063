"""Tello gateway latency: bus command -> UDP datagram at the simulated drone, for 3 and 30 drones.

    .venv/bin/python bench/gateway.py [--commands 600]

Also, in the same run and against the same simulator: the bus command -> CommandReply round trip
through the gateway, a raw UDP round trip, and the DJITelloPy round trip as the baseline (DJITelloPy
binds local ports 8889/8890, so the simulator runs in a network namespace of its own; without root
that baseline is skipped with the reason printed). Goal: bus -> datagram p99 under 1 ms.
"""

from __future__ import annotations

import argparse
import json
import socket
import subprocess
import sys
import threading
import time
import uuid
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from schemas.tello import CommandReply, DroneCommand, Stop  # noqa: E402
from services.common.clock import WallClock  # noqa: E402
from services.common.service import ServiceContext  # noqa: E402
from services.tello_gateway.config import GatewayConfig  # noqa: E402
from services.tello_gateway.core import SafetySettings  # noqa: E402
from services.tello_gateway.service import TelloGateway  # noqa: E402
from sim.tello.simulator import TelloSimulator  # noqa: E402
from sim.world import World  # noqa: E402
from tools import netns  # noqa: E402


class TimedSimulator(TelloSimulator):
    """The simulator with a receive timestamp per datagram (the measurement hook, nothing else)."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.arrivals: dict[bytes, int] = {}

    def _on_datagram(self, drone_id: str, data: bytes, sender: tuple[str, int]) -> None:
        self.arrivals.setdefault(drone_id.encode(), time.perf_counter_ns())
        super()._on_datagram(drone_id, data, sender)


def percentiles(samples_ns: list[int]) -> str:
    ms = np.asarray(samples_ns, dtype=float) / 1e6
    return f"p50 {np.percentile(ms, 50):.3f} ms  p99 {np.percentile(ms, 99):.3f} ms  (n={len(ms)})"


def bench_gateway(n_drones: int, n_commands: int) -> tuple[list[int], list[int]]:
    world, lock, clock = World(), threading.RLock(), WallClock()
    ids = [f"d{i + 1}" for i in range(n_drones)]
    sim = TimedSimulator(world, lock, clock, {d: (f"127.0.1.{i + 2}", 0) for i, d in enumerate(ids)}, state_port=9)
    sim.start()
    drones = {d: "{}:{}".format(*sim.bound_address(d)) for d in ids}
    config = GatewayConfig(
        lab=f"b{uuid.uuid4().hex[:8]}",
        drones=drones,
        state_port=0,
        listen_host="127.0.0.1",
        safety=SafetySettings(watchdog_s=0.0),
    )
    replies: dict[int, int] = {}
    to_datagram: list[int] = []
    round_trip: list[int] = []
    try:
        with ServiceContext.open("tello_gateway", config, clock=clock) as ctx:
            gateway = TelloGateway(config, clock, ctx.bus, ctx.keys, ctx.health)
            gateway.start()
            sim.state_port = gateway.state_address[1]
            ctx.bus.subscribe(
                ctx.keys.reply("*"),
                lambda m, _k: replies.setdefault(m.command_id, time.perf_counter_ns()),
                schema=CommandReply,
            )
            publishers = {d: ctx.bus.publisher(ctx.keys.command(d), DroneCommand, block=True) for d in ids}
            time.sleep(1.5)  # handshakes done, Zenoh routes settled
            for command_id in range(n_commands):
                drone_id = ids[command_id % n_drones]
                publisher = publishers[drone_id]
                message = DroneCommand(
                    header=publisher.header(), drone_id=drone_id, command_id=command_id, action=Stop()
                )
                sim.arrivals.pop(drone_id.encode(), None)
                start = time.perf_counter_ns()
                publisher.put(message)
                deadline = time.monotonic() + 1.0
                while command_id not in replies and time.monotonic() < deadline:
                    time.sleep(0.0001)
                arrived = sim.arrivals.get(drone_id.encode())
                if arrived is not None:
                    to_datagram.append(arrived - start)
                if command_id in replies:
                    round_trip.append(replies[command_id] - start)
            gateway.close()
    finally:
        sim.close()
    return to_datagram, round_trip


DJITELLOPY_CLIENT = r"""
import json, logging, socket, sys, time
from djitellopy import Tello
Tello.LOGGER.setLevel(logging.WARNING)
host, n = sys.argv[1], int(sys.argv[2])
raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
raw.bind(("", 0))
raw.settimeout(2)
raw.sendto(b"command", (host, 8889)); raw.recvfrom(64)
raw_ns = []
for _ in range(n):
    t = time.perf_counter_ns(); raw.sendto(b"battery?", (host, 8889)); raw.recvfrom(64)
    raw_ns.append(time.perf_counter_ns() - t)
tello = Tello(host=host)
tello.connect()
tello_ns = []
for _ in range(n):
    t = time.perf_counter_ns(); tello.send_control_command("stop")
    tello_ns.append(time.perf_counter_ns() - t)
print(json.dumps({"raw": raw_ns, "djitellopy": tello_ns}))
"""


def bench_djitellopy(n_commands: int) -> dict[str, list[int]] | str:
    reason = netns.unavailable()
    if reason:
        return reason
    try:
        import djitellopy  # noqa: F401
    except ImportError:
        return "djitellopy (dev extra) is not installed"
    with netns.veth_namespace() as ns:
        sim = subprocess.Popen(
            [*ns.exec_prefix, sys.executable, "-m", "services.cli", "sim", "tello",
             "--bind", f"{ns.inner_ip}:8889", "--duration", "120"],
            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )  # fmt: skip
        try:
            time.sleep(1.5)
            client = subprocess.run(
                [sys.executable, "-c", DJITELLOPY_CLIENT, ns.inner_ip, str(n_commands)],
                cwd=ROOT, capture_output=True, text=True, timeout=120,
            )  # fmt: skip
        finally:
            sim.terminate()
            sim.wait(timeout=10)
    if client.returncode != 0:
        return f"djitellopy client failed: {client.stderr.strip()[-300:]}"
    return json.loads(client.stdout.strip().splitlines()[-1])


def _port_free(port: int) -> bool:
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        probe.bind(("", port))
        return True
    except OSError:
        return False
    finally:
        probe.close()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--commands", type=int, default=600)
    parser.add_argument("--baseline-commands", type=int, default=30)
    args = parser.parse_args()
    for n_drones in (3, 30):
        to_datagram, round_trip = bench_gateway(n_drones, args.commands)
        print(f"gateway, {n_drones:2d} drones: bus command -> UDP datagram   {percentiles(to_datagram)}")
        print(f"gateway, {n_drones:2d} drones: bus command -> CommandReply   {percentiles(round_trip)}")
    if not (_port_free(8889) and _port_free(8890)):
        print("baseline skipped: host UDP port 8889 or 8890 is taken (DJITelloPy needs both)")
        return 0
    baseline = bench_djitellopy(args.baseline_commands)
    if isinstance(baseline, str):
        print(f"baseline skipped: {baseline}")
        return 0
    print(f"raw UDP round trip (netns, same simulator):  {percentiles(baseline['raw'])}")
    print(f"djitellopy send_control_command round trip:  {percentiles(baseline['djitellopy'])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
