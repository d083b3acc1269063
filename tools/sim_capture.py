"""A capture of the simulated lab, as `marvin capture` writes one, with the renderer's exact boxes beside it.

    python -m tools.sim_capture --out /tmp/cap1 --camera 1 --frames 40 --seed 11 [--mockup second]
    marvin label /tmp/cap1 [--mockup services/vision/mockups/second.toml]
    python -m tools.sim_capture --score /tmp/cap1        # auto-labels against the renderer's boxes
    marvin detector eval --data /tmp/cap1                # the detector on the auto-labels
    marvin detector eval --data /tmp/cap1 --labels truth # ... on the renderer's boxes

The lab world's camera (its optics, its depth model, 424 x 240) at ring pose `--camera`; the capture's
calibration is the lab's, a few cm and a degree off the true pose (sim.camera.geometry.calibrated_pose);
the target's pose at each frame is the true one (the mocap, exact here). The target takes `--frames`
attitudes drawn from `--seed` (any yaw, pitch and roll within +-35 deg), two drones near it as clutter.
Frames go through services.vision.capture's own `record`, so the folder is the one a lab gets; the
renderer's boxes of parts with 12 or more visible pixels go to DIR/truth/ in the same YOLO format.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from schemas.frames import WORLD_TO_APF
from schemas.vision import PART_CLASSES
from services.vision.capture import CaptureDir, record
from services.vision.frames import Frame
from services.vision.labelled import read_yolo, yolo_line
from sim.camera.geometry import CAMERA_INTRINSICS, calibrated_pose, ring_poses
from sim.camera.materials import lab_materials, second_mockup_materials
from sim.camera.optics import lab_camera_realism
from sim.camera.rig import LabCameraRig
from sim.world import SECOND_MOCKUP, MockupGeometry, Target
from tools.detect_utils import box_iou
from tools.gen_dataset import MIN_VISIBLE_PX


class TruePoses:
    name = "simulated mocap"

    def __init__(self) -> None:
        self.by_seq: dict[int, np.ndarray] = {}

    def pose_at(self, frame: Frame) -> np.ndarray | None:
        return self.by_seq.get(frame.seq)


def target_to_apf(target: Target) -> np.ndarray:
    matrix = np.eye(4)
    matrix[:3, :3] = WORLD_TO_APF @ target.rotation
    matrix[:3, 3] = WORLD_TO_APF @ np.asarray(target.position_m, float)
    return matrix


MOCKUPS = {"paper": (MockupGeometry(), lab_materials), "second": (SECOND_MOCKUP, second_mockup_materials)}
"""The simulated lab's mock-ups: geometry and looks (marvin label's files: services/vision/mockups/)."""


def capture(out: Path, camera: int, frames: int, seed: int, mockup: str = "paper") -> None:
    true_pose = ring_poses(3)[camera]
    calibrated = calibrated_pose(true_pose, np.random.default_rng([seed, 0xCA1B]))
    geometry, looks = MOCKUPS[mockup]
    rig = LabCameraRig(CAMERA_INTRINSICS, true_pose, seed=seed, realism=lab_camera_realism(), materials=looks(seed))
    rng = np.random.default_rng([seed, 0x5CA9])
    poses = TruePoses()
    truth_dir = out / "truth"
    truth_dir.mkdir(parents=True, exist_ok=True)
    done = CaptureDir(out).done()
    w, h = CAMERA_INTRINSICS.width, CAMERA_INTRINSICS.height

    def shots():
        for seq in range(done, frames):
            limit = np.radians(35)
            target = Target(
                geometry=geometry,
                yaw_rad=rng.uniform(-np.pi, np.pi),
                pitch_rad=rng.uniform(-limit, limit),
                roll_rad=rng.uniform(-limit, limit),
            )
            drones = [rng.uniform((-2.0, -2.0, -0.5), (2.0, 2.0, 0.8)) for _ in range(2)]
            drones = [d for d in drones if np.linalg.norm(d) > 0.9]
            shot = rig.capture(target, drones, time_s=0.5 * seq, with_boxes=True)
            poses.by_seq[seq] = target_to_apf(target)
            lines = [
                yolo_line(b.class_index, b.box_px, w, h) + "\n" for b in shot.boxes if b.visible_px >= MIN_VISIBLE_PX
            ]
            (truth_dir / f"{seq:06d}.txt").write_text("".join(lines))
            yield Frame(f"cam{camera}", seq, int(seq * 5e8), shot.color_bgr8, shot.depth_u16, 0.001, CAMERA_INTRINSICS)

    t0 = time.perf_counter()
    summary = record(shots(), poses, CaptureDir(out), calibrated.camera_to_apf_matrix(), frames)
    print(f"{summary.total} frames in {out} ({summary.written} rendered in {time.perf_counter() - t0:.0f} s)")


def score(folders: list[Path]) -> None:
    """Each truth box with 12+ visible pixels: its IoU with the auto-label of its class that overlaps it most
    (0: none), over the frames `marvin label` did not flag; and how many frames it flagged."""
    per_class: dict[str, list[float]] = {c: [] for c in PART_CLASSES}
    flagged = frames = 0
    for out in folders:
        capture = CaptureDir(out)
        flagged += _score_one(capture, per_class)
        frames += capture.done()
    every = np.concatenate([np.asarray(v) for v in per_class.values()])
    for cls, values in per_class.items():
        v = np.asarray(values)
        if len(v):
            share, median = np.mean(v >= 0.8), np.median(v)
            print(f"  {cls:12s} {len(v):4d} visible parts: IoU >= 0.8 for {share:.1%}, median {median:.3f}")
    share = np.mean(every >= 0.8)
    print(f"  all          {len(every):4d} visible parts: IoU >= 0.8 for {share:.1%}; {flagged} of {frames} flagged")


def _score_one(capture: CaptureDir, per_class: dict[str, list[float]]) -> int:
    """Adds one capture's IoUs to `per_class`; returns how many of its frames were flagged."""
    k = capture.read_calibration().intrinsics
    flagged = 0
    for index in capture.indices():
        truth = read_yolo(capture.root / "truth" / f"{index:06d}.txt", k.width, k.height)
        path = capture.root / "labels" / f"{index:06d}.txt"
        if not path.exists():
            flagged += 1
            continue
        mine = read_yolo(path, k.width, k.height)
        for row in truth:
            same = mine[mine[:, 0] == row[0], 1:]
            iou = float(box_iou(row[None, 1:], same).max()) if len(same) else 0.0
            per_class[PART_CLASSES[int(row[0])]].append(iou)
    return flagged


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, help="write a capture here")
    parser.add_argument(
        "--score", type=Path, nargs="+", metavar="DIR", help="score labelled captures' labels against truth/, pooled"
    )
    parser.add_argument("--camera", type=int, default=0, choices=(0, 1, 2))
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--mockup", choices=sorted(MOCKUPS), default="paper", help="which mock-up stands there")
    args = parser.parse_args(argv)
    if args.out is None and args.score is None:
        parser.error("Expected --out or --score")
    if args.out is not None:
        capture(args.out, args.camera, args.frames, args.seed, args.mockup)
    if args.score is not None:
        score(args.score)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
