"""Failure rules for one chaser each cycle (drone errors, link, battery, takeoff, tracking, drift),
and waiting -> approaching once it flies."""

from __future__ import annotations

import numpy as np

from schemas.mission import Event
from services.apf.drift import surface_below_m
from services.apf.mission import AIRBORNE, ChaserProgress, MissionSettings
from services.apf.model import TargetModel
from services.apf.state import Inputs, Mission

GHOST_SURFACE_M = 0.06
"""Closer than this to the measured body, a track is on its surface: where no drone's centre can be."""


def check_health(
    progress: ChaserProgress,
    mission: Mission,
    inputs: Inputs,
    model: TargetModel | None,
    now_s: float,
    s: MissionSettings,
) -> list[Event]:
    """The events of the first rule a chaser breaks ([] if none, or it is finished). `model`: the last
    target model, to tell a foil ghost from a drifting drone."""
    if progress.finished:
        return []
    cid = progress.chaser_id
    entry = inputs.statuses.get(cid)
    if progress.command_errors >= s.max_command_errors:
        return progress.fail(now_s, f"drone error ({progress.last_error})")
    last_status_s = entry[1] if entry is not None else mission.started_s
    if now_s - last_status_s > s.t_outage_s:
        return progress.fail(now_s, "no drone status")
    down_since = inputs.link_down_since.get(cid)
    if down_since is not None and now_s - down_since > s.t_fail_s:
        return progress.fail(now_s, "drone link down")
    if entry is not None and entry[0].state_packets > 0 and entry[0].battery_pct < s.battery_min_pct:
        return progress.fail(now_s, f"battery low ({entry[0].battery_pct} %)")
    if progress.phase == "waiting":
        if entry is not None and entry[0].flying:
            return progress.enter("approaching", now_s, "airborne")
        if now_s - progress.phase_since_s > s.takeoff_timeout_s:
            return progress.fail(now_s, "takeoff timeout")
        return []
    if progress.phase not in AIRBORNE:
        return []
    grounded_s = inputs.grounded_since.get(cid)
    if grounded_s is not None and now_s - max(grounded_s, progress.phase_since_s) > s.t_fail_s:
        # A Tello lands itself (15 s without a command, a flat battery): nothing will fly it again.
        return progress.fail(now_s, "down on its own: the drone landed while it was guided")
    track = inputs.tracks.get(cid)
    last_good_s = max(track.received_s if track is not None else progress.phase_since_s, mission.started_s)
    # Frames that came without a good sample of it count against t_fail; a tracker that sends no frames at
    # all (restarting) against t_outage.
    frames_s = inputs.mocap_received_s if inputs.mocap_received_s is not None else last_good_s
    if frames_s - last_good_s > s.t_fail_s or now_s - last_good_s > s.t_outage_s:
        return progress.fail(now_s, "lost tracking")
    if track is not None and track.usable:
        idle = entry is not None and not entry[0].busy and progress.pending_id is None
        floor_z = surface_below_m(track.position, entry[0] if entry is not None else None)
        drifting = mission.drift[cid].observe(track.position, now_s, idle, track.received_s, floor_z)
        if drifting:
            return progress.fail(now_s, explain_drift(model, track.position, drifting))
    return []


def explain_drift(model: TargetModel | None, position: np.ndarray, reason: str) -> str:
    """Mocap and the drone disagree: a track pinned to the target's body is Motive reading the foil
    as the chaser (the paper's test 11), anything else the drone's IMU (tests 3 and 7)."""
    on_body = (
        model is not None
        and len(model.body_keepout) > 0
        and float(np.linalg.norm(model.body_keepout - position, axis=1).min()) <= GHOST_SURFACE_M
    )
    return "lost tracking: mocap pins it to the target body while it flies (a foil ghost)" if on_body else reason


__all__ = ["GHOST_SURFACE_M", "check_health", "explain_drift"]
