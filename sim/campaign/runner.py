"""One campaign test end to end: the simulated lab in this process, the four services as separate
processes on the same Zenoh bus (peer mode, loopback), real Tello UDP, real NatNet, real RGB-D frames.

The campaign is the lab's operator: it sets the scenario up, waits for every service's liveliness
token, lets simulated time run, starts the mission with MissionControl, and scores every chaser from the
world's truth: what the APF's MissionSummary says is kept beside it, and a dock counts only when the truth
judge (sim.campaign.judge) agrees; separations, contacts and crashes are the world's too.
"""

from __future__ import annotations

import json
import logging
import math
import threading
import time
import uuid
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from schemas.mission import Docked, Failed, MissionControl, MissionEvent, MissionSummary, PhaseChanged, TargetMotion
from schemas.tello import CommandReply, DroneStatus
from schemas.tracker import ChaserStates
from schemas.vision import TargetObservation
from services.common.config import RuntimeConfig, env_for, replace_config
from services.desk.settings import config_class
from sim.camera.frontend import SyntheticCamera
from sim.campaign.judge import CrashRecord, DockingJudge, DockTruth, first_crashes, judged_outcome
from sim.campaign.labsetup import LabWorld, addresses, build_lab, lab_cameras, tracker_settings
from sim.campaign.motion import MotionRecorder, TargetTruth
from sim.campaign.processes import ServiceProcess, ServiceSet
from sim.campaign.recorder import McapRecorder
from sim.campaign.scenarios import DRONE_IDS, Scenario
from sim.campaign.truth import TruthRecorder
from sim.lab import SimLab

log = logging.getLogger("marvin.campaign")

SERVICES = ("tello_gateway", "tracker_bridge", "vision", "apf")


@dataclass
class CampaignOptions:
    out_dir: Path
    rate: float = 1.0
    preset: str = "paper"
    timeout_sim_s: float = 300.0
    startup_timeout_s: float = 90.0
    record: bool = True
    drone_base: str = "127.0.0.2"
    natnet_address: str = "127.0.0.1"
    gateway_address: str = "127.0.0.1"
    """Where the gateway binds its Tello state port (8890) and command sockets."""
    chaos: Callable[[TestRun], None] | None = None
    """Called every 0.2 s (real time) while the mission runs: the reliability checks' hook."""
    external_services: bool = False
    """The services run elsewhere (compose, network namespaces): wait for them instead of starting them."""
    runtime: RuntimeConfig | None = None
    """Bus settings of the lab's own session; with external services its `lab` names the lab."""
    service_settings: dict[str, dict[str, Any]] = field(default_factory=dict)
    """Extra settings per service or per process (`vision-cam1`), as in TOML (`{"apf": {"guard":
    {"clearance_m": 0.4}}}`), applied over the campaign's own."""
    lab_world: LabWorld = field(default_factory=LabWorld)
    guidance: str = "full"
    """The APF's `guidance` setting: full (MARVIN-Z) or paper (the paper's algorithm alone)."""


@dataclass
class DroneResult:
    id: str
    outcome: str
    """By the truth: docked only when guidance said so and the world agrees (sim.campaign.judge)."""
    reason: str = ""
    time_to_dock_s: float | None = None
    min_sep_m: float | None = None
    min_panel_m: float | None = None
    guidance_outcome: str = ""
    """What the APF's MissionSummary said (empty: as `outcome`, for results built by hand)."""
    guidance_reason: str = ""
    truth: DockTruth | None = None
    """The world at guidance's Docked event, None when guidance never docked this chaser."""
    crash: str = ""
    """What the chaser crashed into, if it did (a crash after its dock leaves it docked)."""

    @property
    def disagrees(self) -> bool:
        """The truth's word differs from guidance's: a dock it does not confirm, or a crash guidance called
        something else (an inspection orbit, "down on its own", unfinished)."""
        return (self.guidance_outcome, self.guidance_reason) != (self.outcome, self.reason)

    def to_json(self) -> dict:
        out = {k: v for k, v in vars(self).items() if k != "truth"}
        return {**out, "truth": self.truth.to_json() if self.truth is not None else None}


@dataclass
class TestResult:
    test: int
    layout: str
    yaw_dps: float
    faults: list[str]
    drones: list[DroneResult]
    contacts: list[str]
    sim_duration_s: float
    wall_s: float
    paper_outcome: list[str]
    messages_recorded: int = 0
    service_restarts: dict[str, int] = field(default_factory=dict)
    lab_holds: int = 0
    """Times the lab stood still for a late drone status or mocap frame (sim/lab.py hold_checks)."""
    lab_slowdowns: int = 0
    """Times the lab's stepping fell behind and lowered its pace."""
    lab_max_lag_s: float = 0.0
    """The most real seconds the lab's clock was ever behind its pace."""
    lab_lag_episodes: int = 0
    """Stretches in which the lab's clock fell more than 0.1 s behind its pace (sim.lab.LAG_EPISODE_S)."""
    observation_ages_s: list[float] = field(default_factory=list)
    """Per move the gateway sent: how old the newest observation behind it was as its datagram left."""
    mocap_ages_s: list[float] = field(default_factory=list)
    """Likewise for the moved drone's mocap fix."""
    error: str = ""
    pitch_dps: float = 0.0
    roll_dps: float = 0.0
    cameras: dict[str, dict] | None = None
    """Per camera, over the mission: frames rendered per simulated second, the skipped ones, and its vision
    service's observations per simulated second (the campaign only; the Monte Carlo has no frames)."""
    target_motion: dict | None = None
    """The estimate against the truth (sim.campaign.motion.MotionRecorder.summary; the campaign only)."""

    def to_json(self) -> dict:
        return {
            "test": self.test,
            "layout": self.layout,
            "yaw_dps": self.yaw_dps,
            "faults": self.faults,
            "drones": [d.to_json() for d in self.drones],
            "disagreements": self.disagreements(),
            "contacts": self.contacts,
            "sim_duration_s": round(self.sim_duration_s, 2),
            "wall_s": round(self.wall_s, 2),
            "paper_outcome": self.paper_outcome,
            "messages_recorded": self.messages_recorded,
            "service_restarts": self.service_restarts,
            "lab_holds": self.lab_holds,
            "lab_slowdowns": self.lab_slowdowns,
            "lab_max_lag_s": round(self.lab_max_lag_s, 3),
            "lab_lag_episodes": self.lab_lag_episodes,
            "command_input_age_s": input_age_summary(self.observation_ages_s, self.mocap_ages_s),
            "error": self.error,
            "pitch_dps": self.pitch_dps,
            "roll_dps": self.roll_dps,
            **({"cameras": self.cameras} if self.cameras is not None else {}),
            **({"target_motion": self.target_motion} if self.target_motion is not None else {}),
        }

    @property
    def tumbling(self) -> bool:
        return self.pitch_dps != 0.0 or self.roll_dps != 0.0

    def disagreements(self) -> list[dict]:
        """Every chaser guidance calls docked and the truth does not, with the truth's reason."""
        return [
            {"drone": d.id, "guidance": d.guidance_outcome, "truth": d.outcome, "reason": d.reason}
            for d in self.drones
            if d.disagrees
        ]


def input_age_summary(observation_ages_s: list[float], mocap_ages_s: list[float]) -> dict:
    """p50 and p99 of the input ages of the moves sent (seconds), and how many moves they cover."""

    def stats(ages: list[float]) -> dict:
        if not ages:
            return {"moves": 0, "p50": None, "p99": None}
        ordered = sorted(ages)
        p50, p99 = (round(ordered[min(len(ordered) - 1, int(q * len(ordered)))], 3) for q in (0.5, 0.99))
        return {"moves": len(ordered), "p50": p50, "p99": p99}

    return {"observation": stats(observation_ages_s), "mocap": stats(mocap_ages_s)}


class InputAges:
    """The gateway's word, per move it sent, on how old the inputs that decided it were (CommandReply)."""

    def __init__(self, lab: SimLab) -> None:
        self.observation_s: list[float] = []
        self.mocap_s: list[float] = []
        bus, keys = lab.context.bus, lab.context.keys
        self._subscription = bus.subscribe(keys.reply("*"), self._on_reply, schema=CommandReply)

    def _on_reply(self, reply: CommandReply, _key: str) -> None:
        if reply.observation_age_s is not None:
            self.observation_s.append(reply.observation_age_s)
        if reply.mocap_age_s is not None:
            self.mocap_s.append(reply.mocap_age_s)

    def close(self) -> None:
        self._subscription.undeclare()


class CameraRates:
    """Each camera's frames (the lab's renders) and its vision service's observations over the mission."""

    def __init__(self, lab: SimLab) -> None:
        self._lab = lab
        self._cameras: list[SyntheticCamera] = lab_cameras(lab)
        self._observations: dict[str, int] = {}
        self._since: tuple[float, dict[str, int], dict[str, int], dict[str, int]] | None = None
        bus, keys = lab.context.bus, lab.context.keys
        self._subscription = bus.subscribe(keys.observation("*"), self._on_observation, schema=TargetObservation)

    def _on_observation(self, message: TargetObservation, _key: str) -> None:
        self._observations[message.camera_id] = self._observations.get(message.camera_id, 0) + 1

    def _counts(self) -> tuple[dict[str, int], dict[str, int], dict[str, int]]:
        frames = {c.camera_id: c.stats["published"] for c in self._cameras}
        skipped = {c.camera_id: c.stats["skipped"] for c in self._cameras}
        return frames, skipped, dict(self._observations)

    def start(self) -> None:
        """Count from now (the mission's start)."""
        self._since = (self._lab.time_s, *self._counts())

    def rates(self) -> dict[str, dict]:
        """Per camera: rendered frames and observations per simulated second since `start`, frames skipped."""
        if self._since is None:
            return {}
        t0, frames0, skipped0, seen0 = self._since
        span_s = max(self._lab.time_s - t0, 1e-9)
        frames, skipped, seen = self._counts()
        return {
            cid: {
                "frames_per_s": round((frames[cid] - frames0[cid]) / span_s, 2),
                "frames_skipped": skipped[cid] - skipped0[cid],
                "observations_per_s": round((seen.get(cid, 0) - seen0.get(cid, 0)) / span_s, 2),
            }
            for cid in frames
        }

    def close(self) -> None:
        self._subscription.undeclare()


VISION = "vision"


def vision_name(index: int) -> str:
    """Camera `index`'s vision process: cam0's is `vision` (the one-camera lab's name, so its drills and
    logs stay), the others' `vision-cam<k>`."""
    return VISION if index == 0 else f"{VISION}-cam{index}"


def service_plan(lab: str, test_dir: Path, options: CampaignOptions) -> list[ServiceProcess]:
    """The processes one test starts: the gateway, the tracker bridge, one vision per camera, the APF."""
    plan = []
    for name in SERVICES:
        if name != VISION:
            plan.append(ServiceProcess(name, service_env(name, lab, test_dir, options), test_dir / f"{name}.log"))
            continue
        for index in range(options.lab_world.cameras):
            process = vision_name(index)
            env = service_env(VISION, lab, test_dir, options, camera=index)
            plan.append(ServiceProcess(process, env, test_dir / f"{process}.log", module_of=VISION))
    return plan


ANY_INSTANCE = "*"
"""In an expected token: any instance of the service will do."""


def expected_tokens(options: CampaignOptions) -> set[tuple[str, str]]:
    """The (service, instance) liveliness tokens of a test's services: one vision per camera, its instance
    the camera's id (`cam0`, as the compose files name a vision board). External services' gateway runs as
    its board's own instance (each gateway board names its own, GATEWAY_INSTANCE): any will do."""
    gateway = ANY_INSTANCE if options.external_services else "0"
    tokens = {(name, gateway if name == "tello_gateway" else "0") for name in SERVICES if name != VISION}
    return tokens | {(VISION, camera) for camera in options.lab_world.camera_ids()}


def service_settings(
    name: str, lab: str, test_dir: Path, options: CampaignOptions, *, camera: int = 0
) -> dict[str, Any]:
    """The settings (as in TOML) the campaign gives a service; `camera` picks the vision service's camera
    (its own board: its own instance, camera id and calibrated extrinsics)."""
    if name == VISION and not 0 <= camera < options.lab_world.cameras:
        raise ValueError(f"Expected a camera in 0..{options.lab_world.cameras - 1}, got {camera}")
    where = addresses(options.drone_base, options.natnet_address)
    camera_id = options.lab_world.camera_ids()[camera]
    shared = {"lab": lab, "instance": camera_id if name == VISION else "0", "clock": "bus", "log": {"level": "INFO"}}
    own: dict[str, Any]
    if name == "tello_gateway":
        own = {
            "drones": {drone: f"{host}:{port}" for drone, (host, port) in where.drones.items()},
            "listen_host": options.gateway_address,
        }
    elif name == "tracker_bridge":
        own = {
            "server_address": where.natnet_host,
            "command_port": where.natnet_command_port,
            "local_address": "127.0.0.1",
            "multicast": False,
            **tracker_settings(options.guidance),
        }
    elif name == VISION:
        pose = options.lab_world.camera_poses_for_vision()[camera]
        own = {
            "source": "synthetic",
            "camera_id": camera_id,
            "extrinsics": {"matrix": pose.camera_to_apf_matrix().round(6).tolist()},
        }
    elif name == "apf":
        own = {
            "mission": {"preset": options.preset},
            "guidance": options.guidance,
            "plot_dir": str(test_dir),
            "chaser_ids": list(DRONE_IDS),
        }
    else:
        raise ValueError(f"Expected one of {SERVICES}, got {name!r}")
    return shared | own


def service_env(name: str, lab: str, test_dir: Path, options: CampaignOptions, *, camera: int = 0) -> dict[str, str]:
    """A service's MARVIN_* environment: its settings through `env_for`, so every variable is one its config
    declares (ConfigError otherwise); the extra settings of the service, then of its process (`vision-cam1`),
    over the campaign's."""
    config = config_class(name)
    extra = [options.service_settings.get(name, {})]
    if name == VISION and camera:
        extra.append(options.service_settings.get(vision_name(camera), {}))
    env = env_for(config, service_settings(name, lab, test_dir, options, camera=camera))
    for settings in extra:
        env |= env_for(config, settings)
    return env


class TestRun:
    """Live state of one test, read by the progress display."""

    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        self.state = "pending"
        self.phases: dict[str, str] = dict.fromkeys(DRONE_IDS, "waiting")
        self.summary: MissionSummary | None = None
        self.docked: dict[str, Docked] = {}
        self.failures: dict[str, str] = {}
        self.sim_time_s = 0.0
        self.done = threading.Event()
        self.services: ServiceSet | None = None
        self.lab = None
        self.events: list[str] = []
        self.judge: DockingJudge | None = None
        """Scores each Docked from the lab's world as it arrives (set by run_test with the lab)."""
        self.preset = "paper"
        """The docking preset the mission was started with: the range and hold the judge applies."""

    def on_event(self, message: MissionEvent, _key: str) -> None:
        event = message.event
        if isinstance(event, PhaseChanged):
            self.phases[event.chaser_id] = event.phase
            self.events.append(f"{event.chaser_id}: {event.previous} -> {event.phase} {event.reason}".rstrip())
        elif isinstance(event, Docked):
            self.docked[event.chaser_id] = event
            if self.judge is not None and self.lab is not None:
                with self.lab.lock:  # the world as it stands when guidance's word arrives
                    self.judge.on_docked(event.chaser_id, self.preset)
        elif isinstance(event, Failed):
            self.failures[event.chaser_id] = event.reason
        elif isinstance(event, MissionSummary):
            self.summary = event
            self.done.set()


def _wait_for_services(lab: SimLab, tokens: set[tuple[str, str]], timeout_s: float, services: ServiceSet) -> None:
    """Until every (service, instance) in `tokens` has its liveliness token."""
    alive: set[tuple[str, str]] = set()
    seen = threading.Event()

    def absent() -> set[tuple[str, str]]:
        up = {service for service, _instance in alive}
        return {t for t in tokens if t not in alive and not (t[1] == ANY_INSTANCE and t[0] in up)}

    def on_change(key: str, is_alive: bool) -> None:
        token = tuple(key.split("/")[3:5])
        if is_alive:
            alive.add(token)  # type: ignore[arg-type]
        else:
            alive.discard(token)  # type: ignore[arg-type]
        if not absent():
            seen.set()

    def missing() -> str:
        names = sorted(f"{service}/{instance}" for service, instance in absent())
        return f"services not up: missing {names}"

    lab.context.bus.watch_liveliness(lab.context.keys.alive("*", "*"), on_change)
    _wait_during_start_up(seen, timeout_s, services, missing)


def _wait_during_start_up(
    done: threading.Event, timeout_s: float, services: ServiceSet, missing: Callable[[], str]
) -> None:
    """Until `done`; a service that exits meanwhile, or the timeout, stops the test with what is missing."""
    deadline = time.monotonic() + timeout_s
    while not done.wait(0.2):
        dead = services.dead()
        if dead:
            raise RuntimeError(f"service(s) {', '.join(dead)} exited during start-up; see their logs")
        if time.monotonic() > deadline:
            raise RuntimeError(f"{missing()} after {timeout_s:.0f} s")


FEED_LAG_S = 0.5
"""Simulated seconds without a drone status or a mocap frame before the lab holds its time: the gateway
publishes status every 0.1 s and the bridge frames at 25-100 Hz, and the APF fails a chaser after 3 s."""


class FeedWatch:
    """What the campaign knows of the drone status and mocap feeds, from its own subscriptions.

    `all_reported` is set once every drone has sent a status: as an operator checks every drone
    reports before a start (a gateway alive but slow to its first status, on a loaded machine at 4x,
    would otherwise fail its chasers with "no drone status" 3 simulated seconds in, under a second of
    wall time). `behind` is the lab's hold check once the mission runs: True while any drone's status or
    the tracker bridge's frames are older than FEED_LAG_S of simulated time (on a loaded machine both feeds
    can go quiet for a second of real time; see sim/lab.py for why)."""

    def __init__(self, lab: SimLab, drone_ids: tuple[str, ...], lag_s: float = FEED_LAG_S) -> None:
        self._clock = lab.clock
        self._lag_s = lag_s
        self._drone_ids = frozenset(drone_ids)
        self._reported: set[str] = set()
        self.all_reported = threading.Event()
        self._last: dict[str, float] = {}
        self.arm()
        bus, keys = lab.context.bus, lab.context.keys
        self._subscriptions = [
            bus.subscribe(keys.status(), self._on_status, schema=DroneStatus),
            bus.subscribe(keys.chasers(), self._on_chasers, schema=ChaserStates),
        ]

    def arm(self) -> None:
        """Count every feed's lag from now (the start-up wait is not lag)."""
        now = self._clock.now_s()
        self._last = {f"status:{d}": now for d in self._drone_ids} | {"tracker": now}

    def silent_drones(self) -> list[str]:
        return sorted(self._drone_ids - self._reported)

    def _on_status(self, message: DroneStatus, _key: str) -> None:
        name = f"status:{message.drone_id}"
        if name in self._last:
            self._last[name] = self._clock.now_s()
            self._reported.add(message.drone_id)
            if self._reported >= self._drone_ids:
                self.all_reported.set()

    def _on_chasers(self, _message: ChaserStates, _key: str) -> None:
        self._last["tracker"] = self._clock.now_s()

    def behind(self) -> bool:
        now = self._clock.now_s()
        return any(now - seen > self._lag_s for seen in self._last.values())

    def close(self) -> None:
        for subscription in self._subscriptions:
            subscription.undeclare()


def run_test(scenario: Scenario, options: CampaignOptions, run: TestRun | None = None) -> TestResult:
    run = run or TestRun(scenario)
    test_dir = options.out_dir / f"test-{scenario.test:02d}"
    test_dir.mkdir(parents=True, exist_ok=True)
    base = options.runtime or RuntimeConfig()
    lab_name = base.lab if options.external_services else f"c{scenario.test}x{uuid.uuid4().hex[:8]}"
    lab_config = replace_config(base, lab=lab_name, instance="lab")
    started = time.monotonic()
    run.state = "starting"
    reset_chaos = getattr(options.chaos, "reset", None)
    if reset_chaos is not None:
        reset_chaos()  # one drill plan for every test of a campaign, not only the first
    lab = build_lab(
        scenario,
        lab_config,
        rate=options.rate,
        drone_base=options.drone_base,
        natnet_address=options.natnet_address,
        lab_world=options.lab_world,
    )
    run.lab = lab
    truth = TruthRecorder(lab.world)
    lab.step_hooks.append(truth.sample)
    judge = DockingJudge(lab.world)
    lab.step_hooks.append(judge.sample)
    run.judge, run.preset = judge, options.preset
    motion = MotionRecorder(TargetTruth(lab.world.target, lab.world.time_s))
    services = ServiceSet([] if options.external_services else service_plan(lab_name, test_dir, options))
    run.services = services
    recorder: McapRecorder | None = None
    feeds: FeedWatch | None = None
    ages: InputAges | None = None
    rates: CameraRates | None = None
    error = ""
    try:
        lab.start()
        bus, keys = lab.context.bus, lab.context.keys
        if options.record:
            recorder = McapRecorder(test_dir / "bus.mcap", bus, keys.everything())
        bus.subscribe(keys.events(), run.on_event, schema=MissionEvent)
        bus.subscribe(keys.target_motion(), motion.on_motion, schema=TargetMotion)
        ages = InputAges(lab)
        rates = CameraRates(lab)
        control = bus.publisher(keys.mission_control(), MissionControl, block=True)
        services.start()
        _wait_for_services(lab, expected_tokens(options), options.startup_timeout_s, services)
        lab.resume()
        lab.clock.sleep(1.0)  # let links, streams and the first frames settle in simulated time
        feeds = FeedWatch(lab, DRONE_IDS)
        _wait_during_start_up(
            feeds.all_reported, options.startup_timeout_s, services, lambda: f"no status from {feeds.silent_drones()}"
        )
        feeds.arm()
        lab.hold_checks.append(feeds.behind)
        mission_id = f"test-{scenario.test:02d}"
        motion.start_s = lab.time_s
        rates.start()
        control.put(
            MissionControl(
                header=control.header(),
                mission_id=mission_id,
                command="start",
                chaser_ids=list(DRONE_IDS),
                preset=options.preset,  # type: ignore[arg-type]
            )
        )
        run.state = "running"
        while not run.done.wait(0.2):
            run.sim_time_s = lab.time_s
            if options.chaos is not None:
                options.chaos(run)
            if lab.time_s > options.timeout_sim_s:
                control.put(MissionControl(header=control.header(), mission_id=mission_id, command="abort"))
                if not run.done.wait(15.0):
                    error = f"no mission summary within {options.timeout_sim_s:.0f} s of simulated time"
                break
        run.sim_time_s = lab.time_s
        _wait_until_down(lab)
    except Exception as exc:
        log.exception("test %d failed to run", scenario.test)
        error = str(exc)
    finally:
        run.state = "stopping"
        close_chaos = getattr(options.chaos, "close", None)
        if close_chaos is not None:
            close_chaos()
        if feeds is not None:
            # A start-up that failed before the feeds were armed never added the check.
            if feeds.behind in lab.hold_checks:
                lab.hold_checks.remove(feeds.behind)
            feeds.close()
        if recorder is not None:
            recorder.close()
        if ages is not None:
            ages.close()
        camera_rates = rates.rates() if rates is not None else {}
        if rates is not None:
            rates.close()
        services.stop()
        lab.close()
    result = _result(scenario, run, truth, judge, error, time.monotonic() - started)
    result.cameras = camera_rates
    result.target_motion = motion.summary()
    if motion.start_s is not None:
        try:
            motion.plot(
                test_dir / "target_motion.png",
                run.sim_time_s - motion.start_s,
                title=f"test {scenario.test}: {scenario.layout}, yaw/pitch/roll {scenario.rates_label()} deg/s",
            )
        except Exception:  # a figure must not lose the test's result
            log.exception("test %d: target motion figure failed", scenario.test)
    result.messages_recorded = recorder.messages if recorder else 0
    result.service_restarts = {n: s.restarts for n, s in services.services.items() if s.restarts}
    result.lab_holds, result.lab_slowdowns, result.lab_max_lag_s = lab.holds, lab.slowdowns, lab.max_lag_s
    result.lab_lag_episodes = lab.lag_episodes
    if ages is not None:
        result.observation_ages_s, result.mocap_ages_s = list(ages.observation_s), list(ages.mocap_s)
    run.state = "done"
    (test_dir / "result.json").write_text(json.dumps(result.to_json(), indent=2) + "\n")
    return result


LANDING_WAIT_S = 10.0
"""After the mission, the truth watches the last landings for up to this much simulated time."""


def _wait_until_down(lab: SimLab) -> None:
    """A chaser told to land at the mission's end is still in the air: watch it come down."""
    until_s = lab.time_s + LANDING_WAIT_S
    while lab.time_s < until_s:
        with lab.lock:
            if not any(drone.flying for drone in lab.world.drones.values()):
                return
        lab.clock.sleep(0.2)


def _result(
    scenario: Scenario, run: TestRun, truth: TruthRecorder, judge: DockingJudge, error: str, wall_s: float
) -> TestResult:
    return build_result(
        scenario,
        run.summary,
        truth,
        judge=judge,
        sim_duration_s=run.sim_time_s,
        wall_s=wall_s,
        error=error,
        missing_reason=error or "no summary",
    )


def build_result(
    scenario: Scenario,
    summary: MissionSummary | None,
    truth: TruthRecorder,
    *,
    sim_duration_s: float,
    wall_s: float,
    judge: DockingJudge,
    error: str = "",
    missing_reason: str = "no summary",
    crashes: Iterable[CrashRecord] | None = None,
) -> TestResult:
    """A test's result judged by the truth: what the APF's summary says is kept as guidance's word, the
    outcome is the judge's (a dock the world does not confirm, or any crash before it, fails the chaser);
    separations and contacts are the truth recorder's. `crashes`: crash records (None: the truth recorder's
    world's, `World.crashes`)."""
    outcomes = {c.chaser_id: c for c in summary.chasers} if summary else {}
    crashed = first_crashes(truth.crashes if crashes is None else crashes)
    drones = []
    for drone_id in DRONE_IDS:
        said = outcomes.get(drone_id)
        guidance_outcome = said.outcome if said else "unfinished"
        guidance_reason = said.reason if said else missing_reason
        dock, crash = judge.docks.get(drone_id), crashed.get(drone_id)
        outcome, reason = judged_outcome(guidance_outcome, guidance_reason, dock, crash)
        drones.append(
            DroneResult(
                id=drone_id,
                outcome=outcome,
                reason=reason,
                time_to_dock_s=_rounded(said.time_to_dock_s) if said and outcome == "docked" else None,
                min_sep_m=_rounded(truth.min_pair_m.get(drone_id)),
                min_panel_m=_rounded(truth.min_panel_m.get(drone_id)),
                guidance_outcome=guidance_outcome,
                guidance_reason=guidance_reason,
                truth=dock,
                crash=crash.what if crash is not None else "",
            )
        )
    return TestResult(
        test=scenario.test,
        layout=scenario.layout,
        yaw_dps=scenario.yaw_dps,
        faults=[f.label() for f in scenario.faults],
        drones=drones,
        contacts=list(truth.contacts),
        sim_duration_s=sim_duration_s,
        wall_s=wall_s,
        paper_outcome=list(scenario.paper_outcome),
        error=error,
        pitch_dps=scenario.pitch_dps,
        roll_dps=scenario.roll_dps,
    )


def _rounded(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else round(float(value), 3)
