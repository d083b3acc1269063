"""The paper's potential field (SPEC section 3, Eq. 1-3), vectorised over chasers and nodes.

All vectors are in the APF frame (LVLH on the target centroid: x along the target's velocity, z nadir,
which is down in the lab). For a chaser at r and a node at p, rho = r - p points from the node to the
chaser; every scalar term multiplies rho_hat, so a positive scalar pushes the chaser away.

Eq. 1 per node, written as one weight per (chaser, node) pair:

    -[alpha + beta * rho + c (v . rho)] rho_hat = -(alpha / rho + beta + c (v . rho) / rho) * rho

with alpha = mu_R r_d, beta = -mu_R for a repulsive node and alpha = 0, beta = mu_A for an attractive
one. Small scenes (up to SMALL_PAIRS pairs) sum this over the (N, K, 3) differences directly. Larger
ones never build that tensor: gamma = sum_k w_k (p_k - r) comes from three matrix products over a
NodeTable (|r - p|^2 = |r|^2 + |p|^2 - 2 r.p), in row blocks that stay in cache. Eq. 2 is a dense
pairwise sum for a few chasers and a uniform-grid cell list (cell size r_cc) beyond DENSE_PAIR_LIMIT,
so its cost grows with N, not N^2, at a fixed density.

Bad input has defined behaviour: a chaser whose position or velocity is not finite (or beyond MAX_COORDINATE) gets zero
acceleration and repels nobody; a node that is not finite is ignored; a node or chaser closer than
COINCIDENT_M (rho = 0, no direction) contributes nothing.
"""

from __future__ import annotations

import math
from typing import Annotated, NamedTuple

import msgspec
import numpy as np
from msgspec import Meta

COINCIDENT_M = 1e-6
"""Closer than this, rho_hat is undefined and the term is skipped."""

MAX_COORDINATE = 1e12
"""Inputs beyond this (metres, m/s) are treated like non-finite ones, so squares never overflow."""

_MAX_SQUARED = MAX_COORDINATE * MAX_COORDINATE

TINY_PAIR_LIMIT = 6
DENSE_PAIR_LIMIT = 48
"""Up to this many chasers the chaser-chaser term is a dense pairwise sum; beyond it, a cell list."""

_MAX_GRID_CELLS = 1 << 60


Gain = Annotated[float, Meta(ge=-1e6, le=1e6)]


class Gains(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The field's gains: Table 1 of the paper; r_cc is not in it, 1.0 m is the SPEC default."""

    mu_a: Gain = 0.1
    """Attractive gain towards the target's attractive nodes and ports (Eq. 1)."""
    mu_r: Gain = -0.015
    """Repulsive gain of the target's repulsive nodes (negative: pushes away)."""
    r_d: Annotated[float, Meta(ge=0.0, le=1e4)] = 2.0
    """Distance (m) within which the repulsive nodes act."""
    c: Gain = 0.08
    """Damping on the chaser's velocity."""
    mu_c: Gain = -2.5
    """Chaser-chaser collision-avoidance gain (negative: pushes apart)."""
    r_cc: Annotated[float, Meta(ge=0.0, le=1e4)] = 1.0
    """Collision-avoidance radius (m) between chasers."""

    def __post_init__(self) -> None:
        for name in ("mu_a", "mu_r", "r_d", "c", "mu_c", "r_cc"):
            value = getattr(self, name)
            if not isinstance(value, int | float) or not math.isfinite(value):
                raise ValueError(f"Expected a finite number, got {value!r} - at Gains.{name}")
        if self.r_cc < 0:
            raise ValueError(f"Expected r_cc >= 0, got {self.r_cc} - at Gains.r_cc")


def _as_points(value: object, name: str) -> np.ndarray:
    array = np.asarray(value, dtype=np.float64)
    if array.size == 0:
        return np.zeros((0, 3))
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"Expected {name} of shape (N, 3), got {array.shape}")
    return array


def _all_bounded(array: np.ndarray) -> bool:
    """Fast path, one BLAS dot: every value finite and within MAX_COORDINATE.

    The sum of squares is NaN for a NaN, inf for an inf, and >= MAX_COORDINATE^2 for any value beyond
    the limit; False sends the caller to the row-by-row check.
    """
    flat = array.reshape(-1)
    return bool(np.dot(flat, flat) < _MAX_SQUARED)


def _bounded(array: np.ndarray) -> np.ndarray:
    """Rows that are finite and within MAX_COORDINATE."""
    if _all_bounded(array):
        return np.ones(len(array), dtype=bool)
    return (np.abs(array) < MAX_COORDINATE).all(axis=1)


def _finite_nodes(nodes: np.ndarray) -> np.ndarray:
    return nodes if _all_bounded(nodes) else nodes[_bounded(nodes)]


class NodeTable(NamedTuple):
    """Target nodes folded into matrices, so one cycle is three matrix products and a few element-wise ops.

    With a chaser row X1 = [r, |r|^2, 1], X1 @ d2_rows = |r - p_k|^2; with X2 = [c v, c (v . r), 1],
    X2 @ scalar_rows = alpha_k + c v . (r - p_k); then (weights) @ [p_k, 1] gives sum w p_k and sum w.
    The constant beta part, sum_k beta_k (p_k - r), is added from two precomputed sums.
    """

    count: int
    d2_rows: np.ndarray  # (5, K)
    scalar_rows: np.ndarray  # (5, K)
    nodes_one: np.ndarray  # (K, 4)
    beta_nodes: np.ndarray  # (3,) sum_k beta_k p_k
    beta_sum: float


def node_table(repulsive: np.ndarray, attractive: np.ndarray, gains: Gains) -> NodeTable:
    """alpha = mu_R r_d, beta = -mu_R for repulsive nodes; alpha = 0, beta = mu_A for attractive ones."""
    k, count = len(repulsive), len(repulsive) + len(attractive)
    nodes_one = np.empty((count, 4))
    nodes_one[:k, :3] = repulsive
    nodes_one[k:, :3] = attractive
    nodes_one[:, 3] = 1.0
    nodes_t = nodes_one[:, :3].T
    rows = np.empty((11, count))
    np.multiply(nodes_t, -2.0, out=rows[:3])
    rows[3] = 1.0
    np.einsum("ij,ij->j", nodes_t, nodes_t, out=rows[4])
    np.negative(nodes_t, out=rows[5:8])
    rows[8] = 1.0
    rows[9, :k] = gains.mu_r * gains.r_d
    rows[9, k:] = 0.0
    rows[10, :k] = -gains.mu_r
    rows[10, k:] = gains.mu_a
    sums = rows[10] @ nodes_one
    return NodeTable(count, rows[:5], rows[5:10], nodes_one, sums[:3], float(sums[3]))


SMALL_PAIRS = 4096
"""Up to this many (chaser, node) pairs the direct (N, K, 3) form has fewer numpy calls than the table."""


def _target_small(
    r: np.ndarray, v: np.ndarray, repulsive: np.ndarray, attractive: np.ndarray, gains: Gains
) -> np.ndarray:
    """Eq. 1 without gamma_cc, straight from the (N, K, 3) differences: fastest for a handful of chasers."""
    k = len(repulsive)
    rho = r[:, None, :] - np.concatenate((repulsive, attractive))
    distance = np.einsum("nkj,nkj->nk", rho, rho)
    np.maximum(distance, COINCIDENT_M * COINCIDENT_M, out=distance)
    np.sqrt(distance, out=distance)
    weight = np.einsum("nj,nkj->nk", v, rho)
    weight *= gains.c
    weight[:, :k] += gains.mu_r * gains.r_d
    weight /= distance
    weight[:, :k] -= gains.mu_r
    weight[:, k:] += gains.mu_a
    return -np.einsum("nk,nkj->nj", weight, rho)


_CHUNK_ELEMENTS = 1 << 16
"""Rows are processed in blocks of about this many (chaser, node) pairs, so temporaries stay in cache."""


def target_acceleration(positions: np.ndarray, velocities: np.ndarray, table: NodeTable, c: float) -> np.ndarray:
    """Eq. 1 without gamma_cc for finite chasers (N, 3); coincident nodes (rho ~ 0) contribute ~0."""
    n = len(positions)
    out = np.empty((n, 3))
    if table.count == 0 or n == 0:
        out[:] = 0.0
        return out
    rows = max(1, _CHUNK_ELEMENTS // table.count)
    for lo in range(0, n, rows):
        r, v = positions[lo : lo + rows], velocities[lo : lo + rows]
        x = np.empty((len(r), 5))
        x[:, :3] = r
        x[:, 3] = np.einsum("ij,ij->i", r, r)
        x[:, 4] = 1.0
        rho = x @ table.d2_rows
        # Clamping at COINCIDENT_M keeps the weight finite; rho_vec ~ 0 then makes the term ~0.
        np.maximum(rho, COINCIDENT_M * COINCIDENT_M, out=rho)
        np.sqrt(rho, out=rho)
        x[:, :3] = c * v
        x[:, 3] = c * np.einsum("ij,ij->i", v, r)
        weight = x @ table.scalar_rows
        weight /= rho
        sums = weight @ table.nodes_one
        block = out[lo : lo + rows]
        # sum_k w_k (p_k - r) + sum_k beta_k (p_k - r); Eq. 1's leading minus is folded into rho = r - p.
        np.subtract(sums[:, :3], (sums[:, 3:] + table.beta_sum) * r, out=block)
        block += table.beta_nodes
    return out


def _pairs_dense(positions: np.ndarray, r_cc: float) -> tuple[np.ndarray, np.ndarray]:
    diff = positions[:, None, :] - positions[None, :, :]
    d2 = np.einsum("ijk,ijk->ij", diff, diff)
    i, j = np.nonzero(d2 < r_cc * r_cc)
    keep = i != j
    return i[keep], j[keep]


def _pairs_cell_list(positions: np.ndarray, r_cc: float) -> tuple[np.ndarray, np.ndarray] | None:
    """Ordered candidate pairs (i, j) from the 27 cells around each chaser; None if the grid is too large."""
    cells = np.floor(positions / r_cc).astype(np.int64)
    cells -= cells.min(axis=0)
    dims = cells.max(axis=0) + 3  # one empty cell of padding each side, so neighbour keys never wrap
    if float(dims[0]) * float(dims[1]) * float(dims[2]) > _MAX_GRID_CELLS:
        return None
    key = ((cells[:, 0] + 1) * dims[1] + (cells[:, 1] + 1)) * dims[2] + (cells[:, 2] + 1)
    order = np.argsort(key, kind="stable")
    unique_keys, starts, counts = np.unique(key[order], return_index=True, return_counts=True)
    steps = (-1, 0, 1)
    offsets = np.array([(dx * dims[1] + dy) * dims[2] + dz for dx in steps for dy in steps for dz in steps])
    neighbour = (key[:, None] + offsets[None, :]).ravel()
    slot = np.searchsorted(unique_keys, neighbour)
    slot_clipped = np.minimum(slot, len(unique_keys) - 1)
    found = unique_keys[slot_clipped] == neighbour
    owner = np.repeat(np.arange(len(positions)), len(offsets))[found]
    first, size = starts[slot_clipped[found]], counts[slot_clipped[found]]
    total = int(size.sum())
    # Expand each (owner, cell) hit into one pair per member of that cell.
    run_start = np.repeat(np.cumsum(size) - size, size)
    member = order[np.repeat(first, size) + (np.arange(total) - run_start)]
    i = np.repeat(owner, size)
    keep = i != member
    return i[keep], member[keep]


def _chaser_tiny(positions: np.ndarray, gains: Gains) -> np.ndarray:
    """Eq. 2 for the lab's handful of chasers in plain floats: cheaper than any array call at this size."""
    points = positions.tolist()
    out = np.zeros((len(points), 3))
    limit2, floor2 = gains.r_cc * gains.r_cc, COINCIDENT_M * COINCIDENT_M
    for a, (ax, ay, az) in enumerate(points):
        for b in range(a + 1, len(points)):
            bx, by, bz = points[b]
            dx, dy, dz = ax - bx, ay - by, az - bz
            d2 = dx * dx + dy * dy + dz * dz
            if floor2 <= d2 < limit2:
                rho = math.sqrt(d2)
                push = -gains.mu_c * math.exp(-rho) / rho
                out[a] += (push * dx, push * dy, push * dz)
                out[b] -= (push * dx, push * dy, push * dz)
    return out


def _chaser_dense(positions: np.ndarray, gains: Gains) -> np.ndarray:
    """Eq. 2 for a few chasers: the (N, N) sum, leaving at once when nobody is inside r_cc (the usual case)."""
    diff = positions[:, None, :] - positions[None, :, :]
    d2 = np.einsum("ijk,ijk->ij", diff, diff)
    d2.flat[:: len(positions) + 1] = np.inf  # a chaser never repels itself
    if d2.min() >= gains.r_cc * gains.r_cc:
        return np.zeros_like(positions)
    inside = (d2 < gains.r_cc * gains.r_cc) & (d2 >= COINCIDENT_M * COINCIDENT_M)
    rho = np.sqrt(d2[inside])
    scale = np.zeros_like(d2)
    scale[inside] = -gains.mu_c * np.exp(-rho) / rho
    return np.einsum("ij,ijk->ik", scale, diff)


def chaser_acceleration(positions: np.ndarray, gains: Gains) -> np.ndarray:
    """Eq. 2 for finite chasers (N, 3): -mu_c e^(-rho) rho_hat from every other chaser inside r_cc."""
    n = len(positions)
    out = np.zeros((n, 3))
    if n < 2 or gains.r_cc <= 0 or gains.mu_c == 0:
        return out
    if n <= TINY_PAIR_LIMIT:
        return _chaser_tiny(positions, gains)
    if n <= DENSE_PAIR_LIMIT:
        return _chaser_dense(positions, gains)
    pairs = _pairs_cell_list(positions, gains.r_cc)
    if pairs is None:
        pairs = _pairs_dense(positions, gains.r_cc)
    i, j = pairs
    if len(i) == 0:
        return out
    diff = positions[i] - positions[j]
    rho = np.sqrt(np.einsum("ij,ij->i", diff, diff))
    inside = (rho < gains.r_cc) & (rho >= COINCIDENT_M)
    i, diff, rho = i[inside], diff[inside], rho[inside]
    scale = -gains.mu_c * np.exp(-rho) / rho
    for axis in range(3):
        out[:, axis] = np.bincount(i, weights=scale * diff[:, axis], minlength=n)
    return out


def field_acceleration(
    positions: object,
    velocities: object,
    repulsive: object,
    attractive: object,
    gains: Gains | None = None,
    active: object | None = None,
) -> np.ndarray:
    """Eq. 1 plus Eq. 2 for every chaser: (N, 3) in m/s^2, zero for inactive or non-finite chasers.

    positions, velocities: (N, 3) chaser states in the APF frame; repulsive (K, 3) and attractive (L, 3)
    node positions; active: optional (N,) boolean mask of chasers that take part (the others get zero
    acceleration and do not repel).
    """
    # Overflow is handled (bounded checks, last guard); numpy need not warn about it on the way.
    with np.errstate(over="ignore", invalid="ignore"):
        return _field_acceleration(
            positions, velocities, repulsive, attractive, Gains() if gains is None else gains, active
        )


def _field_acceleration(
    positions: object, velocities: object, repulsive: object, attractive: object, gains: Gains, active: object | None
) -> np.ndarray:
    r = _as_points(positions, "positions")
    v = _as_points(velocities, "velocities")
    if v.shape != r.shape:
        raise ValueError(f"Expected velocities of shape {r.shape}, got {v.shape}")
    if active is None and _all_bounded(r) and _all_bounded(v):
        usable, all_usable = None, True
    else:
        usable = _bounded(r) & _bounded(v)
        if active is not None:
            mask = np.asarray(active, dtype=bool)
            if mask.shape != (len(r),):
                raise ValueError(f"Expected active of shape ({len(r)},), got {mask.shape}")
            usable &= mask
        all_usable = bool(usable.all())
    if not all_usable:
        r, v = r[usable], v[usable]
    rep = _finite_nodes(_as_points(repulsive, "repulsive"))
    att = _finite_nodes(_as_points(attractive, "attractive"))
    if len(r) * (len(rep) + len(att)) <= SMALL_PAIRS:
        accel = _target_small(r, v, rep, att, gains)
    else:
        accel = target_acceleration(r, v, node_table(rep, att, gains), gains.c)
    accel += chaser_acceleration(r, gains)
    if not _all_bounded(accel):  # cannot happen within MAX_COORDINATE: a last guard against NaN commands
        accel[~np.isfinite(accel).all(axis=1)] = 0.0
    if all_usable or usable is None:
        return accel
    out = np.zeros((len(usable), 3))
    out[usable] = accel
    return out


def hill_acceleration(positions: object, velocities: object, w: float, w_dot: float) -> np.ndarray:
    """The Hill / Clohessy-Wiltshire part of Eq. 3 (add gamma for r_ddot); zero rows for non-finite chasers."""
    r = _as_points(positions, "positions")
    v = _as_points(velocities, "velocities")
    if v.shape != r.shape:
        raise ValueError(f"Expected velocities of shape {r.shape}, got {v.shape}")
    if not (math.isfinite(w) and math.isfinite(w_dot)):
        raise ValueError(f"Expected finite w and w_dot, got {w!r}, {w_dot!r}")
    out = np.zeros_like(r)
    if w == 0.0 and w_dot == 0.0:
        return out
    x, y, z = r[:, 0], r[:, 1], r[:, 2]
    vx, vz = v[:, 0], v[:, 2]
    out[:, 0] = 2.0 * w * vz + w_dot * z
    out[:, 1] = -(w * w) * y
    out[:, 2] = 3.0 * w * w * z - 2.0 * w * vx - w_dot * x
    out[~(np.isfinite(out).all(axis=1))] = 0.0
    return out


__all__ = [
    "COINCIDENT_M",
    "Gains",
    "NodeTable",
    "chaser_acceleration",
    "field_acceleration",
    "hill_acceleration",
    "node_table",
]
