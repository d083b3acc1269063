"""The guard step: MARVIN-Z's panel guard over the field's moves (guard.guard_commands) for each chaser."""

from __future__ import annotations

import numpy as np

from schemas.mission import Event
from schemas.tello import GO_MIN_MOVE_CM, GO_SPEED_MAX_CMPS, Go
from services.apf.guard import HOLD, RETREAT, GuardSettings, guard_commands
from services.apf.integrate import go_axes_cm
from services.apf.mission import ChaserProgress, MissionSettings, note_stuck
from services.apf.model import TargetModel


def keepout_of(model: TargetModel, guard: GuardSettings) -> tuple[np.ndarray, np.ndarray]:
    """The guard's keep-out points (panels and fragile parts, then the body) and each one's clearance."""
    keepout = np.concatenate([model.keepout, model.body_keepout])
    clearance = np.concatenate(
        [np.full(len(model.keepout), guard.clearance_m), np.full(len(model.body_keepout), guard.body_clearance_m)]
    )
    return keepout, clearance


def plan_guard(
    model: TargetModel,
    positions: np.ndarray,
    planned_m: np.ndarray,
    yaw_rad: np.ndarray,
    guard: GuardSettings,
    final_normals: np.ndarray | None = None,
    final_clearance_m: tuple[float, float] = (0.0, 0.0),
) -> tuple[np.ndarray, np.ndarray]:
    """(verdict (N,), displacement (N, 3) to fly instead) for the planned moves (guard_commands).

    final_normals (N, 3): for each chaser on its final approach or docking (final_approach.plan_leg) the
    outward normal of its port, NaN rows for the others. Those chasers are judged with final_clearance_m,
    (body, own): the body's clearance at `body` (at most the guard's own), as their moves are measured legs
    to a stand-off in front of a docking face, not the field's pull towards the body's centre that the
    guard's body clearance stands against; body keep-out points within `own` of such a chaser are taken
    for the chaser itself. One of them that must step away backs out along its port's normal, the way it
    came in: in front of the face the nearest keep-out point may lie between it and the camera (a
    detection's corner on the chaser's own image), and stepping away from it would take it into the body."""
    keepout, clearance = keepout_of(model, guard)
    # Near the target the port is the goal: a diverted chaser slides round the body towards it.
    goals = positions + planned_m
    if len(model.ports):
        finite = np.isfinite(positions).all(axis=1)
        nearest = np.linalg.norm(positions[finite, None, :] - model.ports[None, :, :], axis=2).argmin(axis=1)
        goals[finite] = model.ports[nearest]
    verdict, instead = guard_commands(positions, planned_m, keepout, guard, clearance, goals, yaw_rad)
    final_rows = (
        np.zeros(len(positions), dtype=bool) if final_normals is None else np.isfinite(final_normals).all(axis=1)
    )
    if final_rows.any():
        body_m, own_m = final_clearance_m
        docking = clearance.copy()
        docking[len(model.keepout) :] = min(body_m, guard.body_clearance_m)
        for k in np.flatnonzero(final_rows):
            # Close to the body the camera sees the chaser over the face it docks at: body detections' boxes
            # take its pixels, and their faces put keep-out points on the chaser itself. Panel points are
            # always kept: a panel that close is the danger the guard is for.
            not_itself = np.linalg.norm(keepout - positions[k], axis=1) >= own_m
            not_itself[: len(model.keepout)] = True
            end = positions[k : k + 1] + planned_m[k : k + 1]
            v, i = guard_commands(
                positions[k : k + 1],
                planned_m[k : k + 1],
                keepout[not_itself],
                guard,
                docking[not_itself],
                end,
                yaw_rad[k : k + 1],
            )
            verdict[k], instead[k] = v[0], i[0]
            if verdict[k] == RETREAT:
                instead[k] = final_normals[k] * (GO_MIN_MOVE_CM / 100.0)
    return verdict, instead


def guard_move(
    progress: ChaserProgress,
    verdict: int,
    instead_m: np.ndarray,
    yaw_rad: float,
    position: np.ndarray,
    now_s: float,
    settings: MissionSettings,
) -> tuple[Go | None, list[Event]]:
    """The Go the guard flies instead of the field's (None: it holds), and the events of the stuck count."""
    go = None
    if verdict != HOLD:
        x, y, z = go_axes_cm(yaw_rad, instead_m)
        go = Go(x_cm=x, y_cm=y, z_cm=z, speed_cmps=GO_SPEED_MAX_CMPS)
        progress.last_go = (x, y, z)
    # Diverted, turned back or held by the guard: not the field's progress. A chaser that slides round
    # a panel soon moves far enough to leave the inspection orbit this starts; one the guard keeps
    # stopping ends there, as the paper's stuck chasers do.
    return go, note_stuck(progress, position, now_s, settings)


__all__ = ["guard_move", "keepout_of", "plan_guard"]
