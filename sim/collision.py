"""Contacts in the simulated lab: the guarded Tello as an oriented box against the mock-up's parts, the motion
platform's post, the lab's walls and ceiling, the floor, and the other chasers. Pure: geometry and the rules of
what a touch does; `sim.world.World.step` applies them after the drones move and keeps the records.

What counts (docs/decisions/0012-collision-model.md):
- A touch is two boxes meeting (separating axis test; touching faces count), the drone's box turned by its true
  attitude (`orientation_xyzw`), each part's by the target's.
- A docking touch is the only touch that is not a contact: the drone meets the body's +x or -x face (its centre
  beyond the face's plane), its centre projected on the face within `dock_fixture_radius_m` of the face centre,
  closing on the face (normal component of the velocity relative to the face) slower than
  `dock_approach_max_mps` when the touch begins. While it lasts it stays a docking touch as long as the drone
  stays over the fixture in front of the face; sliding off it, or pushing through the face's plane, is a crash
  on the body.
- Every other touch by a flying drone crashes it: a part (by its class), the post ("platform"), a wall
  ("wall"), the ceiling ("ceiling"), the floor outside a landing ("floor": a drone that is not landing, or
  lands faster than `landing_touch_max_mps`), another drone ("chaser:<id>"; both crash when both fly; a drone
  on the floor or falling is an obstacle, not a victim).
- Only flying drones are checked: a drone on the floor has its motors off, and a falling one (e-stopped or
  crashed) has already ended its flight; its fall is not stopped by what lies below.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from services.apf.rotation import from_quaternion

TELLO_FRAME_SIZE_M: tuple[float, float, float] = (0.18, 0.18, 0.09)
"""The guarded drone as a box, length x width x height: "The Tello drones are 18 cm long and wide and 9 cm tall"
(the paper: the Tello Talent with its expansion board and prop guards)."""

CHASER_PREFIX = "chaser:"
"""A crash's `what` when it hit another drone: this and the other's id."""

_SAT_EPSILON = 1e-9
"""Added to |R| in the separating axis test: near-parallel edges give near-zero cross axes that must not
separate boxes by round-off."""


@dataclass(frozen=True)
class Box:
    """An oriented box: centre (3,), rotation (3, 3) whose columns are its axes in the world, half extents (3,)."""

    center_m: np.ndarray
    rotation: np.ndarray
    half_extents_m: np.ndarray
    bounding_radius_m: float = field(init=False, repr=False, compare=False)
    """Half its diagonal: the sphere about its centre that holds it."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "bounding_radius_m", math.sqrt(float(self.half_extents_m @ self.half_extents_m)))

    @staticmethod
    def of(
        center_m: Sequence[float] | np.ndarray,
        half_extents_m: Sequence[float] | np.ndarray,
        rotation: np.ndarray | None = None,
    ) -> Box:
        return Box(
            np.asarray(center_m, dtype=float),
            np.eye(3) if rotation is None else np.asarray(rotation, dtype=float),
            np.asarray(half_extents_m, dtype=float),
        )

    def corners(self) -> np.ndarray:
        """The 8 corners (8, 3), world frame."""
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
        return self.center_m + (signs * self.half_extents_m) @ self.rotation.T

    def edges(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """The 12 edges as (start, end) corner pairs."""
        corners = self.corners()
        # Corners are indexed 4 * x + 2 * y + z (each 0 or 1): an edge joins two indices one bit apart.
        return [(corners[i], corners[i | bit]) for i in range(8) for bit in (4, 2, 1) if not i & bit]

    def lowest_z_m(self) -> float:
        return float(self.center_m[2] - np.abs(self.rotation[2]) @ self.half_extents_m)

    def extent_m(self) -> np.ndarray:
        """Half the size (3,) of the world-axis-aligned box around it."""
        return np.abs(self.rotation) @ self.half_extents_m


def drone_box(
    position_m: Sequence[float] | np.ndarray,
    orientation_xyzw: Sequence[float],
    size_m: Sequence[float] = TELLO_FRAME_SIZE_M,
) -> Box:
    """The drone's frame centred on its tracked position, turned by its attitude."""
    rotation = np.eye(3) if tuple(orientation_xyzw) == (0.0, 0.0, 0.0, 1.0) else from_quaternion(orientation_xyzw)
    return Box.of(position_m, np.asarray(size_m, dtype=float) / 2.0, rotation)


def boxes_touch(a: Box, b: Box) -> bool:
    """Whether two oriented boxes overlap or touch: no separating axis among their 3 + 3 face normals and the 9
    cross products of their edges (Gottschalk, Lin and Manocha, "OBBTree", 1996; Ericson, Real-Time Collision
    Detection, 4.4.1)."""
    if math.dist(a.center_m, b.center_m) > a.bounding_radius_m + b.bounding_radius_m:
        return False
    r = a.rotation.T @ b.rotation  # b's axes in a's frame
    t = a.rotation.T @ (b.center_m - a.center_m)
    abs_r = np.abs(r) + _SAT_EPSILON
    ea, eb = a.half_extents_m, b.half_extents_m
    if np.any(np.abs(t) > ea + abs_r @ eb):
        return False
    if np.any(np.abs(r.T @ t) > abs_r.T @ ea + eb):
        return False
    i1, i2 = (1, 2, 0), (2, 0, 1)
    ra = ea[list(i1)][:, None] * abs_r[list(i2), :] + ea[list(i2)][:, None] * abs_r[list(i1), :]
    rb = eb[list(i1)][None, :] * abs_r[:, list(i2)] + eb[list(i2)][None, :] * abs_r[:, list(i1)]
    tt = np.abs(t[list(i2)][:, None] * r[list(i1), :] - t[list(i1)][:, None] * r[list(i2), :])
    return not bool(np.any(tt > ra + rb))


def point_box_distance_m(point: Sequence[float] | np.ndarray, box: Box) -> float:
    """Distance from a point to the box's solid (0 inside)."""
    local = box.rotation.T @ (np.asarray(point, dtype=float) - box.center_m)
    return float(np.linalg.norm(np.maximum(np.abs(local) - box.half_extents_m, 0.0)))


def segment_distance_m(p1: np.ndarray, q1: np.ndarray, p2: np.ndarray, q2: np.ndarray) -> float:
    """Closest distance between segments p1q1 and p2q2 (Ericson, 5.1.9)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e, f = float(d1 @ d1), float(d2 @ d2), float(d2 @ r)
    if a <= 1e-18 and e <= 1e-18:
        return float(np.linalg.norm(r))
    if a <= 1e-18:
        s, t = 0.0, min(max(f / e, 0.0), 1.0)
    else:
        c = float(d1 @ r)
        if e <= 1e-18:
            s, t = min(max(-c / a, 0.0), 1.0), 0.0
        else:
            b = float(d1 @ d2)
            denom = a * e - b * b
            s = min(max((b * f - c * e) / denom, 0.0), 1.0) if denom > 1e-18 else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                s, t = min(max(-c / a, 0.0), 1.0), 0.0
            elif t > 1.0:
                s, t = min(max((b - c) / a, 0.0), 1.0), 1.0
    return float(np.linalg.norm((p1 + d1 * s) - (p2 + d2 * t)))


def box_distance_m(a: Box, b: Box) -> float:
    """Exact distance between two oriented boxes' solids, 0 when they touch.

    Apart, the closest pair of points of two convex polyhedra lies on a corner of one and the other's solid, or
    on an edge of each (a face against a face or an edge is reached at one of those), so the least of the 16
    corner-to-box distances and the 144 edge-to-edge distances is the distance."""
    if boxes_touch(a, b):
        return 0.0
    corners = min(
        min(point_box_distance_m(c, b) for c in a.corners()), min(point_box_distance_m(c, a) for c in b.corners())
    )
    edges = min(segment_distance_m(p1, q1, p2, q2) for p1, q1 in a.edges() for p2, q2 in b.edges())
    return min(corners, edges)


@dataclass(frozen=True)
class Crash:
    """A touch that ended a flight: the drone's motors stopped and it fell."""

    time_s: float
    drone_id: str
    what: str
    """The part's class ("solar_panel", "body", "antenna", "thruster"), "platform", "wall", "ceiling",
    "floor", or "chaser:<other drone's id>"."""
    speed_mps: float
    """Speed relative to what it hit (a part's surface turns with the target; the other chaser moves)."""


@dataclass(frozen=True)
class DockingTouch:
    """A chaser meeting a docking port as a docking does: not a contact."""

    time_s: float
    drone_id: str
    port: str
    """"+x" or "-x": the body face it touched."""
    offset_m: float
    """Its centre, projected on the face, this far from the face centre."""
    approach_speed_mps: float
    """Closing speed along the face's normal, relative to the face."""


@dataclass(frozen=True)
class LabBounds:
    """What a drone can hit besides the mock-up and the others, and the limits of a gentle touch."""

    drone_size_m: tuple[float, float, float] = TELLO_FRAME_SIZE_M
    """The drone's box (see TELLO_FRAME_SIZE_M)."""
    room_size_m: tuple[float, float, float] = (9.0, 9.0, 4.0)
    """Inside of the lab, x by y by floor-to-ceiling height, centred horizontally on the motion platform's post.
    Judgment: the simulated mocap's cameras hang on its walls, on a ring 4.5 m out under a 4 m ceiling
    (`sim.natnet.realism`); the Table 2 layouts reach 2.4 m from the target, the R-bar starts 3.2 m above the
    floor."""
    platform_post_size_m: tuple[float, float] = (0.06, 0.06)
    """The motion platform's post, x by y: a square post from the floor up to the mock-up's lowest point at
    rest (the thruster's underside), which does not turn with the gimbals. Judgment: a 60 mm aluminium
    extrusion. Only collisions and the truth know it: the camera's renderer does not draw it."""
    dock_fixture_radius_m: float = 0.10
    """A docking touch lands within this of the face centre (the drone's centre projected on the face): a
    docking fixture 20 cm across in the middle of the 40 cm face, so the drone's 18 cm front stays on the face.
    Judgment (the paper's ports are the faces' centroids; it gives no fixture size)."""
    dock_approach_max_mps: float = 0.20
    """A docking touch closes on the face slower than this; faster is a crash on the body. Judgment: a soft
    capture of the 87 g guarded drone at a fifth of the SDK's top speed (full-size docking systems close at
    0.03-0.1 m/s)."""
    landing_touch_max_mps: float = 0.6
    """A landing drone meets the floor slower than this (the flight model lands at 0.5 m/s and slows to the
    floor); faster, or touching the floor when not landing, is a crash."""


class CrashableDrone(Protocol):
    """What the collision model needs of a drone besides `sim.world.DroneBody` (`sim.drone.TelloDrone` has it)."""

    mode: str
    """"taking_off" and "landing" may meet the floor; see `sim.drone.Mode`."""

    @property
    def position_m(self) -> np.ndarray: ...

    @property
    def velocity_mps(self) -> np.ndarray: ...

    @property
    def orientation_xyzw(self) -> tuple[float, float, float, float]: ...

    @property
    def flying(self) -> bool: ...

    def crash(self, what: str) -> None: ...


class PartLike(Protocol):
    part: str
    center_m: tuple[float, float, float]
    half_extents_m: tuple[float, float, float]


class GeometryLike(Protocol):
    def parts(self) -> Sequence[PartLike]: ...


class TargetLike(Protocol):
    """What the collision model needs of `sim.world.Target`."""

    position_m: tuple[float, float, float]
    geometry: GeometryLike

    def parts_world(self) -> Sequence[tuple[PartLike, np.ndarray, np.ndarray]]: ...

    def angular_velocity_world(self) -> np.ndarray: ...


def platform_post(target: TargetLike, floor_z_m: float, bounds: LabBounds) -> Box | None:
    """The post from the floor to the mock-up's lowest point at rest, under its centroid; None if no room."""
    centroid = np.asarray(target.position_m, dtype=float)
    top = centroid[2] + min(p.center_m[2] - p.half_extents_m[2] for p in target.geometry.parts())
    if top <= floor_z_m:
        return None
    hx, hy = (s / 2.0 for s in bounds.platform_post_size_m)
    return Box.of((centroid[0], centroid[1], (top + floor_z_m) / 2.0), (hx, hy, (top - floor_z_m) / 2.0))


def port_of(drone_center: np.ndarray, body: Box, fixture_radius_m: float) -> tuple[str, float, np.ndarray] | None:
    """(port, offset from the face centre, the face's outward normal) when the drone's centre is in front of the
    body's +x or -x face over its docking fixture; None otherwise."""
    local = body.rotation.T @ (drone_center - body.center_m)
    if abs(local[0]) <= body.half_extents_m[0]:
        return None
    offset = math.hypot(float(local[1]), float(local[2]))
    if offset > fixture_radius_m:
        return None
    sign = 1.0 if local[0] > 0 else -1.0
    return ("+x" if sign > 0 else "-x"), offset, sign * body.rotation[:, 0]


class _Scene:
    """The mock-up at one step, built only when a drone comes near enough to need it."""

    def __init__(self, target: TargetLike) -> None:
        self.target = target
        self.parts = [
            (part.part, Box(np.asarray(center, dtype=float), rotation, np.asarray(part.half_extents_m, dtype=float)))
            for part, center, rotation in target.parts_world()
        ]
        self.centroid_m = np.asarray(target.position_m, dtype=float)
        self._omega_radps: np.ndarray | None = None

    @property
    def omega_radps(self) -> np.ndarray:
        """The target's angular velocity, computed only when a touch needs it."""
        if self._omega_radps is None:
            self._omega_radps = np.asarray(self.target.angular_velocity_world(), dtype=float)
        return self._omega_radps


@dataclass
class CollisionModel:
    """The lab's collision rules, applied by `sim.world.World.step` once a step after the drones have moved.

    `check` crashes every flying drone that touches anything but a docking port (`drone.crash(what)`) and
    returns what happened this step; it remembers which drones rest on a port, so that a docking touch is
    judged by its speed once, when it begins. Bounding spheres skip the boxes of whatever is clearly apart."""

    bounds: LabBounds = field(default_factory=LabBounds)
    _on_port: dict[str, str] = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        self._drone_radius_m = float(np.linalg.norm(self.bounds.drone_size_m)) / 2.0

    def check(
        self, time_s: float, target: TargetLike, drones: Mapping[str, object], floor_z_m: float
    ) -> tuple[list[Crash], list[DockingTouch]]:
        # By attribute, not isinstance: a runtime Protocol check costs tens of microseconds a drone a step.
        flying: dict[str, CrashableDrone] = {
            drone_id: drone  # type: ignore[misc]
            for drone_id, drone in sorted(drones.items())
            if getattr(drone, "flying", False) and hasattr(drone, "crash")
        }
        for drone_id in list(self._on_port):
            if drone_id not in flying:
                del self._on_port[drone_id]
        if not flying:
            return [], []
        # Drones down (landed, or falling with their motors cut) are obstacles to the flying ones, not victims.
        bodies: dict[str, CrashableDrone] = {
            k: d  # type: ignore[misc]
            for k, d in sorted(drones.items())
            if hasattr(d, "crash")
        }
        positions = {k: tuple(map(float, d.position_m)) for k, d in bodies.items()}
        boxes: dict[str, Box] = {}

        def box_of(drone_id: str) -> Box:
            if drone_id not in boxes:
                drone = bodies[drone_id]
                boxes[drone_id] = drone_box(positions[drone_id], drone.orientation_xyzw, self.bounds.drone_size_m)
            return boxes[drone_id]

        hits: dict[str, tuple[str, float]] = {}
        ids = list(bodies)
        for i, a in enumerate(ids):
            for b in ids[i + 1 :]:
                if a not in flying and b not in flying:
                    continue
                if math.dist(positions[a], positions[b]) > 2.0 * self._drone_radius_m:
                    continue
                if boxes_touch(box_of(a), box_of(b)):
                    speed = float(np.linalg.norm(np.asarray(bodies[a].velocity_mps) - bodies[b].velocity_mps))
                    for one, other in ((a, b), (b, a)):
                        if one in flying:
                            hits.setdefault(one, (CHASER_PREFIX + other, speed))
        docked: list[DockingTouch] = []
        scene: _Scene | None = None
        reach = self._drone_radius_m + _mockup_radius_m(target.geometry)
        for drone_id, drone in flying.items():
            if drone_id in hits:
                continue
            hit = self._room_hit(drone, positions[drone_id], box_of, drone_id, target, floor_z_m)
            if hit is None and math.dist(positions[drone_id], target.position_m) <= reach:
                scene = scene or _Scene(target)
                hit, touch = self._part_hit(time_s, drone_id, drone, box_of(drone_id), scene)
                if touch is not None:
                    docked.append(touch)
            elif hit is None:
                self._on_port.pop(drone_id, None)
            if hit is not None:
                hits[drone_id] = hit
        crashes = []
        for drone_id, (what, speed) in hits.items():
            self._on_port.pop(drone_id, None)
            flying[drone_id].crash(what)
            crashes.append(Crash(time_s, drone_id, what, speed))
        return crashes, docked

    def _room_hit(
        self,
        drone: CrashableDrone,
        position: tuple[float, float, float],
        box_of: Callable[[str], Box],
        drone_id: str,
        target: TargetLike,
        floor_z_m: float,
    ) -> tuple[str, float] | None:
        """The floor, the post, the walls and the ceiling."""
        r = self._drone_radius_m
        centroid = target.position_m
        room_x, room_y, room_height = self.bounds.room_size_m
        dx, dy, z = position[0] - centroid[0], position[1] - centroid[1], position[2]
        post_reach = r + math.hypot(*self.bounds.platform_post_size_m) / 2.0
        if (
            z - r > floor_z_m
            and z + r < floor_z_m + room_height
            and abs(dx) + r < room_x / 2.0
            and abs(dy) + r < room_y / 2.0
            and (math.hypot(dx, dy) > post_reach or z - r > centroid[2])
        ):
            return None
        box = box_of(drone_id)
        velocity = np.asarray(drone.velocity_mps, dtype=float)
        speed = float(np.linalg.norm(velocity))
        if box.lowest_z_m() <= floor_z_m:
            # A takeoff starts on the floor and a landing ends there; anything else that meets it hits it.
            gentle = drone.mode in ("taking_off", "landing") and -velocity[2] <= self.bounds.landing_touch_max_mps
            if not gentle:
                return "floor", speed
        post = platform_post(target, floor_z_m, self.bounds)
        if post is not None and boxes_touch(box, post):
            return "platform", speed
        extent = box.extent_m()
        if abs(dx) + extent[0] >= room_x / 2.0 or abs(dy) + extent[1] >= room_y / 2.0:
            return "wall", speed
        if z + extent[2] >= floor_z_m + room_height:
            return "ceiling", speed
        return None

    def _part_hit(
        self, time_s: float, drone_id: str, drone: CrashableDrone, box: Box, scene: _Scene
    ) -> tuple[tuple[str, float] | None, DockingTouch | None]:
        """The mock-up: a crash on a part, or a docking touch beginning (both None: nothing new)."""
        on_port: tuple[str, float, np.ndarray] | None = None
        touched = False
        for name, part_box in scene.parts:
            if not boxes_touch(box, part_box):
                continue
            touched = True
            port = port_of(box.center_m, part_box, self.bounds.dock_fixture_radius_m) if name == "body" else None
            if port is None:
                return (name, self._relative_speed(drone, box, scene)), None
            on_port = port
        if not touched or on_port is None:
            self._on_port.pop(drone_id, None)
            return None, None
        port_name, offset, normal = on_port
        resting = self._on_port.get(drone_id)
        if resting == port_name:
            return None, None
        # The target's surface moves where the drone meets it.
        relative = np.asarray(drone.velocity_mps, dtype=float) - np.cross(
            scene.omega_radps, box.center_m - scene.centroid_m
        )
        approach = -float(relative @ normal)
        if resting is not None or approach >= self.bounds.dock_approach_max_mps:
            return ("body", float(np.linalg.norm(relative))), None
        self._on_port[drone_id] = port_name
        return None, DockingTouch(time_s, drone_id, port_name, offset, approach)

    @staticmethod
    def _relative_speed(drone: CrashableDrone, box: Box, scene: _Scene) -> float:
        surface = np.cross(scene.omega_radps, box.center_m - scene.centroid_m)
        return float(np.linalg.norm(np.asarray(drone.velocity_mps, dtype=float) - surface))


@functools.lru_cache(maxsize=64)
def _mockup_radius_m(geometry: GeometryLike) -> float:
    """The radius about the centroid that holds every part of the mock-up, whatever its attitude."""
    return max(math.hypot(*p.center_m) + math.hypot(*p.half_extents_m) for p in geometry.parts())
