"""A lab's measured mock-up: each part a box or a cylinder in the target's frame, read from a small TOML file.

The target frame is that of the mocap's `target` rigid body (or of the motion platform's placement): x
forward, y left, z up, origin at the centroid. `PAPER_MOCKUP` is the paper's mock-up, shipped as
`mockups/paper.toml`. `MockupPart.entry_depth` casts camera rays at a part, so `services.vision.autolabel`
can draw the depth the camera should see.
"""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Annotated, Literal

import msgspec
import numpy as np
from msgspec import Meta

from schemas.vision import PART_CLASSES, PartClass

PAPER_MOCKUP = Path(__file__).resolve().parent / "mockups" / "paper.toml"
"""The paper's mock-up (sim.world's MockupGeometry defaults), the default of `marvin label --mockup`."""

Metres = Annotated[float, Meta(gt=0.0)]


def rotation_zyx_deg(yaw_deg: float, pitch_deg: float, roll_deg: float) -> np.ndarray:
    """Rz(yaw) @ Ry(pitch) @ Rx(roll): part -> target."""
    y, p, r = np.radians([yaw_deg, pitch_deg, roll_deg])
    rz = np.array([[np.cos(y), -np.sin(y), 0.0], [np.sin(y), np.cos(y), 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[np.cos(p), 0.0, np.sin(p)], [0.0, 1.0, 0.0], [-np.sin(p), 0.0, np.cos(p)]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(r), -np.sin(r)], [0.0, np.sin(r), np.cos(r)]])
    return rz @ ry @ rx


_AXIS_TO_Z = {
    "z": np.eye(3),
    "x": np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]),
    "y": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]),
}
"""A rotation taking a cylinder's local z onto the named axis of the part (cylinders are cast along z)."""


class MockupPart(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """One part: a box (`size_m`) or a cylinder (`radius_m`, `length_m` along `axis`), at `center_m`."""

    name: str
    part: PartClass
    shape: Literal["box", "cylinder"] = "box"
    center_m: tuple[float, float, float]
    size_m: tuple[float, float, float] | None = None
    radius_m: Metres | None = None
    length_m: Metres | None = None
    axis: Literal["x", "y", "z"] = "z"
    rotation_zyx_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Yaw, pitch, roll of the part in the target frame (0: its edges along the target's axes)."""

    def __post_init__(self) -> None:
        if self.shape == "box" and (self.size_m is None or min(self.size_m) <= 0):
            raise ValueError(f"Expected a box's size_m of three positive metres, got {self.size_m} - at {self.name}")
        if self.shape == "cylinder" and (self.radius_m is None or self.length_m is None):
            raise ValueError(f"Expected a cylinder's radius_m and length_m, got neither or one - at {self.name}")

    @property
    def class_index(self) -> int:
        return PART_CLASSES.index(self.part)

    def rotation(self) -> np.ndarray:
        """Part -> target; for a cylinder, its local z is its axis."""
        turn = rotation_zyx_deg(*self.rotation_zyx_deg)
        return turn @ _AXIS_TO_Z[self.axis] if self.shape == "cylinder" else turn

    def half_extents(self) -> np.ndarray:
        """Of the part's own bounding box, in its local axes."""
        if self.shape == "box":
            assert self.size_m is not None
            return np.asarray(self.size_m, float) / 2
        assert self.radius_m is not None and self.length_m is not None
        return np.array([self.radius_m, self.radius_m, self.length_m / 2])

    def corners(self) -> np.ndarray:
        """(8, 3) corners of the part's bounding box, target frame."""
        signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
        return np.asarray(self.center_m) + (signs * self.half_extents()) @ self.rotation().T

    def entry_depth(self, rays: np.ndarray, part_to_camera: np.ndarray) -> np.ndarray:
        """(N,) depth along the optical axis where each camera ray (N, 3), z = 1, first meets the part (inf: it
        misses). `part_to_camera`: 4x4 rigid transform of the part's local frame into the camera's."""
        rotation, centre = part_to_camera[:3, :3], part_to_camera[:3, 3]
        origin = -centre @ rotation  # the camera's origin in the part's frame
        direction = rays @ rotation
        half = self.half_extents()
        with np.errstate(divide="ignore", invalid="ignore"):
            if self.shape == "box":
                t1, t2 = (-half - origin) / direction, (half - origin) / direction
                near = np.nanmax(np.minimum(t1, t2), axis=1)
                far = np.nanmin(np.maximum(t1, t2), axis=1)
            else:
                near, far = _cylinder_interval(origin, direction, half[0], half[2])
        hit = (far >= near) & (far > 0)
        return np.where(hit, np.maximum(near, 0.0), np.inf)


def _cylinder_interval(
    origin: np.ndarray, direction: np.ndarray, radius: float, half_length: float
) -> tuple[np.ndarray, np.ndarray]:
    """Per ray, the parameter interval inside a cylinder along z (empty: near > far)."""
    dx, dy, dz = direction[:, 0], direction[:, 1], direction[:, 2]
    a = dx * dx + dy * dy
    b = 2 * (origin[0] * dx + origin[1] * dy)
    c = origin[0] ** 2 + origin[1] ** 2 - radius**2
    disc = b * b - 4 * a * c
    root = np.sqrt(np.maximum(disc, 0.0))
    parallel = a < 1e-12
    side_near = np.where(parallel, np.where(c <= 0, -np.inf, np.inf), (-b - root) / (2 * a))
    side_far = np.where(parallel, np.where(c <= 0, np.inf, -np.inf), (-b + root) / (2 * a))
    side_far = np.where(~parallel & (disc < 0), -np.inf, side_far)
    t1, t2 = (-half_length - origin[2]) / dz, (half_length - origin[2]) / dz
    cap_near, cap_far = np.minimum(t1, t2), np.maximum(t1, t2)
    flat = np.abs(dz) < 1e-12
    inside_slab = abs(origin[2]) <= half_length
    cap_near = np.where(flat, -np.inf if inside_slab else np.inf, cap_near)
    cap_far = np.where(flat, np.inf if inside_slab else -np.inf, cap_far)
    return np.maximum(side_near, cap_near), np.minimum(side_far, cap_far)


class Mockup(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The mock-up as a lab measured it."""

    name: str
    parts: list[MockupPart]

    def __post_init__(self) -> None:
        if not self.parts:
            raise ValueError(f"Expected at least one part, got none - at mock-up {self.name!r}")


def load_mockup(path: Path) -> Mockup:
    """ValueError naming what is wrong with the file."""
    try:
        raw = tomllib.loads(Path(path).read_text())
        return msgspec.convert(raw, Mockup)
    except (OSError, tomllib.TOMLDecodeError, msgspec.ValidationError) as exc:
        raise ValueError(f"{path}: {exc}") from None
