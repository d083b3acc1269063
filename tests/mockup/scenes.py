"""Frames of the simulated lab for the mock-up tools' tests: the lab camera (its optics, its depth model)
at a ring pose, the capture's calibration a few cm and a degree off, as the lab world's."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from schemas.frames import WORLD_TO_APF
from services.vision.frames import Frame
from sim.camera.geometry import CAMERA_INTRINSICS, CameraPose, calibrated_pose, ring_poses
from sim.camera.optics import lab_camera_realism
from sim.camera.render import GroundTruthBox
from sim.camera.rig import LabCameraRig
from sim.world import Target


def target_to_apf(target: Target) -> np.ndarray:
    matrix = np.eye(4)
    matrix[:3, :3] = WORLD_TO_APF @ target.rotation
    matrix[:3, 3] = WORLD_TO_APF @ np.asarray(target.position_m, float)
    return matrix


@dataclass
class Shot:
    frame: Frame
    target_to_apf: np.ndarray
    truth: list[GroundTruthBox]


class LabScene:
    """One lab camera, its calibrated (not true) pose, and the target at chosen attitudes."""

    def __init__(self, camera: int = 1, seed: int = 0) -> None:
        self.true_pose: CameraPose = ring_poses(3)[camera]
        self.calibrated = calibrated_pose(self.true_pose, np.random.default_rng([seed, 0xCA1B]))
        self.rig = LabCameraRig(CAMERA_INTRINSICS, self.true_pose, seed=seed, realism=lab_camera_realism())
        self.intrinsics = CAMERA_INTRINSICS
        self._seq = 0

    @property
    def camera_to_apf(self) -> np.ndarray:
        return self.calibrated.camera_to_apf_matrix()

    def shot(self, target: Target, drones_m: list[np.ndarray] | None = None) -> Shot:
        capture = self.rig.capture(target, drones_m or [], time_s=0.1 * self._seq, with_boxes=True)
        stamp_ns = int(self._seq * 1e8)
        frame = Frame("cam1", self._seq, stamp_ns, capture.color_bgr8, capture.depth_u16, 0.001, self.intrinsics)
        self._seq += 1
        return Shot(frame, target_to_apf(target), capture.boxes)


def attitudes(count: int) -> list[Target]:
    """The target turned through `count` attitudes over every gimbal, deterministic."""
    return [
        Target(yaw_rad=2 * np.pi * k / count, pitch_rad=0.3 * np.sin(1.7 * k), roll_rad=0.25 * k) for k in range(count)
    ]


class ShotPoses:
    """The simulated target's true pose at each frame, as the mocap would give it."""

    name = "mocap"

    def __init__(self, shots: list[Shot]) -> None:
        self._by_seq = {shot.frame.seq: shot.target_to_apf for shot in shots}

    def pose_at(self, frame: Frame) -> np.ndarray | None:
        return self._by_seq.get(frame.seq)
