"""Monte Carlo of the guidance in one process, faster than the full stack: the world, the Tello flight
model and the APF Guidance core are the real ones; the camera and the mocap are replaced by their
measurement models (the camera: a perfect one in the ideal world, or sim.perception's model calibrated on
the real vision pipeline in the lab; mocap noise), and the radio by direct calls. Used for
`marvin campaign --monte-carlo N` (hundreds of runs in minutes).

Timing, in the lab world, as the live campaign's (`LabClocks`): each camera free-runs at its frame rate and
phase, its frame taken of the world as it is at capture and handed to guidance when its latency (drawn from
the live campaign's, sim.perception.model.LiveTiming) has passed; guidance cycles on its own grid, each
cycle as late as the live APF's were, and its moves reach the gateway a command latency later. The ideal
world keeps a frame at each cycle, taken then, and moves sent at once.
"""

from __future__ import annotations

import dataclasses
import heapq
import itertools

import msgspec
import numpy as np

from schemas.common import Header
from schemas.frames import WORLD_TO_APF
from schemas.mission import Docked
from schemas.tello import DroneCommand, Go
from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import Detection, TargetObservation, TargetPoint
from services.apf.guard import GuardSettings
from services.apf.guidance import Guidance
from services.apf.mission import MissionSettings
from services.apf.settings import GuidanceSettings
from services.tracker_bridge.config import DEFAULT_MOTIVE_TO_APF
from services.tracker_bridge.core import CoreSettings, TrackerCore
from services.tracker_bridge.natnet.frame import FrameOfData, FrameSuffix
from services.vision.localise import Extrinsics
from sim.camera.depth_model import D435I_SIGMA_PER_M2
from sim.camera.geometry import RECOMMENDED_CAMERA_POSITION_M, CameraPose
from sim.campaign.judge import DockingJudge
from sim.campaign.labsetup import (
    CAMERA_RATE_HZ,
    DEPTH_BIAS_M,
    DEPTH_ERROR_SCALE,
    DEPTH_HOLE_RATE,
    GHOST_START_S,
    IMU_DRIFT_MPS,
    LINK_LOSS_START_S,
    NATNET_RATE_HZ,
    TRACKER_DECIMATION,
    LabWorld,
    build_world,
    tracker_track,
)
from sim.campaign.radio import Radio
from sim.campaign.results import TestResult, build_result
from sim.campaign.runner import LANDING_WAIT_S
from sim.campaign.scenarios import DRONE_IDS, Scenario
from sim.campaign.truth import TruthRecorder
from sim.drone import TelloDrone
from sim.natnet.frames import FrameBuilder, NatNetFaults, snapshot, target_part_boxes
from sim.natnet.realism import lab_mocap_realism
from sim.perception.model import LiveTiming, PerceptionModel, scene_of
from sim.world import World

STEP_S = 0.02
INSET = 0.15
MOCAP_SIGMA_M = 0.001
TUNING_SEEDS = range(0, 1000)
"""Campaign seeds (`--seed`) that gains, clearances and rules may be chosen on, and the tests' pinned runs
use; the ones used so far are named in docs/decisions/0011-monte-carlo-seeds.md."""
REPORTING_SEEDS = range(1000, 2000)
"""Campaign seeds the README's Monte Carlo figures are measured on, never tuned on (decision 0011)."""


def _header(now_s: float) -> Header:
    stamp = int(now_s * 1e9)
    return Header(stamp_mono_ns=stamp, stamp_wall_ns=stamp, seq=0, frame_id="apf", source="montecarlo/0")


def observe(
    world: World,
    rng: np.random.Generator,
    now_s: float,
    depth_scale: float = 1.0,
    perception: PerceptionModel | None = None,
    vision_pose: CameraPose | None = None,
    depth_bias_m: float = 0.0,
    frame_period_s: float = 1.0 / CAMERA_RATE_HZ,
    camera_id: str = "cam0",
    camera_position_m: np.ndarray | None = None,
    hole_rate: float = 0.0,
    latency_s: float | None = None,
    board_latency_s: float = 0.0,
) -> TargetObservation:
    """What camera `camera_id`'s vision service reports to guidance at `now_s`.

    perception None (the ideal world): a perfect camera at `camera_position_m` (None: the campaign camera's),
    every part every cycle, P1..P5 of the face that fills most of its view, range noise only. A
    PerceptionModel (the lab): the calibrated pipeline from its pose, its points deprojected with the pose
    vision was told (`vision_pose`, the lab's calibration; None: the true one), `hole_rate` extra depth
    holes (the RealSense fault). `latency_s` given: the frame captured at `now_s` of the world as it is,
    published `latency_s` later (the lab Monte Carlo's free-running cameras); None: the newest frame
    published by `now_s`, of the world as it was one drawn latency and up to a frame period before, with
    `board_latency_s` on top of the drawn latency (a slower vision board, `LabWorld.frame_delay_s`; the
    perfect camera has none)."""
    if perception is not None:
        return _observe_calibrated(
            world,
            rng,
            now_s,
            depth_scale,
            perception,
            vision_pose,
            depth_bias_m,
            frame_period_s,
            camera_id,
            hole_rate,
            latency_s,
            board_latency_s,
        )
    camera = np.asarray(RECOMMENDED_CAMERA_POSITION_M if camera_position_m is None else camera_position_m)
    detections = []
    for part, center, rotation in world.target.parts_world():
        half = np.asarray(part.half_extents_m)
        seen = _largest_seen_face(camera, center, rotation, half)
        if seen is None:
            continue
        face, axis = seen
        u, v = [k for k in range(3) if k != axis]
        corners = [face] + [
            face + su * (1 - 2 * INSET) * half[u] * rotation[:, u] + sv * (1 - 2 * INSET) * half[v] * rotation[:, v]
            for su, sv in ((1, 1), (-1, 1), (-1, -1), (1, -1))
        ]
        points = []
        for point in corners:
            ray = point - camera
            distance = float(np.linalg.norm(ray))
            # Range error grows with range squared, as the lab camera's depth model has it.
            error_m = rng.normal(0, D435I_SIGMA_PER_M2 * depth_scale * distance**2) + depth_bias_m
            noisy = camera + ray * (1 + error_m / distance)
            apf = WORLD_TO_APF @ noisy
            points.append(TargetPoint(float(apf[0]), float(apf[1]), float(apf[2]), True))
        detections.append(Detection(part=part.part, confidence=0.9, box_px=(0.0, 0.0, 1.0, 1.0), points=points))
    where = WORLD_TO_APF @ camera
    return TargetObservation(
        header=_header(now_s),
        camera_id=camera_id,
        frame_seq=0,
        capture_stamp_ns=int(now_s * 1e9),
        detections=detections,
        camera_position_m=(float(where[0]), float(where[1]), float(where[2])),
    )


def _observe_calibrated(
    world: World,
    rng: np.random.Generator,
    now_s: float,
    depth_scale: float,
    perception: PerceptionModel,
    vision_pose: CameraPose | None = None,
    depth_bias_m: float = 0.0,
    frame_period_s: float = 1.0 / CAMERA_RATE_HZ,
    camera_id: str = "cam0",
    hole_rate: float = 0.0,
    latency_s: float | None = None,
    board_latency_s: float = 0.0,
) -> TargetObservation:
    if latency_s is None:
        latency_s = perception.latency_s(rng) + board_latency_s
        # Guidance reads the newest published frame: captured one latency and up to a frame period before.
        age_s = latency_s + float(rng.uniform(0.0, frame_period_s))
        published_s = now_s
    else:
        age_s = 0.0  # captured now; guidance gets it when its latency has passed
        published_s = now_s + latency_s
    # The platform turns at constant rates and a drone at its velocity over the frame's age: rewind both.
    target = dataclasses.replace(world.target)
    target.step(-age_s)  # Target.step is linear in time, so a negative step rewinds it
    drones = [d.position_m - d.velocity_mps * age_s for d in world.drones.values()]
    spin_dps = float(np.linalg.norm([target.yaw_rate_dps, target.pitch_rate_dps, target.roll_rate_dps]))
    scene = scene_of(target.parts_world(), drones)
    told = None if vision_pose is None else Extrinsics.from_matrix(vision_pose.camera_to_apf_matrix())
    detections = perception.detect(
        scene,
        rng,
        spin_dps=spin_dps,
        depth_scale=depth_scale,
        depth_bias_m=depth_bias_m,
        told=told,
        hole_rate=hole_rate,
    )
    capture_ns = int((now_s - age_s) * 1e9)
    # The vision service sends its extrinsics' translation with every frame: guidance measures the body's
    # depth along the rays from there (without it, a camera 3 m off is taken for a far one and the
    # centroid lands about 0.25 m towards it).
    where = (vision_pose or perception.pose).camera_to_apf_matrix()[:3, 3]
    return TargetObservation(
        header=_header(published_s),
        camera_id=camera_id,
        frame_seq=0,
        capture_stamp_ns=max(0, capture_ns),
        latency_ns=int(latency_s * 1e9),
        detections=detections,
        camera_position_m=(float(where[0]), float(where[1]), float(where[2])),
    )


def track(world: World, rng: np.random.Generator, now_s: float, ghost: str = "") -> ChaserStates:
    bodies = []
    for drone_id, drone in world.drones.items():
        position = WORLD_TO_APF @ (drone.position_m + rng.normal(0, MOCAP_SIGMA_M, 3))
        valid = drone_id != ghost  # a ghost is rejected by the bridge: the chaser reads as untracked
        # The frame change turns a rotation's axis and keeps its angle (the tracker's quat_to_apf).
        q = drone.orientation_xyzw
        axis = WORLD_TO_APF @ np.array(q[:3], dtype=float)
        bodies.append(
            RigidBodyState(
                id=drone_id,
                position_m=tuple(float(p) for p in position),
                velocity_mps=tuple(float(v) for v in WORLD_TO_APF @ drone.velocity_mps),
                orientation_xyzw=(float(axis[0]), float(axis[1]), float(axis[2]), float(q[3])),
                tracking_valid=valid,
                mocap_stamp_ns=int(now_s * 1e9),
            )
        )
    return ChaserStates(header=_header(now_s), chasers=bodies)


STARTUP_S = 1.0
"""World time the radio runs before the mission starts: the links' handshakes, the first states."""
MOCAP_EVERY_STEPS = 4
"""The lab's mocap reaches guidance every this many world steps (12.5 Hz): often enough for the tracker's
jump gate, a sixth of what the bridge sends (30 Hz), for speed."""
TIMING_STREAM = 0x71AE
"""Seeds the lab Monte Carlo's timing draws (the cameras' offset from guidance's grid, latencies, cycle
lateness) on a stream of their own from the scenario's seed, apart from the camera model's draws."""


class LabClocks:
    """The lab Monte Carlo's timing, as the live campaign's runs (`LiveTiming`).

    The cameras free-run: camera k's frames are a frame period apart, `phase_s` k / (cameras x fps) after
    cam0's as the lab starts them (sim.campaign.labsetup), and guidance's grid starts with the APF, not with
    the cameras, so the two grids' offset is drawn once per run, uniform over a frame period. A frame is of
    the world at the first world step at or after its due time (stamped then), handed to guidance when its
    vision latency has passed. A guidance cycle runs at its slot plus a drawn lateness; its moves reach
    the gateway a drawn command latency after it, in the order they were decided."""

    def __init__(
        self, timing: LiveTiming, rng: np.random.Generator, cameras: int, frame_period_s: float, start_s: float
    ) -> None:
        self.timing, self.rng, self.frame_period_s = timing, rng, frame_period_s
        offset_s = float(rng.uniform(0.0, frame_period_s))
        self.next_capture_s = [start_s + offset_s + k * frame_period_s / cameras for k in range(cameras)]
        self._arrivals: list[tuple[float, int, TargetObservation]] = []
        self._moves: list[tuple[float, int, list, tuple[float | None, dict[str, float]]]] = []
        self._order = itertools.count()

    def captures_due(self, now_s: float) -> list[int]:
        """The cameras whose next frame is due by `now_s`, each moved on to its following frame."""
        due = [k for k, t in enumerate(self.next_capture_s) if now_s >= t - 1e-9]
        for k in due:
            self.next_capture_s[k] += self.frame_period_s
        return due

    def publish(self, observation: TargetObservation, arrives_s: float) -> None:
        heapq.heappush(self._arrivals, (arrives_s, next(self._order), observation))

    def arrived(self, now_s: float) -> list[TargetObservation]:
        """The observations whose latency has passed by `now_s`, in order of arrival."""
        out = []
        while self._arrivals and self._arrivals[0][0] <= now_s + 1e-9:
            out.append(heapq.heappop(self._arrivals)[2])
        return out

    def cycle_at(self, slot_s: float) -> float:
        """When the cycle of grid slot `slot_s` runs."""
        return slot_s + self.timing.draw(self.timing.cycle_lateness_s, self.rng)

    def send(self, commands: list, now_s: float, ages: tuple[float | None, dict[str, float]]) -> None:
        """A cycle's moves, decided at `now_s` on inputs this old, to reach the gateway a latency later."""
        if commands:
            due = now_s + self.timing.draw(self.timing.command_latency_s, self.rng)
            self._moves.append((due, next(self._order), commands, ages))

    def moves_due(self, now_s: float) -> list[tuple[list, tuple[float | None, dict[str, float]]]]:
        """The cycles' moves that reach the gateway by `now_s`, in the order they were decided."""
        due = [m for m in self._moves if m[0] <= now_s + 1e-9]
        self._moves = [m for m in self._moves if m[0] > now_s + 1e-9]
        return [(commands, ages) for _due, _order, commands, ages in due]


def input_ages(guidance: Guidance, now_s: float) -> tuple[float | None, dict[str, float]]:
    """As the APF service reports them with a move (services/apf/service.py `_input_ages`): the newest
    observation's age (its latency plus its time since arrival) and each chaser's fix's (the Monte
    Carlo's mocap reaches guidance as it is taken)."""
    observation_ages = [
        now_s - received_s + observation.latency_ns / 1e9 for observation, received_s in guidance.observations.values()
    ]
    fixes = {cid: now_s - track.received_s for cid, track in guidance.tracks.items()}
    return (min(observation_ages) if observation_ages else None), fixes


class LabMocap:
    """The lab world's mocap as the campaign's guidance gets it: the simulated Motive's pure core (noise,
    occlusion by the target, flickering foil ghosts, the ghost fault) through the tracker bridge's own
    core with the campaign's settings (jump gate, confirmation), frame counts scaled to this rate."""

    def __init__(self, seed: int, ghost_drone: str, rate_hz: float, guidance: str = "full") -> None:
        self.faults = NatNetFaults(ghost_drone=ghost_drone)
        self.builder = FrameBuilder(self.faults, seed, realism=lab_mocap_realism(seed), rate_hz=rate_hz)
        per_frame = rate_hz / (NATNET_RATE_HZ / float(TRACKER_DECIMATION))
        lab_track = tracker_track(guidance)
        track = msgspec.structs.replace(
            lab_track,
            confirm_frames=max(1, round(lab_track.confirm_frames * per_frame)),
            acquire_frames=max(1, round(lab_track.acquire_frames * per_frame)),
        )
        self.core = TrackerCore(
            CoreSettings(bodies={d: d for d in DRONE_IDS}, rotation=tuple(DEFAULT_MOTIVE_TO_APF), track=track)
        )
        self._frame = 0

    def frame(self, world: World, now_s: float, ghost_on: bool) -> ChaserStates:
        self.faults.ghost_body = ghost_on and bool(self.faults.ghost_drone)
        bodies = snapshot(world, include_target=False)
        rigid = self.builder.rigid_bodies(bodies, np.asarray(world.target.foil_point_world()), target_part_boxes(world))
        self.core.names = self.builder.names()
        self._frame += 1
        stamp_ns = int(now_s * 1e9)
        frame = FrameOfData(frame_number=self._frame, rigid_bodies=rigid, suffix=FrameSuffix(timestamp_s=now_s))
        result = self.core.process(frame, now_s, stamp_ns)
        return ChaserStates(header=_header(now_s), chasers=result.chasers)


def _largest_seen_face(
    camera: np.ndarray, center: np.ndarray, rotation: np.ndarray, half: np.ndarray
) -> tuple[np.ndarray, int] | None:
    """(centre, normal axis) of the box face with the largest projected area, None if none faces the camera.

    By area seen, not by the angle alone: a thin panel viewed from above fills the box a detector draws
    with its broad face, and its edge, though square to the camera, is a sliver (reporting the edge
    put the keep-out on a strip and let a chaser fly into the rest of the panel).
    """
    best: tuple[float, np.ndarray, int] | None = None
    for axis in range(3):
        u, v = [k for k in range(3) if k != axis]
        area = 4.0 * half[u] * half[v]
        for sign in (1.0, -1.0):
            face = center + sign * rotation[:, axis] * half[axis]
            ray = camera - face
            seen = area * float(sign * rotation[:, axis] @ ray) / float(np.linalg.norm(ray))
            if seen > 0 and (best is None or seen > best[0]):
                best = (seen, face, axis)
    return None if best is None else (best[1], best[2])


def run_closed_loop(
    scenario: Scenario,
    *,
    preset: str = "paper",
    max_s: float = 300.0,
    guard: GuardSettings | None = None,
    perception: PerceptionModel | None = None,
    lab_world: LabWorld | None = None,
    guidance_mode: str = "full",
) -> TestResult:
    """One scenario in closed loop. `perception`: the camera model (None: the ideal world's perfect camera;
    the lab passes `PerceptionModel()`, calibrated on the real pipeline), run from each of the lab world's
    cameras' poses (`LabWorld.cameras`; each camera's frame is drawn in turn, cam0 first). `lab_world`: the
    lab's drones and mocap (kind lab) or exact ones (ideal, the default). `guidance_mode`: full or paper."""
    rng = np.random.default_rng(scenario.seed)
    lab_world = lab_world or LabWorld(kind="ideal")
    world = build_world(scenario, lab_world)
    drones: dict[str, TelloDrone] = world.drones  # type: ignore[assignment]
    mission = MissionSettings(preset=preset)  # type: ignore[arg-type]
    extra = {} if guard is None else {"guard": guard}
    settings = GuidanceSettings(mission=mission, guidance=guidance_mode, **extra)  # type: ignore[arg-type]
    guidance = Guidance(settings, itertools.count(1))
    truth = TruthRecorder(world)
    judge = DockingJudge(world, cycle_s=mission.cycle_s)
    faults = {f.kind: f.drone for f in scenario.faults}
    if "imu" in faults:
        drones[faults["imu"]].faults.imu_drift_mps = IMU_DRIFT_MPS
    links_lost = [f.drone for f in scenario.faults if f.kind == "link"]
    depth_scale = DEPTH_ERROR_SCALE if "depth" in faults else 1.0
    depth_bias_m = DEPTH_BIAS_M if "depth" in faults else 0.0
    hole_rate = DEPTH_HOLE_RATE if "depth" in faults else 0.0
    # The lab's vision deprojects with the calibrated pose, a few cm and a degree off the true one.
    camera_ids, true_poses = lab_world.camera_ids(), lab_world.camera_poses()
    vision_poses = lab_world.camera_poses_for_vision() if lab_world.lab else [None] * len(camera_ids)
    perceptions = [perception] + [None if perception is None else perception.at(pose) for pose in true_poses[1:]]
    mocap = (
        LabMocap(scenario.seed, faults.get("ghost", ""), 1.0 / (STEP_S * MOCAP_EVERY_STEPS), guidance_mode)
        if lab_world.lab
        else None
    )
    steps = 0
    radio = Radio(drones)
    cycle_s = guidance.settings.mission.cycle_s
    now = 0.0
    timing = None if perception is None else perception.calibration.timing
    clocks: LabClocks | None = None
    ages_at_send: tuple[list[float], list[float]] = ([], [])

    def submit(commands: list, ages: tuple[float | None, dict[str, float]] = (None, {})) -> None:
        observation_age_s, fixes = ages
        for command in commands:
            carried = {}
            if isinstance(command.action, Go):
                carried = {"observation_age_s": observation_age_s, "mocap_age_s": fixes.get(command.drone_id)}
            message = DroneCommand(
                header=_header(now),
                drone_id=command.drone_id,
                command_id=command.command_id,
                action=command.action,
                **carried,
            )
            radio.submit(message, now)

    def capture(k: int, camera_id: str, latency_s: float | None = None) -> TargetObservation:
        # The RealSense error is cam0's, as in the lab (labsetup.FaultSchedule).
        return observe(
            world,
            rng,
            now,
            depth_scale if k == 0 else 1.0,
            perceptions[k],
            vision_poses[k],
            depth_bias_m if k == 0 else 0.0,
            frame_period_s=frame_period_s,
            camera_id=camera_id,
            camera_position_m=true_poses[k].position_m,
            hole_rate=hole_rate if k == 0 else 0.0,
            latency_s=latency_s,
            board_latency_s=lab_world.frame_delay_s,
        )

    def judge_docks(events: list) -> None:
        for event in events:
            if isinstance(event, Docked):
                judge.on_docked(event.chaser_id, preset)

    def advance() -> None:
        """One world step, and what it carries to guidance: the gateway's replies and statuses, mocap, and
        with the lab's clocks the frames captured and arrived and the moves that reach the gateway."""
        nonlocal now, steps
        world.step(STEP_S)
        now += STEP_S
        steps += 1
        truth.sample()
        judge.sample()
        if clocks is not None:
            for commands, ages in clocks.moves_due(now):
                submit(commands, ages)
        radio.step(now)
        for reply in radio.take_replies():
            if reply.observation_age_s is not None:
                ages_at_send[0].append(reply.observation_age_s)
            if reply.mocap_age_s is not None:
                ages_at_send[1].append(reply.mocap_age_s)
            guidance.on_reply(reply, now)
        for status in radio.take_statuses():
            guidance.on_status(status, now)
        if links_lost and now >= LINK_LOSS_START_S:
            for drone_id in links_lost:
                drones[drone_id].faults.link_lost = True
        if mocap is not None and steps % MOCAP_EVERY_STEPS == 0:
            guidance.on_chasers(mocap.frame(world, now, now > GHOST_START_S), now)
        if clocks is not None:
            for k in clocks.captures_due(now):
                # A slower vision board (LabWorld.frame_delay_s) adds to the measured latency.
                latency_s = perceptions[k].latency_s(clocks.rng) + lab_world.frame_delay_s  # type: ignore[union-attr]
                clocks.publish(capture(k, camera_ids[k], latency_s), now + latency_s)
            for observation in clocks.arrived(now):
                guidance.on_observation(observation, now)

    # As the campaign's operator does: the gateway has every drone in SDK mode before the start.
    while now < STARTUP_S or not all(drone.sdk_mode for drone in drones.values()):
        advance()
    started_s = now
    frame_period_s = 1.0 / lab_world.camera_fps
    next_frame_s = now
    out = guidance.start(f"mc-{scenario.test}", list(DRONE_IDS), now)
    next_cycle = now + cycle_s
    commands = out.commands
    if lab_world.lab and timing is not None:
        clocks = LabClocks(
            timing, np.random.default_rng([scenario.seed, TIMING_STREAM]), len(camera_ids), frame_period_s, now
        )
        clocks.send(commands, now, (None, {}))
        while guidance.running and now - started_s < max_s:
            cycle_at = clocks.cycle_at(next_cycle)
            while now < cycle_at - 1e-9:
                advance()
            out = guidance.cycle(now)
            judge_docks(out.events)
            clocks.send(out.commands, now, input_ages(guidance, now))
            next_cycle += cycle_s
            while next_cycle <= now:  # woken a whole cycle late: the slots missed are skipped, as the APF does
                next_cycle += cycle_s
        commands = []  # the last cycles' moves are still on their way: `advance` hands them to the gateway
    else:
        while guidance.running and now - started_s < max_s:
            submit(commands)
            while now < next_cycle:
                advance()
            ghost = faults.get("ghost", "") if now > GHOST_START_S else ""
            if now >= next_frame_s:
                # A new frame only at the camera's rate: at the paper's 2 FPS, every other cycle has none.
                next_frame_s = max(next_frame_s + frame_period_s, now - cycle_s)
                for k, camera_id in enumerate(camera_ids):
                    guidance.on_observation(capture(k, camera_id), now)
            if mocap is None:
                guidance.on_chasers(track(world, rng, now, ghost), now)
            out = guidance.cycle(now)
            judge_docks(out.events)
            commands = out.commands
            next_cycle += cycle_s
    # The last cycle's commands (the mission's last landings) still fly; the truth watches them down.
    submit(commands)
    landed_by = world.time_s + LANDING_WAIT_S
    while any(drone.flying for drone in drones.values()) and world.time_s < landed_by:
        advance()
    now -= started_s
    result = build_result(
        scenario, guidance.summary, truth, judge=judge, sim_duration_s=now, wall_s=0.0, missing_reason="time limit"
    )
    result.observation_ages_s, result.mocap_ages_s = ages_at_send
    return result
