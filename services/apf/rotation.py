"""SO(3) helpers for the motion estimate, vectorised: rotation vectors <-> matrices, the left Jacobian,
matrices of quaternions (the other way is schemas.frames.quaternion_xyzw). Rotation vectors are the axis
times the angle (rad); matrices act on column vectors."""

from __future__ import annotations

import math

import numpy as np

_SMALL = 1e-9


def skew(v: np.ndarray) -> np.ndarray:
    """(..., 3) -> (..., 3, 3) with skew(a) @ b == a x b."""
    v = np.asarray(v, dtype=np.float64)
    out = np.zeros((*v.shape[:-1], 3, 3))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def exp(v: np.ndarray) -> np.ndarray:
    """Rotation vectors (..., 3) -> rotation matrices (..., 3, 3) (Rodrigues)."""
    v = np.asarray(v, dtype=np.float64)
    if v.shape == (3,):
        return _exp_one(float(v[0]), float(v[1]), float(v[2]))
    theta = np.linalg.norm(v, axis=-1)[..., None, None]
    k = skew(v)
    small = theta < 1e-6
    safe = np.where(small, 1.0, theta)
    a = np.where(small, 1.0 - theta**2 / 6.0, np.sin(safe) / safe)
    b = np.where(small, 0.5 - theta**2 / 24.0, (1.0 - np.cos(safe)) / (safe * safe))
    return np.eye(3) + a * k + b * (k @ k)


def _exp_one(x: float, y: float, z: float) -> np.ndarray:
    """exp of one rotation vector in scalars: the motion estimate turns single vectors many times a
    cycle, where the batched form's array overhead is most of the cost. The same formulas."""
    theta2 = x * x + y * y + z * z
    theta = math.sqrt(theta2)
    if theta < 1e-6:
        a, b = 1.0 - theta2 / 6.0, 0.5 - theta2 / 24.0
    else:
        a, b = math.sin(theta) / theta, (1.0 - math.cos(theta)) / theta2
    xx, yy, zz, xy, xz, yz = x * x, y * y, z * z, x * y, x * z, y * z
    return np.array(
        [
            [1.0 - b * (yy + zz), b * xy - a * z, b * xz + a * y],
            [b * xy + a * z, 1.0 - b * (xx + zz), b * yz - a * x],
            [b * xz - a * y, b * yz + a * x, 1.0 - b * (xx + yy)],
        ]
    )


def log(r: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) -> rotation vectors (..., 3), angles in [0, pi]."""
    r = np.asarray(r, dtype=np.float64)
    cos = np.clip((np.trace(r, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
    theta = np.arccos(cos)
    axis = np.stack([r[..., 2, 1] - r[..., 1, 2], r[..., 0, 2] - r[..., 2, 0], r[..., 1, 0] - r[..., 0, 1]], axis=-1)
    sin = np.sin(theta)
    scale = np.where(theta < 1e-6, 0.5 + theta**2 / 12.0, theta / (2.0 * np.where(sin < _SMALL, 1.0, sin)))
    out = axis * scale[..., None]
    near_pi = theta > np.pi - 1e-3
    if np.any(near_pi):
        # sin -> 0 loses the axis: read it off the symmetric part, R + R^T = 2 cos I + 2 (1 - cos) a a^T.
        for index in zip(*np.nonzero(near_pi), strict=True) if r.ndim > 2 else [()]:
            m = r[index]
            outer = (m + m.T) / 2.0 - np.cos(theta[index]) * np.eye(3)
            column = int(np.argmax(np.diag(outer)))
            a = outer[:, column] / np.sqrt(max(outer[column, column], _SMALL))
            a = a / np.linalg.norm(a)
            if np.dot(a, axis[index]) < 0:
                a = -a
            out[index] = a * theta[index]
    return out


def left_jacobian(v: np.ndarray) -> np.ndarray:
    """J_l(v) (..., 3, 3): exp(v + d) = exp(J_l(v) d) exp(v) to first order in d."""
    v = np.asarray(v, dtype=np.float64)
    theta = np.linalg.norm(v, axis=-1)[..., None, None]
    k = skew(v)
    small = theta < 1e-4
    safe = np.where(small, 1.0, theta)
    a = np.where(small, 0.5 - theta**2 / 24.0, (1.0 - np.cos(safe)) / (safe * safe))
    b = np.where(small, 1.0 / 6.0 - theta**2 / 120.0, (safe - np.sin(safe)) / safe**3)
    return np.eye(3) + a * k + b * (k @ k)


def from_quaternion(q_xyzw: tuple[float, float, float, float] | np.ndarray) -> np.ndarray:
    """The rotation matrix of a quaternion (x, y, z, w); normalised first."""
    x, y, z, w = np.asarray(q_xyzw, dtype=np.float64) / np.linalg.norm(q_xyzw)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def angle_between(a: np.ndarray, b: np.ndarray) -> float:
    """The angle (rad) of the rotation that takes b to a."""
    return float(np.linalg.norm(log(a @ b.T)))


__all__ = ["angle_between", "exp", "from_quaternion", "left_jacobian", "log", "skew"]
