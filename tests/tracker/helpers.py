"""Shared test fixtures: a kinematic drone, a stepped simulated lab, unique loopback addresses."""

from __future__ import annotations

import itertools
import os
import socket
import threading
import time

from services.common.clock import ManualClock
from sim.natnet.cli import ParkedBody as KinematicBody  # constant-velocity DroneBody
from sim.world import World

__all__ = ["KinematicBody", "SteppedLab", "free_udp_port", "loopback_address"]

_counter = itertools.count(2 + os.getpid() % 200)


def loopback_address() -> str:
    """127.0.1.x, different per test and per test process, so parallel engineers do not collide."""
    return f"127.0.1.{next(_counter) % 250 + 2}"


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class SteppedLab:
    """Steps the world and a ManualClock together (as sim/lab does), a little slower than real time."""

    def __init__(self, world: World, dt_s: float = 0.005, real_pause_s: float = 0.002) -> None:
        self.world, self.dt_s, self.pause = world, dt_s, real_pause_s
        self.lock = threading.RLock()
        self.clock = ManualClock()

    def run(self, sim_seconds: float) -> None:
        for _ in range(round(sim_seconds / self.dt_s)):
            with self.lock:
                self.world.step(self.dt_s)
                self.clock.advance(self.dt_s)
            time.sleep(self.pause)
