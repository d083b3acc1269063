"""The field step: the paper's APF move for each chaser (Eq. 1-3, the Hill term, integration to a Go)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from schemas.mission import Event
from schemas.tello import Go
from services.apf.field import field_acceleration, hill_acceleration
from services.apf.integrate import above_floor, apf_move_m, displacement, go_commands
from services.apf.mission import ChaserProgress, MissionSettings, note_moved, note_stuck
from services.apf.model import TargetModel
from services.apf.settings import GuidanceSettings
from services.apf.state import Snapshot


def compute_commands(
    model: TargetModel,
    positions: np.ndarray,
    velocities: np.ndarray,
    active: np.ndarray,
    dt_s: np.ndarray,
    settings: GuidanceSettings,
    yaw_rad: np.ndarray | None = None,
    nodes: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. 1-3 and integration for every chaser: (acceleration (N, 3), commands (N, 4) in each drone's
    body axes by its heading yaw_rad (N,) (None: all along APF +x), has_command (N,)).

    nodes (N, 3): a chaser with a finite row is attracted by that node alone (its moving port's approach
    node, ports.PortPlanner) with the pull of all the shared attractive nodes together (their count
    times mu_a), so its speed stays the paper's; the repulsive nodes and the other chasers act as ever."""
    accel = field_acceleration(positions, velocities, model.repulsive, model.attractive, settings.gains, active)
    if nodes is not None:
        own = np.isfinite(nodes).all(axis=1) & np.asarray(active, dtype=bool)
        if own.any():
            gains = settings.gains
            alone = field_acceleration(positions, velocities, model.repulsive, np.zeros((0, 3)), gains, active)
            weight = float(max(len(model.attractive), 1))
            for k in np.flatnonzero(own):
                pull = field_acceleration(
                    positions[k : k + 1], velocities[k : k + 1], np.zeros((0, 3)), nodes[k : k + 1], gains
                )
                accel[k] = alone[k] + weight * pull[0]
    if settings.w or settings.w_dot:
        accel += hill_acceleration(np.nan_to_num(positions), np.nan_to_num(velocities), settings.w, settings.w_dot)
        accel[~active] = 0.0
    commands, has_command = go_commands(displacement(velocities, accel, dt_s), dt_s, settings.command, yaw_rad)
    return accel, commands, has_command & active


@dataclass(frozen=True)
class FieldPlan:
    """What the field asks of every chaser this cycle (rows in the snapshot's order)."""

    accel: np.ndarray
    """(N, 3) APF acceleration."""
    commands: np.ndarray
    """(N, 4) Go x, y, z (cm, the drone's body axes) and speed (cm/s)."""
    has_command: np.ndarray
    """(N,) the move is one a Tello accepts."""
    planned: np.ndarray
    """(N, 3) the APF displacement each commandable chaser is about to fly; 0 for the others."""


def plan_field(
    model: TargetModel,
    snapshot: Snapshot,
    dt_s: np.ndarray,
    yaw_rad: np.ndarray,
    commandable: np.ndarray,
    settings: GuidanceSettings,
    nodes: np.ndarray | None = None,
    heights_cm: np.ndarray | None = None,
) -> FieldPlan:
    """The field's move for every chaser; heights_cm (N,): each drone's height above the floor (NaN:
    unknown), which no move takes below MIN_HEIGHT_CM (integrate.above_floor)."""
    positions, velocities = snapshot.positions, snapshot.velocities
    accel, commands, has_command = compute_commands(
        model, positions, velocities, snapshot.obstacle, dt_s, settings, yaw_rad, nodes
    )
    if heights_cm is not None:
        commands, has_command = above_floor(commands, has_command, heights_cm)
    planned = np.where((commandable & has_command)[:, None], apf_move_m(yaw_rad, commands[:, :3]), 0.0)
    return FieldPlan(accel, commands, has_command, planned)


def field_move(
    progress: ChaserProgress,
    command: np.ndarray,
    has_command: bool,
    position: np.ndarray,
    now_s: float,
    settings: MissionSettings,
) -> tuple[Go | None, list[Event]]:
    """A commandable chaser's Go from the field (None: the field is too weak here for a minimum move,
    which counts towards an inspection orbit), and the events of its stuck count."""
    if not has_command:
        return None, note_stuck(progress, position, now_s, settings)
    x, y, z, speed = (int(v) for v in command)
    reversal = progress.last_go == (-x, -y, -z)
    progress.last_go = (x, y, z)
    go = Go(x_cm=x, y_cm=y, z_cm=z, speed_cmps=speed)
    if reversal and settings.reversal_is_stuck:
        return go, note_stuck(progress, position, now_s, settings)
    note_moved(progress)
    return go, []


__all__ = ["FieldPlan", "compute_commands", "field_move", "plan_field"]
