"""Pure: the world's bodies -> NatNet rigid bodies in Motive's frame, with the injected faults."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from schemas.frames import WORLD_TO_MOTIVE
from services.tracker_bridge.natnet.bodies import TRACKING_VALID, RigidBody
from sim.natnet.realism import GhostState, MocapRealism, body_rng, quaternion_multiply, small_rotation_xyzw
from sim.natnet.realism import visible_cameras as _visible_cameras
from sim.world import World

TARGET_NAME = "target"
TARGET_ID = 100


@dataclass
class NatNetFaults:
    """Faults the campaign sets per test (plain attributes, read every frame).

    tracking_lost:     body names (drone ids or 'target') reported with tracking-valid cleared and a
                       zero pose, as Motive does for a body it cannot solve.
    ghost_body:        the paper's OptiTrack error: one drone's id is reported at the target's
                       reflective foil (Target.foil_point_world) instead of at the drone.
    ghost_drone:       which drone the ghost takes; '' means the first drone id in sorted order.
    ghost_frames:      0 = the ghost lasts while ghost_body is True; N > 0 = it lasts N frames, then
                       ghost_body clears itself (a momentary misread).
    position_noise_m:  standard deviation of Gaussian noise added to each position axis.
    drop_probability:  chance that a frame is not sent at all (its frame number is still used).
    """

    tracking_lost: set[str] = field(default_factory=set)
    ghost_body: bool = False
    ghost_drone: str = ""
    ghost_frames: int = 0
    position_noise_m: float = 0.0
    drop_probability: float = 0.0


@dataclass(frozen=True)
class BodySnapshot:
    name: str
    position_world: np.ndarray
    orientation_world: tuple[float, float, float, float]


def snapshot(world: World, include_target: bool) -> list[BodySnapshot]:
    """Copy what a frame needs; call with the world lock held."""
    bodies = [
        BodySnapshot(name, np.array(d.position_m, dtype=float), tuple(d.orientation_xyzw))  # type: ignore[arg-type]
        for name, d in sorted(world.drones.items())
    ]
    if include_target:
        from schemas.frames import quaternion_xyzw

        centroid = np.asarray(world.target.position_m, dtype=float)
        bodies.append(BodySnapshot(TARGET_NAME, centroid, quaternion_xyzw(world.target.rotation)))
    return bodies


TargetBoxes = list[tuple[np.ndarray, np.ndarray, np.ndarray]]
"""The target's parts as (centre (3,), rotation box->world (3, 3), half extents (3,)), world frame."""


def target_part_boxes(world: World) -> TargetBoxes:
    """Copy the target's oriented boxes (what occludes the drones); call with the world lock held."""
    return [
        (np.array(center, float), np.array(rotation, float), np.asarray(part.half_extents_m, float))
        for part, center, rotation in world.target.parts_world()
    ]


def to_motive_quaternion(q_world: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
    """Orientation in Motive axes: M R M^T rotates about M @ axis, so only the vector part turns."""
    vector = WORLD_TO_MOTIVE @ np.asarray(q_world[:3], dtype=float)
    return (float(vector[0]), float(vector[1]), float(vector[2]), float(q_world[3]))


class FrameBuilder:
    """Keeps the name -> streaming id table and applies the faults; no sockets, no clock."""

    def __init__(
        self, faults: NatNetFaults, seed: int = 0, *, realism: MocapRealism | None = None, rate_hz: float = 120.0
    ) -> None:
        self.faults = faults
        self.ids: dict[str, int] = {}
        self._rng = np.random.default_rng(seed)
        self._ghost_frames_done = 0
        self.realism = realism
        """None: the ideal world (no noise, no occlusion, no intermittent ghost beyond `faults`)."""
        self.frame_period_s = 1.0 / rate_hz
        self._seed = seed
        self._frame = 0
        self._body_rngs: dict[str, np.random.Generator] = {}
        self.ghosts: dict[str, GhostState] = {}
        """Per drone: its intermittent foil-ghost process (realism only)."""
        self.last_visible: dict[str, int] = {}
        """Per drone: how many mocap cameras saw it in the last frame (realism with cameras only)."""

    def body_id(self, name: str) -> int:
        if name == TARGET_NAME:
            return TARGET_ID
        if name not in self.ids:
            self.ids[name] = len(self.ids) + 1
        return self.ids[name]

    def names(self) -> dict[int, str]:
        table = {v: k for k, v in self.ids.items()}
        return table

    def should_drop(self) -> bool:
        return self.faults.drop_probability > 0 and self._rng.random() < self.faults.drop_probability

    def _ghost_name(self, names: list[str]) -> str | None:
        faults = self.faults
        if not faults.ghost_body:
            self._ghost_frames_done = 0
            return None
        drones = sorted(n for n in names if n != TARGET_NAME)
        name = faults.ghost_drone or (drones[0] if drones else "")
        if faults.ghost_frames > 0:
            self._ghost_frames_done += 1
            if self._ghost_frames_done > faults.ghost_frames:
                faults.ghost_body = False
                self._ghost_frames_done = 0
                return None
        return name if name in names else None

    def rigid_bodies(
        self, bodies: list[BodySnapshot], foil_world: np.ndarray, target_boxes: TargetBoxes | None = None
    ) -> list[RigidBody]:
        """`target_boxes` (target_part_boxes) is what occludes the drones; realism with cameras needs it."""
        ghost = self._ghost_name([b.name for b in bodies])
        if self.realism is not None:
            return self._lab_rigid_bodies(bodies, foil_world, target_boxes or [], ghost)
        out = []
        for body in bodies:
            body_id = self.body_id(body.name)
            if body.name in self.faults.tracking_lost:
                out.append(RigidBody(id=body_id, position=(0.0, 0.0, 0.0), orientation=(0.0, 0.0, 0.0, 1.0), params=0))
                continue
            position = foil_world if body.name == ghost else body.position_world
            if self.faults.position_noise_m > 0:
                position = position + self._rng.normal(0.0, self.faults.position_noise_m, 3)
            p = WORLD_TO_MOTIVE @ position
            out.append(
                RigidBody(
                    id=body_id,
                    position=(float(p[0]), float(p[1]), float(p[2])),
                    orientation=to_motive_quaternion(body.orientation_world),
                    mean_error_m=0.0002,
                    params=TRACKING_VALID,
                )
            )
        return out

    def _body_rng(self, name: str) -> np.random.Generator:
        if name not in self._body_rngs:
            self._body_rngs[name] = body_rng(self._seed, name)
        return self._body_rngs[name]

    def _lab_rigid_bodies(
        self, bodies: list[BodySnapshot], foil_world: np.ndarray, target_boxes: TargetBoxes, ghost: str | None
    ) -> list[RigidBody]:
        """The realism path: each drone solved or not from the cameras' lines of sight, noisy, ghosting."""
        realism = self.realism
        assert realism is not None
        self._frame += 1
        drones = [b for b in bodies if b.name != TARGET_NAME]
        n_cameras = len(realism.cameras)
        seen = {b.name: n_cameras for b in drones}
        if n_cameras and drones:
            counts = _visible_cameras(realism.cameras, np.array([b.position_world for b in drones]), target_boxes).sum(
                axis=0
            )
            seen = {b.name: int(c) for b, c in zip(drones, counts, strict=True)}
            self.last_visible = dict(seen)
        out = []
        for body in bodies:
            body_id = self.body_id(body.name)
            lost = RigidBody(id=body_id, position=(0.0, 0.0, 0.0), orientation=(0.0, 0.0, 0.0, 1.0), params=0)
            if body.name in self.faults.tracking_lost:
                out.append(lost)
                continue
            if body.name == TARGET_NAME:
                out.append(self._rigid_body(body_id, body.position_world, body.orientation_world, 0.0002))
                continue
            rng = self._body_rng(body.name)
            solved = seen[body.name] >= max(realism.min_cameras, 1) if n_cameras else True
            at_foil = body.name == ghost
            if realism.ghosts:
                state = self.ghosts.get(body.name)
                if state is None:
                    state = self.ghosts[body.name] = GhostState(body_rng(self._seed + 1, body.name))
                near = float(np.linalg.norm(body.position_world - foil_world)) <= realism.ghost_near_foil_m
                at_foil |= state.step(realism, self._frame, self.frame_period_s, solved, near)
            if not (solved or at_foil):
                out.append(lost)
                continue
            # Fewer rays, worse triangulation: sigma ~ 1/sqrt(cameras); a ghost is fitted from many foil glints.
            scale = np.sqrt(n_cameras / max(seen[body.name], 1)) if n_cameras and not at_foil else 1.0
            sigma = realism.position_sigma_m * scale
            position = foil_world if at_foil else body.position_world
            if sigma > 0:
                position = position + rng.normal(0.0, sigma, 3)
            if self.faults.position_noise_m > 0:
                position = position + self._rng.normal(0.0, self.faults.position_noise_m, 3)
            orientation = np.asarray(body.orientation_world, float)
            if realism.orientation_sigma_deg > 0:
                turn = small_rotation_xyzw(rng.normal(0.0, np.radians(realism.orientation_sigma_deg) * scale, 3))
                orientation = quaternion_multiply(turn, orientation)
                orientation /= np.linalg.norm(orientation)
            q = tuple(float(v) for v in orientation)
            out.append(self._rigid_body(body_id, position, q, max(sigma, 0.0002)))  # type: ignore[arg-type]
        return out

    @staticmethod
    def _rigid_body(
        body_id: int, position_world: np.ndarray, q_world: tuple[float, float, float, float], mean_error_m: float
    ) -> RigidBody:
        p = WORLD_TO_MOTIVE @ position_world
        return RigidBody(
            id=body_id,
            position=(float(p[0]), float(p[1]), float(p[2])),
            orientation=to_motive_quaternion(q_world),
            mean_error_m=float(mean_error_m),
            params=TRACKING_VALID,
        )
