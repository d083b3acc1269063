"""The lab's frames and the conventions between them, one definition for the services, the simulated lab and tests.

- `world` ("lab"): origin at the lab's centre, x along the APF x axis (the target's velocity direction),
  y to the left, z up. The simulated lab keeps its truth in this frame (`sim.world`).
- `apf`: the frame of every spatial field a message marks `frame_id="apf"`: LVLH on the target centroid,
  x along the target's velocity, z nadir (down in the lab), y = z x x. It is the world turned 180 deg about
  x, so APF = (x, -y, -z) of the world (`WORLD_TO_APF`), both origins at the target centroid.
- `motive`: Motive's default Y-up axes, origin shared with the world: Motive = (x, z, -y) of the world
  (`WORLD_TO_MOTIVE`). A lab calibrates its own Motive -> APF rotation; the tracker bridge's default is
  the one these two matrices give.
- `drone`: a Tello's `go` axes, x forward (the nose), y left, z up. A drone yawed along APF +x moves in
  exactly the world's axes, (x, -y, -z) of the APF vector; any other heading turns them about z
  (`body_from_apf`). The heading comes from the drone's mocap orientation (`yaw_from_quaternion`).
- `target`: the mock-up's body frame, origin at its centroid, x through the two primary docking faces
  (the body's 0.5 m extent), y along the solar panels' span, z through the antenna (up at rest: the
  thruster is on -z). At rest (no yaw, pitch or roll) it is the world's axes, so its attitude in the APF
  frame is then `WORLD_TO_APF`; `TargetMotion.attitude_xyzw` is the rotation target -> APF. The box is
  symmetric under a half turn about z apart from the antenna and thruster, so an estimate that cannot
  tell the two x faces apart picks the one nearer its previous attitude.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

WORLD_TO_APF = np.diag([1.0, -1.0, -1.0])
"""p_apf = WORLD_TO_APF @ p_world (both origins at the target centroid)."""
WORLD_TO_MOTIVE = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
"""p_motive = WORLD_TO_MOTIVE @ p_world (Motive's default Y-up axes, origin shared)."""


def yaw_from_quaternion(orientation_xyzw: Sequence[float]) -> float:
    """A drone's heading (rad) in the APF frame from its mocap orientation there (RigidBodyState.orientation_xyzw).

    The heading is the bearing atan2(f_y, f_x) of the drone's forward axis f = R e_x projected onto the
    horizontal plane, so tilt does not count: a Tello flies `go` level whatever its attitude. The
    identity faces APF +x: the rigid body is defined in Motive with its x axis along the drone's nose, and
    the tracker's motive_to_apf rotation maps Motive's x onto APF x (as the default does). A lab whose
    calibration turns Motive's x elsewhere must define its bodies' x along that rotated axis instead.
    APF z points down, so a positive heading is a turn clockwise seen from above (towards APF +y, the
    world's -y). 0 for a degenerate quaternion (the forward axis vertical).
    """
    x, y, z, w = (float(v) for v in orientation_xyzw)
    forward_x = 1.0 - 2.0 * (y * y + z * z)
    forward_y = 2.0 * (x * y + w * z)
    yaw = math.atan2(forward_y, forward_x)
    return yaw if math.isfinite(yaw) else 0.0


def body_from_apf(yaw_apf_rad: float | np.ndarray, displacement_apf_m: np.ndarray) -> np.ndarray:
    """A displacement in the APF frame -> the same displacement in a drone's `go` axes (x forward, y left, z up).

    The one convention every Go is made by. A drone with heading psi (`yaw_from_quaternion`) has its
    forward axis along (cos psi, sin psi, 0), its left axis along (sin psi, -cos psi, 0) and up along
    (0, 0, -1) in the APF frame. At psi = 0 this is exactly (x, -y, -z) of the APF vector.
    yaw_apf_rad is a scalar or (N,); displacement_apf_m (3,) or (N, 3); the result has its shape.
    """
    d = np.asarray(displacement_apf_m, dtype=np.float64)
    yaw = np.asarray(yaw_apf_rad, dtype=np.float64)
    c, s = np.cos(yaw), np.sin(yaw)
    out = np.empty(np.broadcast_shapes(d.shape, (*yaw.shape, 3)))
    out[..., 0] = d[..., 0] * c + d[..., 1] * s
    out[..., 1] = d[..., 0] * s - d[..., 1] * c
    out[..., 2] = -d[..., 2]
    return out


def apf_from_body(yaw_apf_rad: float | np.ndarray, displacement_body_m: np.ndarray) -> np.ndarray:
    """The inverse of `body_from_apf`: a move in a drone's `go` axes -> the APF displacement it flies.

    The map is a reflection (z flips, and the horizontal plane turns and mirrors), so it is its own
    inverse; the two names say which way a caller turns a vector.
    """
    return body_from_apf(yaw_apf_rad, displacement_body_m)


__all__ = ["WORLD_TO_APF", "WORLD_TO_MOTIVE", "apf_from_body", "body_from_apf", "yaw_from_quaternion"]


def quaternion_xyzw(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (qx, qy, qz, qw) of a proper rotation matrix, qw >= 0 (Shepperd's method, stable
    for every rotation): the form every `*_xyzw` field of the messages takes."""
    m = rotation
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * np.sqrt(trace + 1.0)
        q = ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s)
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = (0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s)
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = ((m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s)
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = ((m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s, (m[1, 0] - m[0, 1]) / s)
    qa = np.asarray(q, dtype=float)
    qa /= np.linalg.norm(qa)
    if qa[3] < 0:
        qa = -qa
    return (float(qa[0]), float(qa[1]), float(qa[2]), float(qa[3]))
