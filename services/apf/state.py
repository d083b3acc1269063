"""What guidance remembers between cycles: the newest inputs (`Inputs`) and the mission under way (`Mission`).

Plain data and the bookkeeping that keeps it current; the decisions made from it live in the steps
(target_input, field_step, guard_step, departures) and in `Guidance`, which owns one of each.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from schemas.frames import yaw_from_quaternion
from schemas.mission import MissionSummary
from schemas.tello import DroneStatus
from schemas.tracker import ChaserStates
from schemas.vision import TargetObservation
from services.apf.drift import DriftMonitor, DriftSettings
from services.apf.mission import ChaserProgress


@dataclass
class Track:
    position: np.ndarray
    velocity: np.ndarray
    usable: bool
    received_s: float
    yaw_rad: float = 0.0
    """Heading in the APF frame (integrate.yaw_from_quaternion) of the same sample."""


@dataclass
class Inputs:
    """The newest of every input, each with its receive time on the service's clock."""

    observations: dict[str, tuple[TargetObservation, float]] = field(default_factory=dict)
    """Per camera, its newest frame."""
    tracks: dict[str, Track] = field(default_factory=dict)
    """Per chaser, its last mocap sample (the last good pose, once a sample is not usable)."""
    target_centroid: tuple[np.ndarray, float] | None = None
    """The target's position as the tracker reports it (centroid.source tracker)."""
    statuses: dict[str, tuple[DroneStatus, float]] = field(default_factory=dict)
    link_down_since: dict[str, float] = field(default_factory=dict)
    grounded_since: dict[str, float] = field(default_factory=dict)
    """Per drone, since when its status says it is on the ground (not flying)."""
    mocap_received_s: float | None = None
    """When the newest mocap frame (ChaserStates, whatever it holds) arrived: a tracker that is down sends none."""
    late_observations: int = 0
    """Observations dropped for arriving after a newer capture of the same camera."""

    def observe(self, observation: TargetObservation, now_s: float, t_stale_s: float) -> None:
        """Keep each camera's newest frame: with two inferences at once a frame can finish, and arrive,
        after the next one. An older capture replaces a fresh one only once that is stale (the vision
        service restarted on a clock that began again)."""
        previous = self.observations.get(observation.camera_id)
        if previous is not None:
            kept, received_s = previous
            fresh = now_s - received_s <= t_stale_s
            if fresh and observation.capture_stamp_ns < kept.capture_stamp_ns:
                self.late_observations += 1
                return
        self.observations[observation.camera_id] = (observation, now_s)

    def track(self, states: ChaserStates, now_s: float) -> None:
        self.mocap_received_s = now_s
        for body in states.chasers:
            usable = body.tracking_valid and not body.stale
            previous = self.tracks.get(body.id)
            if not usable and previous is not None:
                # Keep the last good pose (an obstacle for t_stale), but never fly on it.
                previous.usable = False
                continue
            heading = yaw_from_quaternion(body.orientation_xyzw)
            self.tracks[body.id] = Track(np.array(body.position_m), np.array(body.velocity_mps), usable, now_s, heading)
        target = states.target
        if target is not None and target.tracking_valid and not target.stale:
            self.target_centroid = (np.array(target.position_m), now_s)

    def status(self, status: DroneStatus, now_s: float) -> None:
        self.statuses[status.drone_id] = (status, now_s)
        if status.link_up:
            self.link_down_since.pop(status.drone_id, None)
        else:
            self.link_down_since.setdefault(status.drone_id, now_s)
        if status.flying:
            self.grounded_since.pop(status.drone_id, None)
        else:
            self.grounded_since.setdefault(status.drone_id, now_s)

    def status_fresh(self, chaser_id: str, now_s: float, t_stale_s: float) -> bool:
        """Its drone's last status arrived within t_stale: a command now reaches a gateway that is up."""
        entry = self.statuses.get(chaser_id)
        return entry is not None and now_s - entry[1] <= t_stale_s

    def height_cm(self, chaser_id: str) -> float:
        """Its drone's own height above the floor (the Tello state's `h`) by its last status; NaN before a
        status that carried a state packet."""
        entry = self.statuses.get(chaser_id)
        if entry is None or entry[0].state_packets == 0:
            return float("nan")
        return float(entry[0].height_cm)

    def flying(self, chaser_id: str) -> bool:
        """Flying by its last status; a drone never heard from counts as flying (an obstacle)."""
        entry = self.statuses.get(chaser_id)
        return entry is None or entry[0].flying

    def heading(self, chaser_id: str) -> float:
        """A chaser's heading (APF yaw) from its last good mocap sample; 0 (along APF +x) before any."""
        track = self.tracks.get(chaser_id)
        return 0.0 if track is None else track.yaw_rad

    def fresh_tracks(self, now_s: float, t_stale_s: float) -> Iterator[tuple[str, Track]]:
        """Every chaser's track sampled within t_stale."""
        return ((cid, track) for cid, track in self.tracks.items() if now_s - track.received_s <= t_stale_s)


@dataclass(frozen=True)
class Snapshot:
    """The mission's chasers as one cycle sees them, in mission order (rows of every array)."""

    ids: list[str]
    positions: np.ndarray
    """(N, 3) APF; NaN where unknown (never tracked, or not for t_stale)."""
    velocities: np.ndarray
    obstacle: np.ndarray
    """(N,) a chaser counts as an obstacle at its last known position for t_stale, while it flies."""
    usable: np.ndarray
    """(N,) its last sample may be flown on."""

    @classmethod
    def take(cls, ids: list[str], inputs: Inputs, now_s: float, t_stale_s: float) -> Snapshot:
        n = len(ids)
        positions, velocities = np.full((n, 3), np.nan), np.zeros((n, 3))
        obstacle, usable = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        for k, cid in enumerate(ids):
            track = inputs.tracks.get(cid)
            if track is None or now_s - track.received_s > t_stale_s:
                continue
            positions[k], velocities[k] = track.position, track.velocity
            obstacle[k] = inputs.flying(cid)
            usable[k] = track.usable
        return cls(ids, positions, velocities, obstacle, usable)


@dataclass
class Mission:
    """One mission: a fresh one at each start, an idle one before the first."""

    mission_id: str = ""
    running: bool = False
    started_s: float = 0.0
    chasers: dict[str, ChaserProgress] = field(default_factory=dict)
    drift: dict[str, DriftMonitor] = field(default_factory=dict)
    cycle_count: int = 0
    frozen_by: str | None = None
    """The chaser whose docking freezes the others (the paper's freeze), or None."""
    occupied: dict[int, str] = field(default_factory=dict)
    """Port -> the chaser docked at it."""
    summary: MissionSummary | None = None

    @classmethod
    def begin(
        cls, mission_id: str, chaser_ids: list[str], now_s: float, cycle_s: float, drift: DriftSettings
    ) -> Mission:
        chasers = {c: ChaserProgress(chaser_id=c, dt_s=cycle_s, phase_since_s=now_s) for c in dict.fromkeys(chaser_ids)}
        monitors = {c: DriftMonitor(drift) for c in chasers}
        return cls(mission_id=mission_id, running=True, started_s=now_s, chasers=chasers, drift=monitors)

    def finish(self, now_s: float, reason: str) -> MissionSummary:
        self.running = False
        self.summary = MissionSummary(
            mission_id=self.mission_id,
            duration_s=max(0.0, now_s - self.started_s),
            chasers=[p.outcome(reason) for p in self.chasers.values()],
        )
        return self.summary


__all__ = ["Inputs", "Mission", "Snapshot", "Track"]
