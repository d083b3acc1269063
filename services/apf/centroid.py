"""The centroid estimator: where the target's centroid and body box are, from the body detections.

`estimate_body` measures the body box (centroid and half extents) from the body detections of one cycle,
along the rays from each camera; `CentroidFilter` smooths it over frames behind a gate (the paper rebuilds
the target "by calculating the target's centroid"): the APF origin is a lab-fixed point, not the target.
`CentroidSettings` says where the centroid comes from (vision, the tracker, or fixed). The target model
(`services.apf.model`) takes the result as its input; decision 0007 treats the two apart.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated, Literal

import msgspec
import numpy as np
from msgspec import Meta

from schemas.common import LAB_LIMIT_M
from schemas.vision import TargetObservation
from services.common.config import ChunkId

CentroidSource = Literal["vision", "tracker", "fixed"]

NOMINAL_BODY_SIZE_M = (0.5, 0.4, 0.4)
"""The lab mock-up's body box (sim/world.py MockupGeometry); the paper: half its 0.5 m docking range lies
within the target, so the body is about 0.5 m deep along x."""
_FAR_CAMERA_M = 100.0
"""A camera of unknown position is put this far out: its rays are then parallel (an orthographic view)."""
_MIN_SLOPE = 1e-6
_PLAUSIBLE_SIZE = (0.5, 2.0)
"""A measured half extent outside these multiples of the nominal one is a misread face: nominal is kept."""


CENTROID_TAU_S = 4.0
"""Smoothing time constant of the vision centroid: 8 of the paper's 2 FPS frames. The centroid does not move
(the target spins in place on its platform), so a slow filter only removes depth noise: under the paper's
RealSense fault (test 5) one frame's estimate scatters by about 0.17 m along the view ray. A property of the
D435i's depth noise, not of a lab."""
CENTROID_GATE_M = 0.35
"""A frame whose centroid lies further than this from the smoothed one is ignored: twice the per-frame
scatter under the RealSense fault, so good frames are rarely lost, while a box on the wrong thing (a panel,
a drone: 0.5 m and more from the body) is. Follows from the target's geometry and the camera's noise."""
CENTROID_MAX_REJECTS = 5
"""After this many frames in a row beyond the gate the target has moved (or the first frame was bad): the
filter restarts at their median."""

Metres = Annotated[float, Meta(ge=-1e4, le=1e4)]
Metres3 = tuple[Metres, Metres, Metres]
Size = Annotated[float, Meta(gt=0.0, le=100.0)]


class CentroidSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """Where the target's centroid comes from, and how the vision estimate is smoothed."""

    source: CentroidSource = "vision"
    """vision: estimated from the body detections (SPEC 9); tracker: the tracked target rigid body while it
    is fresh, else `position_m`; fixed: always `position_m` (unit tests, debugging)."""
    position_m: Metres3 = (0.0, 0.0, 0.0)
    """Target centroid in the APF frame for source fixed (and tracker while the tracker does not report the
    target); vision's prior for a camera of unknown position."""
    body_size_m: tuple[Size, Size, Size] = NOMINAL_BODY_SIZE_M
    """Nominal body box (extent along APF x, y, z): used along every axis whose two opposite faces are not
    both seen (one camera sees one face of each axis at most)."""
    filtered: bool = True
    """Smooth the vision centroid over frames behind a gate (CentroidFilter); False: each frame's own
    estimate, as the paper rebuilds the target "by calculating the target's centroid" every cycle.
    MARVIN-Z's; off under `guidance = "paper"`."""
    camera_positions_m: dict[ChunkId, Metres3] = {}
    """Each camera's optical centre in the APF frame (the translation of vision's camera->APF extrinsics),
    e.g. `{"cam0": [-3, 0, -1.2]}`: the rays along which vision measured the body points' depth. An
    observation's own `camera_position_m` comes first. A camera known neither way is assumed to look at
    position_m from far beyond the points it sees, which holds only while the target lies within half its
    extent of that prior."""

    @property
    def tau_s(self) -> float:
        return CENTROID_TAU_S

    @property
    def gate_m(self) -> float:
        return CENTROID_GATE_M

    @property
    def max_rejects(self) -> int:
        return CENTROID_MAX_REJECTS

    def __post_init__(self) -> None:
        size = np.asarray(self.body_size_m, dtype=np.float64)
        if size.shape != (3,) or not (np.isfinite(size).all() and (size > 0).all()):
            raise ValueError(
                f"Expected 3 positive body sizes, got {self.body_size_m} - at CentroidSettings.body_size_m"
            )
        for camera, where in self.camera_positions_m.items():
            if len(where) != 3 or not all(math.isfinite(v) for v in where):
                raise ValueError(
                    f"Expected 3 finite metres, got {where} - at CentroidSettings.camera_positions_m[{camera!r}]"
                )


@dataclass(frozen=True)
class BodyEstimate:
    """One cycle's measurement of the body box (APF frame)."""

    centroid: np.ndarray
    half_extents_m: np.ndarray
    measured: np.ndarray
    """(3,) bool: axes whose two opposite faces were seen, so the half extent is measured, not the given one."""
    detections: int
    """Body detections that gave a centroid."""


def _detection_centroid(
    points: np.ndarray, centre_seen: bool, camera: np.ndarray, half: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    """One body detection's centroid and per point the face it lies on: (centroid (3,), axis (K,), side (K,),
    usable (K,)); a point is unusable where no slab rule holds for its ray.

    The box's centre lies on the ray through the middle of its image (P1's ray; without P1, the mean of the
    corners' rays). Put it at range s on that ray; the ray of point k enters the box, by the slab rule, at
    range max_i(s * d_i / d_ki - h_i / |d_ki|), and vision measured it at m_k: each point gives
    s_k = min_i (m_k + h_i / |d_ki|) / (d_i / d_ki) over the axes the rays cross alike. A point's face is the
    slab it enters through; the median of s_k over the points resists a point that read the wrong surface.
    """
    rays = points - camera
    ranges = np.sqrt((rays * rays).sum(axis=1))
    if not (ranges > 0).all():
        return None
    dirs = rays / ranges[:, None]
    centre = dirs[0] if centre_seen else dirs.mean(axis=0)
    centre = centre / np.linalg.norm(centre)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = centre / dirs
        reach = (ranges[:, None] + half / np.abs(dirs)) / slope
    reach = np.where(slope > _MIN_SLOPE, reach, np.inf)
    face = reach.argmin(axis=1)
    rows = np.arange(len(points))
    along = reach[rows, face]
    usable = np.isfinite(along)
    if not usable.any():
        return None
    # The face a ray enters through has its outward normal against the ray.
    side = -np.sign(dirs[rows, face])
    return camera + float(np.median(along[usable])) * centre, face, side, usable


def estimate_body(
    observations: Sequence[TargetObservation],
    half_extents_m: Sequence[float] | np.ndarray,
    camera_positions_m: Mapping[str, Sequence[float]],
    prior_m: Sequence[float] | np.ndarray,
    min_confidence: float = 0.0,
) -> BodyEstimate | None:
    """The body box from the body detections of one cycle (each camera's latest frame); None without one.

    half_extents_m: the body's half extents as known so far (nominal, or the smoothed estimate). Each
    detection's centroid comes from `_detection_centroid`; they are combined by the median per axis. Along
    an axis where some points lie on the face at either end (two cameras on opposite sides), the centroid is
    the middle of the two faces and the half extent half their distance, whatever was given; elsewhere the
    given half extent stays. prior_m: where the target was last (or nominally) for cameras of unknown
    position (neither TargetObservation.camera_position_m nor CentroidSettings.camera_positions_m).
    """
    half = np.asarray(half_extents_m, dtype=np.float64).reshape(3)
    prior = np.asarray(prior_m, dtype=np.float64).reshape(3)
    centroids: list[np.ndarray] = []
    faces: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    for observation in observations:
        # The observation's own word on where its camera was first; the setting serves a minor-0 vision.
        where = observation.camera_position_m or camera_positions_m.get(observation.camera_id)
        for detection in observation.detections:
            if detection.part != "body" or detection.confidence < min_confidence:
                continue
            seen = [(p.x_m, p.y_m, p.z_m) for p in detection.points if p.valid]
            points = np.array(seen, dtype=np.float64).reshape(-1, 3)
            keep = (np.abs(points) <= LAB_LIMIT_M).all(axis=1)
            centre_seen = bool(detection.points[0].valid and keep[0])
            points = points[keep]
            if len(points) == 0:
                continue
            if where is None:
                outward = points.mean(axis=0) - prior
                norm = float(np.linalg.norm(outward))
                if norm < 1e-9:
                    continue
                camera = prior + outward * (_FAR_CAMERA_M / norm)
            else:
                camera = np.asarray(where, dtype=np.float64)
            result = _detection_centroid(points, centre_seen, camera, half)
            if result is None:
                continue
            centroid, axis, side, usable = result
            centroids.append(centroid)
            faces.append((points[usable], axis[usable], side[usable]))
    if not centroids:
        return None
    centroid = np.median(np.array(centroids), axis=0)
    measured = np.zeros(3, dtype=bool)
    size = half.copy()
    points = np.concatenate([f[0] for f in faces])
    axis = np.concatenate([f[1] for f in faces])
    side = np.concatenate([f[2] for f in faces])
    for i in range(3):
        near, far = points[(axis == i) & (side > 0), i], points[(axis == i) & (side < 0), i]
        if len(near) == 0 or len(far) == 0:
            continue
        plus, minus = float(np.median(near)), float(np.median(far))
        depth = (plus - minus) / 2.0
        if _PLAUSIBLE_SIZE[0] * half[i] <= depth <= _PLAUSIBLE_SIZE[1] * half[i]:
            centroid[i], size[i], measured[i] = (plus + minus) / 2.0, depth, True
    return BodyEstimate(centroid=centroid, half_extents_m=size, measured=measured, detections=len(centroids))


class CentroidFilter:
    """The body estimate smoothed over frames: a gated exponential filter on injected time.

    The target's centroid stands still (the motion platform spins it in place), so each accepted frame moves
    the estimate by max(1 / n, 1 - exp(-dt / tau_s)) of its innovation, n the frames taken since the start:
    the plain mean of the first frames, then a fading memory of about tau_s. A frame beyond gate_m moves it
    not at all, so one bad frame shifts it by at most that gain times the gate. max_rejects frames in a row
    beyond the gate restart it at their median. Half extents are smoothed alike, along the measured axes.
    With `filtered` off every frame restarts it at that frame's own estimate: no memory, no gate.
    """

    def __init__(self, settings: CentroidSettings) -> None:
        self.settings = settings
        self.centroid: np.ndarray | None = None
        self.half_extents_m = np.asarray(settings.body_size_m, dtype=np.float64) / 2.0
        self.updated_s = 0.0
        self.outliers = 0
        """Frames ignored for lying beyond the gate, since the last reset."""
        self.frames = 0
        """Frames taken since the start or the last restart."""
        self._rejected: list[BodyEstimate] = []

    def reset(self) -> None:
        """Forget the estimate: the next body detection starts it again."""
        self.centroid = None
        self.half_extents_m = np.asarray(self.settings.body_size_m, dtype=np.float64) / 2.0
        self.updated_s, self.outliers, self.frames, self._rejected = 0.0, 0, 0, []

    def update(self, estimate: BodyEstimate, now_s: float) -> bool:
        """Take one frame's estimate; False when it was ignored as an outlier."""
        if self.centroid is None or not self.settings.filtered:
            self._restart([estimate], now_s)
            return True
        if float(np.linalg.norm(estimate.centroid - self.centroid)) > self.settings.gate_m:
            self.outliers += 1
            self._rejected.append(estimate)
            if len(self._rejected) >= self.settings.max_rejects:
                self._restart(self._rejected, now_s)
            return False
        self._rejected.clear()
        self.frames += 1
        gain = max(1.0 / self.frames, 1.0 - math.exp(-max(now_s - self.updated_s, 0.0) / self.settings.tau_s))
        self.centroid = self.centroid + gain * (estimate.centroid - self.centroid)
        measured = estimate.measured
        self.half_extents_m[measured] += gain * (estimate.half_extents_m[measured] - self.half_extents_m[measured])
        self.updated_s = now_s
        return True

    def _restart(self, estimates: list[BodyEstimate], now_s: float) -> None:
        self.centroid = np.median(np.array([e.centroid for e in estimates]), axis=0)
        measured = np.array([e.measured for e in estimates]).all(axis=0)
        if measured.any():
            sizes = np.median(np.array([e.half_extents_m for e in estimates]), axis=0)
            self.half_extents_m[measured] = sizes[measured]
        self.updated_s, self.frames = now_s, len(estimates)
        self._rejected = []


__all__ = [
    "NOMINAL_BODY_SIZE_M",
    "BodyEstimate",
    "CentroidFilter",
    "CentroidSettings",
    "CentroidSource",
    "estimate_body",
]
