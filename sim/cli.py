"""`marvin sim ...`: each simulated device on its own, or the whole lab in one process."""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable

# name -> (module with `register(parser)`, one-line help)
DEVICES: dict[str, tuple[str, str]] = {
    "tello": ("sim.tello.cli", "Tello SDK drones over UDP"),
    "natnet": ("sim.natnet.cli", "OptiTrack Motive NatNet stream"),
    "camera": ("sim.camera.cli", "synthetic RealSense RGB-D camera"),
    "lab": ("sim.campaign.lab_cli", "the whole simulated lab: world, drones, mocap, camera, clock"),
}


def register(parser: argparse.ArgumentParser) -> None:
    devices = parser.add_subparsers(dest="device", metavar="DEVICE")
    for name, (module_name, summary) in DEVICES.items():
        sub = devices.add_parser(name, help=summary, description=summary)
        sub.set_defaults(_module=module_name)
        try:
            importlib.import_module(module_name).register(sub)
        except ImportError as exc:
            sub.set_defaults(func=_unavailable(name, exc))


def _unavailable(name: str, exc: ImportError) -> Callable[[argparse.Namespace], int]:
    def run(_args: argparse.Namespace) -> int:
        print(f"marvin sim {name}: not available here ({exc})")
        return 2

    return run
