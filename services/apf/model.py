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

The centroid is an input: the APF frame is centred on the target, so it is the origin unless the
tracker reports the target body. Invalid or non-finite points are ignored; several cameras' points
are merged (and then not mirrored, unless the settings say so).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import msgspec
import numpy as np

from schemas.common import LAB_LIMIT_M
from schemas.vision import TargetObservation
from services.apf.guard import body_box_points, keepout_points

MirrorRule = Literal["single_view", "always", "never"]


class TargetModelError(ValueError):
    """The observations cannot make a target model (e.g. no valid body point); the text says why."""


@dataclass(frozen=True)
class ModelSettings:
    inflation: float = 1.75
    mirror: MirrorRule = "single_view"
    adjacent_nodes: bool = True
    """Add the two attractive nodes on the unseen adjacent faces when mirroring."""
    fragile_repulsive: bool = True
    """Antenna and thruster points are repulsive; False ignores them."""
    arm_root_ports: bool = False
    """Two more docking ports at the solar-array arm roots (body faces on +-y)."""
    min_confidence: float = 0.0
    point_inset: float = 0.15
    """Vision's inset of P2..P5; the guard rebuilds each part's full face from it."""
    chaser_exclusion_m: float = 0.2
    """A non-body point this close to a chaser (where it was at capture) is that chaser; 0 keeps all.
    Half the paper's 18 cm drone, plus the depth error at 3 m and the box centre's offset from the
    drone's: the campaign's chaser detections lie within 0.15 m of the chaser, the target's parts
    beyond 0.3 m of any chaser the guard keeps clear. Body points are kept: a chaser the mocap pins to
    the body (a foil ghost) must not delete the body the ghost check compares it with."""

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
    """Samples through the body box as measured (seen face to mirrored face), never inflated."""
    chaser_points: tuple[int, ...] = ()
    """Per observation (in the order given), valid points dropped for lying on a chaser
    (ModelSettings.chaser_exclusion_m)."""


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
) -> TargetModel:
    """The nodes of one cycle from the latest observation of each camera; TargetModelError without a body.

    chasers_m: per observation, (K, 3) where the chasers were at its capture (see without_chaser_points).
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
    # Half extents from the seen points; after the mirror the body is symmetric about the vertical axis.
    half = np.abs(relative).max(axis=0)
    mirrored = settings.mirror == "always" or (settings.mirror == "single_view" and len(cameras) <= 1)
    port_offsets = [(half[0], 0.0, 0.0), (-half[0], 0.0, 0.0)]
    if settings.arm_root_ports:
        port_offsets += [(0.0, half[1], 0.0), (0.0, -half[1], 0.0)]
    ports = np.array(port_offsets)
    # One array relative to the centroid, attractive rows first: [body, (mirrored body, adjacent), ports,
    # repulsive, (mirrored repulsive)]; one inflation, then plain slices.
    seen_repulsive = repulsive - center
    if mirrored:
        adjacent = _adjacent_face_nodes(relative, half) if settings.adjacent_nodes else _NO_POINTS
        parts = (relative, relative * _HALF_TURN, adjacent, ports, seen_repulsive, seen_repulsive * _HALF_TURN)
    else:
        parts = (relative, ports, seen_repulsive)
    nodes = np.concatenate(parts)
    nodes *= settings.inflation
    nodes += center
    split = len(nodes) - len(repulsive) * (2 if mirrored else 1)
    repulsive_parts = _REPULSIVE_PARTS + (_FRAGILE_PARTS if settings.fragile_repulsive else ())
    keepout = keepout_points(observations, repulsive_parts, settings.point_inset)
    body_face = keepout_points(observations, ("body",), settings.point_inset)
    if mirrored and len(keepout):
        keepout = np.concatenate([keepout, mirror_about_vertical(keepout, center)])
    body_keepout = body_box_points(body_face, mirror_about_vertical(body_face, center)) if mirrored else body_face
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
