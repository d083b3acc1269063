"""`marvin`: the umbrella command. Each subcommand lives with the code it drives and is imported
only when chosen, so a board with one service's extra installed can still run `marvin` for it."""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from services.common.config import ConfigError

# name -> (module with `register(parser)`, one-line help)
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "sim": ("sim.cli", "run parts of the simulated lab (tello, natnet, camera, lab)"),
    "campaign": ("sim.campaign.cli", "run the paper's Table 2 campaign in the simulated lab"),
    "tracker": ("services.tracker_bridge.cli", "NatNet tools: decode captured packets"),
    "vision": ("services.vision.cli", "run the detector on image files"),
    "schemas": ("schemas.__main__", "export the message contracts as JSON Schema"),
    "mission": ("services.desk.operator", "operator: start / abort a mission, e-stop every drone"),
    "router": ("services.desk.operator", "a Zenoh router (for hosts without the eclipse/zenoh image)"),
    "certs": ("services.desk.certs", "the lab's CA and one mTLS certificate per role, for the secure bus"),
    "health": ("services.desk.health_check", "is a service up? exit 0 if it is alive and running (or degraded)"),
    "export": ("services.ros2.bag", "convert a recording: `export ros2bag RUN.mcap --out DIR` writes a ROS 2 bag"),
    "ros2-bridge": ("services.ros2.bridge", "publish the bus live as ROS 2 topics in rmw_zenoh's format"),
    "settings": ("services.desk.settings", "list a service's settings (default, env name), or count them"),
    "record": ("services.recording.record", "record every bus message (and the Foxglove 3-D scene) to MCAP"),
    "replay": ("services.recording.replay", "put an MCAP recording back onto a bus, on the bus clock"),
    "capture": ("services.vision.lab_tools", "record colour, depth and the target's pose at each frame, for labelling"),
    "label": ("services.vision.lab_tools", "YOLO labels for captured frames from the measured mock-up and the depth"),
    "detector": ("tools.detector_cli", "score the detector on a labelled set (from a checkout: tools/)"),
    "view": ("services.recording.view", "serve the lab's Foxglove 3-D scene live over Foxglove's WebSocket protocol"),
}
# Modules that serve several subcommands name their registration function per subcommand.
REGISTER_FUNCTIONS: dict[str, str] = {
    "mission": "register_mission",
    "router": "register_router",
    "capture": "register_capture",
    "label": "register_label",
}


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(prog="marvin", description="MARVIN-Z: swarm rendezvous and docking")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (_module, summary) in SUBCOMMANDS.items():
        commands.add_parser(name, help=summary, add_help=False)
    if not args:
        parser.print_help(sys.stderr)
        return 2
    if args[0] not in SUBCOMMANDS:
        parser.parse_args(args)  # --help exits 0; anything else is argparse's error, exit 2
        return 2
    name = args[0]
    module_name, summary = SUBCOMMANDS[name]
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        print(f"marvin {name}: not available here ({exc}); install the extra that provides it", file=sys.stderr)
        return 2
    sub = argparse.ArgumentParser(prog=f"marvin {name}", description=summary)
    getattr(module, REGISTER_FUNCTIONS.get(name, "register"))(sub)
    # Operator tools take the runtime's own flags (--lab, --zenoh.connect, ...) after their own.
    parsed, extra = sub.parse_known_args(args[1:])
    if extra and not getattr(parsed, "runtime_flags", False):
        sub.error(f"unrecognized arguments: {' '.join(extra)}")
    parsed.settings = extra
    func = getattr(parsed, "func", None)
    if func is None:
        sub.print_help()
        return 2
    try:
        return int(func(parsed) or 0)
    except ConfigError as exc:
        print(f"marvin {name}: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # Ctrl-C, or SIGTERM where the command turns it into one (campaign)
        print(f"marvin {name}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
