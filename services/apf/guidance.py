"""The guidance core: latest inputs -> one cycle of commands, events and a record. No network, no clock.

The service feeds it bus messages (`on_*`, with the receive time on its clock) and calls `cycle(now_s)`
every cycle_s; tests and the closed-loop simulation drive it the same way with plain numbers.

A cycle, in order: each chaser's failure rules (health); this cycle's target model from the cameras
(target_input); the docking checker (docking); the paper's field move for each chaser (field_step) under
MARVIN-Z's panel guard (guard_step); docked chasers on their way down (departures). What is remembered
between cycles is in state: the newest inputs and the mission under way.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np

from schemas.mission import ChaserGuidance, Docked, Event, MissionSummary
from schemas.tello import Action, CommandReply, DroneStatus, Go, Land, Stop, Takeoff
from schemas.tracker import ChaserStates
from schemas.vision import TargetObservation
from services.apf.centroid import CentroidFilter
from services.apf.departures import (
    AwaitFix,
    ClearBelow,
    LandingPlan,
    landing_move,
    next_step,
    others_for_landing,
    take_step,
)
from services.apf.docking import dock
from services.apf.field_step import FieldPlan, compute_commands, field_move, plan_field
from services.apf.final_approach import plan_leg
from services.apf.guard import HOLD, NONE, RETREAT, SLIDE
from services.apf.guard_step import guard_move, keepout_of, plan_guard
from services.apf.health import check_health
from services.apf.integrate import above_floor, apf_move_m
from services.apf.mission import AIRBORNE, ChaserProgress, check_orbit_exit
from services.apf.model import TargetModel
from services.apf.motion import MotionEstimate
from services.apf.ports import PortPlanner
from services.apf.settings import GuidanceSettings
from services.apf.state import Inputs, Mission, Snapshot, Track
from services.apf.target_input import TargetInput

FLOWN_SHARE = 0.5
"""A timed-out Go counts as flown when the mocap shows the drone moved along it by at least this share of
the move since it was sent. A Go is 20 cm at least and the mocap's noise a few mm. A drone that did not fly
the Go moved along it only by what its hover drift gave it in those few seconds, a few cm in the lab world."""
HELD_KEEPALIVE_S = 10.0
"""An airborne chaser guidance has sent nothing for this long (held by the freeze, stuck in an inspection
orbit) gets a `stop`: hover where it is, which is what holding it asks. A Tello lands itself 15 s after
the last command it heard. The gateway's own keep-alive is held back while a timed-out move is in
quarantine (the drone's state never reads at rest), but a `stop` is sent at once. 10 s after the last
command leaves 5 s for a lost `stop` to be sent again (1 s command timeout) before the drone comes down."""
MOVES_KEPT = 4
"""Gos remembered per chaser for that check: the gateway flies one at a time and answers each before the
next leaves, so a reply is to one of the last few."""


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


def _above_floor(go: Go | None, height_cm: float) -> Go | None:
    """One Go under integrate.above_floor (None: nothing left of it)."""
    if go is None:
        return None
    command = np.array([[go.x_cm, go.y_cm, go.z_cm, go.speed_cmps]])
    kept, moving = above_floor(command, np.array([True]), np.array([height_cm]))
    return (
        Go(x_cm=int(kept[0, 0]), y_cm=int(kept[0, 1]), z_cm=int(kept[0, 2]), speed_cmps=go.speed_cmps)
        if moving[0]
        else None
    )


class Guidance:
    """One mission at a time over the latest observations, tracks and drone statuses."""

    def __init__(self, settings: GuidanceSettings, next_command_id: Callable[[], int] | Iterator[int]) -> None:
        self.settings = settings
        self._next_id = next_command_id if callable(next_command_id) else next_command_id.__next__
        self._inputs = Inputs()
        self._target = TargetInput(settings.centroid, settings.motion, settings.fusion)
        self._ports = PortPlanner()
        self._mission = Mission()
        self._guard_interventions = {SLIDE: 0, RETREAT: 0, HOLD: 0}
        self._last_issued_id = -1
        self._moves: dict[str, dict[int, tuple[np.ndarray, np.ndarray]]] = {}
        """Per chaser, its newest Gos: command id -> (its mocap position when sent, the APF move asked for)."""
        self._timeouts_flown = 0
        self._last_sent_s: dict[str, float] = {}
        """Per chaser, when guidance last sent it a command (the Tello's auto-land counts from the last one)."""
        self._keepalives = 0
        self._halted_at_dock = 0

    # ---- read by the service, its health report and tests ------------------------------------

    @property
    def running(self) -> bool:
        return self._mission.running

    @property
    def mission_id(self) -> str:
        return self._mission.mission_id

    @property
    def summary(self) -> MissionSummary | None:
        """The last mission's summary, once it has finished."""
        return self._mission.summary

    @property
    def chasers(self) -> dict[str, ChaserProgress]:
        return self._mission.chasers

    @property
    def frozen_by(self) -> str | None:
        return self._mission.frozen_by

    @property
    def occupied(self) -> dict[int, str]:
        """Port -> the chaser docked at it."""
        return self._mission.occupied

    @property
    def observations(self) -> dict[str, tuple[TargetObservation, float]]:
        """Per camera, its newest frame and when it arrived."""
        return self._inputs.observations

    @property
    def tracks(self) -> dict[str, Track]:
        return self._inputs.tracks

    @property
    def statuses(self) -> dict[str, tuple[DroneStatus, float]]:
        return self._inputs.statuses

    @property
    def late_observations(self) -> int:
        """Observations dropped for arriving after a newer capture of the same camera."""
        return self._inputs.late_observations

    @property
    def last_model(self) -> TargetModel | None:
        return self._target.last_model

    @property
    def motion(self) -> MotionEstimate | None:
        """The target's motion estimate (valid or not), None before the first."""
        return self._target.motion.estimate

    def motion_capture_time(self, now_s: float) -> float | None:
        """The cameras' clock at `now_s`, as the motion estimate maps it."""
        return self._target.motion.capture_time_at(now_s)

    @property
    def port_planner(self) -> PortPlanner:
        return self._ports

    @property
    def centroid_filter(self) -> CentroidFilter:
        """The vision estimate of the target's body (centroid.source vision), smoothed over frames."""
        return self._target.centroid_filter

    @property
    def chaser_points(self) -> int:
        """Observed target points dropped for lying on a chaser, over the service's life."""
        return self._target.chaser_points

    @property
    def guard_interventions(self) -> dict[int, int]:
        """Panel guard verdicts over the service's life (slides, retreats, holds)."""
        return self._guard_interventions

    @property
    def timeouts_flown(self) -> int:
        """Timed-out Gos the mocap showed flown (a lost `ok`), not counted as drone errors, over the service's life."""
        return self._timeouts_flown

    @property
    def keepalives(self) -> int:
        """`stop`s sent to chasers guidance held for HELD_KEEPALIVE_S, over the service's life."""
        return self._keepalives

    @property
    def halted_at_dock(self) -> int:
        """`stop`s sent to chasers that docked mid-move, over the service's life."""
        return self._halted_at_dock

    @property
    def last_issued_id(self) -> int:
        """The newest command id this guidance sent."""
        return self._last_issued_id

    # ---- inputs -------------------------------------------------------------------------------

    def on_observation(self, observation: TargetObservation, now_s: float) -> None:
        self._inputs.observe(observation, now_s, self.settings.mission.t_stale_s)
        self._target.observe(observation, now_s, self._inputs)

    def on_chasers(self, states: ChaserStates, now_s: float) -> None:
        self._inputs.track(states, now_s)

    def on_status(self, status: DroneStatus, now_s: float) -> None:
        previous = self._inputs.statuses.get(status.drone_id)
        self._inputs.status(status, now_s)
        progress = self._mission.chasers.get(status.drone_id)
        if progress is not None and previous is not None and status.last_command_id < previous[0].last_command_id:
            # A restarted gateway: the command it was carrying will never be answered, and may or may not
            # have been flown, so it no longer blocks the next one and the drift reckoning starts again.
            self._forget_pending(progress, now_s)
        pending = None if progress is None else progress.pending_id
        done = pending is not None and pending <= status.last_command_id <= self._last_issued_id
        if progress is not None and done and not status.busy:
            progress.pending_id = None

    def _forget_pending(self, progress: ChaserProgress, now_s: float) -> None:
        if progress.pending_id is not None:
            self._mission.drift[progress.chaser_id].confirmed(progress.pending_id, False, now_s)
        progress.pending_id = None

    def on_reply(self, reply: CommandReply, now_s: float) -> list[Event]:
        progress = self._mission.chasers.get(reply.drone_id)
        if progress is None:
            return []
        # A reply to the pending command or a later one ends the wait; one to an id never issued does not.
        if progress.pending_id is not None and progress.pending_id <= reply.command_id <= self._last_issued_id:
            progress.pending_id = None
        flown = reply.outcome == "ok" or (reply.outcome == "timeout" and self._flown(reply, now_s))
        if flown and reply.outcome == "timeout":
            self._timeouts_flown += 1
        monitor = self._mission.drift.get(reply.drone_id)
        if monitor is not None:
            monitor.confirmed(reply.command_id, flown, now_s)
        if flown:
            progress.command_errors = 0
        elif reply.outcome in ("error", "timeout"):
            progress.command_errors += 1
            progress.last_error = f"{reply.outcome}: {reply.detail}".strip()
        return []

    def _flown(self, reply: CommandReply, now_s: float) -> bool:
        """The mocap shows this Go flown: the drone moved along it by FLOWN_SHARE of it since it was sent.
        False without a fresh fix, for any other command, or for a Go sent without a fix."""
        move = self._moves.get(reply.drone_id, {}).pop(reply.command_id, None)
        track = self._inputs.tracks.get(reply.drone_id)
        if move is None or track is None or not track.usable:
            return False
        if now_s - track.received_s > self.settings.mission.t_stale_s:
            return False
        sent_from, asked = move
        length = float(np.linalg.norm(asked))
        along = float(np.dot(track.position - sent_from, asked)) / length if length > 0 else 0.0
        return along >= FLOWN_SHARE * length

    # ---- mission control ----------------------------------------------------------------------

    def start(self, mission_id: str, chaser_ids: list[str], now_s: float) -> CycleOutput:
        """Reset and take off every chaser; guidance cycles follow once their status shows flying."""
        s = self.settings
        self._mission = Mission.begin(mission_id, chaser_ids, now_s, s.mission.cycle_s, s.drift)
        self._moves, self._last_sent_s = {}, {}
        self._target.reset()
        self._ports.reset()
        out = CycleOutput(commands=[self._send(p, Takeoff(), now_s) for p in self._mission.chasers.values()])
        if not self._mission.chasers:
            out.events.append(self._mission.finish(now_s, "no chasers"))
            out.finished = True
        return out

    def resume(self, mission: Mission, last_issued_id: int) -> None:
        """Carry on with a mission a previous run of the service checkpointed (checkpoint.restore): no
        takeoff, the next cycle guides it from the inputs that arrive from now on."""
        self._mission = mission
        self._target.reset()
        self._last_issued_id = max(self._last_issued_id, last_issued_id)

    @property
    def mission(self) -> Mission:
        """The mission under way (or the last one), for a checkpoint."""
        return self._mission

    def abort(self, now_s: float, reason: str = "aborted") -> CycleOutput:
        """Land everything and close the mission with a summary."""
        out = CycleOutput()
        if not self._mission.running:
            return out
        for progress in self._mission.chasers.values():
            self._land(progress, now_s, out)
        out.events.append(self._mission.finish(now_s, reason))
        out.finished = True
        return out

    def _send(self, progress: ChaserProgress, action: Action, now_s: float) -> OutgoingCommand:
        command = OutgoingCommand(progress.chaser_id, int(self._next_id()), action)
        self._last_issued_id = command.command_id
        self._last_sent_s[progress.chaser_id] = now_s
        if isinstance(action, Go | Takeoff):
            progress.pending_id, progress.pending_since_s = command.command_id, now_s
        if isinstance(action, Go):
            # Every Go is built with the same heading (Inputs.heading): this is the APF move it asks for.
            move = apf_move_m(self._inputs.heading(progress.chaser_id), [action.x_cm, action.y_cm, action.z_cm])
            self._mission.drift[progress.chaser_id].sent(command.command_id, move)
            track = self._inputs.tracks.get(progress.chaser_id)
            moves = self._moves.setdefault(progress.chaser_id, {})
            if track is not None and track.usable:
                moves[command.command_id] = (track.position.copy(), move)
            while len(moves) > MOVES_KEPT:
                del moves[min(moves)]
        return command

    def _land(self, progress: ChaserProgress, now_s: float, out: CycleOutput) -> None:
        out.commands.append(self._send(progress, Land(), now_s))
        progress.landing_sent = True

    # ---- the cycle ----------------------------------------------------------------------------

    def cycle(self, now_s: float) -> CycleOutput:
        mission = self._mission
        if not mission.running:
            return CycleOutput(cycle=mission.cycle_count)
        mission.cycle_count += 1
        out = CycleOutput(cycle=mission.cycle_count)
        for progress in mission.chasers.values():
            out.events += check_health(
                progress, mission, self._inputs, self._target.last_model, now_s, self.settings.mission
            )
            if progress.phase == "failed" and not progress.landing_sent:
                self._land(progress, now_s, out)
        model, events = self._target.build(self._inputs, self.settings, now_s)
        out.events += events
        out.model = model
        if model is not None:
            self._guide(model, now_s, out)
        self._depart(model or self._target.last_model, now_s, out)
        self._keep_alive(now_s, out)
        self._record_separation(now_s)
        if all(p.finished and not self._departing(p) for p in mission.chasers.values()):
            self._end(now_s, out, "")
        elif now_s - mission.started_s >= self.settings.mission.mission_timeout_s:
            self._end(now_s, out, "mission timeout")
        return out

    def _keep_alive(self, now_s: float, out: CycleOutput) -> None:
        """A `stop` to every airborne chaser guidance has sent nothing for HELD_KEEPALIVE_S and no command
        of its is pending: busy or not, since a gateway quarantine reads busy and is what the `stop` ends."""
        for progress in self._mission.chasers.values():
            if (
                progress.landing_sent
                or progress.phase not in AIRBORNE
                or not self._idle(progress, now_s, even_busy=True)
            ):
                continue
            if now_s - self._last_sent_s.setdefault(progress.chaser_id, now_s) >= HELD_KEEPALIVE_S:
                self._keepalives += 1
                out.commands.append(self._send(progress, Stop(), now_s))

    def _end(self, now_s: float, out: CycleOutput, reason: str) -> None:
        if self.settings.mission.land_at_end:
            for progress in self._mission.chasers.values():
                if not progress.landing_sent and self._inputs.flying(progress.chaser_id):
                    self._land(progress, now_s, out)
        out.events.append(self._mission.finish(now_s, reason))
        out.finished = True

    def _snapshot(self, now_s: float) -> Snapshot:
        return Snapshot.take(list(self._mission.chasers), self._inputs, now_s, self.settings.mission.t_stale_s)

    def _guide(self, model: TargetModel, now_s: float, out: CycleOutput) -> None:
        """The docking checker, then each chaser's move: the field's, or the guard's instead."""
        mission, s = self._mission, self.settings.mission
        snapshot = self._snapshot(now_s)
        ids, positions, usable = snapshot.ids, snapshot.positions, snapshot.usable
        for k, cid in enumerate(ids):
            if usable[k]:
                mission.chasers[cid].path.append(
                    (float(positions[k, 0]), float(positions[k, 1]), float(positions[k, 2]))
                )
                out.events += check_orbit_exit(mission.chasers[cid], positions[k], now_s, s)
        docking_events = dock(mission, model, snapshot, self._inputs.flying, now_s, s)
        out.events += docking_events
        if self.settings.guard.enabled:
            self._halt_docked(docking_events, now_s, out)
        # After the docking checker, which resets the dt of a chaser it takes out of an inspection orbit.
        dt = np.array([mission.chasers[cid].dt_s for cid in ids])
        yaw = np.array([self._inputs.heading(cid) for cid in ids])
        commandable = np.array(
            [bool(usable[k]) and self._commandable(mission.chasers[c], now_s) for k, c in enumerate(ids)]
        )
        nodes = self._port_nodes(model, snapshot)
        heights = np.array([self._inputs.height_cm(cid) for cid in ids])
        plan = plan_field(model, snapshot, dt, yaw, commandable, self.settings, nodes, heights)
        holding, final_normals = self._final_approach(model, snapshot, commandable, yaw, heights, plan)
        final = self.settings.final
        verdict, instead = plan_guard(
            model,
            positions,
            plan.planned,
            yaw,
            self.settings.guard,
            final_normals,
            (final.body_clearance_m, final.own_image_m),
        )
        for k, cid in enumerate(ids):
            progress = mission.chasers[cid]
            go: Go | None = None
            events: list[Event] = []
            if verdict[k] != NONE and usable[k] and (commandable[k] or self._guardable(progress, now_s)):
                self._guard_interventions[int(verdict[k])] += 1
                go, events = guard_move(progress, int(verdict[k]), instead[k], yaw[k], positions[k], now_s, s)
                go = _above_floor(go, heights[k])
            elif commandable[k] and not holding[k]:
                go, events = field_move(progress, plan.commands[k], bool(plan.has_command[k]), positions[k], now_s, s)
            if go is not None:
                out.commands.append(self._send(progress, go, now_s))
            out.events += events
            if np.isfinite(positions[k]).all():
                out.chasers.append(self._record(progress, positions[k], plan.accel[k], go))

    def _final_approach(
        self,
        model: TargetModel,
        snapshot: Snapshot,
        commandable: np.ndarray,
        yaw: np.ndarray,
        heights_cm: np.ndarray,
        plan: FieldPlan,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Replace the field's move of each commandable chaser near a free fixed port by its final-approach
        leg (final_approach.plan_leg), before the guard judges the moves; ((N,) where it holds, (N, 3) the
        outward normal of the port each chaser on its final approach or docking flies to, NaN rows for the
        others)."""
        n = len(snapshot.ids)
        holding, normals = np.zeros(n, dtype=bool), np.full((n, 3), np.nan)
        if not self.settings.final.enabled or model.moving_ports:
            return holding, normals
        free = [port not in self._mission.occupied for port in range(len(model.dock_ports))]
        flying = np.array([self._inputs.flying(cid) for cid in snapshot.ids], dtype=bool)
        positions = snapshot.positions
        # Nearest to a port first: one chaser a port, so two never converge on the same approach point.
        reach = np.linalg.norm(positions[:, None, :] - model.dock_ports[None, :, :], axis=2).min(axis=1, initial=np.inf)
        for k in np.argsort(np.where(np.isfinite(reach), reach, np.inf), kind="stable"):
            cid = snapshot.ids[k]
            phase = self._mission.chasers[cid].phase
            port = self._mission.chasers[cid].dock_port
            if phase == "docking" and port is not None and port < len(model.port_normals):
                # Held at its stand-off while the check counts: the guard judges it as on the way in.
                normals[k] = model.port_normals[port]
                free[port] = False
                continue
            if not commandable[k] or phase not in ("approaching", "inspection_orbit"):
                continue
            others = positions[flying & (np.arange(len(positions)) != k)]
            leg = plan_leg(
                positions[k],
                float(yaw[k]),
                model.dock_ports,
                model.port_normals,
                free,
                self.settings.final,
                others,
                hold_within_m=self.settings.mission.r_dock_m,
            )
            if leg is None:
                continue
            free[leg.port] = False
            normals[k] = model.port_normals[leg.port]
            if leg.go is None:
                holding[k] = True
                plan.has_command[k] = False
                plan.planned[k] = 0.0
                continue
            # The floor rule holds for the legs as for the field's moves.
            kept, moving = above_floor(np.array([leg.go]), np.array([True]), heights_cm[k : k + 1])
            plan.commands[k] = kept[0]
            plan.has_command[k] = bool(moving[0])
            plan.planned[k] = apf_move_m(float(yaw[k]), kept[0, :3].astype(np.float64))
        return holding, normals

    def _port_nodes(self, model: TargetModel, snapshot: Snapshot) -> np.ndarray | None:
        """Moving ports: each approaching chaser's own node (ports.PortPlanner); None: the paper's field."""
        if not model.moving_ports:
            return None
        chasers = self._mission.chasers
        approaching = np.array([chasers[c].phase in ("approaching", "docking") for c in snapshot.ids])
        return self._ports.nodes(
            snapshot.ids,
            snapshot.positions,
            approaching & snapshot.usable,
            model.ports,
            model.port_normals,
            model.port_motion_m,  # type: ignore[arg-type]
            self._mission.occupied,
            self.settings.ports,
        )

    def _record(
        self, progress: ChaserProgress, position: np.ndarray, accel: np.ndarray, go: Go | None
    ) -> ChaserGuidance:
        frozen_by = self._mission.frozen_by
        frozen = frozen_by is not None and progress.chaser_id != frozen_by and not progress.finished
        return ChaserGuidance(
            chaser_id=progress.chaser_id,
            phase="frozen" if frozen else progress.phase,
            position_m=tuple(position.tolist()),
            acceleration_mps2=tuple(accel.tolist()),
            dt_s=progress.dt_s,
            command=None if go is None else (go.x_cm, go.y_cm, go.z_cm, go.speed_cmps),
        )

    def _halt_docked(self, events: list[Event], now_s: float, out: CycleOutput) -> None:
        """A chaser that docks mid-move is told `stop` (the guard's, off in paper mode): the move that brought
        it within range goes on towards the face, and a slow final leg (a 0.34 m Go at 15 cm/s is 2 s of
        flight) plus its overshoot carries it into the body after the dock. It departs once stopped."""
        for event in events:
            if not isinstance(event, Docked):
                continue
            progress = self._mission.chasers[event.chaser_id]
            if progress.pending_id is not None and not progress.landing_sent:
                self._halted_at_dock += 1
                out.commands.append(self._send(progress, Stop(), now_s))

    def _depart(self, model: TargetModel | None, now_s: float, out: CycleOutput) -> None:
        """Land each docked chaser: straight down where that column is clear (departures.landing_move),
        else after at most MAX_DEPARTURES moves to where it is. One that finds no clear way, or never
        stops to take it, within the pending timeout lands where it is: hovering for ever is no option."""
        s = self.settings.mission
        for progress in self._mission.chasers.values():
            if not self._departing(progress):
                continue
            track = self._inputs.tracks.get(progress.chaser_id)
            # The last good fix (received_s is only moved by usable samples) is t_stale old, or none.
            fresh = track if track is not None and now_s - track.received_s <= s.t_stale_s else None
            plan = self._landing_plan(progress, fresh, model, now_s)
            since_s = progress.pending_since_s if progress.departures else progress.phase_since_s
            step = next_step(
                plan,
                departures=progress.departures,
                idle=self._idle(progress, now_s),
                lost=fresh is None,
                waited_s=now_s - since_s,
                timeout_s=s.pending_timeout_s,
            )
            action = take_step(progress, step, track, self._inputs.heading(progress.chaser_id))
            if action is not None:
                out.commands.append(self._send(progress, action, now_s))

    def _landing_plan(
        self, progress: ChaserProgress, fresh: Track | None, model: TargetModel | None, now_s: float
    ) -> LandingPlan:
        """ClearBelow where the guard does not clear landings (`paper`, no model) or the chaser is lost."""
        guard = self.settings.guard
        if not (guard.enabled and guard.clear_before_landing) or model is None or fresh is None:
            return ClearBelow()
        if not fresh.usable:
            return AwaitFix()
        cid = progress.chaser_id
        flying, columns = others_for_landing(
            cid, self._inputs, self._mission.chasers, now_s, self.settings.mission.t_stale_s
        )
        keepout, clearance = keepout_of(model, guard)
        return landing_move(
            fresh.position,
            model.centroid,
            keepout,
            clearance,
            flying,
            guard.landing_separation_m,
            columns,
            yaw_rad=self._inputs.heading(cid),
        )

    def _record_separation(self, now_s: float) -> None:
        snapshot = self._snapshot(now_s)
        idx = np.flatnonzero(snapshot.obstacle)
        if len(idx) < 2:
            return
        p = snapshot.positions[idx]
        distance = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
        np.fill_diagonal(distance, np.inf)
        for k, nearest in zip(idx, distance.min(axis=1), strict=True):
            progress = self._mission.chasers[snapshot.ids[k]]
            progress.min_separation_m = min(progress.min_separation_m, float(nearest))

    # ---- who may be told what -----------------------------------------------------------------

    def _departing(self, progress: ChaserProgress) -> bool:
        """Lab mode: docked, and not yet told to land (it may be flying out of the target's way)."""
        return self.settings.mission.mode == "lab" and progress.phase == "docked" and not progress.landing_sent

    def _commandable(self, progress: ChaserProgress, now_s: float) -> bool:
        if progress.finished or progress.phase not in ("approaching", "inspection_orbit") or self._mission.frozen_by:
            return False
        return self._idle(progress, now_s)

    def _guardable(self, progress: ChaserProgress, now_s: float) -> bool:
        """The guard may move a chaser even while it is frozen; never one that is done or landing."""
        if progress.finished or progress.landing_sent or progress.phase not in AIRBORNE:
            return False
        return self._idle(progress, now_s)

    def _idle(self, progress: ChaserProgress, now_s: float, *, even_busy: bool = False) -> bool:
        """Flying, its gateway heard lately, no command of guidance's pending, and not busy (unless `even_busy`)."""
        entry = self._inputs.statuses.get(progress.chaser_id)
        if entry is None or not entry[0].flying or (entry[0].busy and not even_busy):
            return False
        if not self._inputs.status_fresh(progress.chaser_id, now_s, self.settings.mission.t_stale_s):
            return False  # its gateway is silent (restarting): a command now would be lost
        waited_s = now_s - progress.pending_since_s
        return progress.pending_id is None or waited_s >= self.settings.mission.pending_timeout_s


__all__ = [
    "CycleOutput",
    "Guidance",
    "OutgoingCommand",
    "Track",
    "compute_commands",
]
