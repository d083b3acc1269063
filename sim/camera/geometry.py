"""Camera pose and pinhole projection for the synthetic RGB-D camera.

Camera axes are OpenCV / RealSense: x right, y down, z forward (optical axis). A `CameraPose` holds the
camera -> world transform: p_world = rotation @ p_camera + position_m. The world frame is sim.world's
("lab": x along APF x, y left, z up, origin at the target centroid).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from schemas.frames import WORLD_TO_APF
from schemas.vision import CameraIntrinsics

D435I_COLOR_848X480 = CameraIntrinsics(width=848, height=480, fx=615.0, fy=615.0, ppx=424.0, ppy=240.0)
"""A D435i colour stream at 848x480 (about 69 x 42 deg field of view), no distortion."""

RECOMMENDED_CAMERA_POSITION_M = (-3.0, 0.0, 1.2)
"""Campaign camera: 3.2 m from the centroid on the -x side, 1.2 m above it (2.2 m above the floor)."""


class PoseError(ValueError):
    """A camera pose that cannot be built (degenerate look-at, not a rotation)."""


@dataclass(frozen=True)
class CameraPose:
    """Camera -> world extrinsics: p_world = rotation @ p_camera + position_m."""

    rotation: np.ndarray
    position_m: np.ndarray

    def __post_init__(self) -> None:
        rot = np.asarray(self.rotation, dtype=float)
        pos = np.asarray(self.position_m, dtype=float)
        if rot.shape != (3, 3) or not np.allclose(rot.T @ rot, np.eye(3), atol=1e-6) or np.linalg.det(rot) < 0:
            raise PoseError(f"Expected a 3x3 proper rotation, got {rot.tolist()} - at `rotation`")
        if pos.shape != (3,) or not np.all(np.isfinite(pos)):
            raise PoseError(f"Expected 3 finite metres, got {pos.tolist()} - at `position_m`")
        object.__setattr__(self, "rotation", rot)
        object.__setattr__(self, "position_m", pos)

    @classmethod
    def look_at(
        cls,
        eye_m: tuple[float, float, float] | np.ndarray,
        target_m: tuple[float, float, float] | np.ndarray = (0.0, 0.0, 0.0),
        up: tuple[float, float, float] = (0.0, 0.0, 1.0),
    ) -> CameraPose:
        """A camera at `eye_m` whose optical axis points at `target_m`, image 'up' towards world `up`."""
        eye = np.asarray(eye_m, dtype=float)
        forward = np.asarray(target_m, dtype=float) - eye
        if np.linalg.norm(forward) < 1e-9:
            raise PoseError(f"Expected target_m away from eye_m, got both at {eye.tolist()} - at `look_at`")
        z_axis = forward / np.linalg.norm(forward)
        x_axis = np.cross(z_axis, np.asarray(up, dtype=float))
        if np.linalg.norm(x_axis) < 1e-9:
            raise PoseError(f"Expected an up vector not parallel to the view direction, got {up} - at `look_at`")
        x_axis /= np.linalg.norm(x_axis)
        y_axis = np.cross(z_axis, x_axis)
        return cls(np.column_stack([x_axis, y_axis, z_axis]), eye)

    def world_to_camera(self, points_world: np.ndarray) -> np.ndarray:
        """(N, 3) world points -> (N, 3) camera points."""
        return (np.asarray(points_world, dtype=float) - self.position_m) @ self.rotation

    def camera_to_apf_matrix(self) -> np.ndarray:
        """4x4 homogeneous transform p_apf = T @ p_camera: the vision service's extrinsics for this pose."""
        transform = np.eye(4)
        transform[:3, :3] = WORLD_TO_APF @ self.rotation
        transform[:3, 3] = WORLD_TO_APF @ self.position_m
        return transform


def recommended_pose() -> CameraPose:
    """The campaign camera: sees the whole mock-up and about +-2 m around it."""
    return CameraPose.look_at(RECOMMENDED_CAMERA_POSITION_M, (0.0, 0.0, 0.0))


CAMERA_RING: tuple[tuple[float, float], ...] = ((3.0, 1.2), (2.8, 0.4), (2.6, 2.0))
"""The lab's cameras around the target: (metres out, metres above the centroid) of cam0, cam1, cam2, each
looking at the lab centre from a bearing of 180 deg - k x 360 deg / N (`ring_poses`; three cameras: 180,
60 and 300 deg). cam0 is the one campaign camera (RECOMMENDED_CAMERA_POSITION_M), on the -x side.
The others stand 120 deg on either side of it, so no face of the turning body is out of every view, and at
other heights (0.4 m, nearly level, sees the faces a pitch turns under the body; 2.0 m, 37 deg down, sees
the top a roll tips towards the R-bar column) so that pitch and roll move points across every view and
not only along one camera's rays. 2.8-3.3 m from the centroid: the D435i's depth error grows with range
squared (2.8 cm at 2.8 m, 3.9 cm at 3.3 m), and nearer than about 2.3 m its 42 deg vertical field no
longer holds the panels' 1.7 m span rolled upright; the Table 2 layouts start at most 2.3 m out, so no
camera stands in a start."""


def ring_poses(count: int) -> list[CameraPose]:
    """`count` cameras around the lab centre: CAMERA_RING's distances and heights, bearings evenly spread
    from cam0's 180 deg (3: CAMERA_RING exactly; 1: the recommended pose)."""
    if not 1 <= count <= len(CAMERA_RING) + 1:
        raise ValueError(f"Expected 1..{len(CAMERA_RING) + 1} cameras, got {count}")
    poses = [recommended_pose()]
    for k in range(1, count):
        out_m, height_m = CAMERA_RING[k % len(CAMERA_RING)]
        bearing = np.radians(180.0 - 360.0 * k / count)
        eye = (out_m * float(np.cos(bearing)), out_m * float(np.sin(bearing)), height_m)
        poses.append(CameraPose.look_at(eye, (0.0, 0.0, 0.0)))
    return poses


CALIBRATION_POSITION_ERROR_M = 0.03
"""How far a lab's camera-to-mocap calibration puts the camera from where it is: issue 23's "a few cm" (a
tape-measured or checkerboard-to-markers extrinsic; err large)."""
CALIBRATION_ANGLE_ERROR_DEG = 1.0
"""How far that calibration turns the camera: "a degree or so" (1 deg is 5.6 cm at the target's 3.2 m)."""


def calibrated_pose(
    true_pose: CameraPose,
    rng: np.random.Generator,
    position_error_m: float = CALIBRATION_POSITION_ERROR_M,
    angle_error_deg: float = CALIBRATION_ANGLE_ERROR_DEG,
) -> CameraPose:
    """The pose a lab's calibration reports for a camera at `true_pose`: moved exactly `position_error_m` and
    turned exactly `angle_error_deg`, each in a direction drawn from `rng` (uniform on the sphere)."""
    shift, axis = rng.standard_normal(3), rng.standard_normal(3)
    shift *= position_error_m / np.linalg.norm(shift)
    axis /= np.linalg.norm(axis)
    angle = np.radians(angle_error_deg)
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    turn = np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)
    return CameraPose(turn @ true_pose.rotation, true_pose.position_m + shift)


def project(points_camera: np.ndarray, intrinsics: CameraIntrinsics) -> np.ndarray:
    """(N, 3) camera points (z > 0) -> (N, 2) pixel coordinates, pinhole, pixel centres on integers."""
    pts = np.asarray(points_camera, dtype=float)
    u = intrinsics.fx * pts[:, 0] / pts[:, 2] + intrinsics.ppx
    v = intrinsics.fy * pts[:, 1] / pts[:, 2] + intrinsics.ppy
    return np.column_stack([u, v])


def scaled_intrinsics(intrinsics: CameraIntrinsics, width: int, height: int) -> CameraIntrinsics:
    """The same field of view at another resolution (pixel centres on integers in both)."""
    sx, sy = width / intrinsics.width, height / intrinsics.height
    return CameraIntrinsics(
        width=width,
        height=height,
        fx=intrinsics.fx * sx,
        fy=intrinsics.fy * sy,
        ppx=(intrinsics.ppx + 0.5) * sx - 0.5,
        ppy=(intrinsics.ppy + 0.5) * sy - 0.5,
        model=intrinsics.model,
        coeffs=intrinsics.coeffs,
    )


CAMERA_INTRINSICS = scaled_intrinsics(D435I_COLOR_848X480, 424, 240)
"""The simulated lab's camera: the D435i's colour field of view at 424x240, what the campaign's synthetic
cameras render and the Monte Carlo's camera model projects with."""


def box_corners(center: np.ndarray, rotation: np.ndarray, half_extents: np.ndarray) -> np.ndarray:
    """The 8 corners (8, 3) of an oriented box."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
    return np.asarray(center) + (signs * np.asarray(half_extents)) @ np.asarray(rotation).T
