"""Boxes + aligned depth -> five labelled 3-D points per detection, in the APF frame.

Per box: P1 the centroid, P2..P5 the corners (top-left, top-right, bottom-right, bottom-left)
moved inwards by `inset` of the box's width and height so they land on the part, not on the
background. Depth of a point is the median of the valid pixels in a small square window around it;
0 is a hole, and readings outside [min_depth_m, max_depth_m] are not valid either. A point with too
few valid pixels is marked invalid (its coordinates are zeros that no consumer may use).
An inset corner can still miss an oblique or thin part and read the floor or the wall behind it: a
point whose depth differs from the part's own (P1's, else the median) by more than the part's size
(`spread_factor` x the box's larger side in metres at that depth, at least `min_spread_m`) is the
background, and invalid too.
Everything is vectorised over all points of a frame.
"""

from __future__ import annotations

import functools
from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.common import LAB_LIMIT_M
from schemas.vision import CORNER_INSET, PART_CLASSES, CameraIntrinsics, Detection, TargetPoint
from services.vision.boxes import Boxes
from services.vision.deproject import deproject

SPREAD_FACTOR = 1.0
"""A point whose depth differs from its part's reference by more than this many times the box's larger side
(in metres at that depth) lies off the part: a part is about as deep as it is wide. Geometry, not a lab's
choice."""
MIN_SPREAD_M = 0.15
"""The least such allowance: a small or far box still spans the depth noise of the D435i at range."""


class DepthPolicy(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """How each of the five points of a box reads its depth."""

    window_px: Annotated[int, Meta(ge=1, le=31)] = 5
    """Side of the square median window (odd)."""
    min_valid_px: Annotated[int, Meta(ge=1)] = 3
    """A point needs at least this many valid depth pixels in its window."""
    min_depth_m: Annotated[float, Meta(gt=0.0)] = 0.3
    """Closer depth pixels are holes (the D435i's minimum range)."""
    max_depth_m: Annotated[float, Meta(gt=0.0)] = 6.0
    """Further depth pixels are holes (beyond the lab)."""

    def __post_init__(self) -> None:
        if self.window_px < 1 or self.window_px % 2 == 0:
            raise ValueError(f"Expected an odd window_px >= 1, got {self.window_px}")
        if not 1 <= self.min_valid_px <= self.window_px**2:
            raise ValueError(f"Expected min_valid_px in [1, {self.window_px**2}], got {self.min_valid_px}")
        if not 0.0 < self.min_depth_m < self.max_depth_m:
            raise ValueError(f"Expected 0 < min_depth_m < max_depth_m, got {self.min_depth_m}, {self.max_depth_m}")


_INVALID = TargetPoint(0.0, 0.0, 0.0, False)
"""The schema's invalid point: the flag says so, the zeros are placeholders never to be used."""


class Extrinsics:
    """camera -> APF rigid transform: p_apf = R @ p_camera + t."""

    def __init__(self, rotation: np.ndarray, translation_m: np.ndarray) -> None:
        r = np.asarray(rotation, dtype=np.float64)
        t = np.asarray(translation_m, dtype=np.float64).reshape(-1)
        if r.shape != (3, 3) or t.shape != (3,):
            raise ValueError(f"Expected a 3x3 rotation and a 3-vector, got {r.shape} and {t.shape}")
        if not np.all(np.isfinite(r)) or not np.all(np.isfinite(t)):
            raise ValueError("Expected finite extrinsics, got NaN or inf")
        if not np.allclose(r @ r.T, np.eye(3), atol=1e-4) or np.linalg.det(r) < 0:
            raise ValueError(f"Expected a proper rotation (R R^T = I, det +1), got {r.tolist()}")
        self.rotation = r
        self.translation_m = t

    @classmethod
    def identity(cls) -> Extrinsics:
        return cls(np.eye(3), np.zeros(3))

    @classmethod
    def from_matrix(cls, matrix: list[list[float]] | np.ndarray) -> Extrinsics:
        m = np.asarray(matrix, dtype=np.float64)
        if m.shape != (4, 4):
            raise ValueError(f"Expected a 4x4 camera->APF matrix, got shape {m.shape}")
        if not np.allclose(m[3], [0.0, 0.0, 0.0, 1.0]):
            raise ValueError(f"Expected the last row 0 0 0 1, got {m[3].tolist()}")
        return cls(m[:3, :3], m[:3, 3])

    @classmethod
    def from_translation_quaternion(
        cls, translation_m: tuple[float, ...], quaternion_xyzw: tuple[float, ...]
    ) -> Extrinsics:
        q = np.asarray(quaternion_xyzw, dtype=np.float64)
        norm = float(np.linalg.norm(q)) if q.shape == (4,) else 0.0
        if norm < 1e-9 or abs(norm - 1.0) > 1e-3:
            raise ValueError(f"Expected a unit quaternion (qx, qy, qz, qw), got {list(quaternion_xyzw)}")
        x, y, z, w = q / norm
        rotation = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
            ]
        )
        return cls(rotation, np.asarray(translation_m, dtype=np.float64))

    def apply(self, points_camera: np.ndarray) -> np.ndarray:
        return points_camera @ self.rotation.T + self.translation_m


class CameraPose(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The camera -> APF transform as configured: a 4x4 matrix, or a translation and a quaternion."""

    matrix: list[list[float]] = []
    """Camera -> APF, 4x4 row-major (p_apf = T @ p_camera, camera axes x right, y down, z forward).
    Takes precedence over the translation + quaternion pair when given."""
    translation_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Camera origin in the APF frame."""
    quaternion_xyzw: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    """Rotation camera -> APF."""

    def extrinsics(self) -> Extrinsics:
        """ValueError naming what is wrong with the transform."""
        if self.matrix:
            return Extrinsics.from_matrix(self.matrix)
        return Extrinsics.from_translation_quaternion(self.translation_m, self.quaternion_xyzw)


@functools.lru_cache(maxsize=8)
def _point_weights(inset: float) -> np.ndarray:
    """(4, 10) weights: xyxy (N, 4) @ W = (N, 10) rows u1, v1, ..., u5, v5 of P1..P5 (one call per frame).
    Built once per inset (a policy setting), read-only because it is shared."""
    near, far = 1.0 - inset, inset
    # (x1, x2) weights of P1..P5's u: centre, left, right, right, left; (y1, y2) of v: centre, top, top, bottom, bottom
    u_weights = [(0.5, 0.5), (near, far), (far, near), (far, near), (near, far)]
    v_weights = [(0.5, 0.5), (near, far), (near, far), (far, near), (far, near)]
    weights = np.zeros((4, 10))
    for k, ((a, b), (c, d)) in enumerate(zip(u_weights, v_weights, strict=True)):
        weights[0, 2 * k], weights[2, 2 * k] = a, b
        weights[1, 2 * k + 1], weights[3, 2 * k + 1] = c, d
    weights.flags.writeable = False
    return weights


def image_points(xyxy: np.ndarray, inset: float = CORNER_INSET) -> np.ndarray:
    """Boxes (N, 4) -> (N, 5, 2) pixel coordinates of P1..P5 (continuous, pixel edges at integers)."""
    return (np.asarray(xyxy, dtype=np.float64) @ _point_weights(inset)).reshape(-1, 5, 2)


def _median_of_valid(values: np.ndarray, valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per row of (M, K) values: the median of the valid ones (inf where none) and their count.

    Written with plain ufuncs and indexing: np.clip, np.mean and take_along_axis cost several
    microseconds each in Python-level wrappers, and this runs twice per frame."""
    count = valid.sum(axis=1)
    ordered = np.sort(np.where(valid, values, np.inf), axis=1)
    rows = np.arange(len(values))
    low = np.maximum(count - 1, 0) // 2
    high = np.minimum(count // 2, values.shape[1] - 1)
    return (ordered[rows, low] + ordered[rows, high]) * 0.5, count


def window_depth_m(depth: np.ndarray, depth_scale_m: float, pixels: np.ndarray, policy: DepthPolicy) -> np.ndarray:
    """Median valid depth (metres) around each pixel (M, 2) given as integer-centred (u, v); NaN: none valid."""
    h, w = depth.shape
    half = policy.window_px // 2
    offsets = np.arange(-half, half + 1)
    centres = np.rint(pixels).astype(np.int64)
    cols = np.minimum(np.maximum(centres[:, 0:1] + offsets, 0), w - 1)
    rows = np.minimum(np.maximum(centres[:, 1:2] + offsets, 0), h - 1)
    values = depth[rows[:, :, None], cols[:, None, :]].reshape(len(pixels), -1) * depth_scale_m
    valid = (values >= policy.min_depth_m) & (values <= policy.max_depth_m)  # a hole (0) fails the lower bound
    median, count = _median_of_valid(values, valid)
    return np.where(count >= policy.min_valid_px, median, np.nan)


def reject_background(z: np.ndarray, xyxy: np.ndarray, intrinsics: CameraIntrinsics, policy: DepthPolicy) -> np.ndarray:
    """(N, 5) depths with the points that lie off their part (further than its size) set to NaN."""
    finite = np.isfinite(z)
    reference = z[:, 0]
    if not finite[:, 0].all():  # rare: a centroid on a hole; the median costs a dozen numpy calls
        median, count = _median_of_valid(z, finite)
        reference = np.where(finite[:, 0], reference, np.where(count > 0, median, np.nan))
    # The box's larger side, in metres at the part's depth (pinhole: pixels / focal length x depth).
    side = np.maximum((xyxy[:, 2] - xyxy[:, 0]) / intrinsics.fx, (xyxy[:, 3] - xyxy[:, 1]) / intrinsics.fy)
    allowed = np.maximum(MIN_SPREAD_M, SPREAD_FACTOR * side * reference)
    # NaN compares False without a warning: a point with no depth, or no reference, is never "off".
    off = np.abs(z - reference[:, None]) > allowed[:, None]
    return np.where(off, np.nan, z)


def localise(
    boxes: Boxes,
    depth: np.ndarray | None,
    depth_scale_m: float,
    intrinsics: CameraIntrinsics,
    extrinsics: Extrinsics,
    policy: DepthPolicy,
) -> list[Detection]:
    """One Detection per box with its five points in the APF frame."""
    n = len(boxes)
    if n == 0:
        return []
    # Box coordinates put pixel edges on integers; librealsense puts pixel centres there.
    uv = image_points(boxes.xyxy, CORNER_INSET).reshape(-1, 2) - 0.5
    z = np.full(n * 5, np.nan) if depth is None else window_depth_m(depth, depth_scale_m, uv, policy)
    z = reject_background(z.reshape(n, 5), boxes.xyxy, intrinsics, policy).reshape(-1)
    # Invalid points deproject to NaN and are never read: cheaper than selecting the valid ones first.
    points = extrinsics.apply(deproject(intrinsics, uv, z))
    # A valid depth can still deproject to no point: an undistortion that diverges far off-axis.
    valid = np.isfinite(z) & (np.abs(points) <= LAB_LIMIT_M).all(axis=1)  # NaN compares False
    # One tolist() per array: Python floats in bulk instead of a numpy scalar per field.
    point_rows = points.reshape(n, 5, 3).tolist()
    valid_rows = valid.reshape(n, 5).tolist()
    confidences = np.minimum(np.maximum(boxes.scores, 0.0), 1.0).tolist()
    box_rows = np.asarray(boxes.xyxy, dtype=np.float64).tolist()
    return [
        Detection(
            part=PART_CLASSES[cls],  # type: ignore[arg-type]
            confidence=confidence,
            box_px=tuple(box),  # type: ignore[arg-type]
            points=[TargetPoint(p[0], p[1], p[2], True) if ok else _INVALID for p, ok in zip(pts, oks, strict=True)],
        )
        for cls, confidence, box, pts, oks in zip(
            boxes.classes.tolist(), confidences, box_rows, point_rows, valid_rows, strict=True
        )
    ]
