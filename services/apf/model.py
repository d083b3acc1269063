"""Target model: TargetObservation detections -> attractive nodes, repulsive nodes and docking ports.

SPEC section 3, rebuilt every cycle from the latest detections (APF frame, z vertical pointing down):
- body points -> attractive; solar panel points -> repulsive; antenna and thruster -> repulsive
  (fragile) unless configured otherwise;
- single view: every node is mirrored 180 deg about the target's vertical axis through the centroid,
  and two attractive nodes are added on the unseen faces adjacent to the seen one;
- every target node is inflated about the centroid by the safety scale (1.75);
- docking ports are the two body face centres on the APF x axis, from the measured body size (the
  paper's stationary docking ports), optionally two more at the solar-array arm roots (on y);
- a panel, antenna or thruster point where a tracked chaser was at capture time measures that chaser:
  the camera sees the drones too, and a dark drone looks like a thruster. Such points are dropped.

The centroid and the body's half extents are inputs here; the centroid estimator (`services.apf.centroid`:
`estimate_body` measures them from the body detections of one cycle and `CentroidFilter` smooths them over
frames) provides them (the paper rebuilds the target
"by calculating the target's centroid"): the APF origin is a lab-fixed point, not the target. Invalid
or non-finite points are ignored; several cameras' points are merged (and then not mirrored, unless
the settings say so).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Annotated, Literal

import msgspec
import numpy as np
from msgspec import Meta

from schemas.common import LAB_LIMIT_M
from schemas.vision import CORNER_INSET, TargetObservation
from services.apf.fusion import mirror_mask
from services.apf.guard import body_box_points, box_lattice, keepout_points
from services.apf.ports import BodyPose, port_frame

MirrorRule = Literal["single_view", "always", "never"]


class TargetModelError(ValueError):
    """The observations cannot make a target model (e.g. no valid body point); the text says why."""


MIN_CONFIDENCE = 0.0
"""Detections the model ignores for low confidence: none. Vision's `thresholds.conf` is the one
confidence filter; a second one here would only hide what vision was told to send."""


class ModelSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The target model rebuilt from the detections every cycle (SPEC section 3)."""

    inflation: Annotated[float, Meta(gt=0.0, le=100.0)] = 1.75
    """Every target node is moved out from the centroid by this factor (the paper's safety scale)."""
    mirror: MirrorRule = "single_view"
    """single_view: one camera's nodes are mirrored 180 deg about the target's vertical axis; always: every
    camera's; never: none."""
    adjacent_nodes: bool = True
    """Add the two attractive nodes on the unseen adjacent faces when mirroring."""
    fragile_repulsive: bool = True
    """Antenna and thruster points are repulsive; False ignores them. MARVIN-Z's: the paper's field used
    solar panels and bodies only ("these components are not used in the current article"); off under
    `guidance = "paper"`."""
    arm_root_ports: bool = False
    """Two more docking ports at the solar-array arm roots (body faces on +-y)."""
    check_at_face: bool = True
    """The docking check measures each chaser against its port on the body face (the estimated face
    centre), where a dock physically happens and where the world judges it; False measures against the
    inflated port node the field flies to, as the paper's checker did (1.75 x the half extent out from
    the centroid: 0.19 m off a 0.5 m body's face, so a chaser within 0.5 m of it can stand 0.7 m from the
    face). Off under `guidance = "paper"`."""
    chaser_exclusion_m: Annotated[float, Meta(ge=0.0, le=5.0)] = 0.2
    """A non-body point this close to a chaser (where it was at capture) is that chaser; 0 keeps all.
    Half the paper's 18 cm drone, plus the depth error at 3 m and the box centre's offset from the
    drone's: chaser detections lie within 0.15 m of the chaser, the target's parts beyond 0.3 m of any
    chaser the guard keeps clear. Body points are kept: a chaser the mocap pins to the body (a foil
    ghost) must not delete the body the ghost check compares it with. Off under `guidance = "paper"`."""

    @property
    def min_confidence(self) -> float:
        return MIN_CONFIDENCE

    def __post_init__(self) -> None:
        if not (np.isfinite(self.inflation) and self.inflation > 0):
            raise ValueError(f"Expected inflation > 0, got {self.inflation} - at ModelSettings.inflation")
        if not (np.isfinite(self.chaser_exclusion_m) and self.chaser_exclusion_m >= 0):
            raise ValueError(
                f"Expected chaser_exclusion_m >= 0, got {self.chaser_exclusion_m} - at ModelSettings.chaser_exclusion_m"
            )


@dataclass(frozen=True)
class TargetModel:
    """Nodes (APF frame, metres) of one cycle. Ports are also attractive nodes."""

    attractive: np.ndarray
    repulsive: np.ndarray
    ports: np.ndarray
    centroid: np.ndarray
    body_half_extents_m: np.ndarray
    cameras: tuple[str, ...]
    keepout: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    """Panel (and fragile part) faces as measured, mirrored like the nodes, never inflated: the guard's."""
    body_keepout: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    """Samples through the body box as measured (seen face to mirrored face) and through the estimated body
    box (centroid +- body_half_extents_m), never inflated."""
    chaser_points: tuple[int, ...] = ()
    """Per observation (in the order given), valid points dropped for lying on a chaser
    (ModelSettings.chaser_exclusion_m)."""
    port_normals: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    """(P, 3) each port's outward normal (the face it sits on)."""
    check_ports: np.ndarray | None = None
    """(P, 3) the ports where the docking check measures them (moving ports: predicted at the check, while
    `ports` are where they will be when the command lands); None: `ports`."""
    port_motion_m: np.ndarray | None = None
    """(P,) moving ports: each one's predicted motion over the final approach (ports.PortSettings)."""

    @property
    def dock_ports(self) -> np.ndarray:
        """The ports the docking check measures against."""
        return self.ports if self.check_ports is None else self.check_ports

    @property
    def moving_ports(self) -> bool:
        return self.port_motion_m is not None


_DEFAULT_SETTINGS = ModelSettings()
_REPULSIVE_PARTS = ("solar_panel",)
_NO_POINTS = np.zeros((0, 3))
_HALF_TURN = np.array([-1.0, -1.0, 1.0])
"""180 deg about the vertical (APF z) axis, for points relative to the centroid."""
_FRAGILE_PARTS = ("antenna", "thruster")


def _collect(observations: Sequence[TargetObservation], settings: ModelSettings) -> tuple[np.ndarray, np.ndarray]:
    """Valid, finite points: (body (B, 3), repulsive (R, 3))."""
    body: list[tuple[float, float, float]] = []
    repulsive: list[tuple[float, float, float]] = []
    repulsive_parts = _REPULSIVE_PARTS + (_FRAGILE_PARTS if settings.fragile_repulsive else ())
    for observation in observations:
        for detection in observation.detections:
            if detection.confidence < settings.min_confidence:
                continue
            if detection.part == "body":
                target = body
            elif detection.part in repulsive_parts:
                target = repulsive
            else:
                continue
            target.extend((p.x_m, p.y_m, p.z_m) for p in detection.points if p.valid)
    points = np.array(body + repulsive, dtype=np.float64).reshape(-1, 3)
    # Finite and in the lab: a point at 9e14 m passes the bus's checks, but inflated it would not.
    usable = (np.abs(points) <= LAB_LIMIT_M).all(axis=1)
    return points[: len(body)][usable[: len(body)]], points[len(body) :][usable[len(body) :]]


def without_chaser_points(
    observation: TargetObservation, chasers_m: np.ndarray, radius_m: float
) -> tuple[TargetObservation, int]:
    """The observation with every valid non-body point within radius_m of a chaser marked invalid.

    chasers_m (K, 3): where the chasers were when the frame was captured (APF). Returns the number dropped.
    """
    chasers = np.asarray(chasers_m, dtype=np.float64).reshape(-1, 3)
    chasers = chasers[np.isfinite(chasers).all(axis=1)]
    checked = [k for k, d in enumerate(observation.detections) if d.part != "body"]
    if radius_m <= 0 or len(chasers) == 0 or not checked:
        return observation, 0
    points = np.array([(p.x_m, p.y_m, p.z_m) for k in checked for p in observation.detections[k].points])
    valid = np.array([p.valid for k in checked for p in observation.detections[k].points])
    # Only chasers near the target's points can lie on one; then one (points x chasers) pass.
    low, high = points.min(axis=0) - radius_m, points.max(axis=0) + radius_m
    chasers = chasers[((chasers >= low) & (chasers <= high)).all(axis=1)]
    if len(chasers) == 0:
        return observation, 0
    squared = (points * points).sum(axis=1)[:, None] - 2.0 * points @ chasers.T + (chasers * chasers).sum(axis=1)
    near = (squared.min(axis=1) < radius_m * radius_m) & valid
    if not near.any():
        return observation, 0
    detections = list(observation.detections)
    start = 0
    for k in checked:
        count = len(detections[k].points)
        flags, start = near[start : start + count], start + count
        if flags.any():
            detection = detections[k]
            kept = [
                msgspec.structs.replace(p, valid=False) if on_chaser else p
                for p, on_chaser in zip(detection.points, flags, strict=True)
            ]
            detections[k] = msgspec.structs.replace(detection, points=kept)
    return msgspec.structs.replace(observation, detections=detections), int(near.sum())


def mirror_about_vertical(points: np.ndarray, centroid: np.ndarray) -> np.ndarray:
    """Rotate 180 deg about the vertical (APF z) axis through the centroid: (x, y) -> (2c - x, 2c - y)."""
    mirrored = points.copy()
    mirrored[:, :2] = 2.0 * centroid[:2] - points[:, :2]
    return mirrored


def inflate(points: np.ndarray, centroid: np.ndarray, scale: float) -> np.ndarray:
    return centroid + scale * (points - centroid)


def _adjacent_face_nodes(relative_body: np.ndarray, half: np.ndarray) -> np.ndarray:
    """Centres of the two faces beside the seen one (relative to the centroid), before inflation.

    The seen face is the horizontal direction the observed body points lie in from the centroid; its
    neighbours are the faces along the other horizontal axis.
    """
    mean = relative_body[:, :2].mean(axis=0)
    if abs(mean[0]) >= abs(mean[1]):
        return np.array([[0.0, half[1], 0.0], [0.0, -half[1], 0.0]])
    return np.array([[half[0], 0.0, 0.0], [-half[0], 0.0, 0.0]])


def build_target_model(
    observations: Sequence[TargetObservation],
    centroid: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0),
    settings: ModelSettings | None = None,
    chasers_m: Sequence[np.ndarray] | None = None,
    body_half_extents_m: Sequence[float] | np.ndarray | None = None,
    views: Sequence[np.ndarray | None] | None = None,
    pose: BodyPose | None = None,
    body_frame_half_m: Sequence[float] | np.ndarray | None = None,
) -> TargetModel:
    """The nodes of one cycle from the latest observation of each camera; TargetModelError without a body.

    chasers_m: per observation, (K, 3) where the chasers were at its capture (see without_chaser_points).
    body_half_extents_m: the body box's half extents (APF axes), as `estimate_body` measures them with the
    centroid; None takes, per axis, the largest offset of a seen body point from the centroid.
    views: per observation, its camera's position (None unknown): with several cameras and mirror
    single_view, a node is mirrored only where no camera sees the side its image falls on
    (fusion.mirror_mask); None keeps the rule by camera count.
    pose: the body's estimated pose (ports.body_pose); the ports are then on its faces (body frame half
    extents body_frame_half_m), turned with it, and the body box of the guard turns too.
    """
    settings = _DEFAULT_SETTINGS if settings is None else settings
    center = np.asarray(centroid, dtype=np.float64).reshape(3)
    if not math.isfinite(center[0] + center[1] + center[2]):
        raise TargetModelError(f"Expected a finite target centroid, got {center.tolist()}")
    chaser_points: tuple[int, ...] = (0,) * len(observations)
    if chasers_m is not None:
        if len(chasers_m) != len(observations):
            raise ValueError(f"Expected chaser positions for {len(observations)} observations, got {len(chasers_m)}")
        cleaned = [
            without_chaser_points(observation, chasers, settings.chaser_exclusion_m)
            for observation, chasers in zip(observations, chasers_m, strict=True)
        ]
        observations = [observation for observation, _ in cleaned]
        chaser_points = tuple(dropped for _, dropped in cleaned)
    cameras = tuple(sorted({o.camera_id for o in observations}))
    body, repulsive = _collect(observations, settings)
    if len(body) == 0:
        raise TargetModelError(f"Expected at least one valid body point, got none - at cameras {list(cameras)}")
    relative = body - center
    if body_half_extents_m is None:
        # Half extents from the seen points; after the mirror the body is symmetric about the vertical axis.
        half = np.abs(relative).max(axis=0)
    else:
        half = np.asarray(body_half_extents_m, dtype=np.float64).reshape(3)
        if not (np.isfinite(half).all() and (half > 0).all()):
            raise TargetModelError(f"Expected finite positive body half extents, got {half.tolist()}")
    mirrored = settings.mirror == "always" or (settings.mirror == "single_view" and len(cameras) <= 1)
    port_offsets = [(half[0], 0.0, 0.0), (-half[0], 0.0, 0.0)]
    if settings.arm_root_ports:
        port_offsets += [(0.0, half[1], 0.0), (0.0, -half[1], 0.0)]
    ports = np.array(port_offsets)
    normals = np.sign(ports)
    body_half = half if body_frame_half_m is None else np.asarray(body_frame_half_m, dtype=np.float64)
    if pose is not None:
        offsets, body_normals = port_frame(body_half, settings.arm_root_ports)
        ports, normals = offsets @ pose.attitude.T, body_normals @ pose.attitude.T
    # One array relative to the centroid, attractive rows first: [body, (mirrored body, adjacent), ports,
    # repulsive, (mirrored repulsive)]; one inflation, then plain slices.
    seen_repulsive = repulsive - center
    selective = views is not None and not mirrored and settings.mirror == "single_view" and len(cameras) > 1
    if selective:
        # Several cameras: the paper's mirror stands in only for the sides none of them sees.
        where = [v for v in views if v is not None]  # type: ignore[union-attr]
        body_image = relative[mirror_mask(body, center, where)] * _HALF_TURN
        repulsive_image = seen_repulsive[mirror_mask(repulsive, center, where)] * _HALF_TURN
        parts = (relative, body_image, ports, seen_repulsive, repulsive_image)
        nodes = np.concatenate(parts)
        nodes *= settings.inflation
        nodes += center
        split = len(nodes) - len(repulsive) - len(repulsive_image)
    elif mirrored:
        adjacent = _adjacent_face_nodes(relative, half) if settings.adjacent_nodes else _NO_POINTS
        parts = (relative, relative * _HALF_TURN, adjacent, ports, seen_repulsive, seen_repulsive * _HALF_TURN)
    else:
        parts = (relative, ports, seen_repulsive)
    if not selective:
        nodes = np.concatenate(parts)
        nodes *= settings.inflation
        nodes += center
        split = len(nodes) - len(repulsive) * (2 if mirrored else 1)
    repulsive_parts = _REPULSIVE_PARTS + (_FRAGILE_PARTS if settings.fragile_repulsive else ())
    keepout = keepout_points(observations, repulsive_parts, CORNER_INSET)
    body_face = keepout_points(observations, ("body",), CORNER_INSET)
    if mirrored and len(keepout):
        keepout = np.concatenate([keepout, mirror_about_vertical(keepout, center)])
    body_keepout = body_box_points(body_face, mirror_about_vertical(body_face, center)) if mirrored else body_face
    # The body box as estimated (over frames, along the rays from the camera) too: a real detector's box
    # corners read whatever surface their pixels hit (the top face, the floor beyond, nothing), so the
    # face rebuilt from one frame's P2..P5 is often skewed or a few points, and misses an edge a chaser
    # then flies into.
    check_scale = 1.0 if settings.check_at_face else settings.inflation
    if pose is None:
        body_keepout = np.concatenate([body_keepout, box_lattice(center, half)])
        dock_ports = center + ports if settings.check_at_face else None
    else:
        body_keepout = np.concatenate([body_keepout, center + box_lattice(np.zeros(3), body_half) @ pose.attitude.T])
        offsets, _ = port_frame(body_half, settings.arm_root_ports)
        dock_ports = pose.check_centroid + check_scale * offsets @ pose.check_attitude.T
    return TargetModel(
        keepout=keepout,
        body_keepout=body_keepout,
        attractive=nodes[:split],
        repulsive=nodes[split:],
        ports=nodes[split - len(ports) : split],
        centroid=center,
        body_half_extents_m=half,
        cameras=cameras,
        chaser_points=chaser_points,
        port_normals=normals,
        check_ports=dock_ports,
        port_motion_m=None if pose is None else pose.port_motion_m,
    )


__all__ = [
    "ModelSettings",
    "TargetModel",
    "TargetModelError",
    "build_target_model",
    "inflate",
    "mirror_about_vertical",
    "without_chaser_points",
]
