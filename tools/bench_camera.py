"""Synthetic camera speed: one 848x480 RGB-D frame (render + depth model + encode), against baselines in the same run.

    python -m tools.bench_camera [--frames 60]

Baselines: the same scene with the floor drawn every frame instead of cached as a static layer, and
the render alone without the depth model, so each stage's share is visible. Goal: < 15 ms per frame.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from schemas.common import Header
from schemas.registry import encode
from schemas.vision import RgbdFrame
from sim.camera.geometry import D435I_COLOR_848X480, recommended_pose
from sim.camera.render import Renderer, drone_box, floor_box, target_boxes
from sim.camera.rig import LabCameraRig
from sim.world import Target

DRONES = [np.array([-1.2, 0.6, 0.3]), np.array([-1.0, -0.7, -0.2]), np.array([0.9, 1.2, 0.1])]


def _timed(fn, frames: int) -> np.ndarray:
    times = []
    for k in range(frames):
        t0 = time.perf_counter()
        fn(k)
        times.append(time.perf_counter() - t0)
    return 1000.0 * np.asarray(times)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=60)
    args = parser.parse_args(argv)
    intr, pose = D435I_COLOR_848X480, recommended_pose()
    rig = LabCameraRig(intr, pose)
    uncached = Renderer(intr, pose)
    floor = floor_box(1.0, rig.materials["floor"])
    header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, source="bench/0")

    def full_frame(k: int) -> None:
        shot = rig.capture(Target(yaw_rad=0.05 * k), DRONES, k / 15)
        frame = RgbdFrame(
            header=header,
            camera_id="cam0",
            frame_seq=k,
            capture_stamp_ns=k,
            intrinsics=intr,
            depth_scale_m=0.001,
            color_bgr8=shot.color_bgr8.tobytes(),
            depth_u16=shot.depth_u16.tobytes(),
        )
        encode(frame)

    def render_only(k: int) -> None:
        boxes = target_boxes(Target(yaw_rad=0.05 * k), rig.materials)
        rig.renderer.render(
            boxes + [drone_box(p, rig.materials["drone"]) for p in DRONES], rig.lighting.at(k / 15), False
        )

    def floor_every_frame(k: int) -> None:
        boxes = [floor, *target_boxes(Target(yaw_rad=0.05 * k), rig.materials)]
        shot = uncached.render(
            boxes + [drone_box(p, rig.materials["drone"]) for p in DRONES], rig.lighting.at(k / 15), False
        )
        rig.depth_model.apply(shot.depth_m, shot.ids, shot.hole_prob)

    full_frame(0)
    print(f"848x480 RGB-D frame, {args.frames} frames each, ms (median / p95):")
    for name, fn in (
        ("frame: render + depth model + RgbdFrame encode", full_frame),
        ("render only (cached floor)", render_only),
        ("baseline: floor drawn every frame + depth model", floor_every_frame),
    ):
        ms = _timed(fn, args.frames)
        print(f"  {name:50s} {np.median(ms):6.2f} / {np.percentile(ms, 95):6.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
