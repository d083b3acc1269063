"""The guidance core: latest inputs -> one cycle of commands, events and a record. No network, no clock.

The service feeds it bus messages (`on_*`, with the receive time on its clock) and calls `cycle(now_s)`
every cycle_s; tests and the closed-loop simulation drive it the same way with plain numbers.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Literal

import msgspec
import numpy as np

from schemas.mission import ChaserGuidance, Event, Frozen, Hold, MissionSummary
from schemas.tello import GO_SPEED_MAX_CMPS, Action, CommandReply, DroneStatus, Go, Land, Takeoff
from schemas.tracker import ChaserStates
from schemas.vision import TargetObservation
from services.apf.drift import DriftMonitor, DriftSettings
from services.apf.field import Gains, field_acceleration, hill_acceleration
from services.apf.guard import (
    HOLD,
    NONE,
    RETREAT,
    SLIDE,
    GuardSettings,
    guard_commands,
    landing_move,
)
from services.apf.integrate import (
    CommandSettings,
    apf_move_m,
    displacement,
    go_axes_cm,
    go_commands,
    yaw_from_quaternion,
)
from services.apf.mission import (
    AIRBORNE,
    ChaserProgress,
    MissionSettings,
    assign_ports,
    check_orbit_exit,
    dock_progress,
    note_moved,
    note_stuck,
)
from services.apf.model import (
    CentroidFilter,
    CentroidSettings,
    ModelSettings,
    TargetModel,
    TargetModelError,
    build_target_model,
    estimate_body,
)

GHOST_SURFACE_M = 0.06
"""Closer than this to the measured body, a track is on its surface: where no drone's centre can be."""
_MAX_CAPTURE_LAG_S = 0.5
"""Move a track back by at most this to its frame's capture: beyond it the velocity says little."""
MAX_DEPARTURES = 3
"""Moves a docked chaser makes, at most, to where it may land."""
_UNKNOWN_HEIGHT_M = 1e3
"""A held landing spot of a chaser never tracked counts from this high (APF -z): above everyone."""

GuidanceMode = Literal["full", "paper"]


class GuidanceSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """Everything one mission's guidance core reads; the APF service assembles it from its config sections."""

    gains: Gains = Gains()
    model: ModelSettings = ModelSettings()
    command: CommandSettings = CommandSettings()
    mission: MissionSettings = MissionSettings()
    w: float = 0.0
    """Orbital rate for the Hill term (0 in the lab, which is not in orbit)."""
    w_dot: float = 0.0
    """Its rate of change."""
    centroid: CentroidSettings = CentroidSettings()
    guard: GuardSettings = GuardSettings()
    drift: DriftSettings = DriftSettings()
    guidance: GuidanceMode = "full"
    """`full`: MARVIN-Z. `paper`: the paper's algorithm alone, as a baseline: Eq. 1-3, the target model,
    the docking checker with its freeze, landing and the inspection orbit; the panel guard, the chaser
    filter, the drift monitor and the way out before landing are off whatever `guard`, `model` and
    `drift` say (applied here, once). Both turn each Go into the drone's body frame by its mocap
    heading: that is the Tello's command interface, not part of the algorithm."""

    def __post_init__(self) -> None:
        if self.guidance == "paper":
            # The one place `paper` overrides MARVIN-Z's additions; everything downstream reads the result.
            replace, force = msgspec.structs.replace, msgspec.structs.force_setattr
            force(self, "guard", replace(self.guard, enabled=False, clear_before_landing=False))
            force(self, "model", replace(self.model, chaser_exclusion_m=0.0))
            force(self, "drift", replace(self.drift, enabled=False))
        elif self.guidance != "full":
            raise ValueError(f"Expected guidance 'full' or 'paper', got {self.guidance!r} - at GuidanceSettings")

    @property
    def centroid_m(self) -> tuple[float, float, float]:
        """The configured centroid (`centroid.position_m`)."""
        return self.centroid.position_m

    def features(self) -> dict[str, bool]:
        """The effective switches of what MARVIN-Z adds to the paper (after `guidance`), for logs and health."""
        return {
            "panel_guard": self.guard.enabled,
            "clear_before_landing": self.guard.enabled and self.guard.clear_before_landing,
            "chaser_filter": self.model.chaser_exclusion_m > 0,
            "drift_check": self.drift.enabled,
            "heading_compensation": True,
        }


@dataclass(frozen=True)
class OutgoingCommand:
    drone_id: str
    command_id: int
    action: Action


@dataclass
class CycleOutput:
    commands: list[OutgoingCommand] = field(default_factory=list)
    events: list[Event] = field(default_factory=list)
    chasers: list[ChaserGuidance] = field(default_factory=list)
    model: TargetModel | None = None
    cycle: int = 0
    """1 for a mission's first guidance cycle; 0 for outputs that are not a cycle (start, abort)."""
    finished: bool = False


@dataclass
class Track:
    position: np.ndarray
    velocity: np.ndarray
    usable: bool
    received_s: float
    yaw_rad: float = 0.0
    """Heading in the APF frame (integrate.yaw_from_quaternion) of the same sample."""


def compute_commands(
    model: TargetModel,
    positions: np.ndarray,
    velocities: np.ndarray,
    active: np.ndarray,
    dt_s: np.ndarray,
    settings: GuidanceSettings,
    yaw_rad: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. 1-3 and integration for every chaser: (acceleration (N, 3), commands (N, 4) in each drone's
    body axes by its heading yaw_rad (N,) (None: all along APF +x), has_command (N,))."""
    accel = field_acceleration(positions, velocities, model.repulsive, model.attractive, settings.gains, active)
    if settings.w or settings.w_dot:
        accel += hill_acceleration(np.nan_to_num(positions), np.nan_to_num(velocities), settings.w, settings.w_dot)
        accel[~active] = 0.0
    commands, has_command = go_commands(displacement(velocities, accel, dt_s), dt_s, settings.command, yaw_rad)
    return accel, commands, has_command & active


class Guidance:
    """One mission at a time over the latest observations, tracks and drone statuses."""

    def __init__(self, settings: GuidanceSettings, next_command_id: Callable[[], int] | Iterator[int]) -> None:
        self.settings = settings
        self._next_id = next_command_id if callable(next_command_id) else next_command_id.__next__
        self.observations: dict[str, tuple[TargetObservation, float]] = {}
        self.tracks: dict[str, Track] = {}
        self.target_centroid: tuple[np.ndarray, float] | None = None
        self.centroid_filter = CentroidFilter(settings.centroid)
        """The vision estimate of the target's body (centroid.source vision), smoothed over frames."""
        self._centroid_frames: dict[str, int] = {}
        """Per camera, the capture stamp of the last frame fed to the centroid filter."""
        self.statuses: dict[str, tuple[DroneStatus, float]] = {}
        self.link_down_since: dict[str, float] = {}
        self.grounded_since: dict[str, float] = {}
        """Per drone, since when its status says it is on the ground (not flying)."""
        self.mission_id = ""
        self.running = False
        self.started_s = 0.0
        self.chasers: dict[str, ChaserProgress] = {}
        self.cycle_count = 0
        self.hold_reason = ""
        self.frozen_by: str | None = None
        self.occupied: dict[int, str] = {}
        self.last_model: TargetModel | None = None
        self.summary: MissionSummary | None = None
        self.guard_interventions = {SLIDE: 0, RETREAT: 0, HOLD: 0}
        """Panel guard verdicts over the service's life (slides, retreats, holds)."""
        self.drift: dict[str, DriftMonitor] = {}
        self.late_observations = 0
        """Observations dropped for arriving after a newer capture of the same camera."""
        self.last_issued_id = -1
        """The newest command id this guidance sent."""
        self.chaser_points = 0
        """Observed target points dropped for lying on a chaser (the camera sees the drones too), over
        the service's life, each frame counted once."""
        self._filtered: dict[str, int] = {}
        """Per camera, the capture stamp of the last frame whose dropped points were counted."""

    # ---- inputs -------------------------------------------------------------------------------

    def on_observation(self, observation: TargetObservation, now_s: float) -> None:
        """Keep each camera's newest frame: with two inferences at once a frame can finish, and arrive,
        after the next one. An older capture replaces a fresh one only once that is stale (the vision
        service restarted on a clock that began again)."""
        previous = self.observations.get(observation.camera_id)
        if previous is not None:
            kept, received_s = previous
            fresh = now_s - received_s <= self.settings.mission.t_stale_s
            if fresh and observation.capture_stamp_ns < kept.capture_stamp_ns:
                self.late_observations += 1
                return
        self.observations[observation.camera_id] = (observation, now_s)

    def on_chasers(self, states: ChaserStates, now_s: float) -> None:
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

    def on_status(self, status: DroneStatus, now_s: float) -> None:
        self.statuses[status.drone_id] = (status, now_s)
        if status.link_up:
            self.link_down_since.pop(status.drone_id, None)
        else:
            self.link_down_since.setdefault(status.drone_id, now_s)
        if status.flying:
            self.grounded_since.pop(status.drone_id, None)
        else:
            self.grounded_since.setdefault(status.drone_id, now_s)
        progress = self.chasers.get(status.drone_id)
        pending = None if progress is None else progress.pending_id
        done = pending is not None and pending <= status.last_command_id <= self.last_issued_id
        if progress is not None and done and not status.busy:
            progress.pending_id = None

    def on_reply(self, reply: CommandReply, now_s: float) -> list[Event]:
        progress = self.chasers.get(reply.drone_id)
        if progress is None:
            return []
        # A reply to the pending command or a later one ends the wait; one to an id never issued does not.
        if progress.pending_id is not None and progress.pending_id <= reply.command_id <= self.last_issued_id:
            progress.pending_id = None
        monitor = self.drift.get(reply.drone_id)
        if monitor is not None:
            monitor.confirmed(reply.command_id, reply.outcome == "ok", now_s)
        if reply.outcome == "ok":
            progress.command_errors = 0
        elif reply.outcome in ("error", "timeout"):
            progress.command_errors += 1
            progress.last_error = f"{reply.outcome}: {reply.detail}".strip()
        return []

    # ---- mission control ----------------------------------------------------------------------

    def start(self, mission_id: str, chaser_ids: list[str], now_s: float) -> CycleOutput:
        """Reset and take off every chaser; guidance cycles follow once their status shows flying."""
        cycle_s = self.settings.mission.cycle_s
        self.mission_id, self.running, self.started_s = mission_id, True, now_s
        self.chasers = {
            c: ChaserProgress(chaser_id=c, dt_s=cycle_s, phase_since_s=now_s) for c in dict.fromkeys(chaser_ids)
        }
        self.drift = {c: DriftMonitor(self.settings.drift) for c in self.chasers}
        self.cycle_count, self.hold_reason, self.frozen_by = 0, "", None
        self.occupied, self.summary, self.last_model = {}, None, None
        self.centroid_filter.reset()
        self._centroid_frames = {}
        out = CycleOutput(commands=[self._send(p, Takeoff(), now_s) for p in self.chasers.values()])
        if not self.chasers:
            out.events.append(self._finish(now_s, "no chasers"))
            out.finished = True
        return out

    def abort(self, now_s: float, reason: str = "aborted") -> CycleOutput:
        """Land everything and close the mission with a summary."""
        out = CycleOutput()
        if not self.running:
            return out
        for progress in self.chasers.values():
            out.commands.append(self._send(progress, Land(), now_s))
            progress.landing_sent = True
        out.events.append(self._finish(now_s, reason))
        out.finished = True
        return out

    def _send(self, progress: ChaserProgress, action: Action, now_s: float) -> OutgoingCommand:
        command = OutgoingCommand(progress.chaser_id, int(self._next_id()), action)
        self.last_issued_id = command.command_id
        if isinstance(action, Go | Takeoff):
            progress.pending_id, progress.pending_since_s = command.command_id, now_s
        if isinstance(action, Go):
            # Every Go is built with the same heading (`_heading`): this is the APF move it asks for.
            move = apf_move_m(self._heading(progress.chaser_id), [action.x_cm, action.y_cm, action.z_cm])
            self.drift[progress.chaser_id].sent(command.command_id, move)
        return command

    def _heading(self, chaser_id: str) -> float:
        """A chaser's heading (APF yaw) from its last good mocap sample; 0 (along APF +x) before any."""
        track = self.tracks.get(chaser_id)
        return 0.0 if track is None else track.yaw_rad

    def _finish(self, now_s: float, reason: str) -> MissionSummary:
        self.running = False
        self.summary = MissionSummary(
            mission_id=self.mission_id,
            duration_s=max(0.0, now_s - self.started_s),
            chasers=[p.outcome(reason) for p in self.chasers.values()],
        )
        return self.summary

    # ---- the cycle ----------------------------------------------------------------------------

    def cycle(self, now_s: float) -> CycleOutput:
        if not self.running:
            return CycleOutput(cycle=self.cycle_count)
        self.cycle_count += 1
        out = CycleOutput(cycle=self.cycle_count)
        for progress in self.chasers.values():
            out.events += self._check_health(progress, now_s)
            if progress.phase == "failed" and not progress.landing_sent:
                out.commands.append(self._send(progress, Land(), now_s))
                progress.landing_sent = True
        model = self._model(now_s, out)
        out.model = model
        if model is not None:
            self._guide(model, now_s, out)
        self._depart(model or self.last_model, now_s, out)
        self._record_separation(now_s)
        if all(p.finished and not self._departing(p) for p in self.chasers.values()):
            self._end(now_s, out, "")
        elif now_s - self.started_s >= self.settings.mission.mission_timeout_s:
            self._end(now_s, out, "mission timeout")
        return out

    def _end(self, now_s: float, out: CycleOutput, reason: str) -> None:
        if self.settings.mission.land_at_end:
            for progress in self.chasers.values():
                if not progress.landing_sent and self._flying(progress.chaser_id):
                    out.commands.append(self._send(progress, Land(), now_s))
                    progress.landing_sent = True
        out.events.append(self._finish(now_s, reason))
        out.finished = True

    def _flying(self, chaser_id: str) -> bool:
        entry = self.statuses.get(chaser_id)
        return entry is None or entry[0].flying

    def _check_health(self, progress: ChaserProgress, now_s: float) -> list[Event]:
        """Failure rules (drone errors, link, battery, takeoff, tracking) and waiting -> approaching."""
        if progress.finished:
            return []
        s = self.settings.mission
        cid = progress.chaser_id
        entry = self.statuses.get(cid)
        if progress.command_errors >= s.max_command_errors:
            return progress.fail(now_s, f"drone error ({progress.last_error})")
        last_status_s = entry[1] if entry is not None else self.started_s
        if now_s - last_status_s > s.t_fail_s:
            return progress.fail(now_s, "no drone status")
        down_since = self.link_down_since.get(cid)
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
        grounded_s = self.grounded_since.get(cid)
        if (
            progress.phase in AIRBORNE
            and grounded_s is not None
            and now_s - max(grounded_s, progress.phase_since_s) > s.t_fail_s
        ):
            # A Tello lands itself (15 s without a command, a flat battery): nothing will fly it again.
            return progress.fail(now_s, "down on its own: the drone landed while it was guided")
        track = self.tracks.get(cid)
        last_good_s = track.received_s if track is not None else progress.phase_since_s
        if progress.phase in AIRBORNE and now_s - max(last_good_s, self.started_s) > s.t_fail_s:
            return progress.fail(now_s, "lost tracking")
        if progress.phase in AIRBORNE and track is not None and track.usable:
            idle = entry is not None and not entry[0].busy and progress.pending_id is None
            drifting = self.drift[cid].observe(track.position, now_s, idle, track.received_s)
            if drifting:
                return progress.fail(now_s, self._explain_drift(track.position, drifting))
        return []

    def _explain_drift(self, position: np.ndarray, reason: str) -> str:
        """Mocap and the drone disagree: a track pinned to the target's body is Motive reading the foil
        as the chaser (the paper's test 11), anything else the drone's IMU (tests 3 and 7)."""
        model = self.last_model
        on_body = (
            model is not None
            and len(model.body_keepout) > 0
            and float(np.linalg.norm(model.body_keepout - position, axis=1).min()) <= GHOST_SURFACE_M
        )
        return "lost tracking: mocap pins it to the target body while it flies (a foil ghost)" if on_body else reason

    def _model(self, now_s: float, out: CycleOutput) -> TargetModel | None:
        """This cycle's target model, or None with a Hold event when the inputs cannot make one."""
        t_stale = self.settings.mission.t_stale_s
        fresh = [(obs, received_s) for obs, received_s in self.observations.values() if now_s - received_s <= t_stale]
        centroid, half = self._centroid([obs for obs, _ in fresh], now_s)
        model, reason = None, ""
        if not fresh:
            reason = f"no target observation for more than {t_stale} s"
        elif centroid is None:
            # No guess to fly towards: the field waits for the body to be seen.
            reason = "no target body seen yet to estimate its centroid from"
        else:
            chasers = [self._chasers_at_capture(obs, received_s, now_s) for obs, received_s in fresh]
            try:
                model = build_target_model([obs for obs, _ in fresh], centroid, self.settings.model, chasers, half)
            except TargetModelError as exc:
                reason = str(exc)
            else:
                # Each frame once: a frame stays the newest for several cycles and is filtered each time.
                for (obs, _), dropped in zip(fresh, model.chaser_points, strict=True):
                    if self._filtered.get(obs.camera_id) != obs.capture_stamp_ns:
                        self._filtered[obs.camera_id] = obs.capture_stamp_ns
                        self.chaser_points += dropped
        if reason and not self.hold_reason:
            out.events.append(Hold(reason=reason[:1024], held=True))
        elif not reason and self.hold_reason:
            out.events.append(Hold(reason="target model rebuilt", held=False))
        self.hold_reason = reason
        if model is not None:
            self.last_model = model
        return model

    def _centroid(
        self, fresh: list[TargetObservation], now_s: float
    ) -> tuple[np.ndarray | tuple[float, float, float] | None, np.ndarray | None]:
        """This cycle's target centroid and body half extents (None: measured from the points) by
        centroid.source; vision: (None, None) until a body has been seen. Each frame feeds the filter once:
        a frame stays the newest for several cycles and counted again it would outweigh the others."""
        source = self.settings.centroid.source
        if source == "fixed":
            return self.settings.centroid_m, None
        if source == "tracker":
            tracked = self.target_centroid
            if tracked is not None and now_s - tracked[1] <= self.settings.mission.t_stale_s:
                return tracked[0], None
            return self.settings.centroid_m, None
        body = self.centroid_filter
        if any(self._centroid_frames.get(obs.camera_id) != obs.capture_stamp_ns for obs in fresh):
            for obs in fresh:
                self._centroid_frames[obs.camera_id] = obs.capture_stamp_ns
            prior = self.settings.centroid_m if body.centroid is None else body.centroid
            estimate = estimate_body(
                fresh,
                body.half_extents_m,
                self.settings.centroid.camera_positions_m,
                prior,
                self.settings.model.min_confidence,
            )
            if estimate is not None:
                body.update(estimate, now_s)
        if body.centroid is None:
            return None, None
        return body.centroid.copy(), body.half_extents_m.copy()

    def _chasers_at_capture(self, observation: TargetObservation, received_s: float, now_s: float) -> np.ndarray:
        """(K, 3) where every recently tracked chaser was when the frame was captured: each track moved
        back by its velocity over the time from the capture (the frame's age on arrival, reported by
        vision as its latency) to the track's sample; both read on this clock but the latency."""
        captured_s = received_s - observation.latency_ns / 1e9
        rows = [
            track.position - track.velocity * min(max(track.received_s - captured_s, 0.0), _MAX_CAPTURE_LAG_S)
            for track in self.tracks.values()
            if now_s - track.received_s <= self.settings.mission.t_stale_s
        ]
        return np.array(rows).reshape(-1, 3)

    def _snapshot(self, now_s: float) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """ids, positions (NaN where unknown), velocities, obstacle mask, usable (may be flown on) mask."""
        ids = list(self.chasers)
        n = len(ids)
        positions, velocities = np.full((n, 3), np.nan), np.zeros((n, 3))
        obstacle, usable = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        t_stale = self.settings.mission.t_stale_s
        for k, cid in enumerate(ids):
            track = self.tracks.get(cid)
            if track is None or now_s - track.received_s > t_stale:
                continue
            positions[k], velocities[k] = track.position, track.velocity
            # A chaser counts as an obstacle at its last known position for t_stale, while it flies.
            obstacle[k] = self._flying(cid)
            usable[k] = track.usable
        return ids, positions, velocities, obstacle, usable

    def _record_separation(self, now_s: float) -> None:
        ids, positions, _, obstacle, _ = self._snapshot(now_s)
        idx = np.flatnonzero(obstacle)
        if len(idx) < 2:
            return
        p = positions[idx]
        distance = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
        np.fill_diagonal(distance, np.inf)
        for k, nearest in zip(idx, distance.min(axis=1), strict=True):
            progress = self.chasers[ids[k]]
            progress.min_separation_m = min(progress.min_separation_m, float(nearest))

    def _free_ports(self, model: TargetModel, positions: dict[str, np.ndarray]) -> list[bool]:
        """Lab mode: a docked chaser's port is free again once it has left it; orbit mode: never."""
        r_dock = self.settings.mission.r_dock_m
        if self.settings.mission.mode == "lab":
            for port, occupant in list(self.occupied.items()):
                where = positions.get(occupant)
                if where is None or not self._flying(occupant) or np.linalg.norm(where - model.ports[port]) > r_dock:
                    del self.occupied[port]
        return [port not in self.occupied for port in range(len(model.ports))]

    def _dock(
        self,
        model: TargetModel,
        ids: list[str],
        positions: np.ndarray,
        usable: np.ndarray,
        now_s: float,
        out: CycleOutput,
    ) -> None:
        s = self.settings.mission
        known = {cid: positions[k] for k, cid in enumerate(ids) if np.isfinite(positions[k]).all()}
        free = self._free_ports(model, known)
        candidates = {
            cid: positions[k]
            for k, cid in enumerate(ids)
            if usable[k] and not self.chasers[cid].finished and self.chasers[cid].phase in AIRBORNE
        }
        claims = assign_ports(candidates, model.ports, free, s.r_dock_m)
        for cid in candidates:
            progress = self.chasers[cid]
            out.events += dock_progress(progress, claims.get(cid), now_s, self.started_s, s)
            if progress.phase == "docked":
                self.occupied[progress.docked_port or 0] = cid
        if s.mode == "orbit" and len(model.ports) and len(self.occupied) >= len(model.ports):
            for progress in self.chasers.values():
                if not progress.finished and progress.phase in AIRBORNE:
                    out.events += progress.enter("inspection_orbit", now_s, "every docking port is taken")
                    progress.settled = True
        docking = [cid for cid in ids if self.chasers[cid].phase == "docking"]
        by = docking[0] if docking else None
        if by != self.frozen_by:
            held = [c for c in ids if c != by and not self.chasers[c].finished] if by else []
            out.events.append(Frozen(by=by or self.frozen_by or "none", chaser_ids=held))
            self.frozen_by = by

    def _departing(self, progress: ChaserProgress) -> bool:
        """Lab mode: docked, and not yet told to land (it may be flying out of the target's way)."""
        return self.settings.mission.mode == "lab" and progress.phase == "docked" and not progress.landing_sent

    def _depart(self, model: TargetModel | None, now_s: float, out: CycleOutput) -> None:
        """Land each docked chaser: straight down where that column is clear (guard.landing_move),
        else after at most MAX_DEPARTURES moves to where it is. One that finds no clear way, or never
        stops to take it, within the pending timeout lands where it is: hovering for ever is no option."""
        guard = self.settings.guard
        timeout_s = self.settings.mission.pending_timeout_s
        for progress in self.chasers.values():
            if not self._departing(progress):
                continue
            cid = progress.chaser_id
            track = self.tracks.get(cid)
            # The last good fix (received_s is only moved by usable samples) is t_stale old, or none.
            lost = track is None or now_s - track.received_s > self.settings.mission.t_stale_s
            position = None if lost or track is None else track.position
            plan: np.ndarray | str | None = None
            guarded = guard.enabled and guard.clear_before_landing and model is not None
            if guarded and position is not None and track is not None and not track.usable:
                # One invalid frame: wait for a fix while the last good one still makes it an obstacle.
                plan = "wait"
            elif guarded and position is not None:
                flying, columns = self._others_for_landing(cid, now_s)
                keepout, clearance = self._keepout(model)
                plan = landing_move(
                    position,
                    model.centroid,
                    keepout,
                    clearance,
                    flying,
                    guard.landing_separation_m,
                    columns,
                    yaw_rad=self._heading(cid),
                )
            idle = self._idle(progress, now_s)
            if isinstance(plan, np.ndarray) and position is not None and progress.departures < MAX_DEPARTURES and idle:
                x, y, z = go_axes_cm(self._heading(cid), plan)
                go = Go(x_cm=x, y_cm=y, z_cm=z, speed_cmps=GO_SPEED_MAX_CMPS)
                out.commands.append(self._send(progress, go, now_s))
                progress.departures += 1
                end = position + plan
                progress.landing_spot = (float(end[0]), float(end[1]))
                continue
            since_s = progress.pending_since_s if progress.departures else progress.phase_since_s
            # Clear below, or out of moves (a drone that does not get there): land once it has stopped.
            done_moving = plan is None or (isinstance(plan, np.ndarray) and progress.departures >= MAX_DEPARTURES)
            clear_here = done_moving and (idle or not progress.departures)
            # No good fix for t_stale: nobody can steer round it, and it cannot steer: down at once.
            if clear_here or lost or now_s - since_s >= timeout_s:
                out.commands.append(self._send(progress, Land(), now_s))
                progress.landing_sent = True
                if track is not None:
                    progress.landing_spot = (float(track.position[0]), float(track.position[1]))

    def _keepout(self, model: TargetModel) -> tuple[np.ndarray, np.ndarray]:
        """The guard's keep-out points (panels and fragile parts, then the body) and each one's clearance."""
        guard = self.settings.guard
        keepout = np.concatenate([model.keepout, model.body_keepout])
        clearance = np.concatenate(
            [np.full(len(model.keepout), guard.clearance_m), np.full(len(model.body_keepout), guard.body_clearance_m)]
        )
        return keepout, clearance

    def _others_for_landing(self, chaser_id: str, now_s: float) -> tuple[np.ndarray, np.ndarray]:
        """The last fresh positions of the other chasers: (in the air and not told to land (K, 3), told
        to land or on the ground (L, 3): each holds the column below it)."""
        t_stale = self.settings.mission.t_stale_s
        flying: list[np.ndarray] = []
        columns: list[np.ndarray] = []
        for cid, track in self.tracks.items():
            if cid == chaser_id or now_s - track.received_s > t_stale:
                continue
            progress = self.chasers.get(cid)
            landing = not self._flying(cid) or (progress is not None and progress.landing_sent)
            (columns if landing else flying).append(track.position)
        for cid, progress in self.chasers.items():
            if cid == chaser_id or progress.landing_spot is None:
                continue
            # Where it comes down, decided this cycle or before, held whether or not the mocap sees it
            # now; at its last known height, or through every height where none is known.
            track = self.tracks.get(cid)
            height = track.position[2] if track is not None else -_UNKNOWN_HEIGHT_M
            columns.append(np.array([*progress.landing_spot, height]))
        return np.array(flying).reshape(-1, 3), np.array(columns).reshape(-1, 3)

    def _commandable(self, progress: ChaserProgress, now_s: float) -> bool:
        if progress.finished or progress.phase not in ("approaching", "inspection_orbit") or self.frozen_by:
            return False
        return self._idle(progress, now_s)

    def _guardable(self, progress: ChaserProgress, now_s: float) -> bool:
        """The guard may move a chaser even while it is frozen; never one that is done or landing."""
        if progress.finished or progress.landing_sent or progress.phase not in AIRBORNE:
            return False
        return self._idle(progress, now_s)

    def _idle(self, progress: ChaserProgress, now_s: float) -> bool:
        entry = self.statuses.get(progress.chaser_id)
        if entry is None or not entry[0].flying or entry[0].busy:
            return False
        waited_s = now_s - progress.pending_since_s
        return progress.pending_id is None or waited_s >= self.settings.mission.pending_timeout_s

    def _guide(self, model: TargetModel, now_s: float, out: CycleOutput) -> None:
        ids, positions, velocities, obstacle, usable = self._snapshot(now_s)
        for k, cid in enumerate(ids):
            if usable[k]:
                self.chasers[cid].path.append((float(positions[k, 0]), float(positions[k, 1]), float(positions[k, 2])))
                out.events += check_orbit_exit(self.chasers[cid], positions[k], now_s, self.settings.mission)
        self._dock(model, ids, positions, usable, now_s, out)
        dt = np.array([self.chasers[cid].dt_s for cid in ids])
        yaw = np.array([self._heading(cid) for cid in ids])
        accel, commands, has_command = compute_commands(model, positions, velocities, obstacle, dt, self.settings, yaw)
        commandable = np.array(
            [bool(usable[k]) and self._commandable(self.chasers[c], now_s) for k, c in enumerate(ids)]
        )
        planned = np.where((commandable & has_command)[:, None], apf_move_m(yaw, commands[:, :3]), 0.0)
        guard = self.settings.guard
        keepout, clearance = self._keepout(model)
        # Near the target the port is the goal: a diverted chaser slides round the body towards it.
        goals = positions + planned
        if len(model.ports):
            finite = np.isfinite(positions).all(axis=1)
            nearest = np.linalg.norm(positions[finite, None, :] - model.ports[None, :, :], axis=2).argmin(axis=1)
            goals[finite] = model.ports[nearest]
        verdict, instead = guard_commands(positions, planned, keepout, guard, clearance, goals, yaw)
        for k, cid in enumerate(ids):
            progress = self.chasers[cid]
            sent: tuple[int, int, int, int] | None = None
            guarded = verdict[k] != NONE and usable[k] and (commandable[k] or self._guardable(progress, now_s))
            if guarded:
                self.guard_interventions[int(verdict[k])] += 1
                if verdict[k] != HOLD:
                    x, y, z = go_axes_cm(yaw[k], instead[k])
                    go = Go(x_cm=x, y_cm=y, z_cm=z, speed_cmps=GO_SPEED_MAX_CMPS)
                    out.commands.append(self._send(progress, go, now_s))
                    progress.last_go, sent = (x, y, z), (x, y, z, GO_SPEED_MAX_CMPS)
                # Diverted, turned back or held by the guard: not the field's progress. A chaser that
                # slides round a panel soon moves far enough to leave the inspection orbit this starts;
                # one the guard keeps stopping ends there, as the paper's stuck chasers do.
                out.events += note_stuck(progress, positions[k], now_s, self.settings.mission)
            elif commandable[k]:
                if has_command[k]:
                    x, y, z, speed = (int(v) for v in commands[k])
                    out.commands.append(self._send(progress, Go(x_cm=x, y_cm=y, z_cm=z, speed_cmps=speed), now_s))
                    reversal = progress.last_go == (-x, -y, -z)
                    progress.last_go, sent = (x, y, z), (x, y, z, speed)
                    if reversal and self.settings.mission.reversal_is_stuck:
                        out.events += note_stuck(progress, positions[k], now_s, self.settings.mission)
                    else:
                        note_moved(progress)
                else:
                    out.events += note_stuck(progress, positions[k], now_s, self.settings.mission)
            if np.isfinite(positions[k]).all():
                frozen = self.frozen_by is not None and cid != self.frozen_by and not progress.finished
                out.chasers.append(
                    ChaserGuidance(
                        chaser_id=cid,
                        phase="frozen" if frozen else progress.phase,
                        position_m=tuple(positions[k].tolist()),
                        acceleration_mps2=tuple(accel[k].tolist()),
                        dt_s=progress.dt_s,
                        command=sent,
                    )
                )


__all__ = [
    "CycleOutput",
    "Guidance",
    "GuidanceMode",
    "GuidanceSettings",
    "OutgoingCommand",
    "Track",
    "compute_commands",
]
