"""`marvin sim camera`: the synthetic RGB-D camera on its own, watching a world of its own, over Zenoh.

    marvin sim camera --lab lab --yaw-rate-dps 1
    marvin sim camera --position-m -2.5,0.5,1.0 --depth-error-scale 5
    marvin sim camera --snapshot /tmp/cam    # writes /tmp/cam_color.png + /tmp/cam_depth.png and exits

The world is stepped at `--dt` simulated seconds, `--rate` times real time, with a ManualClock
following it, as the simulated lab does with its shared world. That clock stamps the frames and goes out
as ClockTicks on `marvin/<lab>/clock` every `TICK_PERIOD_S`: run the vision service with `MARVIN_CLOCK=bus`
so its stamps and latencies are on the camera's time (on its own wall clock, every latency would be off
by however long this machine has been up).
"""

from __future__ import annotations

import argparse
import logging
import threading

import msgspec

from schemas.system import ClockTick
from services.common.clock import ManualClock
from services.common.config import RuntimeConfig, ZenohSettings
from services.common.service import ServiceContext
from sim.camera.frame_io import write_frame_png
from sim.camera.frontend import SyntheticCamera
from sim.camera.geometry import RECOMMENDED_CAMERA_POSITION_M, CameraPose, PoseError
from sim.lab import serve
from sim.world import Target, World

log = logging.getLogger("marvin.sim.camera")

TICK_PERIOD_S = 0.01
"""Real seconds between ClockTicks, as often as the simulated lab sends them at its default step."""


def _vec3(text: str) -> tuple[float, float, float]:
    try:
        x, y, z = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"Expected X,Y,Z in metres, got {text!r}") from None
    return (x, y, z)


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--lab", default="lab", help="key prefix marvin/<lab>/")
    parser.add_argument("--camera-id", default="cam0")
    parser.add_argument("--zenoh-connect", action="append", default=[], metavar="ENDPOINT")
    parser.add_argument("--rate-hz", type=float, default=15.0, help="frames per simulated second")
    parser.add_argument(
        "--position-m",
        type=_vec3,
        default=RECOMMENDED_CAMERA_POSITION_M,
        metavar="X,Y,Z",
        help="camera position, world frame (default %(default)s)",
    )
    parser.add_argument("--look-at", type=_vec3, default=(0.0, 0.0, 0.0), metavar="X,Y,Z")
    parser.add_argument("--yaw-rate-dps", type=float, default=0.0, help="target spin")
    parser.add_argument("--depth-error-scale", type=float, default=1.0, help="fault: depth noise x this")
    parser.add_argument("--depth-bias-m", type=float, default=0.0, help="fault: depth offset")
    parser.add_argument("--no-floor", action="store_true")
    parser.add_argument("--rate", type=float, default=1.0, help="simulated seconds per real second")
    parser.add_argument("--dt", type=float, default=0.01, help="world step, simulated seconds")
    parser.add_argument("--duration", type=float, default=0.0, help="stop after this many real seconds (0: never)")
    parser.add_argument("--snapshot", metavar="PREFIX", help="write PREFIX_color.png and PREFIX_depth.png, then exit")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    try:
        pose = CameraPose.look_at(args.position_m, args.look_at)
        config = RuntimeConfig(lab=args.lab, zenoh=ZenohSettings(connect=list(args.zenoh_connect)))
        msgspec.convert(msgspec.to_builtins(config), RuntimeConfig)  # validates the lab name
        if not (args.rate > 0 and args.dt > 0):
            raise ValueError(f"Expected --rate > 0 and --dt > 0, got {args.rate} and {args.dt}")
    except (PoseError, ValueError, msgspec.ValidationError) as exc:
        print(f"marvin sim camera: {exc}")
        return 2
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    world, lock, clock = World(target=Target(yaw_rate_dps=args.yaw_rate_dps)), threading.RLock(), ManualClock()
    with ServiceContext.open("sim-camera", config, clock=clock) as ctx:
        try:
            camera = SyntheticCamera(
                world, lock, clock, ctx, args.camera_id, pose, rate_hz=args.rate_hz, floor=not args.no_floor
            )
        except ValueError as exc:
            print(f"marvin sim camera: {exc}")
            return 2
        camera.faults.depth_error_scale = args.depth_error_scale
        camera.faults.depth_bias_m = args.depth_bias_m
        if args.snapshot:
            write_frame_png(camera.capture(), f"{args.snapshot}_color.png", f"{args.snapshot}_depth.png")
            print(f"wrote {args.snapshot}_color.png and {args.snapshot}_depth.png")
            return 0
        camera.start()
        log.info(
            "camera %s publishing on %s at %.1f Hz", args.camera_id, ctx.keys.camera_frame(args.camera_id), args.rate_hz
        )
        ticking = threading.Event()
        ticker = threading.Thread(target=_publish_ticks, args=(ctx, clock, args.rate, ticking), daemon=True)
        ticker.start()
        try:
            serve(world, lock, clock, dt_s=args.dt, rate=args.rate, duration_s=args.duration)
        finally:
            ticking.set()
            ticker.join(timeout=2.0)
            camera.close()
            log.info("camera %s: %s", args.camera_id, dict(camera.stats))
    return 0


def _publish_ticks(ctx: ServiceContext[RuntimeConfig], clock: ManualClock, rate: float, stop: threading.Event) -> None:
    publisher = ctx.bus.publisher(ctx.keys.clock(), ClockTick, express=True)
    while not stop.wait(TICK_PERIOD_S):
        publisher.put(ClockTick(header=publisher.header(), sim_time_ns=clock.now_ns(), rate=rate))
