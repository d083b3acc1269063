"""A tumbling mock-up seen by several cameras: noisy 5-point detections of each part's face most turned
to each camera, built from the lab's mock-up geometry (sim.world) turned by the platform's yaw, pitch and
roll rates, for the fusion, motion and moving-port tests."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import msgspec
import numpy as np

from schemas.frames import WORLD_TO_APF
from schemas.vision import Detection, TargetObservation, TargetPoint
from services.apf import rotation
from sim.sample_messages import INSET, header
from sim.world import MockupGeometry, Target

D435I = 0.08 / (447.0 * 0.050)


def cameras_around(count: int, radius_m: float = 3.0) -> list[np.ndarray]:
    """`count` camera centres (APF) around the centroid at different bearings and heights (APF z up is -)."""
    heights = (-1.2, -0.5, -1.6, -0.9)
    return [
        np.array(
            [radius_m * math.cos(2 * math.pi * k / count), radius_m * math.sin(2 * math.pi * k / count), heights[k % 4]]
        )
        for k in range(count)
    ]


@dataclass
class TumblingScene:
    """The mock-up on its platform (world frame truth), seen from APF camera centres."""

    yaw_rate_dps: float = 0.0
    pitch_rate_dps: float = 0.0
    roll_rate_dps: float = 0.0
    start_deg: tuple[float, float, float] = (20.0, 0.0, 0.0)
    centroid_world_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    geometry: MockupGeometry = field(default_factory=MockupGeometry)

    def target_at(self, t_s: float) -> Target:
        y, p, r = (math.radians(a) for a in self.start_deg)
        target = Target(
            geometry=self.geometry,
            position_m=self.centroid_world_m,
            yaw_rad=y,
            pitch_rad=p,
            roll_rad=r,
            yaw_rate_dps=self.yaw_rate_dps,
            pitch_rate_dps=self.pitch_rate_dps,
            roll_rate_dps=self.roll_rate_dps,
        )
        target.step(t_s)
        return target

    def attitude(self, t_s: float) -> np.ndarray:
        """Target body -> APF at t_s."""
        return WORLD_TO_APF @ self.target_at(t_s).rotation

    def centroid(self) -> np.ndarray:
        return WORLD_TO_APF @ np.asarray(self.centroid_world_m, dtype=float)

    def angular_velocity(self, t_s: float, h: float = 1e-4) -> np.ndarray:
        """APF frame, rad/s (central difference of the attitude)."""
        return rotation.log(self.attitude(t_s + h) @ self.attitude(t_s - h).T) / (2 * h)

    def observation(
        self,
        t_s: float,
        camera_m: np.ndarray,
        rng: np.random.Generator | None = None,
        camera_id: str = "cam0",
        seq: int = 0,
        depth_scale: float = 1.0,
        lost: float = 0.1,
        min_cos: float = 0.25,
    ) -> TargetObservation:
        """What a camera at camera_m (APF) reports at t_s: each part's face most turned to it, P1 at its
        centre and the corners inset, with the D435i's depth noise (times depth_scale), a box placement
        error across the ray, and `lost` of the points invalid (rng None: exact)."""
        a = self.attitude(t_s)
        c = self.centroid()
        detections = []
        for part in self.geometry.parts():
            m, h = np.asarray(part.center_m, float), np.asarray(part.half_extents_m, float)
            best = None
            for axis in range(3):
                for sign in (1.0, -1.0):
                    normal_b = np.zeros(3)
                    normal_b[axis] = sign
                    centre = c + a @ (m + normal_b * h[axis])
                    view = camera_m - centre
                    cos = float((a @ normal_b) @ view / np.linalg.norm(view))
                    if best is None or cos > best[0]:
                        best = (cos, axis, sign)
            cos, axis, sign = best  # type: ignore[misc]
            if cos < min_cos:
                continue
            j, k = [i for i in range(3) if i != axis]
            points_b = []
            face = m.copy()
            face[axis] += sign * h[axis]
            points_b.append(face)
            for sj, sk in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
                corner = face.copy()
                corner[j] += sj * (1 - 2 * INSET) * h[j]
                corner[k] += sk * (1 - 2 * INSET) * h[k]
                points_b.append(corner)
            points = []
            for pb in points_b:
                p = c + a @ pb
                valid = True
                if rng is not None:
                    ray = p - camera_m
                    r = float(np.linalg.norm(ray))
                    along = ray / r
                    across_u = np.cross(along, [0.0, 0.0, 1.0])
                    across_u /= np.linalg.norm(across_u)
                    across_v = np.cross(along, across_u)
                    p = (
                        p
                        + along * rng.normal(0.0, (0.003 + D435I * r * r) * depth_scale)
                        + across_u * rng.normal(0.0, 0.006 * r)
                        + across_v * rng.normal(0.0, 0.006 * r)
                    )
                    valid = bool(rng.random() >= lost)
                points.append(
                    TargetPoint(*(float(v) for v in p), valid) if valid else TargetPoint(0.0, 0.0, 0.0, False)
                )
            detections.append(Detection(part=part.part, confidence=0.9, box_px=(0.0, 0.0, 10.0, 10.0), points=points))
        stamp = round(t_s * 1e9)
        return TargetObservation(
            header=header(seq, stamp),
            camera_id=camera_id,
            frame_seq=seq,
            capture_stamp_ns=stamp,
            detections=detections,
            camera_position_m=tuple(float(v) for v in camera_m),
        )


@dataclass
class TrackResult:
    """Errors of a motion estimate against the truth, from `settle_s` on (one row per cycle)."""

    attitude_deg: list[float]
    rate_dps: list[float]
    valid: list[bool]
    cost_s: list[float]
    tracker: object

    @property
    def max_attitude_deg(self) -> float:
        return max(self.attitude_deg)

    @property
    def rms_rate_dps(self) -> float:
        return float(np.sqrt(np.mean(np.square(self.rate_dps))))


def track(
    scene: TumblingScene,
    cameras_m: list[np.ndarray],
    fps: float,
    seed: int,
    duration_s: float = 12.0,
    settle_s: float = 5.0,
    cycle_s: float = 0.25,
    latency_s: float = 0.1,
    settings: object = None,
    clock: object = None,
) -> TrackResult:
    """Drive a MotionTracker as guidance does: each camera's frames (at `fps`, the cameras out of phase)
    arrive `latency_s` after capture, the tracker is updated every cycle with every camera's newest; the
    estimate is compared with the truth at its own time. `clock` (a () -> float) times each update."""
    from services.apf.fusion import FusionSettings
    from services.apf.motion import MotionSettings, MotionTracker

    rng = np.random.default_rng(seed)
    tracker = MotionTracker(settings or MotionSettings(), FusionSettings(), (0.5, 0.4, 0.4))  # type: ignore[arg-type]
    period = 1.0 / fps
    next_t = [k * period / len(cameras_m) for k in range(len(cameras_m))]
    newest: dict[int, tuple[TargetObservation, float]] = {}
    seq = [0] * len(cameras_m)
    result = TrackResult([], [], [], [], tracker)
    now = 0.0
    while now < duration_s - 1e-9:
        now += cycle_s
        for k, camera in enumerate(cameras_m):
            while next_t[k] + latency_s <= now + 1e-9:
                obs = scene.observation(next_t[k], camera, rng, camera_id=f"cam{k}", seq=seq[k])
                obs = msgspec.structs.replace(obs, latency_ns=round(latency_s * 1e9))
                tracker.observe(obs, next_t[k] + latency_s)
                newest[k] = (obs, next_t[k] + latency_s)
                seq[k] += 1
                next_t[k] += period
        started = clock() if clock is not None else 0.0  # type: ignore[operator]
        tracker.update(list(newest.values()), np.zeros(3), now)
        if clock is not None:
            result.cost_s.append(clock() - started)  # type: ignore[operator]
        est = tracker.estimate
        if est is None or now < settle_s:
            continue
        result.attitude_deg.append(math.degrees(rotation.angle_between(est.attitude, scene.attitude(est.t_s))))
        rate = est.angular_velocity - scene.angular_velocity(est.t_s)
        result.rate_dps.append(math.degrees(float(np.linalg.norm(rate))))
        result.valid.append(est.valid)
    return result
