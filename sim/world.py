"""The simulated lab's world: the target mock-up on its motion platform and the drones, no sockets.

Everything here is in the world frame of `schemas.frames` (x along the target's velocity, y to the left,
z up); the target's centroid stands at the origin unless `Target.position_m` puts it elsewhere, and a
drone yawed along +x moves in exactly the world axes when told `go x y z`. The floor lies at
z = -floor_depth_m.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from schemas.vision import PartClass
from sim.collision import CollisionModel, Crash, DockingTouch


def rotation_zyx(yaw_rad: float, pitch_rad: float, roll_rad: float) -> np.ndarray:
    """R = Rz(yaw) @ Ry(pitch) @ Rx(roll): target body -> world."""
    cy, sy = np.cos(yaw_rad), np.sin(yaw_rad)
    cp, sp = np.cos(pitch_rad), np.sin(pitch_rad)
    cr, sr = np.cos(roll_rad), np.sin(roll_rad)
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return rz @ ry @ rx


@dataclass(frozen=True)
class Part:
    """An oriented box of the mock-up, in the target's body frame (same axes as the world at zero attitude)."""

    part: PartClass
    center_m: tuple[float, float, float]
    half_extents_m: tuple[float, float, float]


@dataclass(frozen=True)
class MockupGeometry:
    """The lab's mock-up: a body box, two solar panels on the +-y sides, an antenna on top, a thruster below."""

    body_size_m: tuple[float, float, float] = (0.5, 0.4, 0.4)
    panel_size_m: tuple[float, float, float] = (0.3, 0.6, 0.02)
    """Each panel: x depth, y span, z thickness; attached along y with a gap."""
    panel_gap_m: float = 0.05
    antenna_size_m: tuple[float, float, float] = (0.04, 0.04, 0.15)
    thruster_size_m: tuple[float, float, float] = (0.1, 0.1, 0.08)
    with_antenna: bool = True
    with_thruster: bool = True

    def parts(self) -> list[Part]:
        bx, by, bz = (s / 2 for s in self.body_size_m)
        px, py, pz = (s / 2 for s in self.panel_size_m)
        parts = [Part("body", (0.0, 0.0, 0.0), (bx, by, bz))]
        for side in (1.0, -1.0):
            parts.append(Part("solar_panel", (0.0, side * (by + self.panel_gap_m + py), 0.0), (px, py, pz)))
        if self.with_antenna:
            ax, ay, az = (s / 2 for s in self.antenna_size_m)
            parts.append(Part("antenna", (0.0, 0.0, bz + az), (ax, ay, az)))
        if self.with_thruster:
            tx, ty, tz = (s / 2 for s in self.thruster_size_m)
            parts.append(Part("thruster", (0.0, 0.0, -bz - tz), (tx, ty, tz)))
        return parts


SECOND_MOCKUP = MockupGeometry(
    body_size_m=(0.4, 0.4, 0.55),
    panel_size_m=(0.25, 0.8, 0.02),
    panel_gap_m=0.08,
    antenna_size_m=(0.03, 0.03, 0.2),
    thruster_size_m=(0.14, 0.14, 0.06),
)
"""A mock-up the detector never saw, the stand-in for a lab's own: a taller, narrower body (0.4 x 0.4 x 0.55 m
against 0.5 x 0.4 x 0.4), longer and narrower wings (0.8 x 0.25 m against 0.6 x 0.3) further out, a thinner and
longer mast, a flatter and wider nozzle; its look is sim.camera.materials.second_mockup_materials'. Built of
boxes like the lab's, as the renderer draws only boxes. services/vision/mockups/second.toml is its file."""


@dataclass
class Target:
    """The mock-up on its motion platform, which turns it about its centroid at `position_m`.

    The platform is three gimbals, yaw outermost (about the world's z), pitch (about the yawed y) and roll
    innermost (about the body's x), each turning at its own constant rate: the attitude is
    `rotation_zyx(yaw, pitch, roll)` with every angle linear in time, as a lab's pan-tilt-roll stage
    drives it. With more than one gimbal turning, the body's angular velocity (`angular_velocity_world`)
    is therefore not constant: its direction turns with the outer gimbals.
    """

    geometry: MockupGeometry = field(default_factory=MockupGeometry)
    position_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Where the platform holds the centroid, world frame. Guidance is not told: it finds it by vision."""
    yaw_rad: float = 0.0
    pitch_rad: float = 0.0
    roll_rad: float = 0.0
    yaw_rate_dps: float = 0.0
    pitch_rate_dps: float = 0.0
    roll_rate_dps: float = 0.0

    def step(self, dt_s: float) -> None:
        self.yaw_rad += np.radians(self.yaw_rate_dps) * dt_s
        self.pitch_rad += np.radians(self.pitch_rate_dps) * dt_s
        self.roll_rad += np.radians(self.roll_rate_dps) * dt_s

    @property
    def rotation(self) -> np.ndarray:
        return rotation_zyx(self.yaw_rad, self.pitch_rad, self.roll_rad)

    def angular_velocity_world(self) -> np.ndarray:
        """The body's angular velocity (3,), rad/s, world frame: each gimbal's rate about its own axis as
        the outer gimbals have turned it (z; Rz(yaw) y; Rz(yaw) Ry(pitch) x)."""
        outer = rotation_zyx(self.yaw_rad, 0.0, 0.0)
        middle = rotation_zyx(self.yaw_rad, self.pitch_rad, 0.0)
        return (
            np.radians(self.yaw_rate_dps) * np.array([0.0, 0.0, 1.0])
            + np.radians(self.pitch_rate_dps) * outer[:, 1]
            + np.radians(self.roll_rate_dps) * middle[:, 0]
        )

    def parts_world(self) -> list[tuple[Part, np.ndarray, np.ndarray]]:
        """Each part with its centre (3,) and rotation (3, 3) in the world frame."""
        rot, centroid = self.rotation, np.asarray(self.position_m, dtype=float)
        return [(p, centroid + rot @ np.asarray(p.center_m), rot) for p in self.geometry.parts()]

    def to_world(self, point_body: np.ndarray) -> np.ndarray:
        """A point of the target's body frame, in the world frame."""
        return np.asarray(self.position_m, dtype=float) + self.rotation @ np.asarray(point_body, dtype=float)

    def foil_point_world(self) -> np.ndarray:
        """A point on the body's reflective foil facing +x (where Motive sees the paper's ghost body)."""
        return self.to_world(np.array([self.geometry.body_size_m[0] / 2, 0.0, 0.0]))


class DroneBody(Protocol):
    """What the world and every front-end (NatNet, camera) need of a simulated drone."""

    drone_id: str

    @property
    def position_m(self) -> np.ndarray:
        """True position (3,) in the world frame."""
        ...

    @property
    def velocity_mps(self) -> np.ndarray: ...

    @property
    def orientation_xyzw(self) -> tuple[float, float, float, float]: ...

    def step(self, dt_s: float) -> None: ...


class DroneInteraction(Protocol):
    """Something the drones do to each other, applied once a step before they move (`sim.drone.Downwash`)."""

    def apply(self, drones: Mapping[str, DroneBody], dt_s: float) -> None: ...


@dataclass
class World:
    """Advanced only by `step`; the caller owns the clock (real time or faster)."""

    target: Target = field(default_factory=Target)
    drones: dict[str, DroneBody] = field(default_factory=dict)
    floor_depth_m: float = 1.0
    time_s: float = 0.0
    downwash: DroneInteraction | None = None
    """The drones' rotor wakes on each other; None: drones fly as if alone."""
    collisions: CollisionModel = field(default_factory=CollisionModel)
    """The lab's collision rules (`sim.collision`): what a flying drone may touch, and the room around it."""
    crashes: list[Crash] = field(default_factory=list)
    """Every touch that ended a flight, in order (a drone crashes once: it stays down)."""
    docking_touches: list[DockingTouch] = field(default_factory=list)
    """Every slow touch of a docking port, in order: not a contact."""

    def step(self, dt_s: float) -> None:
        """Turn the target, move the drones, then crash every drone that touches what it must not."""
        if dt_s <= 0:
            raise ValueError(f"Expected dt_s > 0, got {dt_s}")
        self.target.step(dt_s)
        if self.downwash is not None:
            self.downwash.apply(self.drones, dt_s)
        for drone in self.drones.values():
            drone.step(dt_s)
        self.time_s += dt_s
        crashes, touches = self.collisions.check(self.time_s, self.target, self.drones, -self.floor_depth_m)
        self.crashes.extend(crashes)
        self.docking_touches.extend(touches)
