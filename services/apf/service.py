"""marvin-apf: the shell around the Guidance core (config, Zenoh I/O, cycle timing, plots).

Subscribes: keys.observation('*') TargetObservation, keys.chasers() ChaserStates, keys.status('*')
DroneStatus, keys.reply('*') CommandReply, keys.mission_control() MissionControl.
Publishes: keys.command(<drone>) DroneCommand (Takeoff / Go / Land), keys.events() MissionEvent,
keys.guidance() GuidanceRecord (one per cycle while a mission runs), keys.target_motion() TargetMotion
(one per cycle while a mission runs, once the motion estimate has a first frame; `valid` says whether
guidance flies on it).

A MissionControl `start` resets the mission and takes every chaser off; guidance cycles run every
cycle_s on ctx.clock (simulated time in the lab) and command only drones that are flying and idle.
The mission ends when every chaser is docked, in a final inspection orbit or failed (or at
mission_timeout_s): a MissionSummary event follows and the Figure 9 PNG is written to plot_dir.
`abort` lands every chaser and closes the mission the same way.
Restarts: the running mission is checkpointed to `checkpoint.dir` every cycle (services/apf/checkpoint.py);
a service that starts and finds a checkpoint of a running mission younger than `checkpoint.resume_s`
resumes it (no takeoff; a PhaseChanged per chaser says so), else deletes it and starts clean. A stop on a
signal aborts the mission (every chaser lands) like any other end: only a crash leaves one to resume.
E-stop (keys.estop() EStop): the mission ends at once with its MissionSummary and no command is sent (the
gateways refuse them all); a `start` is refused until an EStopRelease, and a release resumes nothing.
Health: counters `cycles`, `commands`, `events`, `holds`, `missions`, `plot_errors`, `bad_control`;
gauges `cycle_ms`, `chasers_active`.
"""

from __future__ import annotations

import os
import threading
import time
from pathlib import Path

from schemas.common import Header
from schemas.frames import quaternion_xyzw
from schemas.keys import concrete_chunk
from schemas.mission import Event, GuidanceRecord, MissionControl, MissionEvent, PhaseChanged, TargetMotion
from schemas.system import EStop, EStopRelease
from schemas.tello import CommandReply, DroneCommand, DroneStatus, Go
from schemas.tracker import ChaserStates
from schemas.vision import TargetObservation
from services.apf import checkpoint
from services.apf.config import ApfConfig, guidance_settings
from services.apf.guidance import CycleOutput, Guidance
from services.apf.model import TargetModel
from services.apf.motion import MotionEstimate
from services.apf.plot import write_mission_plot
from services.apf.settings import GuidanceSettings
from services.common.bus import TypedPublisher
from services.common.clock import BusClock, WallClock
from services.common.config import ConfigError
from services.common.service import ServiceContext

NAME = "apf"


class CommandIds:
    """Unique, increasing command ids, also across restarts: they start at the wall clock in ms."""

    def __init__(self, start: int) -> None:
        self._next = start
        self._lock = threading.Lock()

    def __call__(self) -> int:
        with self._lock:
            value = self._next
            self._next += 1
            return value

    def after(self, issued: int) -> None:
        """Never hand out `issued` or less (a resumed mission's commands: the wall clock may have gone back)."""
        with self._lock:
            self._next = max(self._next, issued + 1)


class ApfService:
    def __init__(self, ctx: ServiceContext[ApfConfig]) -> None:
        self.ctx = ctx
        config = ctx.config
        self.ids = CommandIds(ctx.clock.wall_ns() // 1_000_000)
        self.guidance = Guidance(guidance_settings(config), self.ids)
        # Which of MARVIN-Z's additions to the paper run (MARVIN_GUIDANCE=paper turns them off).
        features = self.guidance.settings.features()
        for feature, on in features.items():
            ctx.health.gauge(f"feature_{feature}", float(on))
        ctx.log.info(
            "guidance %s: %s", config.guidance, ", ".join(f"{f} {'on' if on else 'off'}" for f, on in features.items())
        )
        self.lock = threading.Lock()
        self._output_lock = threading.RLock()  # taken before `lock`, never after it (start calls abort)
        self.missions_started = 0
        directory = config.checkpoint.dir
        self.checkpoint_path = Path(directory) / f"apf-{config.lab}-{config.instance}.checkpoint" if directory else None
        self._checkpoint_failing = False
        self._settle_until_s: float | None = None
        """After a resume, no cycle before this: every input is heard again first (a docked chaser with no
        fix would be landed where it is, a chaser with no status taken as gone)."""
        bus, keys = ctx.bus, ctx.keys
        self._events = bus.publisher(keys.events(), MissionEvent, block=True)
        self._record = bus.publisher(keys.guidance(), GuidanceRecord)
        self._motion = bus.publisher(keys.target_motion(), TargetMotion)
        self._commands: dict[str, TypedPublisher[DroneCommand]] = {}
        self._fixes: dict[str, tuple[float, float]] = {}
        """Per chaser, its last good mocap fix: (received on this clock, its age on arrival on the bridge's)."""
        self._fed: dict[str, tuple[int, int]] = {}
        """Per input stream (its key below the lab), the newest message the core was fed: (its header.seq,
        received on this clock in ns). Each GuidanceRecord carries it, so a re-run knows each cycle's inputs."""
        self._cycle_fed: tuple[int, dict[str, tuple[int, int]]] = (0, {})
        """The clock and `_fed` when the cycle being published ran, taken under `lock` with its inputs."""
        bus.subscribe(keys.observation("*"), self._on_observation, schema=TargetObservation, queue=16)
        bus.subscribe(keys.chasers(), self._on_chasers, schema=ChaserStates, queue=16)
        bus.subscribe(keys.status("*"), self._on_status, schema=DroneStatus, queue=64)
        bus.subscribe(keys.reply("*"), self._on_reply, schema=CommandReply, queue=64)
        bus.subscribe(keys.mission_control(), self._on_control, schema=MissionControl, queue=8)
        self.estopped = False
        """Set by an EStop, cleared by an EStopRelease: no mission starts in between."""
        bus.subscribe(keys.estop(), self._on_estop, schema=EStop, queue=8)
        bus.subscribe(keys.estop_release(), self._on_estop_release, schema=EStopRelease, queue=8)

    # ---- inputs (worker threads) ---------------------------------------------------------------

    def _feed(self, key: str, message: TargetObservation | ChaserStates | DroneStatus | CommandReply) -> float:
        """The receive time to feed `message` to the core with, noted as its stream's newest (under `lock`)."""
        now_ns = self.ctx.clock.now_ns()
        self._fed[key.removeprefix(self.ctx.keys.prefix + "/")] = (message.header.seq, now_ns)
        return now_ns * 1e-9

    def _on_observation(self, message: TargetObservation, key: str) -> None:
        with self.lock:
            self.guidance.on_observation(message, self._feed(key, message))

    def _on_chasers(self, message: ChaserStates, key: str) -> None:
        with self.lock:
            now_s = self._feed(key, message)
            self.guidance.on_chasers(message, now_s)
            for body in message.chasers:
                if body.tracking_valid and not body.stale:
                    # Exposure to publish, both on the bridge's clock; the bus's transit is not counted.
                    age_s = max(0, message.header.stamp_mono_ns - body.mocap_stamp_ns) / 1e9
                    self._fixes[body.id] = (now_s, age_s)

    def _input_ages(self, now_s: float) -> tuple[float | None, dict[str, float]]:
        """The age now of the newest observation (any camera), and of each chaser's last good fix."""
        observation_ages = [
            now_s - received_s + observation.latency_ns / 1e9
            for observation, received_s in self.guidance.observations.values()
        ]
        fixes = {cid: now_s - received_s + age_s for cid, (received_s, age_s) in self._fixes.items()}
        return (min(observation_ages) if observation_ages else None), fixes

    def _from_its_own_key(self, drone_id: str, key: str) -> bool:
        """`tello/<drone>/status|reply` speaks for <drone> only: one drone's gateway must not move another."""
        if key.rsplit("/", 2)[-2:-1] != [drone_id]:
            self.ctx.health.incr("drone_key_mismatch")
            return False
        return True

    def _on_status(self, message: DroneStatus, key: str) -> None:
        if not self._from_its_own_key(message.drone_id, key):
            return
        with self.lock:
            self.guidance.on_status(message, self._feed(key, message))

    def _on_reply(self, message: CommandReply, key: str) -> None:
        if not self._from_its_own_key(message.drone_id, key):
            return
        with self.lock:
            self.guidance.on_reply(message, self._feed(key, message))
        if message.outcome == "rejected":
            # Guidance never builds a command the drone refuses; a rejection means a limit mismatch.
            self.ctx.health.incr("rejected_commands")
            self.ctx.log.warning("command %s to %s rejected: %s", message.command_id, message.drone_id, message.detail)

    def _on_control(self, message: MissionControl, _key: str) -> None:
        if message.command == "abort":
            self.abort("aborted by mission control")
            return
        if self.estopped:
            self.ctx.health.incr("starts_refused_estopped")
            self.ctx.log.warning("mission %s not started: the e-stop is engaged", message.mission_id)
            return
        chaser_ids = list(message.chaser_ids) or list(self.ctx.config.chaser_ids)
        try:
            for chaser_id in chaser_ids:
                concrete_chunk(chaser_id, "chaser id")  # it names the drone's command key
            settings = guidance_settings(self.ctx.config, message.preset, dict(message.extra))
        except (ConfigError, ValueError) as exc:
            self.ctx.health.incr("bad_control")
            self.ctx.log.warning("mission %s not started: %s", message.mission_id, exc)
            return
        self.start(message.mission_id, chaser_ids, settings)

    # ---- mission control ----------------------------------------------------------------------

    # Outputs are computed and published under `_output_lock`, one decision at a time: an abort's Land
    # can then never reach a drone before a Go that the cycle before it decided, and a cycle publishes
    # under the mission it was computed for. Inputs only take `lock`, so they never wait on a publish.

    def start(self, mission_id: str, chaser_ids: list[str], settings: GuidanceSettings | None = None) -> None:
        with self._output_lock:
            self.abort("superseded by a new mission")
            with self.lock:
                if settings is not None:
                    self.guidance.settings = settings
                out = self.guidance.start(mission_id, chaser_ids, self.ctx.clock.now_s())
                self.missions_started += 1
            self.ctx.health.incr("missions")
            self.ctx.log.info("mission %s started with %s", mission_id, chaser_ids)
            self._publish(out, mission_id)
            self.save_checkpoint()

    def abort(self, reason: str) -> None:
        with self._output_lock:
            with self.lock:
                if not self.guidance.running:
                    return
                out = self.guidance.abort(self.ctx.clock.now_s(), reason)
                mission_id = self.guidance.mission_id
            self.ctx.log.info("mission %s aborted: %s", mission_id, reason)
            self._publish(out, mission_id)
            self.save_checkpoint()

    def _on_estop(self, message: EStop, _key: str) -> None:
        self.estopped = True
        reason = f"e-stop by {message.sender}: {message.reason}"
        with self._output_lock:
            with self.lock:
                if not self.guidance.running:
                    return
                out = self.guidance.abort(self.ctx.clock.now_s(), reason)
                mission_id = self.guidance.mission_id
            # Every gateway refuses commands while e-stopped, and a landing must not follow the release.
            out.commands.clear()
            self.ctx.log.warning("mission %s ended: %s", mission_id, reason)
            self._publish(out, mission_id)
        self.save_checkpoint()

    def _on_estop_release(self, message: EStopRelease, _key: str) -> None:
        # Nothing resumes: the mission the e-stop ended stays ended until a new `start`.
        self.estopped = False
        self.ctx.log.info("e-stop released by %s: %s", message.sender, message.reason)

    # ---- checkpoint -----------------------------------------------------------------------------

    def save_checkpoint(self) -> None:
        """The running mission to its file (write, then rename over: a reader never sees half of one); a
        mission that is over removes it. A failing disk is logged once and counted, never fatal."""
        path = self.checkpoint_path
        if path is None:
            return
        config = self.ctx.config
        with self.lock:
            running = self.guidance.running
            if running:
                saved = checkpoint.snapshot(
                    self.guidance.mission,
                    self.guidance.settings,
                    self.guidance.last_issued_id,
                    lab=config.lab,
                    instance=config.instance,
                    now_s=self.ctx.clock.now_s(),
                )
        try:
            if not running:
                path.unlink(missing_ok=True)
                return
            path.parent.mkdir(parents=True, exist_ok=True)
            partial = path.with_name(path.name + ".partial")
            # No fsync: a crashed process leaves its writes in the page cache, and after a power cut there
            # is nothing to resume (the drones land on their own).
            partial.write_bytes(checkpoint.encode(saved))
            os.replace(partial, path)
            self._checkpoint_failing = False
        except OSError as exc:
            self.ctx.health.incr("checkpoint_errors")
            if not self._checkpoint_failing:
                self.ctx.log.warning("mission checkpoint not written to %s: %s", path, exc)
            self._checkpoint_failing = True

    def resume_or_start_clean(self) -> bool:
        """Resume the checkpointed mission if it may be (checkpoint.why_not_resume), else delete the file;
        True when a mission was resumed. Under a simulated clock, after its first tick (time is 0 before)."""
        path = self.checkpoint_path
        if path is None or not path.exists():
            return False
        config, clock = self.ctx.config, self.ctx.clock
        if isinstance(clock, BusClock):
            wall = WallClock()
            while clock.first_tick_ns is None and wall.sleep(0.05, self.ctx.stop):
                pass
        try:
            saved = checkpoint.decode(path.read_bytes())
            now_s = clock.now_s()
            why = checkpoint.why_not_resume(
                saved, lab=config.lab, instance=config.instance, now_s=now_s, resume_s=config.checkpoint.resume_s
            )
        except (OSError, ValueError) as exc:
            why = str(exc)
        if why:
            self.ctx.log.info("starting clean, checkpoint %s deleted: %s", path, why)
            path.unlink(missing_ok=True)
            return False
        age_s = now_s - saved.saved_s
        with self._output_lock:
            with self.lock:
                self.guidance.settings = saved.settings
                self.guidance.resume(checkpoint.restore(saved), saved.last_issued_id)
                self.ids.after(saved.last_issued_id)
                self.missions_started += 1
                # Statuses come at 10 Hz and mocap faster: within t_stale every feed is heard from again.
                self._settle_until_s = clock.now_s() + saved.settings.mission.t_stale_s
                phases = {cid: p.phase for cid, p in self.guidance.chasers.items()}
            reason = f"resumed: mission {saved.mission_id} from a checkpoint {age_s:.1f} s old"
            events = [PhaseChanged(chaser_id=c, previous=ph, phase=ph, reason=reason) for c, ph in phases.items()]
            for event in events:
                self._publish_event(saved.mission_id, event)
        self.ctx.health.incr("missions_resumed")
        self.ctx.log.warning(
            "mission %s resumed from a checkpoint %.1f s old: %s",
            saved.mission_id,
            age_s,
            ", ".join(f"{c} {ph}" for c, ph in phases.items()),
        )
        return True

    # ---- output ---------------------------------------------------------------------------------

    def _command_publisher(self, drone_id: str) -> TypedPublisher[DroneCommand]:
        publisher = self._commands.get(drone_id)
        if publisher is None:
            publisher = self.ctx.bus.publisher(self.ctx.keys.command(drone_id), DroneCommand, block=True)
            self._commands[drone_id] = publisher
        return publisher

    def _publish(
        self, out: CycleOutput, mission_id: str, ages: tuple[float | None, dict[str, float]] = (None, {})
    ) -> None:
        """`ages`: what `_input_ages` said when the cycle ran; a move carries them (DroneCommand)."""
        # Events first: a cycle that ends a hold says so before the moves it sends, so no recording shows
        # a move stamped inside a hold when the bus clock ticks between the two puts.
        for event in out.events:
            self._publish_event(mission_id, event)
        for command in out.commands:
            publisher = self._command_publisher(command.drone_id)
            publisher.put(
                DroneCommand(
                    header=publisher.header(frame_id="drone"),
                    drone_id=command.drone_id,
                    command_id=command.command_id,
                    action=command.action,
                    **self._ages_of(command.action, command.drone_id, ages),
                )
            )
            self.ctx.health.incr("commands")
        if out.cycle and self.ctx.config.record_guidance:
            self._publish_record(mission_id, out)
        if out.finished:
            self._write_plot(mission_id)

    @staticmethod
    def _ages_of(action: object, drone_id: str, ages: tuple[float | None, dict[str, float]]) -> dict:
        if not isinstance(action, Go):
            return {}
        observation_age_s, fixes = ages
        return {"observation_age_s": observation_age_s, "mocap_age_s": fixes.get(drone_id)}

    def _publish_event(self, mission_id: str, event: Event) -> None:
        self._events.put(MissionEvent(header=self._events.header(frame_id="apf"), mission_id=mission_id, event=event))
        self.ctx.health.incr("events")
        if type(event).__name__ == "Hold":
            self.ctx.health.incr("holds")

    def _publish_record(self, mission_id: str, out: CycleOutput) -> None:
        cycle_ns, fed = self._cycle_fed
        self._record.put(guidance_record(self._record.header(frame_id="apf"), mission_id, out, fed, cycle_ns))

    def _write_plot(self, mission_id: str) -> None:
        plot_dir = self.ctx.config.plot_dir
        if not plot_dir:
            return
        with self.lock:
            paths = {cid: list(p.path) for cid, p in self.guidance.chasers.items()}
            model, summary = self.guidance.last_model, self.guidance.summary
        try:
            path = write_mission_plot(Path(plot_dir) / f"{mission_id}.png", paths, model, summary)
            self.ctx.log.info("mission plot written to %s", path)
        except Exception as exc:  # a plot must never take guidance down
            self.ctx.health.incr("plot_errors")
            self.ctx.log.warning("mission plot not written: %s", exc)

    # ---- the loop -------------------------------------------------------------------------------

    def run(self) -> None:
        config, clock, stop = self.ctx.config, self.ctx.clock, self.ctx.stop
        resumed = self.resume_or_start_clean()
        if config.auto_start and not resumed:
            self.start(f"auto-{clock.wall_ns() // 1_000_000}", list(config.chaser_ids))
        # The grid is in integer nanoseconds: in float seconds, a wake-up exactly k cycles late could
        # floor to k - 1 and put the next slot 1e-14 s ahead, which a clock runs at once.
        cycle_ns = round(config.mission.cycle_s * 1e9)
        next_ns = clock.now_ns()
        while not stop.is_set():
            next_ns += cycle_ns
            if not clock.sleep(max(0, next_ns - clock.now_ns()) * 1e-9, stop):
                break
            late_ns = clock.now_ns() - next_ns
            if late_ns >= cycle_ns:
                # Woken a whole cycle or more late: skip the missed slots, on the same grid. Run, they would
                # fire at one clock reading, and docking counts cycles (two would pass for n_dock = 2).
                next_ns += (late_ns // cycle_ns) * cycle_ns
            self.cycle()
        self.abort("service stopping")

    def cycle(self) -> None:
        started = time.perf_counter()
        with self._output_lock:
            with self.lock:
                if not self.guidance.running:
                    return
                now_ns = self.ctx.clock.now_ns()
                now_s = now_ns * 1e-9
                if self._settle_until_s is not None and now_s < self._settle_until_s:
                    return
                self._settle_until_s = None
                out = self.guidance.cycle(now_s)
                self._cycle_fed = (now_ns, dict(self._fed))
                ages = self._input_ages(now_s)
                active = sum(1 for p in self.guidance.chasers.values() if not p.finished)
                late = self.guidance.late_observations
                chaser_points = self.guidance.chaser_points
                timeouts_flown, keepalives = self.guidance.timeouts_flown, self.guidance.keepalives
                halted_at_dock = self.guidance.halted_at_dock
                mission_id = self.guidance.mission_id
                motion = self.guidance.motion
            self._publish(out, mission_id, ages)
            if motion is not None and out.cycle:
                self._motion.put(target_motion(self._motion.header(frame_id="apf"), motion))
        self.save_checkpoint()
        self.ctx.health.incr("cycles")
        self.ctx.health.gauge("cycle_ms", (time.perf_counter() - started) * 1e3)
        self.ctx.health.gauge("chasers_active", float(active))
        self.ctx.health.gauge("late_observations", float(late))
        self.ctx.health.gauge("chaser_points", float(chaser_points))
        self.ctx.health.gauge("timeouts_flown", float(timeouts_flown))
        self.ctx.health.gauge("keepalives", float(keepalives))
        self.ctx.health.gauge("halted_at_dock", float(halted_at_dock))


def _points(array: object) -> list[tuple[float, float, float]]:
    return [(float(x), float(y), float(z)) for x, y, z in array.tolist()]  # type: ignore[attr-defined]


def guidance_record(
    header: Header,
    mission_id: str,
    out: CycleOutput,
    fed: dict[str, tuple[int, int]] | None = None,
    cycle_ns: int | None = None,
) -> GuidanceRecord:
    """The per-cycle record (nodes, chaser states, accelerations, commands) for plots and recordings;
    `fed`: per input stream, the (seq, receive ns) of the newest message the cycle was computed from."""
    model: TargetModel | None = out.model
    fed = fed or {}
    return GuidanceRecord(
        header=header,
        mission_id=mission_id,
        cycle=out.cycle,
        attractive_m=_points(model.attractive) if model else [],
        repulsive_m=_points(model.repulsive) if model else [],
        ports_m=_points(model.ports) if model else [],
        centroid_m=tuple(float(v) for v in model.centroid) if model else None,  # type: ignore[arg-type]
        chasers=out.chasers,
        inputs={stream: seq for stream, (seq, _received_ns) in fed.items()},
        inputs_received_ns={stream: received_ns for stream, (_seq, received_ns) in fed.items()},
        cycle_ns=cycle_ns,
    )


def target_motion(header: Header, estimate: MotionEstimate) -> TargetMotion:
    """The motion estimate as published: as of its newest frame's capture (consumers propagate it)."""
    return TargetMotion(
        header=header,
        valid=estimate.valid,
        capture_stamp_ns=max(0, round(estimate.t_s * 1e9)),
        centroid_m=tuple(float(v) for v in estimate.centroid),  # type: ignore[arg-type]
        velocity_mps=tuple(float(v) for v in estimate.velocity),  # type: ignore[arg-type]
        attitude_xyzw=quaternion_xyzw(estimate.attitude),
        angular_velocity_radps=tuple(float(v) for v in estimate.angular_velocity),  # type: ignore[arg-type]
        attitude_sigma_rad=float(estimate.attitude_sigma_rad),
        angular_velocity_sigma_radps=float(estimate.rate_sigma_radps),
        cameras=list(estimate.cameras),
    )


def body(ctx: ServiceContext[ApfConfig]) -> None:
    service = ApfService(ctx)  # subscribes to its inputs and to mission control
    ctx.announce()
    service.run()


__all__ = ["NAME", "ApfService", "CommandIds", "body", "guidance_record", "target_motion"]
