"""Pixel <-> camera-ray maths of librealsense (rsutil.h, 2.59), vectorised in numpy.

Camera frame (RealSense convention): x right, y down, z forward along the optical axis, metres.
`deproject` matches `rs2_deproject_pixel_to_point` for `none`, `brown_conrady` and
`inverse_brown_conrady` (same 10-iteration schemes). librealsense refuses to deproject
`modified_brown_conrady` (a forward-distorted image); here it is inverted by fixed-point iteration
of the forward model so a point still lands on its ray. `project` matches
`rs2_project_point_to_pixel` and is the inverse used by the round-trip tests and the renderers.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from schemas.vision import CameraIntrinsics

_ITERATIONS = 10
"""librealsense's empirically chosen iteration count; kept so results agree with the SDK."""
_MODIFIED_ITERATIONS = 20


def _radial(coeffs: np.ndarray, r2: np.ndarray) -> np.ndarray:
    k1, k2, k3 = coeffs[0], coeffs[1], coeffs[4]
    return 1.0 + ((k3 * r2 + k2) * r2 + k1) * r2


def _tangential(coeffs: np.ndarray, x: np.ndarray, y: np.ndarray, r2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    p1, p2 = coeffs[2], coeffs[3]
    return 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x), 2.0 * p2 * x * y + p1 * (r2 + 2.0 * y * y)


def _forward_brown(coeffs: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ideal -> distorted normalised coordinates (Brown-Conrady, OpenCV's model)."""
    r2 = x * x + y * y
    f = _radial(coeffs, r2)
    dx, dy = _tangential(coeffs, x, y, r2)
    return x * f + dx, y * f + dy


def _forward_modified(coeffs: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tangential terms applied to the radially distorted point, r2 from the ideal one."""
    r2 = x * x + y * y
    f = _radial(coeffs, r2)
    xr, yr = x * f, y * f
    dx, dy = _tangential(coeffs, xr, yr, r2)
    return xr + dx, yr + dy


def _undistort_brown(coeffs: np.ndarray, xo: np.ndarray, yo: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x, y = xo.copy(), yo.copy()
    for _ in range(_ITERATIONS):
        r2 = x * x + y * y
        icdist = 1.0 / _radial(coeffs, r2)
        dx, dy = _tangential(coeffs, x, y, r2)
        x, y = (xo - dx) * icdist, (yo - dy) * icdist
    return x, y


def _undistort_inverse_brown(coeffs: np.ndarray, xo: np.ndarray, yo: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x, y = xo.copy(), yo.copy()
    for _ in range(_ITERATIONS):
        r2 = x * x + y * y
        icdist = 1.0 / _radial(coeffs, r2)
        dx, dy = _tangential(coeffs, x / icdist, y / icdist, r2)
        x, y = (xo - dx) * icdist, (yo - dy) * icdist
    return x, y


def _undistort_modified(coeffs: np.ndarray, xo: np.ndarray, yo: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    # Fixed point x <- x + (target - F(x)); converges where the lens Jacobian is near identity,
    # which holds across the image of every real RealSense colour lens.
    x, y = xo.copy(), yo.copy()
    for _ in range(_MODIFIED_ITERATIONS):
        fx, fy = _forward_modified(coeffs, x, y)
        x, y = x + (xo - fx), y + (yo - fy)
    return x, y


def _distorts(intrinsics: CameraIntrinsics) -> bool:
    """False where the lens model is the identity. A D435(i) colour stream reports inverse Brown-Conrady with all
    five coefficients zero (librealsense issues 1430 and 10203), and the iterations would then return their input
    exactly, at 10 (deproject) or 200 (project) rounds of numpy calls per frame."""
    return intrinsics.model != "none" and any(c != 0.0 for c in intrinsics.coeffs)


def deproject(intrinsics: CameraIntrinsics, pixels: np.ndarray, depth_m: np.ndarray) -> np.ndarray:
    """Pixels (N, 2) (u, v) and depths (N,) in metres -> camera-frame points (N, 3)."""
    uv = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
    z = np.asarray(depth_m, dtype=np.float64).reshape(-1)
    if z.shape[0] != uv.shape[0]:
        raise ValueError(f"Expected one depth per pixel ({uv.shape[0]}), got {z.shape[0]} - at deproject")
    x = (uv[:, 0] - intrinsics.ppx) / intrinsics.fx
    y = (uv[:, 1] - intrinsics.ppy) / intrinsics.fy
    if _distorts(intrinsics):
        x, y = _UNDISTORT[intrinsics.model](np.asarray(intrinsics.coeffs, dtype=np.float64), x, y)
    return np.stack([x * z, y * z, z], axis=1)


def project(intrinsics: CameraIntrinsics, points: np.ndarray) -> np.ndarray:
    """Camera-frame points (N, 3) with z > 0 -> pixels (N, 2)."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    x, y = p[:, 0] / p[:, 2], p[:, 1] / p[:, 2]
    if _distorts(intrinsics):
        x, y = _DISTORT[intrinsics.model](np.asarray(intrinsics.coeffs, dtype=np.float64), x, y)
    return np.stack([x * intrinsics.fx + intrinsics.ppx, y * intrinsics.fy + intrinsics.ppy], axis=1)


def _distort_inverse_brown(
    coeffs: np.ndarray, x_ideal: np.ndarray, y_ideal: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    # The inverse model's closed form runs distorted -> ideal through `_undistort_inverse_brown`;
    # projection inverts that map by fixed-point iteration.
    xd, yd = x_ideal.copy(), y_ideal.copy()
    for _ in range(_MODIFIED_ITERATIONS):
        xu, yu = _undistort_inverse_brown(coeffs, xd, yd)
        xd, yd = xd + (x_ideal - xu), yd + (y_ideal - yu)
    return xd, yd


Lens = Callable[[np.ndarray, np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
"""(coeffs, x, y) normalised coordinates -> the same, through one direction of a lens model."""
_UNDISTORT: dict[str, Lens] = {
    "brown_conrady": _undistort_brown,
    "inverse_brown_conrady": _undistort_inverse_brown,
    "modified_brown_conrady": _undistort_modified,
}
_DISTORT: dict[str, Lens] = {
    "brown_conrady": _forward_brown,
    "inverse_brown_conrady": _distort_inverse_brown,
    "modified_brown_conrady": _forward_modified,
}
