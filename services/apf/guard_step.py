"""The guard step: MARVIN-Z's panel guard over the field's moves (guard.guard_commands) for each chaser."""

from __future__ import annotations

import numpy as np

from schemas.mission import Event
from schemas.tello import GO_SPEED_MAX_CMPS, Go
from services.apf.guard import HOLD, GuardSettings, guard_commands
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
    model: TargetModel, positions: np.ndarray, planned_m: np.ndarray, yaw_rad: np.ndarray, guard: GuardSettings
) -> tuple[np.ndarray, np.ndarray]:
    """(verdict (N,), displacement (N, 3) to fly instead) for the field's planned moves (guard_commands)."""
    keepout, clearance = keepout_of(model, guard)
    # Near the target the port is the goal: a diverted chaser slides round the body towards it.
    goals = positions + planned_m
    if len(model.ports):
        finite = np.isfinite(positions).all(axis=1)
        nearest = np.linalg.norm(positions[finite, None, :] - model.ports[None, :, :], axis=2).argmin(axis=1)
        goals[finite] = model.ports[nearest]
    return guard_commands(positions, planned_m, keepout, guard, clearance, goals, yaw_rad)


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
