"""The lab camera rig: the renderer, the depth model and the lab's scene (floor, drones, lighting drift).

`LabCameraRig.capture(target, drone_positions, time_s)` is the pure core of the synthetic camera: no
threads, no bus, no clock of its own; the front-end snapshots the world and calls it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from schemas.vision import CameraIntrinsics
from sim.camera.depth_model import DepthModel, DepthModelConfig, lab_depth_config
from sim.camera.geometry import CameraPose, box_corners, project
from sim.camera.materials import Material, lab_materials
from sim.camera.optics import CameraRealism, apply_glare
from sim.camera.render import NEAR_M, GroundTruthBox, Light, Renderer, drone_box, floor_box, target_boxes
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
        realism: CameraRealism | None = None,
        materials: dict[str, Material] | None = None,
    ) -> None:
        """`realism`: the lab camera's optics (sim.camera.optics.lab_camera_realism); None renders the ideal world.
        `depth_config`: the depth model's; None: the lab's (`lab_depth_config`) with `realism`, else the ideal's.
        `materials`: the parts' looks by class (sim.camera.materials); None: the lab mock-up's."""
        if intrinsics.model != "none" and any(intrinsics.coeffs):
            raise ValueError(
                f"Expected undistorted intrinsics for rendering, got {intrinsics.model} {intrinsics.coeffs}"
            )
        self.materials = materials or lab_materials(seed)
        self.lighting = lighting or LightingDrift()
        statics = [] if floor_depth_m is None else [floor_box(floor_depth_m, self.materials["floor"])]
        self.renderer = Renderer(intrinsics, pose, statics, background_bgr8, self.lighting.base)
        if depth_config is None and realism is not None:
            depth_config = lab_depth_config(intrinsics.width)
        self.depth_model = DepthModel(intrinsics.width, intrinsics.height, seed, depth_config)
        self.realism = realism
        self.last_subframes = 1
        """How many renders the last capture averaged over its exposure."""
        if realism is not None:
            self.renderer.enable_glints(realism, seed)
            rng = np.random.default_rng([seed, 0x6E01])
            h, w = intrinsics.height, intrinsics.width
            self._noise_rng = rng
            self._noise_bank = rng.standard_normal((2 * h, 2 * w, 3)).astype(np.float32)

    @property
    def faults(self):
        return self.depth_model.faults

    def capture(
        self, target: Target, drone_positions_m: list[np.ndarray], time_s: float, with_boxes: bool = False
    ) -> Capture:
        if self.realism is not None:
            return self._lab_capture(target, drone_positions_m, time_s, with_boxes)
        boxes = target_boxes(target, self.materials)
        boxes += [drone_box(p, self.materials["drone"]) for p in drone_positions_m]
        result = self.renderer.render(boxes, self.lighting.at(time_s), with_boxes=with_boxes)
        depth = self.depth_model.apply(result.depth_m, result.ids, result.hole_prob)
        return Capture(result.color_bgr8, depth, result.boxes)

    def subframes(self, target: Target) -> int:
        """Renders needed over the exposure: one per pixel the target's parts move, one per step of turn."""
        realism = self.realism
        if realism is None or realism.exposure_s <= 0:
            return 1
        rates = np.array([target.yaw_rate_dps, target.pitch_rate_dps, target.roll_rate_dps], float)
        turn_deg = float(np.linalg.norm(rates)) * realism.exposure_s
        if turn_deg == 0:
            return 1
        before = dataclasses.replace(target)
        before.step(-realism.exposure_s)
        pose, intrinsics = self.renderer.pose, self.renderer.intrinsics
        moved_px = 0.0
        for now, then in zip(target_boxes(target, self.materials), target_boxes(before, self.materials), strict=True):
            a = pose.world_to_camera(box_corners(now.center_m, now.rotation, now.half_extents_m))
            b = pose.world_to_camera(box_corners(then.center_m, then.rotation, then.half_extents_m))
            front = (a[:, 2] > NEAR_M) & (b[:, 2] > NEAR_M)
            if front.any():
                shift = project(a[front], intrinsics) - project(b[front], intrinsics)
                moved_px = max(moved_px, float(np.max(np.linalg.norm(shift, axis=1))))
        wanted = max(np.ceil(moved_px / realism.subframe_step_px), np.ceil(turn_deg / realism.subframe_step_deg))
        return int(np.clip(wanted, 1, realism.max_subframes))

    def _lab_capture(
        self, target: Target, drone_positions_m: list[np.ndarray], time_s: float, with_boxes: bool
    ) -> Capture:
        """Average renders across the exposure (colour only: depth and labels are of the capture instant), the
        lamps' glints with them, spread by the lens, plus read noise."""
        realism = self.realism
        assert realism is not None
        count = self.subframes(target)
        self.last_subframes = count
        drones = [drone_box(p, self.materials["drone"]) for p in drone_positions_m]
        h, w = self.renderer.intrinsics.height, self.renderer.intrinsics.width
        color = np.zeros((h, w, 3), np.float32)
        glint = np.zeros((h, w), np.float32)
        result = None
        for k in range(count):
            # Evenly over the exposure that ends at the capture instant; the last render is that instant.
            back_s = realism.exposure_s * (count - 1 - k) / count
            moment = dataclasses.replace(target)
            if back_s > 0:
                moment.step(-back_s)
            result = self.renderer.render(
                target_boxes(moment, self.materials) + drones,
                self.lighting.at(time_s - back_s),
                with_boxes=with_boxes and k == count - 1,
            )
            color += result.color_bgr8
            if result.glint is not None:
                glint += result.glint
        assert result is not None
        color *= np.float32(1.0 / count)
        if realism.glints:
            color += apply_glare(glint * np.float32(1.0 / count), realism, w)[..., None]
        if realism.read_noise_dn > 0:
            oy, ox = int(self._noise_rng.integers(0, h)), int(self._noise_rng.integers(0, w))
            color += np.float32(realism.read_noise_dn) * self._noise_bank[oy : oy + h, ox : ox + w]
        np.clip(color + np.float32(0.5), 0, 255, out=color)
        depth = self.depth_model.apply(result.depth_m, result.ids, result.hole_prob)
        return Capture(color.astype(np.uint8), depth, result.boxes)
