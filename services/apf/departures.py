"""Departures: a docked chaser (lab mode) -> where it may land, and when it is told to.

A Tello lands straight down. A docked chaser whose column would cross the circle the spinning target's
parts sweep first flies out of it, clear of the other chasers (`landing_move`: the geometry, as a
LandingPlan); `next_step` turns the plan, the moves made and the drone's state into what it is told
this cycle (a DepartureStep). Under `paper` guidance, or with the guard off, every plan is ClearBelow.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from schemas.frames import body_from_apf
from schemas.tello import GO_MIN_MOVE_CM, GO_SPEED_MAX_CMPS, Go, Land
from services.apf.integrate import go_axes_cm
from services.apf.mission import ChaserProgress
from services.apf.state import Inputs, Track

MAX_DEPARTURES = 3
"""Moves a docked chaser makes, at most, to where it may land."""
UNKNOWN_HEIGHT_M = 1e3
"""A held landing spot of a chaser never tracked counts from this high (APF -z): above everyone."""


@dataclass(frozen=True)
class ClearBelow:
    """The column below the chaser is clear: it lands straight down from where it is."""


@dataclass(frozen=True, eq=False)
class WayOut:
    """Fly this first: as a plan, the way out of the swept circle; as a step, the move to send now."""

    move_m: np.ndarray
    """(3,) horizontal APF displacement (z 0), at least the minimum move a Tello accepts."""


@dataclass(frozen=True)
class NoWayOut:
    """No way out of the swept circle is clear of the others now: hover and look again next cycle."""


@dataclass(frozen=True)
class AwaitFix:
    """Its last mocap sample is not usable: hover for a fix while the last good one, still fresh, makes it
    an obstacle the others steer round."""


LandingPlan = ClearBelow | WayOut | NoWayOut | AwaitFix


@dataclass(frozen=True)
class LandHere:
    """Tell it to land where it is."""


@dataclass(frozen=True)
class Hover:
    """Nothing this cycle: it is still moving, or waits for a way out or a fix."""


DepartureStep = WayOut | LandHere | Hover


def next_step(
    plan: LandingPlan, *, departures: int, idle: bool, lost: bool, waited_s: float, timeout_s: float
) -> DepartureStep:
    """What a docked chaser is told this cycle. `departures`: the moves it made so far; `idle`: its
    drone has stopped and answered; `lost`: no good fix for t_stale; `waited_s`: since its last move
    (or since it docked, before any) against the pending timeout. A way out is flown while moves are
    left and it has stopped; it lands once clear below (after its last move has ended), or out of
    moves; and whatever the plan, once lost or past the timeout: hovering for ever is no option."""
    out_of_moves = departures >= MAX_DEPARTURES
    if isinstance(plan, WayOut) and not out_of_moves and idle:
        return plan
    # Clear below, or out of moves (a drone that does not get there): land once it has stopped.
    done_moving = isinstance(plan, ClearBelow) or (isinstance(plan, WayOut) and out_of_moves)
    clear_here = done_moving and (idle or departures == 0)
    # No good fix for t_stale: nobody can steer round it, and it cannot steer: down at once.
    if clear_here or lost or waited_s >= timeout_s:
        return LandHere()
    return Hover()


def take_step(progress: ChaserProgress, step: DepartureStep, track: Track | None, yaw_rad: float) -> Go | Land | None:
    """The command for a step (None: hover), noting the move and where the chaser will come down."""
    match step:
        case WayOut(move_m=move):
            assert track is not None, "a way out is only planned from a fresh fix"
            x, y, z = go_axes_cm(yaw_rad, move)
            progress.departures += 1
            end = track.position + move
            progress.landing_spot = (float(end[0]), float(end[1]))
            return Go(x_cm=x, y_cm=y, z_cm=z, speed_cmps=GO_SPEED_MAX_CMPS)
        case LandHere():
            progress.landing_sent = True
            if track is not None:
                progress.landing_spot = (float(track.position[0]), float(track.position[1]))
            return Land()
    return None


def others_for_landing(
    chaser_id: str, inputs: Inputs, chasers: dict[str, ChaserProgress], now_s: float, t_stale_s: float
) -> tuple[np.ndarray, np.ndarray]:
    """The last fresh positions of the other chasers: (in the air and not told to land (K, 3), told
    to land or on the ground (L, 3): each holds the column below it)."""
    flying: list[np.ndarray] = []
    columns: list[np.ndarray] = []
    for cid, track in inputs.fresh_tracks(now_s, t_stale_s):
        if cid == chaser_id:
            continue
        progress = chasers.get(cid)
        landing = not inputs.flying(cid) or (progress is not None and progress.landing_sent)
        (columns if landing else flying).append(track.position)
    for cid, progress in chasers.items():
        if cid == chaser_id or progress.landing_spot is None:
            continue
        # Where it comes down, decided this cycle or before, held whether or not the mocap sees it
        # now; at its last known height, or through every height where none is known.
        track = inputs.tracks.get(cid)
        height = track.position[2] if track is not None else -UNKNOWN_HEIGHT_M
        columns.append(np.array([*progress.landing_spot, height]))
    return np.array(flying).reshape(-1, 3), np.array(columns).reshape(-1, 3)


LANDING_RADIUS_LIMIT_M = 2.0
"""The widest swept circle a landing clears: the mock-up sweeps 1.2 m with the clearance, and a keep-out
point farther out is a stray depth reading, not a reason to fly metres across the lab."""


LANDING_BEARINGS_DEG = (0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0)
"""Ways out of the swept circle, from straight out from the axis: the first that is clear is flown."""
GO_RESOLUTION_M = 0.01
"""A Go's axes are whole centimetres."""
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
) -> ClearBelow | WayOut | NoWayOut:
    """Where a docked chaser lands from: ClearBelow (straight down from here), WayOut (a horizontal APF
    displacement to fly first) or NoWayOut (none is clear now).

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
        return ClearBelow()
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
        return ClearBelow()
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
            # One centimetre more than the edge: a Go is whole centimetres, and rounded down it would end
            # the way out just inside the circle, where the chaser may not land.
            step = direction * (to_edge + extra + GO_RESOLUTION_M)
            if not step.any():
                continue
            # The largest body axis at least the minimum move, or the drone refuses the command.
            body = body_from_apf(yaw_rad, np.array([step[0], step[1], 0.0]))
            step *= max(1.0, GO_MIN_MOVE_CM / 100.0 / float(np.abs(body[:2]).max()))
            move = np.array([step[0], step[1], 0.0])
            if not free_spot(position + move):
                continue
            if len(near) and (segment_distances(position, move, near) < keep_near - 1e-9).any():
                continue
            if (segment_distances(position, move, keepout) < keep_off - 1e-9).any():
                continue
            return WayOut(move)
    return NoWayOut()


def _finite_rows(points: np.ndarray | None) -> np.ndarray:
    rows = np.zeros((0, 3)) if points is None else np.array(points, dtype=np.float64).reshape(-1, 3)
    return rows[np.isfinite(rows).all(axis=1)]


def segment_distances(start: np.ndarray, move: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(K,) distance from each of `points` (K, 3) to the segment start -> start + move."""
    t = np.clip((points - start) @ move / float(move @ move), 0.0, 1.0)
    return np.linalg.norm(start + t[:, None] * move[None, :] - points, axis=1)


__all__ = [
    "MAX_DEPARTURES",
    "AwaitFix",
    "ClearBelow",
    "DepartureStep",
    "Hover",
    "LandHere",
    "LandingPlan",
    "NoWayOut",
    "WayOut",
    "landing_move",
    "next_step",
    "others_for_landing",
    "segment_distances",
    "take_step",
]
