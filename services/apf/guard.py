"""Panel guard: a safety filter over the paper's field, not part of it.

With Table 1's gains a repulsive node pushes with at most ~0.03 m/s^2 while the attractive sum pulls
like a spring towards the body, and inflation moves the repulsive nodes *outwards*, away from the
panel roots a chaser passes on its way to a port; a spinning target can also sweep a panel into a
chaser frozen while another docks. The guard keeps a clearance to the panels as measured (not
inflated): a planned move that would end within the clearance slides to the nearest clear minimum
move, and a chaser already within it (frozen or not) steps away from the nearest point, to where the
clearance to every keep-out is largest. A docked chaser that would land (straight down) through the
circle the spinning target's parts sweep first flies out of it (`landing_move`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Annotated, Literal

import msgspec
import numpy as np
from msgspec import Meta

from schemas.tello import GO_MIN_MOVE_CM
from schemas.vision import CORNER_INSET, TargetObservation
from services.apf.integrate import apf_from_body, body_from_apf

GRID = 5
"""Keep-out points per panel edge (GRID x GRID over the reconstructed face)."""


Clearance = Annotated[float, Meta(ge=0.0, le=5.0)]


class GuardSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The panel guard, a safety filter over the paper's field (off under `guidance = "paper"`)."""

    enabled: bool = True
    """Keep clearance_m to the measured panels and body_clearance_m to the body."""
    clearance_m: Clearance = 0.35
    """To panels and fragile parts: the drone's half-diagonal (0.07 m) plus margin for a spinning
    panel that sweeps on while the drone finishes a move it cannot abort; the port stays 0.38 m from
    the nearest panel corner, so it remains reachable."""
    body_clearance_m: Clearance = 0.25
    """To the body box: the attractive sum pulls towards the body's centre, so without it a chaser
    flies into the body, or into an antenna on top the detector may miss. A chaser held 0.25 m off a
    face is still within 0.1 m of that face's inflated port (1.75 x the half extent), so it docks."""
    clear_before_landing: bool = True
    """A docked chaser over the target's swept circle flies out of it before it lands: a Tello lands
    straight down, and a chaser docked above the target would descend through a panel."""
    landing_separation_m: Clearance = 0.5
    """The way out keeps this far from the other flying chasers (twice the campaign's contact
    distance); with none clear the chaser waits, docked, for them to move."""

    def __post_init__(self) -> None:
        for name in ("clearance_m", "body_clearance_m", "landing_separation_m"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise ValueError(f"Expected {name} >= 0, got {value} - at GuardSettings.{name}")


def body_box_points(face_grid: np.ndarray, opposite_grid: np.ndarray) -> np.ndarray:
    """Samples through the body box between a seen face's grid and the opposite face's."""
    if len(face_grid) == 0 or len(face_grid) != len(opposite_grid):
        return face_grid
    a = np.linspace(0.0, 1.0, GRID)[:, None, None]
    return ((1.0 - a) * face_grid[None] + a * opposite_grid[None]).reshape(-1, 3)


def box_lattice(center: np.ndarray, half_extents_m: np.ndarray) -> np.ndarray:
    """(GRID^3, 3) points through the axis-aligned box centre +- half extents, its faces included."""
    s = np.linspace(-1.0, 1.0, GRID)
    grid = np.stack(np.meshgrid(s, s, s, indexing="ij"), axis=-1).reshape(-1, 3)
    return np.asarray(center, dtype=np.float64) + grid * np.asarray(half_extents_m, dtype=np.float64)


def keepout_points(
    observations: Sequence[TargetObservation], parts: tuple[str, ...], inset: float = CORNER_INSET
) -> np.ndarray:
    """(K, 3) points covering every detected part face in `parts` (APF frame, as measured), each face
    rebuilt from P1 and the corners vision moved in by `inset` (the contract's CORNER_INSET)."""
    rows: list[np.ndarray] = []
    s = np.linspace(-1.0, 1.0, GRID)
    for observation in observations:
        for detection in observation.detections:
            if detection.part not in parts:
                continue
            pts = np.array([(p.x_m, p.y_m, p.z_m) for p in detection.points], dtype=np.float64)
            valid = np.array([p.valid for p in detection.points]) & np.isfinite(pts).all(axis=1)
            if valid[0] and valid[1:].sum() >= 3:
                corners = pts[1:][valid[1:]]
                # P2..P5 sit at (1 - 2 inset) of the half extents: scale them back out to the face corners.
                full = pts[0] + (corners - pts[0]) / (1.0 - 2.0 * inset)
                # Two in-plane half axes from opposite corners (P2 - P4 and P3 - P5 when all are valid).
                if len(full) == 4:
                    a, b = (full[0] - full[2]) / 2.0, (full[1] - full[3]) / 2.0
                    u, v = (a + b) / 2.0, (a - b) / 2.0
                    grid = pts[0] + s[:, None, None] * u + s[None, :, None] * v
                    rows.append(grid.reshape(-1, 3))
                    continue
                rows.append(full)
            rows.append(pts[valid])
    return np.concatenate(rows) if rows else np.zeros((0, 3))


NONE, SLIDE, RETREAT, HOLD = 0, 1, 2, 3
"""Guard verdicts: leave the command; drop the axes that close on a panel; move away; send nothing."""


def _min_margin(keepout: np.ndarray, clearance: np.ndarray, point: np.ndarray) -> tuple[float, int]:
    """Smallest (distance - clearance) to the keep-out points, and which point; < 0 is a violation."""
    margins = np.linalg.norm(keepout - point, axis=1) - clearance
    nearest = int(np.argmin(margins))
    return float(margins[nearest]), nearest


def guard_commands(
    positions: np.ndarray,
    planned_m: np.ndarray,
    keepout: np.ndarray,
    settings: GuardSettings,
    clearance_m: np.ndarray | None = None,
    goals_m: np.ndarray | None = None,
    yaw_rad: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(verdict (N,), displacement (N, 3) APF metres to fly instead) for every chaser.

    positions and planned_m (the displacement each chaser is about to fly; 0 if none) are (N, 3) APF.
    clearance_m (K,) gives each keep-out point its own clearance (default: settings.clearance_m);
    goals_m (N, 3) where each chaser is heading (default: the end of its planned move); yaw_rad (N,)
    each chaser's heading (default 0, along APF +x): the minimum moves are the drone's, in its body axes.
    A planned move that would end inside the clearance is replaced by the clear minimum move that ends
    nearest to the chaser's goal (SLIDE); a chaser already inside the clearance is moved one
    minimum step away from the nearest point (within 60 deg of straight away), the one that ends
    clearest of all keep-outs (RETREAT); with no clear move it holds (HOLD).
    """
    n = len(positions)
    verdict = np.full(n, NONE, dtype=np.int8)
    instead = np.zeros((n, 3))
    if not settings.enabled or len(keepout) == 0 or n == 0:
        return verdict, instead
    step = GO_MIN_MOVE_CM / 100.0
    clearance = np.full(len(keepout), settings.clearance_m) if clearance_m is None else np.asarray(clearance_m)
    finite = np.isfinite(positions).all(axis=1) & np.isfinite(planned_m).all(axis=1)
    for k in np.flatnonzero(finite):
        here, nearest_here = _min_margin(keepout, clearance, positions[k])
        there, _ = _min_margin(keepout, clearance, positions[k] + planned_m[k])
        if min(here, there) >= 0.0:
            continue
        steps = _STEPS if yaw_rad is None else minimum_moves(float(yaw_rad[k]))
        ends = positions[k] + steps * step
        end_margins = (np.linalg.norm(ends[:, None, :] - keepout[None, :, :], axis=2) - clearance[None, :]).min(axis=1)
        if here < 0.0:
            away = positions[k] - keepout[nearest_here]
            norm = float(np.linalg.norm(away))
            outward = np.flatnonzero(steps @ away > 0.5 * norm * np.linalg.norm(steps, axis=1)) if norm > 1e-9 else []
            if len(outward):
                # Away from the nearest point, and of those moves the one that ends clearest of every
                # keep-out: stepping straight back from an antenna must not put the chaser on a panel.
                best = outward[int(np.argmax(end_margins[outward]))]
                verdict[k], instead[k] = RETREAT, steps[best] * step
            else:
                verdict[k] = HOLD
            continue
        # The clear minimum move whose end lies nearest the end the field wanted: it slides round the panel.
        clear = end_margins >= 0
        if clear.any():
            goal = positions[k] + planned_m[k] if goals_m is None else goals_m[k]
            best = np.flatnonzero(clear)[int(np.argmin(np.linalg.norm(ends[clear] - goal, axis=1)))]
            verdict[k], instead[k] = SLIDE, steps[best] * step
        else:
            verdict[k] = HOLD
    return verdict, instead


LANDING_RADIUS_LIMIT_M = 2.0
"""The widest swept circle a landing clears: the mock-up sweeps 1.2 m with the clearance, and a keep-out
point farther out is a stray depth reading, not a reason to fly metres across the lab."""


LANDING_BEARINGS_DEG = (0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0)
"""Ways out of the swept circle, from straight out from the axis: the first that is clear is flown."""
LANDING_EXTRA_M = (0.0, 0.25, 0.5)
"""How much farther than the circle's edge a way out may go, where the spot at the edge is taken."""


def landing_move(
    position: np.ndarray,
    centroid: np.ndarray,
    keepout: np.ndarray,
    clearance_m: np.ndarray | float,
    others: np.ndarray | None = None,
    separation_m: float = 0.0,
    columns: np.ndarray | None = None,
    yaw_rad: float = 0.0,
) -> np.ndarray | Literal["wait"] | None:
    """Where a docked chaser lands from. None: straight down from here; a horizontal APF displacement
    to fly first; "wait" if no way out is clear.

    A Tello lands straight down. The column it descends in must be outside the circle the target's
    parts sweep about the vertical axis through the centroid (out to the farthest keep-out point plus
    its clearance: whatever the spin, nothing enters it there), and at least separation_m across from
    every chaser below it (`others` (K, 3) lower down) and every chaser landing or landed (`columns`
    (L, 3): each holds the column below it). The way there is straight out from the axis, or up to
    90 deg off it and up to 0.5 m past the circle, the first that comes no closer than separation_m
    to the others (a lander above counts at this height: it comes down through it) nor than
    clearance_m (per keep-out point, or one for all) to the keep-outs, unless it is nearer already;
    at least the minimum move a Tello accepts, in the body axes of a drone with heading yaw_rad.
    """
    if len(keepout) == 0 or not np.isfinite(position).all():
        return None
    clearance = np.broadcast_to(np.asarray(clearance_m, dtype=np.float64), (len(keepout),))
    radius = float((np.linalg.norm(keepout[:, :2] - centroid[:2], axis=1) + clearance).max())
    radius = min(radius, LANDING_RADIUS_LIMIT_M)
    flying = _finite_rows(others)
    held = _finite_rows(columns)
    # Below this chaser's height (APF z points down) a chaser holds the spot under it, as a lander does.
    spots = np.vstack([held, flying[flying[:, 2] > position[2]]])[:, :2]
    # A lander above comes down through this height; one below, or on the floor, only goes away.
    passing = held.copy()
    passing[:, 2] = np.maximum(passing[:, 2], position[2])
    near = np.vstack([flying, passing])

    def free_spot(end: np.ndarray) -> bool:
        return len(spots) == 0 or float(np.linalg.norm(spots - end[:2], axis=1).min()) >= separation_m

    outward = position[:2] - centroid[:2]
    distance = float(np.linalg.norm(outward))
    if distance >= radius and free_spot(position):
        return None
    # Straight over the axis any direction is outward: take +x (a port's side).
    bearing = math.atan2(outward[1], outward[0]) if distance > 1e-6 else 0.0
    keep_near = np.minimum(np.linalg.norm(near - position, axis=1), separation_m)
    keep_off = np.minimum(np.linalg.norm(keepout - position, axis=1), clearance)
    for offset_deg in LANDING_BEARINGS_DEG:
        angle = bearing + math.radians(offset_deg)
        direction = np.array([math.cos(angle), math.sin(angle)])
        # Out to the circle along this way: |outward + t direction| = radius, t > 0 (0 if out already).
        along = float(outward @ direction)
        to_edge = max(-along + math.sqrt(max(along * along - distance * distance + radius * radius, 0.0)), 0.0)
        for extra in LANDING_EXTRA_M:
            step = direction * (to_edge + extra)
            if not step.any():
                continue
            # The largest body axis at least the minimum move, or the drone refuses the command.
            body = body_from_apf(yaw_rad, np.array([step[0], step[1], 0.0]))
            step *= max(1.0, GO_MIN_MOVE_CM / 100.0 / float(np.abs(body[:2]).max()))
            move = np.array([step[0], step[1], 0.0])
            if not free_spot(position + move):
                continue
            if len(near) and (_segment_distances(position, move, near) < keep_near - 1e-9).any():
                continue
            if (_segment_distances(position, move, keepout) < keep_off - 1e-9).any():
                continue
            return move
    return "wait"


def _finite_rows(points: np.ndarray | None) -> np.ndarray:
    rows = np.zeros((0, 3)) if points is None else np.array(points, dtype=np.float64).reshape(-1, 3)
    return rows[np.isfinite(rows).all(axis=1)]


def _segment_distances(start: np.ndarray, move: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(K,) distance from each of `points` (K, 3) to the segment start -> start + move."""
    t = np.clip((points - start) @ move / float(move @ move), 0.0, 1.0)
    return np.linalg.norm(start + t[:, None] * move[None, :] - points, axis=1)


_STEPS = np.array(
    [(x, y, z) for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1) if (x, y, z) != (0, 0, 0)], float
)
"""The 26 minimum moves (unit signs per axis) a Tello yawed along APF +x accepts."""


def minimum_moves(yaw_rad: float) -> np.ndarray:
    """(26, 3) APF directions of the minimum moves (unit signs per body axis) of a drone with this
    heading, in the order of _STEPS (exactly _STEPS at heading 0)."""
    return apf_from_body(yaw_rad, body_from_apf(0.0, _STEPS))
