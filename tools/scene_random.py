"""Procedural satellite mock-ups and viewing conditions for detector training and held-out evaluation.

Everything is drawn from a `GeometryRanges` (the training and held-out sets use different ranges) and a
numpy Generator (disjoint seeds). The lab's own mock-up (sim.world.MockupGeometry defaults) is kept out
of the training set by rejecting geometry close to it, so the campaign's renders are never trained on.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from schemas.vision import PART_CLASSES, CameraIntrinsics
from sim.camera import materials as mats
from sim.camera.geometry import CameraPose
from sim.camera.render import Light, SceneBox
from sim.world import MockupGeometry, rotation_zyx

BODY, PANEL, ANTENNA, THRUSTER = (PART_CLASSES.index(c) for c in ("body", "solar_panel", "antenna", "thruster"))


@dataclass(frozen=True)
class GeometryRanges:
    body_edge_m: tuple[float, float] = (0.25, 0.65)
    panel_span_m: tuple[float, float] = (0.3, 0.8)
    panel_depth_m: tuple[float, float] = (0.15, 0.45)
    antenna_height_m: tuple[float, float] = (0.08, 0.3)
    thruster_edge_m: tuple[float, float] = (0.06, 0.15)
    distance_m: tuple[float, float] = (0.8, 5.0)
    exclude_lab_mockup: bool = True


TRAIN_RANGES = GeometryRanges()
HELDOUT_RANGES = GeometryRanges(
    body_edge_m=(0.3, 0.8),
    panel_span_m=(0.45, 1.0),
    panel_depth_m=(0.2, 0.5),
    antenna_height_m=(0.1, 0.35),
    thruster_edge_m=(0.08, 0.18),
    exclude_lab_mockup=False,
)

_FOIL_COLOURS = [(0.25, 0.62, 0.85), (0.75, 0.75, 0.78), (0.3, 0.45, 0.75), (0.12, 0.12, 0.12), (0.5, 0.55, 0.6)]
_CELL_COLOURS = [(0.42, 0.16, 0.08), (0.12, 0.08, 0.06), (0.35, 0.12, 0.25), (0.3, 0.25, 0.05), (0.55, 0.3, 0.15)]
_PAINT_COLOURS = [(0.85, 0.85, 0.82), (0.55, 0.55, 0.55), (0.2, 0.55, 0.8), (0.7, 0.7, 0.75), (0.9, 0.9, 0.9)]
_DARK_COLOURS = [(0.18, 0.18, 0.2), (0.08, 0.08, 0.08), (0.25, 0.35, 0.55), (0.45, 0.45, 0.48), (0.3, 0.3, 0.3)]


def _jitter(rng: np.random.Generator, colour: tuple[float, float, float], amount: float = 0.08) -> tuple:
    return tuple(float(np.clip(c + rng.uniform(-amount, amount), 0.02, 1.0)) for c in colour)


def _pick(rng: np.random.Generator, options: list) -> tuple:
    return options[int(rng.integers(len(options)))]


def _near_lab_mockup(body: np.ndarray, span: float) -> bool:
    lab = MockupGeometry()
    return bool(np.all(np.abs(body - np.asarray(lab.body_size_m)) < 0.08) and abs(span - lab.panel_size_m[1]) < 0.1)


def random_mockup(
    rng: np.random.Generator, ranges: GeometryRanges
) -> list[tuple[int, int, np.ndarray, np.ndarray, np.ndarray, object]]:
    """Parts in the body frame: (class_index, label, center, rotation, half_extents, material)."""
    while True:
        body = rng.uniform(*ranges.body_edge_m, size=3)
        span = rng.uniform(*ranges.panel_span_m)
        if not (ranges.exclude_lab_mockup and _near_lab_mockup(body, span)):
            break
    half = body / 2
    body_mat = (
        mats.foil(rng, _jitter(rng, _pick(rng, _FOIL_COLOURS)), rng.uniform(0.005, 0.03))
        if rng.random() < 0.75
        else mats.painted(rng, _jitter(rng, _pick(rng, _PAINT_COLOURS)))
    )
    parts = [(BODY, 0, np.zeros(3), np.eye(3), half, body_mat)]
    grid = _jitter(rng, (0.75, 0.75, 0.75), 0.2)
    panel_mat = mats.solar_cells(rng, _jitter(rng, _pick(rng, _CELL_COLOURS)), grid, rng.uniform(0.05, 0.16))
    sides = (1.0, -1.0) if rng.random() < 0.85 else (float(rng.choice([1.0, -1.0])),)
    per_side = 2 if rng.random() < 0.12 else 1
    depth = rng.uniform(*ranges.panel_depth_m) / per_side
    thickness = rng.uniform(0.01, 0.04)
    gap = rng.uniform(0.02, 0.25)
    z_off = rng.uniform(-0.3, 0.3) * half[2]
    tilt = 0.0 if rng.random() < 0.5 else rng.uniform(-1.2, 1.2)
    boom_mat = mats.painted(rng, _jitter(rng, (0.6, 0.6, 0.6)))
    for side in sides:
        # A wing is one solar_panel instance, however many panels it has: two coplanar panels a tenth of
        # their depth apart look like one panel with a grid line, and at an oblique view their boxes
        # overlap past the NMS threshold, so per-panel truths could not all be found (held-out panel AP
        # 0.55 on such wings against 0.95 on single-panel ones, run 8).
        wing_label = len(parts)
        for k in range(per_side):
            x_off = 0.0 if per_side == 1 else (k - 0.5) * (depth * 1.1)
            center = np.array([x_off, side * (half[1] + gap + span / 2), z_off])
            parts.append(
                (
                    PANEL,
                    wing_label,
                    center,
                    rotation_zyx(0.0, tilt, 0.0),
                    np.array([depth / 2, span / 2, thickness / 2]),
                    panel_mat,
                )
            )
        if gap > 0.06:  # a boom between body and wing, unlabelled
            boom = np.array([0.0, side * (half[1] + gap / 2), z_off])
            parts.append((-1, -1, boom, np.eye(3), np.array([0.012, gap / 2, 0.012]), boom_mat))
    for _ in range(int(rng.choice([0, 1, 1, 1, 2]))):
        parts += _antenna(rng, ranges, half, len(parts))
    for _ in range(int(rng.choice([0, 1, 1, 1, 2]))):
        parts += _thruster(rng, ranges, half, len(parts))
    return parts


def _antenna(rng: np.random.Generator, ranges: GeometryRanges, half: np.ndarray, label: int) -> list:
    height = rng.uniform(*ranges.antenna_height_m)
    width = rng.uniform(0.02, 0.06)
    mat = mats.painted(rng, _jitter(rng, _pick(rng, _PAINT_COLOURS)))
    top = 1.0 if rng.random() < 0.7 else -1.0
    x, y = rng.uniform(-0.7, 0.7) * half[0], rng.uniform(-0.7, 0.7) * half[1]
    mast = np.array([x, y, top * (half[2] + height / 2)])
    out = [(ANTENNA, label, mast, np.eye(3), np.array([width / 2, width / 2, height / 2]), mat)]
    if rng.random() < 0.4:  # a dish plate on the mast
        plate = rng.uniform(0.06, 0.2)
        centre = np.array([x, y, top * (half[2] + height + 0.01)])
        out.append(
            (
                ANTENNA,
                label,
                centre,
                rotation_zyx(rng.uniform(0, 3), rng.uniform(-0.5, 0.5), 0.0),
                np.array([plate / 2, plate / 2, 0.01]),
                mat,
            )
        )
    return out


def _thruster(rng: np.random.Generator, ranges: GeometryRanges, half: np.ndarray, label: int) -> list:
    edge = rng.uniform(*ranges.thruster_edge_m)
    height = rng.uniform(0.5, 1.2) * edge
    mat = mats.painted(rng, _jitter(rng, _pick(rng, _DARK_COLOURS)), specular=0.4)
    if rng.random() < 0.65:  # below the body
        center = np.array([rng.uniform(-0.5, 0.5) * half[0], rng.uniform(-0.5, 0.5) * half[1], -half[2] - height / 2])
        ext = np.array([edge / 2, edge / 2, height / 2])
    else:  # on the back face
        center = np.array([-half[0] - height / 2, rng.uniform(-0.5, 0.5) * half[1], rng.uniform(-0.5, 0.5) * half[2]])
        ext = np.array([height / 2, edge / 2, edge / 2])
    return [(THRUSTER, label, center, np.eye(3), ext, mat)]


def random_intrinsics(rng: np.random.Generator) -> CameraIntrinsics:
    width, height = _pick(rng, [(848, 480), (848, 480), (640, 480), (1280, 720), (640, 360)])
    hfov = np.radians(rng.uniform(55.0, 90.0))
    fx = width / 2 / np.tan(hfov / 2)
    return CameraIntrinsics(
        width=width,
        height=height,
        fx=fx,
        fy=fx * rng.uniform(0.98, 1.02),
        ppx=width / 2 + rng.uniform(-8, 8),
        ppy=height / 2 + rng.uniform(-8, 8),
    )


def random_view(
    rng: np.random.Generator, ranges: GeometryRanges, intrinsics: CameraIntrinsics
) -> tuple[CameraPose, np.ndarray]:
    """A camera around the target, looking near it so it lands anywhere in the frame; and the target attitude."""
    distance = float(np.exp(rng.uniform(np.log(ranges.distance_m[0]), np.log(ranges.distance_m[1]))))
    azimuth, elevation = rng.uniform(0, 2 * np.pi), rng.uniform(np.radians(-25), np.radians(65))
    eye = distance * np.array(
        [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)]
    )
    spread = 0.35 * distance * intrinsics.width / intrinsics.fx
    look = rng.uniform(-1, 1, 3) * np.array([spread, spread, spread * 0.6])
    up = np.array([rng.uniform(-0.25, 0.25), rng.uniform(-0.25, 0.25), 1.0])
    attitude = rotation_zyx(rng.uniform(0, 2 * np.pi), rng.normal(0, 0.3), rng.normal(0, 0.3))
    return CameraPose.look_at(eye, look, tuple(up)), attitude


def random_light(rng: np.random.Generator) -> Light:
    return Light(
        direction=tuple(rng.normal(0, 1, 3) + np.array([0, 0, -0.8])),
        intensity=rng.uniform(0.4, 1.1),
        ambient=rng.uniform(0.12, 0.55),
        tint_bgr=tuple(rng.uniform(0.85, 1.0, 3)),
    )


def random_background(rng: np.random.Generator, width: int, height: int) -> np.ndarray:
    """Lab walls, space with stars, noise, gradients and clutter rectangles."""
    kind = rng.integers(4)
    base = np.asarray(rng.uniform(0, 200, 3), np.float32)
    if kind == 0:  # space
        img = np.zeros((height, width, 3), np.float32) + rng.uniform(0, 20)
        stars = rng.random((height, width)) < 0.002
        img[stars] = rng.uniform(100, 255)
    elif kind == 1:  # gradient wall
        ramp = np.linspace(rng.uniform(0.4, 1.2), rng.uniform(0.4, 1.2), height, dtype=np.float32)[:, None, None]
        img = np.broadcast_to(ramp * base, (height, width, 3)).copy()
    else:  # smooth noise
        small = rng.uniform(0, 255, (max(2, height // 40), max(2, width // 40), 3)).astype(np.float32)
        img = cv2.resize(small, (width, height), interpolation=cv2.INTER_CUBIC) * 0.6 + base * 0.4
    for _ in range(int(rng.integers(0, 8))):  # clutter: doors, cabinets, cables
        x0, y0 = int(rng.integers(0, width)), int(rng.integers(0, height))
        w, h = int(rng.integers(5, width // 3)), int(rng.integers(5, height // 3))
        cv2.rectangle(img, (x0, y0), (x0 + w, y0 + h), tuple(float(v) for v in rng.uniform(0, 255, 3)), -1)
    return np.clip(img, 0, 255).astype(np.uint8)


def distractors(rng: np.random.Generator, target_radius_m: float) -> list[SceneBox]:
    """Unlabelled boxes (drones, stands, lab gear) around the target."""
    out = []
    for _ in range(int(rng.integers(0, 5))):
        direction = rng.normal(0, 1, 3)
        center = direction / np.linalg.norm(direction) * rng.uniform(target_radius_m + 0.2, target_radius_m + 1.5)
        half = rng.uniform(0.02, 0.25, 3)
        mat = mats.painted(rng, tuple(rng.uniform(0.05, 0.9, 3)))
        out.append(SceneBox(center, rotation_zyx(*rng.uniform(0, 3, 3)), half, mat))
    return out
