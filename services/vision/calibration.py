"""The camera -> APF calibration from point pairs, and its check against a stated tolerance.

A pair is one spot seen by both: where the colour camera puts it (a pixel and its aligned depth, or a point
in the camera frame: x right, y down, z forward) and where Motive puts it in the APF frame. From four or
more pairs spread over the camera's view, `fit_extrinsics` finds the rigid transform that takes the camera's
points onto Motive's (least squares, Kabsch); `check_extrinsics` holds a configured transform (the vision
board's CAMERA_EXTRINSICS) against that fit: the camera's position and its orientation must each be within
a tolerance, and the pairs must agree with one rigid transform to within the position tolerance, or they
say nothing about it. `marvin vision calibrate` runs both on a CSV of pairs (docs/lab.md, Calibration).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from schemas.vision import CameraIntrinsics
from services.apf.rotation import angle_between
from services.vision.deproject import deproject
from services.vision.localise import Extrinsics

MAX_POSITION_ERROR_M = 0.03
"""How far the configured camera may sit from where the pairs put it: the simulated lab's calibration error
(sim/camera/geometry.py, CALIBRATION_POSITION_ERROR_M), the one the README's figures hold with."""
MAX_ANGLE_ERROR_DEG = 1.0
"""How far the configured camera may be turned from the pairs' fit: the simulated lab's (1 deg is 5.6 cm at
the target's 3.2 m)."""
MIN_PAIRS = 4
"""Three pairs fix a rigid transform exactly; a fourth is the first that can disagree, so an error shows."""
MIN_SPREAD_M = 0.2
"""The pairs' spread (RMS distance from their mean) across their second principal axis: pairs nearly on one
line leave the rotation about it unmeasured."""

CAMERA_COLUMNS = ("x_cam", "y_cam", "z_cam")
PIXEL_COLUMNS = ("u", "v", "depth_m")
APF_COLUMNS = ("x_apf", "y_apf", "z_apf")


@dataclass(frozen=True)
class Fit:
    extrinsics: Extrinsics
    residuals_m: np.ndarray
    """(N,) distance of each pair's APF point from its camera point moved by the fit."""

    @property
    def rms_m(self) -> float:
        return float(np.sqrt(np.mean(self.residuals_m**2)))


@dataclass(frozen=True)
class Check:
    fit: Fit
    position_error_m: float
    """Distance between the configured camera position and the fit's."""
    angle_error_deg: float
    """Angle of the rotation between the configured orientation and the fit's."""
    residuals_m: np.ndarray
    """(N,) each pair's APF point from its camera point moved by the configured transform."""
    max_position_error_m: float
    max_angle_error_deg: float

    @property
    def pairs_agree(self) -> bool:
        return self.fit.rms_m <= self.max_position_error_m

    @property
    def passed(self) -> bool:
        return (
            self.pairs_agree
            and self.position_error_m <= self.max_position_error_m
            and self.angle_error_deg <= self.max_angle_error_deg
        )


def fit_extrinsics(camera_m: np.ndarray, apf_m: np.ndarray) -> Fit:
    """The rigid camera -> APF transform that best takes `camera_m` (N, 3) onto `apf_m` (N, 3).
    ValueError when the pairs are too few or too close to a line to fix it."""
    cam, apf = np.asarray(camera_m, dtype=np.float64), np.asarray(apf_m, dtype=np.float64)
    if cam.ndim != 2 or cam.shape[1] != 3 or cam.shape != apf.shape:
        raise ValueError(f"Expected two (N, 3) point sets of one size, got {cam.shape} and {apf.shape}")
    if len(cam) < MIN_PAIRS:
        raise ValueError(f"Expected at least {MIN_PAIRS} point pairs, got {len(cam)}")
    if not (np.all(np.isfinite(cam)) and np.all(np.isfinite(apf))):
        raise ValueError("Expected finite points, got NaN or inf")
    cam_mean, apf_mean = cam.mean(axis=0), apf.mean(axis=0)
    spread = np.linalg.svd(cam - cam_mean, compute_uv=False) / math.sqrt(len(cam))
    if spread[1] < MIN_SPREAD_M:
        raise ValueError(
            f"Expected pairs spread at least {MIN_SPREAD_M} m across the camera's view, got {spread[1]:.3f} m"
            " off their main line: move the marker further apart, and not along one line"
        )
    u, _s, vt = np.linalg.svd((cam - cam_mean).T @ (apf - apf_mean))
    reflect = np.sign(np.linalg.det(vt.T @ u.T))
    rotation = vt.T @ np.diag([1.0, 1.0, reflect]) @ u.T
    translation = apf_mean - rotation @ cam_mean
    extrinsics = Extrinsics(rotation, translation)
    return Fit(extrinsics, _residuals(extrinsics, cam, apf))


def check_extrinsics(
    configured: Extrinsics,
    camera_m: np.ndarray,
    apf_m: np.ndarray,
    *,
    max_position_error_m: float = MAX_POSITION_ERROR_M,
    max_angle_error_deg: float = MAX_ANGLE_ERROR_DEG,
) -> Check:
    fit = fit_extrinsics(camera_m, apf_m)
    return Check(
        fit=fit,
        position_error_m=float(np.linalg.norm(configured.translation_m - fit.extrinsics.translation_m)),
        angle_error_deg=math.degrees(angle_between(configured.rotation, fit.extrinsics.rotation)),
        residuals_m=_residuals(configured, np.asarray(camera_m, float), np.asarray(apf_m, float)),
        max_position_error_m=max_position_error_m,
        max_angle_error_deg=max_angle_error_deg,
    )


def _residuals(extrinsics: Extrinsics, cam: np.ndarray, apf: np.ndarray) -> np.ndarray:
    moved = cam @ extrinsics.rotation.T + extrinsics.translation_m
    return np.linalg.norm(moved - apf, axis=1)


def matrix_of(extrinsics: Extrinsics) -> list[list[float]]:
    """The 4x4 row-major camera -> APF matrix, as `extrinsics.matrix` (CAMERA_EXTRINSICS) takes it."""
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = extrinsics.rotation, extrinsics.translation_m
    return [[round(float(x), 6) for x in row] for row in m]


def read_pairs(path: Path, intrinsics: CameraIntrinsics | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(camera points, APF points), (N, 3) each, from a CSV with a header: `x_apf,y_apf,z_apf` and either
    `x_cam,y_cam,z_cam` (metres) or `u,v,depth_m` (a colour pixel and its aligned depth; needs
    `intrinsics`). Lines starting with `#` are comments. ValueError naming the line that is wrong."""
    with path.open(newline="") as handle:
        rows = csv.DictReader(line for line in handle if line.strip() and not line.lstrip().startswith("#"))
        header = set(rows.fieldnames or ())
        pixels = set(PIXEL_COLUMNS) <= header
        if not set(APF_COLUMNS) <= header or not (pixels or set(CAMERA_COLUMNS) <= header):
            raise ValueError(
                f"Expected columns {','.join(APF_COLUMNS)} and either {','.join(CAMERA_COLUMNS)} or"
                f" {','.join(PIXEL_COLUMNS)}, got {','.join(sorted(header)) or 'none'} - in {path}"
            )
        if pixels and intrinsics is None:
            raise ValueError(f"Expected the colour intrinsics for the u,v,depth_m columns of {path}, got none")
        camera_columns = PIXEL_COLUMNS if pixels else CAMERA_COLUMNS
        camera, apf = [], []
        for row in rows:
            try:
                camera.append([float(row[c]) for c in camera_columns])
                apf.append([float(row[c]) for c in APF_COLUMNS])
            except (TypeError, ValueError):
                raise ValueError(f"Expected numbers in every column, got {row} - in {path}") from None
    cam, apf_m = np.asarray(camera, dtype=np.float64).reshape(-1, 3), np.asarray(apf, dtype=np.float64).reshape(-1, 3)
    if pixels and intrinsics is not None:
        if np.any(cam[:, 2] <= 0.0):
            raise ValueError(f"Expected a positive depth_m on every line, got {cam[:, 2].tolist()} - in {path}")
        cam = deproject(intrinsics, cam[:, :2], cam[:, 2])
    return cam, apf_m
