"""`marvin sim tello`: simulated Tello drones on their own loopback addresses, in a world of their own.

    marvin sim tello --bind 127.0.0.2            # one drone `d1` on 127.0.0.2:8889
    marvin sim tello --drones 3 --drone-base 127.0.0.2 --rate 4

The world is stepped here at `--dt` simulated seconds, `--rate` times faster than real time, and a
ManualClock follows it, exactly as the simulated lab does with its shared world.
"""

from __future__ import annotations

import argparse
import ipaddress
import logging
import threading

from services.common.clock import ManualClock
from sim.lab import serve
from sim.tello.simulator import Address, TelloSimulator
from sim.world import World

log = logging.getLogger("marvin.sim.tello")
DEFAULT_PORT = 8889


def parse_bind(text: str, default_port: int = DEFAULT_PORT) -> Address:
    """`ADDR` or `ADDR:PORT` -> (addr, port); ValueError naming what is wrong."""
    host, sep, port_text = text.rpartition(":")
    if not sep:
        host, port_text = text, str(default_port)
    try:
        ipaddress.IPv4Address(host)
        port = int(port_text)
    except ValueError:
        raise ValueError(f"Expected ADDR[:PORT] with an IPv4 address, got {text!r}") from None
    if not 0 <= port <= 65535:
        raise ValueError(f"Expected a port in [0, 65535], got {port}")
    return host, port


def drone_addresses(count: int, base: str, port: int = DEFAULT_PORT, prefix: str = "d") -> dict[str, Address]:
    """`d1`, `d2`, ... on consecutive addresses from `base` (127.0.0.2, 127.0.0.3, ...)."""
    if count < 1:
        raise ValueError(f"Expected at least 1 drone, got {count}")
    first = ipaddress.IPv4Address(base)
    return {f"{prefix}{i + 1}": (str(first + i), port) for i in range(count)}


def register(parser: argparse.ArgumentParser) -> None:
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--bind", metavar="ADDR[:PORT]", help="one drone on this address (default 127.0.0.2:8889)")
    where.add_argument("--drone-base", metavar="ADDR", help="first address of --drones N consecutive ones")
    parser.add_argument("--drones", type=int, default=1, metavar="N", help="how many drones (with --drone-base)")
    parser.add_argument("--port", type=int, default=DEFAULT_PORT, help="command port of each drone")
    parser.add_argument("--state-port", type=int, default=8890, help="client port the state string goes to")
    parser.add_argument("--rate", type=float, default=1.0, help="simulated seconds per real second")
    parser.add_argument("--dt", type=float, default=0.01, help="world step, simulated seconds")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--duration", type=float, default=0.0, help="stop after this many real seconds (0: never)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    try:
        if args.drone_base:
            drones = drone_addresses(args.drones, args.drone_base, args.port)
        else:
            drones = {"d1": parse_bind(args.bind or "127.0.0.2", args.port)}
        if not (args.rate > 0 and args.dt > 0):
            raise ValueError(f"Expected --rate > 0 and --dt > 0, got {args.rate} and {args.dt}")
    except ValueError as exc:
        print(f"marvin sim tello: {exc}")
        return 2
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    world, lock, clock = World(), threading.RLock(), ManualClock()
    simulator = TelloSimulator(world, lock, clock, drones, state_port=args.state_port, seed=args.seed)
    try:
        simulator.start()
    except OSError as exc:
        print(f"marvin sim tello: cannot bind {drones}: {exc.strerror}")
        return 2
    log.info("tello sim: %s, rate %.1fx", ", ".join(f"{k}@{h}:{p}" for k, (h, p) in drones.items()), args.rate)
    try:
        serve(world, lock, clock, dt_s=args.dt, rate=args.rate, duration_s=args.duration)
    finally:
        simulator.close()
    return 0
