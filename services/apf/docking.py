"""The docking step: the paper's docking checker over every airborne chaser, port occupancy and the freeze.

The check measures each chaser against `TargetModel.dock_ports`: the ports where they are at the check
(moving ports: predicted to now, not to when the next command lands); the paper's fixed ports otherwise."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from schemas.mission import Event, Frozen
from services.apf.mission import AIRBORNE, MissionSettings, assign_ports, dock_progress
from services.apf.model import TargetModel
from services.apf.state import Mission, Snapshot


def free_ports(
    mission: Mission,
    model: TargetModel,
    positions: dict[str, np.ndarray],
    flying: Callable[[str], bool],
    settings: MissionSettings,
) -> list[bool]:
    """Lab mode: a docked chaser's port is free again once it has left it; orbit mode: never."""
    if settings.mode == "lab":
        for port, occupant in list(mission.occupied.items()):
            where = positions.get(occupant)
            if (
                where is None
                or not flying(occupant)
                or np.linalg.norm(where - model.dock_ports[port]) > settings.r_dock_m
            ):
                del mission.occupied[port]
    return [port not in mission.occupied for port in range(len(model.dock_ports))]


def dock(
    mission: Mission,
    model: TargetModel,
    snapshot: Snapshot,
    flying: Callable[[str], bool],
    now_s: float,
    settings: MissionSettings,
) -> list[Event]:
    """Advance every airborne chaser's docking count near a free port; orbit mode: every port taken
    ends the others' approach in a final inspection orbit; a chaser docking freezes the others."""
    ids, positions, usable = snapshot.ids, snapshot.positions, snapshot.usable
    chasers = mission.chasers
    events: list[Event] = []
    known = {cid: positions[k] for k, cid in enumerate(ids) if np.isfinite(positions[k]).all()}
    free = free_ports(mission, model, known, flying, settings)
    candidates = {
        cid: positions[k]
        for k, cid in enumerate(ids)
        if usable[k] and not chasers[cid].finished and chasers[cid].phase in AIRBORNE
    }
    claims = assign_ports(candidates, model.dock_ports, free, settings.r_dock_m)
    for cid in candidates:
        progress = chasers[cid]
        events += dock_progress(progress, claims.get(cid), now_s, mission.started_s, settings)
        if progress.phase == "docked":
            mission.occupied[progress.docked_port or 0] = cid
    if settings.mode == "orbit" and len(model.ports) and len(mission.occupied) >= len(model.ports):
        for progress in chasers.values():
            if not progress.finished and progress.phase in AIRBORNE:
                events += progress.enter("inspection_orbit", now_s, "every docking port is taken")
                progress.settled = True
    docking = [cid for cid in ids if chasers[cid].phase == "docking"]
    by = docking[0] if docking else None
    if by != mission.frozen_by:
        held = [c for c in ids if c != by and not chasers[c].finished] if by else []
        events.append(Frozen(by=by or mission.frozen_by or "none", chaser_ids=held))
        mission.frozen_by = by
    return events


__all__ = ["dock", "free_ports"]
