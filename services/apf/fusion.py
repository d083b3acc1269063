"""Several cameras' observations -> one set of weighted points of the target, on one time.

What the motion estimate (`motion`) fits and what the target model (`model`) is built from when more
than one camera sees the target; one camera's observation passes through untouched (`fuse_for_model`).

- Alignment: each camera captures on its own time. Once the motion estimate is valid, every point is
  carried from its frame's capture to the newest capture by the predicted rigid motion
  (p' = c(t) + R(t) R(t_j)^T (p - c(t_j))); before it, frames more than `max_skew_s` older than the
  newest are left out of the estimate (the target turns under them).
- Weights: a point's expected error normal to the surface it lies on (`normal_sigma`), from the D435i's
  depth noise (growing with the range squared: stereo disparity error times range^2 / (focal x
  baseline)) seen along the ray, the box placement across the ray (growing with the range: a pixel
  error), and the angle between the ray and the surface: along the normal a depth error counts by
  cos(view angle) and an across-ray error by sin(view angle), so a face seen obliquely is measured by
  the box's placement, not its depth. A detection with depth holes (invalid points) is likelier off its
  part: its points' sigmas grow by sqrt(5 / valid points).
- Outliers across cameras: a detection whose points lie, on average, beyond `outlier_sigmas` of
  their expected error (and `outlier_floor_m`) from the pose that every camera's points fit together
  (`motion.fit_pose`, robust) disagrees with the others: it is left out of the model. One camera's
  frame is never judged so (nothing to disagree with).
- Mirroring: the paper's single view mirrors every node about the vertical axis to stand in for the
  unseen side. With several cameras of known position a node is mirrored only where no camera looks at
  the side its mirror image would lie on (`mirror_mask`); cameras all round mirror nothing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.common import LAB_LIMIT_M
from schemas.vision import TargetObservation

PART_CODES = {"body": 0, "solar_panel": 1, "antenna": 2, "thruster": 3}
"""The parts the motion estimate fits, by code."""
D435I_SIGMA_PER_M2 = 0.08 / (447.0 * 0.050)
"""The D435i's depth RMS per metre of range squared: subpixel 0.08 / (depth focal 447 px at 848 x 480
times the 50 mm baseline). A property of the camera, not of a lab."""
_FAR_CAMERA_M = 100.0


class FusionSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """How several cameras' points are weighted, aligned and checked against each other."""

    depth_sigma_per_m2: Annotated[float, Meta(ge=0.0, le=1.0)] = D435I_SIGMA_PER_M2
    """Depth error along the ray per metre of range squared (the D435i's stereo noise)."""
    depth_sigma_floor_m: Annotated[float, Meta(ge=0.0, le=1.0)] = 0.005
    """Depth error at any range (the depth window's median over a face's texture)."""
    across_sigma_per_m: Annotated[float, Meta(ge=0.0, le=1.0)] = 0.01
    """Error across the ray per metre of range: a box corner placed a few pixels off (about 6 px at
    615 px focal length)."""
    surface_sigma_m: Annotated[float, Meta(gt=0.0, le=1.0)] = 0.01
    """Error of the body model itself: the mock-up's parts are not exact boxes where its points land."""
    outlier_sigmas: Annotated[float, Meta(gt=0.0, le=100.0)] = 4.0
    """A detection whose points lie, on average, beyond this many of their sigmas from the pose all
    cameras fit together is an outlier (and beyond outlier_floor_m)."""
    outlier_floor_m: Annotated[float, Meta(ge=0.0, le=5.0)] = 0.05
    """Never call a detection an outlier within this of the fitted surface (the model's own error)."""
    max_skew_s: Annotated[float, Meta(ge=0.0, le=10.0)] = 0.3
    """Without a valid motion estimate, frames older than this before the newest are not fused into
    the estimate (at 5 deg/s the target turns 1.5 deg in 0.3 s)."""


@dataclass
class FusedPoints:
    """Every usable point of a set of observations (one row each), carried to `t_s`."""

    t_s: float
    """Capture time (s, the cameras' clock) the points are carried to: the newest frame's."""
    points: np.ndarray
    """(N, 3) APF."""
    part: np.ndarray
    """(N,) PART_CODES."""
    ray: np.ndarray
    """(N, 3) unit view ray from the point's camera to the point."""
    range_m: np.ndarray
    hole_scale: np.ndarray
    """(N,) sqrt(5 / valid points of its detection)."""
    detection: np.ndarray
    """(N,) index into `detections`."""
    new: np.ndarray
    """(N,) from a frame not fused before."""
    time_s: np.ndarray
    """(N,) capture time of each point's frame (s, the cameras' clock), before any carrying."""
    detections: list[tuple[int, int]]
    """(observation index, detection index) of each detection with points here."""
    cameras: tuple[str, ...]

    def __len__(self) -> int:
        return len(self.points)

    def subset(self, keep: np.ndarray) -> FusedPoints:
        """The rows where `keep` holds (detection indices still index `detections`)."""
        return FusedPoints(
            self.t_s,
            self.points[keep],
            self.part[keep],
            self.ray[keep],
            self.range_m[keep],
            self.hole_scale[keep],
            self.detection[keep],
            self.new[keep],
            self.time_s[keep],
            self.detections,
            self.cameras,
        )


def camera_position(
    observation: TargetObservation, camera_positions_m: Mapping[str, Sequence[float]]
) -> np.ndarray | None:
    """The camera's optical centre: the observation's own word first, then the setting; None unknown."""
    where = observation.camera_position_m or camera_positions_m.get(observation.camera_id)
    return None if where is None else np.asarray(where, dtype=np.float64)


def collect_points(
    observations: Sequence[TargetObservation],
    times_s: Sequence[float],
    new: Sequence[bool],
    camera_positions_m: Mapping[str, Sequence[float]],
    prior_m: np.ndarray,
    predict: object = None,
) -> FusedPoints:
    """The fitted parts' valid points of every observation, carried to the newest time when `predict`
    (t_s -> (R, c), the motion estimate) is given. A camera of unknown position looks from far out
    along the line from prior_m through the detection (an orthographic view)."""
    t_ref = max(times_s) if len(times_s) else 0.0
    reference = predict(t_ref) if predict is not None else None  # type: ignore[operator]
    tables: list[np.ndarray] = []
    detections: list[tuple[int, int]] = []
    for i, observation in enumerate(observations):
        # One flat table per observation: x, y, z, part code, detection index, the valid points only.
        coded = [(k, PART_CODES.get(d.part), d) for k, d in enumerate(observation.detections)]
        coded = [(k, code, d) for k, code, d in coded if code is not None]
        flat = [(p.x_m, p.y_m, p.z_m, code, k) for k, code, d in coded for p in d.points if p.valid]
        if not flat:
            continue
        table = np.array(flat, dtype=np.float64)
        table = table[(np.abs(table[:, :3]) <= LAB_LIMIT_M).all(axis=1)]
        if not len(table):
            continue
        index = table[:, 4].astype(np.int64)
        # Detections renumbered in order (the points come detection after detection).
        local = np.concatenate([[0], np.cumsum(index[1:] != index[:-1])])
        present = index[np.concatenate([[True], index[1:] != index[:-1]])]
        counts = np.bincount(local)
        pts = table[:, :3]
        camera = camera_position(observation, camera_positions_m)
        if camera is None:
            means = np.stack([np.bincount(local, weights=pts[:, a]) for a in range(3)], axis=1) / counts[:, None]
            outward = means - prior_m
            norm = np.linalg.norm(outward, axis=1)
            cams = (prior_m + outward * (_FAR_CAMERA_M / np.maximum(norm, 1e-9))[:, None])[local]
        else:
            cams = np.broadcast_to(camera, pts.shape)
        if reference is not None and times_s[i] != t_ref:
            r_j, c_j = predict(times_s[i])  # type: ignore[operator]
            turn = reference[0] @ r_j.T
            pts = reference[1] + (pts - c_j) @ turn.T
            cams = reference[1] + (cams - c_j) @ turn.T
        extra = np.empty((len(pts), 5))
        extra[:, 0] = table[:, 3]
        extra[:, 1] = local + len(detections)
        extra[:, 2] = np.sqrt(5.0 / counts)[local]
        extra[:, 3] = bool(new[i])
        extra[:, 4] = float(times_s[i])
        tables.append(np.concatenate([pts, cams, extra], axis=1))
        detections.extend((i, int(k)) for k in present)
    if not tables:
        empty = np.zeros((0, 3))
        z = np.zeros(0)
        return FusedPoints(t_ref, empty, z.astype(int), empty, z, z, z.astype(int), z.astype(bool), z, [], ())
    table = np.concatenate(tables)
    points = np.ascontiguousarray(table[:, :3])
    rays = points - table[:, 3:6]
    ranges = np.linalg.norm(rays, axis=1)
    rays /= np.maximum(ranges, 1e-9)[:, None]
    part = table[:, 6].astype(np.int64)
    detection = table[:, 7].astype(np.int64)
    hole = np.ascontiguousarray(table[:, 8])
    is_new = table[:, 9] > 0.5
    times = np.ascontiguousarray(table[:, 10])
    cameras = tuple(sorted({o.camera_id for o in observations}))
    return FusedPoints(t_ref, points, part, rays, ranges, hole, detection, is_new, times, detections, cameras)


def normal_sigma(fused: FusedPoints, normals: np.ndarray, settings: FusionSettings) -> np.ndarray:
    """(N,) each point's expected error along the surface normal (N, 3) it lies on (see the module)."""
    cos = np.abs((fused.ray * normals).sum(axis=1))
    sin = np.sqrt(np.maximum(0.0, 1.0 - cos * cos))
    r = fused.range_m
    depth = settings.depth_sigma_floor_m + settings.depth_sigma_per_m2 * r * r
    across = settings.across_sigma_per_m * r
    measured = np.sqrt((depth * cos) ** 2 + (across * sin) ** 2) * fused.hole_scale
    return np.sqrt(measured**2 + settings.surface_sigma_m**2)


def outlier_detections(
    fused: FusedPoints, residual_m: np.ndarray, sigma_m: np.ndarray, settings: FusionSettings
) -> set[tuple[int, int]]:
    """(observation, detection) of every detection whose points disagree with the joint fit (module): their
    mean miss, each point's clipped at twice the detection's limit so that one stray corner (a depth read on
    the floor beyond) does not condemn the four on the part, beyond outlier_sigmas of their mean sigma and
    outlier_floor_m."""
    out: set[tuple[int, int]] = set()
    if len(fused.cameras) < 2 or len(fused) == 0:
        return out
    count = np.bincount(fused.detection, minlength=len(fused.detections)).astype(float)
    seen = count > 0
    sigma = np.bincount(fused.detection, weights=sigma_m, minlength=len(count))[seen] / count[seen]
    limit = np.maximum(settings.outlier_floor_m, settings.outlier_sigmas * sigma)
    per_point = np.full(len(count), np.inf)
    per_point[seen] = limit
    clipped = np.minimum(np.abs(residual_m), 2.0 * per_point[fused.detection])
    miss = np.bincount(fused.detection, weights=clipped, minlength=len(count))[seen] / count[seen]
    for index in np.flatnonzero(seen)[miss > limit]:
        out.add(fused.detections[int(index)])
    return out


def without_detections(
    observations: Sequence[TargetObservation], dropped: set[tuple[int, int]]
) -> list[TargetObservation]:
    """The observations with the named (observation, detection) pairs left out."""
    if not dropped:
        return list(observations)
    out = []
    for i, observation in enumerate(observations):
        kept = [d for k, d in enumerate(observation.detections) if (i, k) not in dropped]
        out.append(
            msgspec.structs.replace(observation, detections=kept)
            if len(kept) != len(observation.detections)
            else observation
        )
    return out


def mirror_mask(nodes: np.ndarray, centre: np.ndarray, cameras_m: Sequence[np.ndarray | None]) -> np.ndarray:
    """(K,) which nodes to mirror about the vertical axis through `centre`: those whose mirror image
    lies on a side no camera looks at. A side is looked at by a camera whose horizontal bearing from the
    centre lies within 90 deg of it. Every node when a camera's position is unknown (nothing can be
    said about what it covers) and there is only that one."""
    known = [c for c in cameras_m if c is not None]
    if not known:
        return np.ones(len(nodes), dtype=bool)
    image = (nodes - centre) * np.array([-1.0, -1.0, 0.0])
    bearings = np.array([(c - centre) * np.array([1.0, 1.0, 0.0]) for c in known])
    seen = (image @ bearings.T > 0.0).any(axis=1)
    return ~seen


__all__ = [
    "D435I_SIGMA_PER_M2",
    "PART_CODES",
    "FusedPoints",
    "FusionSettings",
    "camera_position",
    "collect_points",
    "mirror_mask",
    "normal_sigma",
    "outlier_detections",
    "without_detections",
]
