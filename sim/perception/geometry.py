"""What the lab camera can see of a scene of boxes, by ray casting: no image, numpy only.

The scene is the target's parts and the drones (oriented boxes) over the floor plane. `visibility` samples a
grid on each box's camera-facing faces, keeps the samples whose ray meets no other box first, and gives each
box its visible fraction (by projected area), its visible pixel box and its most-seen face; `surface_depth`
casts the rays through pixels and returns the depth (camera z) of the first surface each one meets. Both are
what the vision pipeline would read off a perfect render, so the perception model adds only what the
calibration measured on top of them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from schemas.vision import CameraIntrinsics
from sim.camera.geometry import CameraPose

GRID = 5
"""Samples per face side (edges included, so the outermost samples give the box's extent exactly)."""
OCCLUSION_EPS_M = 0.002
"""A sample is hidden when another box's surface lies this much nearer along its ray (float slack)."""


@dataclass(frozen=True)
class SceneBoxes:
    """Oriented boxes in the world frame: centres (B, 3), rotations (B, 3, 3) box->world, half extents (B, 3)."""

    centers: np.ndarray
    rotations: np.ndarray
    halves: np.ndarray
    floor_z_m: float | None = None
    """The floor plane's height (world z), None: no floor."""


@dataclass(frozen=True)
class Visibility:
    """Per box: what the camera sees of it."""

    fraction: np.ndarray
    """(B,) visible share of the projected area of its camera-facing faces (0: hidden or out of the image)."""
    box_px: np.ndarray
    """(B, 4) x1, y1, x2, y2 of its visible samples, pixel edges on integers (NaN where none is visible)."""
    view_cos: np.ndarray
    """(B,) cosine between the ray to its most-seen face's centre and that face's normal (0: edge on)."""
    range_m: np.ndarray
    """(B,) camera to box centre."""


def _unit_grid() -> np.ndarray:
    s = np.linspace(-1.0, 1.0, GRID)
    a, b = np.meshgrid(s, s, indexing="ij")
    return np.stack([a.ravel(), b.ravel()], axis=1)


_GRID_AB = _unit_grid()


def ray_entry(origin: np.ndarray, directions: np.ndarray, scene: SceneBoxes) -> np.ndarray:
    """(R, 3) ray directions from `origin` -> (R, B) ray parameter where each ray enters each box (inf: misses).

    Slab test in each box's frame; the camera is outside every box, so the entry is the nearest surface."""
    n_box = len(scene.centers)
    # R_b^T d for every ray and box, as one matrix product (an einsum here cost most of a frame's time).
    d_local = (directions @ scene.rotations.transpose(1, 0, 2).reshape(3, 3 * n_box)).reshape(-1, n_box, 3)
    o_local = np.einsum("bk,bkj->bj", origin[None, :] - scene.centers, scene.rotations)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d_local
        t1 = (-scene.halves[None] - o_local[None]) * inv
        t2 = (scene.halves[None] - o_local[None]) * inv
    # A ray parallel to a slab (inv inf) gives +-inf or NaN: NaN where it lies on the slab's plane; treat as miss
    # (fmax and fmin skip a NaN as nanmax and nanmin do, without their cost).
    low, high = np.minimum(t1, t2), np.maximum(t1, t2)
    t_near = np.fmax(np.fmax(low[:, :, 0], low[:, :, 1]), low[:, :, 2])
    t_far = np.fmin(np.fmin(high[:, :, 0], high[:, :, 1]), high[:, :, 2])
    hit = (t_far >= np.maximum(t_near, 0.0)) & np.isfinite(t_near)
    return np.where(hit, np.maximum(t_near, 0.0), np.inf)


_AXES = np.array([0, 0, 1, 1, 2, 2])
_SIGNS = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
_U = np.array([1, 1, 0, 0, 0, 0])
_V = np.array([2, 2, 2, 2, 1, 1])
"""The six faces of a box: normal axis and sign, and the two in-face axes."""


def visibility(scene: SceneBoxes, pose: CameraPose, intrinsics: CameraIntrinsics) -> Visibility:
    origin = pose.position_m
    n_box = len(scene.centers)
    range_m = np.linalg.norm(scene.centers - origin, axis=1)
    rot, half = scene.rotations, scene.halves
    normals = rot[:, :, _AXES].transpose(0, 2, 1) * _SIGNS[None, :, None]  # (B, 6, 3)
    faces = scene.centers[:, None, :] + normals * half[:, _AXES][:, :, None]
    to_camera = origin - faces
    distance2 = np.einsum("bfk,bfk->bf", to_camera, to_camera)
    cos = np.einsum("bfk,bfk->bf", normals, to_camera) / np.sqrt(distance2)
    area = 4.0 * half[:, _U] * half[:, _V]
    seen_area = np.where(cos > 0, area * cos, 0.0)
    best = np.argmax(seen_area, axis=1)
    view_cos = np.where(seen_area.max(axis=1) > 0, cos[np.arange(n_box), best], 0.0)
    fraction = np.zeros(n_box)
    box_px = np.full((n_box, 4), np.nan)
    facing_b, facing_f = np.nonzero(cos > 0)
    if not len(facing_b):
        return Visibility(fraction, box_px, view_cos, range_m)
    e_u = rot[facing_b, :, _U[facing_f]]  # (F, 3)
    e_v = rot[facing_b, :, _V[facing_f]]
    h_u, h_v = half[facing_b, _U[facing_f]], half[facing_b, _V[facing_f]]
    points = (
        faces[facing_b, facing_f][:, None, :]
        + (_GRID_AB[None, :, :1] * h_u[:, None, None]) * e_u[:, None, :]
        + (_GRID_AB[None, :, 1:] * h_v[:, None, None]) * e_v[:, None, :]
    ).reshape(-1, 3)
    # Projected area of the face (solid angle ~ area cos / r^2), shared by its samples.
    face_weight = seen_area[facing_b, facing_f] / distance2[facing_b, facing_f] / len(_GRID_AB)
    weight = np.repeat(face_weight, len(_GRID_AB))
    who = np.repeat(facing_b, len(_GRID_AB))
    rays = points - origin
    distance = np.linalg.norm(rays, axis=1)
    entry = ray_entry(origin, rays / distance[:, None], scene)
    entry[np.arange(len(points)), who] = np.inf  # a sample lies on its own box
    unblocked = entry.min(axis=1) >= distance - OCCLUSION_EPS_M
    cam = pose.world_to_camera(points)
    in_front = cam[:, 2] > 0.05
    z = np.where(in_front, cam[:, 2], 1.0)
    # Box pixels put edges on integers: project's pixel centres + 0.5.
    u = intrinsics.fx * cam[:, 0] / z + intrinsics.ppx + 0.5
    v = intrinsics.fy * cam[:, 1] / z + intrinsics.ppy + 0.5
    inside = in_front & (u >= 0) & (u <= intrinsics.width) & (v >= 0) & (v <= intrinsics.height)
    seen = unblocked & inside
    total = np.bincount(who, weight, n_box)
    fraction = np.bincount(who, weight * seen, n_box) / np.maximum(total, 1e-300)
    if seen.any():
        owner = who[seen]
        for col, values, reduce in ((0, u, np.minimum), (1, v, np.minimum), (2, u, np.maximum), (3, v, np.maximum)):
            start = np.full(n_box, np.inf if reduce is np.minimum else -np.inf)
            reduce.at(start, owner, values[seen])
            box_px[:, col] = np.where(np.isfinite(start), start, np.nan)
    return Visibility(fraction, box_px, view_cos, range_m)


def surface_depth(
    scene: SceneBoxes, pose: CameraPose, intrinsics: CameraIntrinsics, pixels: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Pixels (N, 2), centres on integers -> (depth along the optical axis (N,) NaN where no surface, the index
    of the box hit (N,), -1 for the floor or nothing)."""
    rays_cam = np.column_stack(
        [(pixels[:, 0] - intrinsics.ppx) / intrinsics.fx, (pixels[:, 1] - intrinsics.ppy) / intrinsics.fy]
    )
    rays_cam = np.column_stack([rays_cam, np.ones(len(pixels))])  # z = 1: the ray parameter is the depth
    rays = rays_cam @ pose.rotation.T
    entry = ray_entry(pose.position_m, rays, scene) if len(scene.centers) else np.full((len(pixels), 0), np.inf)
    hit_box = np.argmin(entry, axis=1) if entry.shape[1] else np.full(len(pixels), -1)
    depth = entry[np.arange(len(pixels)), hit_box] if entry.shape[1] else np.full(len(pixels), np.inf)
    if scene.floor_z_m is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            t_floor = (scene.floor_z_m - pose.position_m[2]) / rays[:, 2]
        t_floor = np.where(t_floor > 0, t_floor, np.inf)
        floor_first = t_floor < depth
        depth = np.where(floor_first, t_floor, depth)
        hit_box = np.where(floor_first, -1, hit_box)
    hit_box = np.where(np.isfinite(depth), hit_box, -1)
    return np.where(np.isfinite(depth), depth, np.nan), hit_box
