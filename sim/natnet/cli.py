"""`marvin sim natnet`: a standalone simulated Motive with parked drones (for client testing at a desk).

The full lab (`marvin sim lab`) runs the same NatNetServer on its shared world instead.
"""

from __future__ import annotations

import argparse
import threading
from dataclasses import dataclass, field

import numpy as np

from services.common.clock import WallClock
from sim.natnet.server import NatNetServer
from sim.world import World


@dataclass
class ParkedBody:
    """A drone that holds its velocity (zero by default: parked); satisfies sim.world.DroneBody."""

    drone_id: str
    position_m: np.ndarray = field(default_factory=lambda: np.zeros(3))
    velocity_mps: np.ndarray = field(default_factory=lambda: np.zeros(3))
    orientation_xyzw: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)

    def step(self, dt_s: float) -> None:
        self.position_m = self.position_m + self.velocity_mps * dt_s


def _drone(text: str) -> tuple[str, np.ndarray]:
    name, sep, coords = text.partition("=")
    values = coords.split(",")
    if not sep or len(values) != 3:
        raise argparse.ArgumentTypeError(f"Expected ID=X,Y,Z (world metres), got {text!r}")
    try:
        return name, np.array([float(v) for v in values])
    except ValueError:
        raise argparse.ArgumentTypeError(f"Expected numbers in ID=X,Y,Z, got {text!r}") from None


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--address", default="0.0.0.0", help="command socket address (default 0.0.0.0)")
    parser.add_argument("--command-port", type=int, default=1510)
    parser.add_argument("--data-port", type=int, default=1511)
    parser.add_argument("--unicast", action="store_true", help="unicast instead of multicast")
    parser.add_argument("--multicast-group", default="239.255.42.99")
    parser.add_argument("--multicast-interface", default="127.0.0.1")
    parser.add_argument("--rate-hz", type=float, default=120.0)
    parser.add_argument("--target", action="store_true", help="stream the target as rigid body 'target'")
    parser.add_argument("--yaw-rate-dps", type=float, default=0.0, help="target spin")
    parser.add_argument("--drone", type=_drone, action="append", metavar="ID=X,Y,Z",
                        help="a parked drone in world metres (default d1, d2, d3)")  # fmt: skip
    parser.add_argument("--ghost", action="store_true", help="report the first drone at the target's foil")
    parser.add_argument("--noise-m", type=float, default=0.0)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    world = World()
    world.target.yaw_rate_dps = args.yaw_rate_dps
    drones = args.drone or [("d1", np.array([-2.0, 0.5, 0.0])), ("d2", np.array([0.0, 2.0, 0.3])),
                            ("d3", np.array([2.0, -1.0, -0.2]))]  # fmt: skip
    for name, position in drones:
        world.drones[name] = ParkedBody(name, position)
    lock, clock, stop = threading.RLock(), WallClock(), threading.Event()
    server = NatNetServer(
        world, lock, clock,
        command_address=(args.address, args.command_port), data_port=args.data_port,
        multicast=not args.unicast, multicast_group=args.multicast_group,
        multicast_interface=args.multicast_interface, rate_hz=args.rate_hz, include_target=args.target,
    )  # fmt: skip
    server.faults.ghost_body = args.ghost
    server.faults.position_noise_m = args.noise_m
    print(f"NatNet server on {args.address}:{args.command_port} ({'unicast' if args.unicast else 'multicast'}), "
          f"data port {args.data_port}; Ctrl-C to stop")  # fmt: skip
    with server:
        try:
            while clock.sleep(0.01, stop):
                with lock:
                    world.step(0.01)
        except KeyboardInterrupt:
            pass
    return 0
