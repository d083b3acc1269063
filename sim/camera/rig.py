"""The lab camera rig: the renderer, the depth model and the lab's scene (floor, drones, lighting drift).

`LabCameraRig.capture(target, drone_positions, time_s)` is the pure core of the synthetic camera: no
threads, no bus, no clock of its own; the front-end snapshots the world and calls it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from schemas.vision import CameraIntrinsics
from sim.camera.depth_model import DepthModel, DepthModelConfig
from sim.camera.geometry import CameraPose
from sim.camera.materials import lab_materials
from sim.camera.render import GroundTruthBox, Light, Renderer, drone_box, floor_box, target_boxes
from sim.world import Target


@dataclass(frozen=True)
class LightingDrift:
    """Slow lighting variation over simulated time (lamps, shadows of people walking by)."""

    base: Light = field(default_factory=Light)
    intensity_amplitude: float = 0.15
    direction_amplitude: float = 0.25
    period_s: float = 40.0

    def at(self, time_s: float) -> Light:
        phase = 2.0 * np.pi * time_s / self.period_s
        dx, dy, dz = self.base.direction
        return Light(
            direction=(
                dx + self.direction_amplitude * np.sin(phase),
                dy + self.direction_amplitude * np.cos(phase),
                dz,
            ),
            intensity=self.base.intensity * (1.0 + self.intensity_amplitude * np.sin(2.3 * phase)),
            ambient=self.base.ambient,
            tint_bgr=self.base.tint_bgr,
        )


@dataclass
class Capture:
    color_bgr8: np.ndarray
    depth_u16: np.ndarray
    boxes: list[GroundTruthBox]


class LabCameraRig:
    """One camera looking at the lab: floor at z = -floor_depth_m, the target, drones as clutter."""

    def __init__(
        self,
        intrinsics: CameraIntrinsics,
        pose: CameraPose,
        floor_depth_m: float | None = 1.0,
        background_bgr8: np.ndarray | None = None,
        lighting: LightingDrift | None = None,
        depth_config: DepthModelConfig | None = None,
        seed: int = 0,
    ) -> None:
        if intrinsics.model != "none" and any(intrinsics.coeffs):
            raise ValueError(
                f"Expected undistorted intrinsics for rendering, got {intrinsics.model} {intrinsics.coeffs}"
            )
        self.materials = lab_materials(seed)
        self.lighting = lighting or LightingDrift()
        statics = [] if floor_depth_m is None else [floor_box(floor_depth_m, self.materials["floor"])]
        self.renderer = Renderer(intrinsics, pose, statics, background_bgr8, self.lighting.base)
        self.depth_model = DepthModel(intrinsics.width, intrinsics.height, seed, depth_config)

    @property
    def faults(self):
        return self.depth_model.faults

    def capture(
        self, target: Target, drone_positions_m: list[np.ndarray], time_s: float, with_boxes: bool = False
    ) -> Capture:
        boxes = target_boxes(target, self.materials)
        boxes += [drone_box(p, self.materials["drone"]) for p in drone_positions_m]
        result = self.renderer.render(boxes, self.lighting.at(time_s), with_boxes=with_boxes)
        depth = self.depth_model.apply(result.depth_m, result.ids, result.hole_prob)
        return Capture(result.color_bgr8, depth, result.boxes)
