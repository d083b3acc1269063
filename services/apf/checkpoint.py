"""The mission in a few kilobytes, so a restarted APF carries on with it: pure snapshot, restore and the
resume rule. The service writes one each cycle and reads it once at start (services/apf/service.py).

What is kept is what the mission decided: its id and start, each chaser's phase, dt, docking count and
port, docked and failed ones with their reasons, the frozen chaser and the occupied ports, the pending
command and the settings it runs under. Not kept: the inputs (a restarted service hears them again, and
holds until it has), the drift reckoning (started again from the next fix, as after a lost move) and each
chaser's flown path (plot data, which grows with the mission: the Figure 9 plot of a resumed mission
starts at the resume).
"""

from __future__ import annotations

from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.mission import Phase
from services.apf.drift import DriftMonitor
from services.apf.mission import ChaserProgress
from services.apf.settings import GuidanceSettings
from services.apf.state import Mission

FORMAT_VERSION = 1
"""Bumped whenever the snapshot's fields change meaning: a checkpoint of another version is not resumed."""


class CheckpointSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The mission checkpoint a restarted APF resumes from."""

    dir: str = "runs/apf/state"
    """Where the checkpoint lives (`apf-<lab>-<instance>.checkpoint`), written every cycle; empty: none, a
    restart starts clean. In a container, a volume: it must outlive the container."""
    resume_s: Annotated[float, Meta(gt=0.0, le=3600.0)] = 10.0
    """A checkpoint of a running mission at most this old (on the service's clock) is resumed at start;
    an older one is deleted and the service starts clean. 10 s: when guidance goes, the gateway keeps its
    drones hovering for `safety.guidance_grace_s` (10 s) and then lands them; a Tello left without any
    command lands itself after 15 s. Within 10 s the drones are still in the air, where the mission left
    them; later they are on their way down and a resume would find them landed."""


class ChaserSnapshot(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """One ChaserProgress, as the mission left it (its path aside)."""

    chaser_id: str
    dt_s: float
    phase: Phase
    phase_since_s: float
    settled: bool
    reason: str
    stuck_cycles: int
    stuck_anchor: tuple[float, float, float] | None
    dt_doublings: int
    dock_cycles: int
    dock_port: int | None
    docked_port: int | None
    time_to_dock_s: float | None
    min_separation_m: float
    command_errors: int
    last_error: str
    last_go: tuple[int, int, int] | None
    pending_id: int | None
    pending_since_s: float
    landing_sent: bool
    landing_spot: tuple[float, float] | None
    departures: int


class MissionSnapshot(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """A running mission, the settings it runs under and when (and by whom) the snapshot was taken."""

    version: int
    lab: str
    instance: str
    saved_s: float
    """On the service's clock (monotonic, or the lab's simulated time): what the resume window is judged on."""
    mission_id: str
    running: bool
    started_s: float
    cycle_count: int
    frozen_by: str | None
    occupied: dict[int, str]
    chasers: list[ChaserSnapshot]
    last_issued_id: int
    settings: GuidanceSettings


_CHASER_FIELDS = tuple(ChaserSnapshot.__struct_fields__)


def snapshot(
    mission: Mission, settings: GuidanceSettings, last_issued_id: int, *, lab: str, instance: str, now_s: float
) -> MissionSnapshot:
    chasers = []
    for progress in mission.chasers.values():
        values = {name: getattr(progress, name) for name in _CHASER_FIELDS}
        anchor = progress.stuck_anchor
        values["stuck_anchor"] = None if anchor is None else tuple(float(v) for v in anchor)
        chasers.append(ChaserSnapshot(**values))
    return MissionSnapshot(
        version=FORMAT_VERSION,
        lab=lab,
        instance=instance,
        saved_s=now_s,
        mission_id=mission.mission_id,
        running=mission.running,
        started_s=mission.started_s,
        cycle_count=mission.cycle_count,
        frozen_by=mission.frozen_by,
        occupied=dict(mission.occupied),
        chasers=chasers,
        last_issued_id=last_issued_id,
        settings=settings,
    )


def restore(saved: MissionSnapshot) -> Mission:
    """The Mission a snapshot describes. Nothing sent before is pending any more: when guidance went, the
    gateway stopped every drone and dropped what was queued for it, and the replies went to the old run."""
    chasers: dict[str, ChaserProgress] = {}
    for chaser in saved.chasers:
        values = {name: getattr(chaser, name) for name in _CHASER_FIELDS}
        anchor = chaser.stuck_anchor
        values["stuck_anchor"] = None if anchor is None else np.array(anchor, dtype=float)
        values["pending_id"] = None
        chasers[chaser.chaser_id] = ChaserProgress(**values)
    return Mission(
        mission_id=saved.mission_id,
        running=saved.running,
        started_s=saved.started_s,
        chasers=chasers,
        drift={cid: DriftMonitor(saved.settings.drift) for cid in chasers},
        cycle_count=saved.cycle_count,
        frozen_by=saved.frozen_by,
        occupied=dict(saved.occupied),
    )


def encode(saved: MissionSnapshot) -> bytes:
    return msgspec.msgpack.encode(saved)


def decode(data: bytes) -> MissionSnapshot:
    """ValueError for bytes that are no snapshot (a torn or foreign file)."""
    try:
        return msgspec.msgpack.decode(data, type=MissionSnapshot)
    except (msgspec.DecodeError, msgspec.ValidationError, ValueError) as exc:
        raise ValueError(f"not a mission checkpoint: {exc}") from None


def why_not_resume(saved: MissionSnapshot, *, lab: str, instance: str, now_s: float, resume_s: float) -> str:
    """Why this checkpoint must not be resumed now, or "" when it must."""
    age_s = now_s - saved.saved_s
    if saved.version != FORMAT_VERSION:
        return f"checkpoint format {saved.version}, this service reads {FORMAT_VERSION}"
    if (saved.lab, saved.instance) != (lab, instance):
        return f"checkpoint of {saved.lab}/{saved.instance}, this is {lab}/{instance}"
    if not saved.running:
        return f"mission {saved.mission_id} was over"
    if age_s < 0:
        return f"checkpoint from another clock ({-age_s:.1f} s ahead of this one: a reboot, a new lab)"
    if age_s > resume_s:
        return f"checkpoint {age_s:.1f} s old, older than {resume_s:g} s: its drones are landing or down"
    return ""


__all__ = [
    "FORMAT_VERSION",
    "ChaserSnapshot",
    "CheckpointSettings",
    "MissionSnapshot",
    "decode",
    "encode",
    "restore",
    "snapshot",
    "why_not_resume",
]
