"""Measure what the lab camera's optics do to the real detector: detections per frame per class at 0, 1 and 5
deg/s of yaw, ideal against lab, on the campaign camera (424 x 240, recommended pose, the paper's 2 FPS).

    PYTHONPATH=. .venv/bin/python -m sim.camera.spin_detections [--seconds 60] [--spins 0,1,5]

The shipped OpenVINO detector and `localise` run as the vision service runs them (services.vision.pipeline,
conf 0.25); the lab's vision gets the calibrated extrinsics. A detection counts when its P1 has valid depth.
"""

from __future__ import annotations

import argparse
import dataclasses
from collections import Counter

import numpy as np

from schemas.vision import PART_CLASSES
from sim.camera.geometry import CAMERA_INTRINSICS, calibrated_pose, recommended_pose
from sim.camera.optics import lab_camera_realism
from sim.camera.rig import LabCameraRig
from sim.world import Target


def measure(spins: list[float], seconds: float, fps: float = 2.0, seed: int = 0) -> list[dict]:
    import openvino as ov

    from services.vision.config import shipped_model
    from services.vision.detector import CompiledDetector, load_model
    from services.vision.frames import Frame
    from services.vision.localise import DepthPolicy, Extrinsics
    from services.vision.pipeline import Pipeline
    from services.vision.settings import OvSettings, Thresholds

    model = shipped_model()
    if model is None:
        raise SystemExit("no shipped detector in services/vision/models")
    core = ov.Core()
    detector = CompiledDetector(core, load_model(core, model), OvSettings(precision="f32", threads=1), Thresholds())
    true_pose = recommended_pose()
    rows = []
    for world in ("ideal", "lab"):
        realism = lab_camera_realism() if world == "lab" else None
        pose = calibrated_pose(true_pose, np.random.default_rng(seed)) if realism else true_pose
        pipeline = Pipeline(detector, DepthPolicy(), Extrinsics.from_matrix(pose.camera_to_apf_matrix()))
        for spin in spins:
            rig = LabCameraRig(CAMERA_INTRINSICS, true_pose, 1.0, seed=seed, realism=realism)
            target = Target(yaw_rate_dps=spin)
            counts: Counter[str] = Counter()
            frames_with: Counter[str] = Counter()
            saturated = 0
            n = round(seconds * fps)
            for k in range(n):
                moment = dataclasses.replace(target)
                moment.step(k / fps)
                shot = rig.capture(moment, [], k / fps)
                saturated += int((shot.color_bgr8.max(axis=2) >= 250).sum())
                frame = Frame("cam0", k, 0, shot.color_bgr8, shot.depth_u16, 0.001, CAMERA_INTRINSICS)
                found = Counter(d.part for d in pipeline.process(frame).detections if d.points[0].valid)
                counts.update(found)
                frames_with.update(found.keys())
            row = {"world": world, "spin_dps": spin, "frames": n, "saturated_px_per_frame": saturated / n}
            for part in PART_CLASSES:
                row[f"{part}_per_frame"] = counts[part] / n
                row[f"{part}_frames_seen"] = frames_with[part] / n
            rows.append(row)
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0, help="simulated seconds per case")
    parser.add_argument("--spins", default="0,1,5", help="yaw rates, deg/s")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rows = measure([float(s) for s in args.spins.split(",")], args.seconds, seed=args.seed)
    parts = [p for p in PART_CLASSES if any(r[f"{p}_per_frame"] for r in rows)] or list(PART_CLASSES)
    print("world  spin  sat_px/frame  " + "  ".join(f"{p}/frame (seen)" for p in parts))
    for r in rows:
        cells = "  ".join(f"{r[f'{p}_per_frame']:.2f} ({r[f'{p}_frames_seen']:.2f})".ljust(len(p) + 15) for p in parts)
        print(f"{r['world']:<6} {r['spin_dps']:>4.0f}  {r['saturated_px_per_frame']:>12.1f}  {cells}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
