"""One campaign test end to end: the simulated lab in this process, the four services as separate
processes on the same Zenoh bus (peer mode, loopback), real Tello UDP, real NatNet, real RGB-D frames.

The campaign is the lab's operator: it sets the scenario up, waits for every service's liveliness
token, lets simulated time run, starts the mission with MissionControl, and scores every chaser from the
world's truth: what the APF's MissionSummary says is kept beside it, and a dock counts only when the truth
judge (sim.campaign.judge) agrees; separations, contacts and crashes are the world's too.

What it starts, with which settings, is sim.campaign.service_plan's; the records it returns are
sim.campaign.results'.
"""

from __future__ import annotations

import json
import logging
import threading
import time
import uuid
from collections.abc import Callable

from schemas.mission import Docked, Failed, MissionControl, MissionEvent, MissionSummary, PhaseChanged, TargetMotion
from schemas.tello import CommandReply, DroneStatus
from schemas.tracker import ChaserStates
from schemas.vision import TargetObservation
from services.common.config import RuntimeConfig, replace_config
from sim.camera.frontend import SyntheticCamera
from sim.campaign.judge import DockingJudge
from sim.campaign.labsetup import build_lab, lab_cameras
from sim.campaign.motion import MotionRecorder, TargetTruth
from sim.campaign.processes import ServiceSet
from sim.campaign.recorder import McapRecorder
from sim.campaign.results import TestResult, build_result
from sim.campaign.scenarios import DRONE_IDS, Scenario
from sim.campaign.service_plan import ANY_INSTANCE, CampaignOptions, expected_tokens, service_plan
from sim.campaign.truth import TruthRecorder
from sim.lab import SimLab

log = logging.getLogger("marvin.campaign")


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
