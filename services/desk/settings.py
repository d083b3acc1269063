"""`marvin settings [SERVICE]`: every setting of a service with its default and environment name, or the
count of settings per service."""

from __future__ import annotations

import argparse
import importlib
import json

import msgspec

from services.common.config import RuntimeConfig, check_names

CONFIGS: dict[str, str] = {
    "apf": "services.apf.config:ApfConfig",
    "vision": "services.vision.config:VisionConfig",
    "tracker_bridge": "services.tracker_bridge.config:TrackerConfig",
    "tello_gateway": "services.tello_gateway.config:GatewayConfig",
}
"""Service -> its config class, imported only when asked for (vision's needs the vision extra)."""


def config_class(service: str) -> type[RuntimeConfig]:
    module, _, name = CONFIGS[service].partition(":")
    return getattr(importlib.import_module(module), name)


def counts() -> dict[str, int]:
    """Settings per service beyond the shared ones, and the shared ones (`shared`)."""
    shared = len(check_names(RuntimeConfig))
    return {"shared": shared} | {s: len(check_names(config_class(s))) - shared for s in CONFIGS}


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("service", nargs="?", choices=sorted(CONFIGS), help="list this service's settings")
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    if args.service is None:
        for name, count in counts().items():
            print(f"{name:15} {count}")
        return 0
    leaves = check_names(config_class(args.service))
    for leaf in leaves:
        default = "required" if leaf.default is msgspec.NODEFAULT else json.dumps(msgspec.to_builtins(leaf.default))
        print(f"{leaf.name:36} {default:24} {leaf.env}")
    print(f"{len(leaves)} settings")
    return 0
