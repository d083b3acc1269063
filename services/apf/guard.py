"""Panel guard: a safety filter over the paper's field, not part of it.

With Table 1's gains a repulsive node pushes with at most ~0.03 m/s^2 while the attractive sum pulls
like a spring towards the body, and inflation moves the repulsive nodes *outwards*, away from the
panel roots a chaser passes on its way to a port; a spinning target can also sweep a panel into a
chaser frozen while another docks. The guard keeps a clearance to the panels as measured (not
inflated): a planned move that would end within the clearance slides to the nearest clear minimum
move, and a chaser already within it (frozen or not) steps away from the nearest point, to where the
clearance to every keep-out is largest. Where a docked chaser lands is departures.py's.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.frames import apf_from_body, body_from_apf
from schemas.tello import GO_MIN_MOVE_CM
from schemas.vision import CORNER_INSET, TargetObservation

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


_STEPS = np.array(
    [(x, y, z) for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1) if (x, y, z) != (0, 0, 0)], float
)
"""The 26 minimum moves (unit signs per axis) a Tello yawed along APF +x accepts."""


def minimum_moves(yaw_rad: float) -> np.ndarray:
    """(26, 3) APF directions of the minimum moves (unit signs per body axis) of a drone with this
    heading, in the order of _STEPS (exactly _STEPS at heading 0)."""
    return apf_from_body(yaw_rad, body_from_apf(0.0, _STEPS))
