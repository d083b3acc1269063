"""Builds the simulated lab for one scenario: world, drones, Tello SDK simulator, NatNet server,
synthetic camera, and the fault schedule. The addresses here are the ones the services are given."""

from __future__ import annotations

import ipaddress
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from services.common.config import RuntimeConfig
from services.tracker_bridge.core import TrackSettings
from sim.camera.frontend import SyntheticCamera
from sim.camera.geometry import CAMERA_INTRINSICS, CAMERA_RING, CameraPose, calibrated_pose, ring_poses
from sim.camera.optics import lab_camera_realism
from sim.campaign.scenarios import DRONE_IDS, FLOOR_DEPTH_M, Scenario
from sim.drone import Downwash, DroneParams, TelloDrone, lab_drone_params, lab_link_params
from sim.lab import SimLab
from sim.natnet.realism import lab_mocap_realism
from sim.natnet.server import NatNetServer
from sim.tello.simulator import TelloSimulator
from sim.world import MockupGeometry, Target, World

TELLO_PORT = 8889
CAMERA_ID = "cam0"
MAX_CAMERAS = len(CAMERA_RING) + 1
"""`--cameras` at most: the ring's three placements, and a fourth bearing between them."""
CAMERA_RATE_HZ = 5.0
"""Simulated frames per second by default: above the 4 Hz guidance cycle, cheap enough for a 2-core
machine. The paper's camera ran at 2 FPS (`LabWorld.camera_fps`)."""
NATNET_RATE_HZ = 60.0

TRACKER_TRACK = TrackSettings(
    # A body reappearing far away must hold still for 10 s before it is believed: a foil ghost (the
    # paper's test 11) is then rejected and the chaser goes stale instead.
    confirm_frames=600,
    # A Tello flies at most 1 m/s: a tighter gate than the 3 m/s default for bigger drones.
    v_max_mps=1.5,
    max_jump_m=0.3,
)
"""The lab's tracker track section over its defaults (the campaign's service and the Monte Carlo's core)."""
PAPER_TRACKER_TRACK = TrackSettings(
    # The paper's guidance took OptiTrack's ROS 2 broadcast as it came: no jump gate, no confirmation.
    v_max_mps=1e6,
    max_jump_m=100.0,
    confirm_frames=1,
    acquire_frames=1,
)
"""The tracker track section of a `--guidance paper` run: every sample Motive sends is believed, as the
paper's were; the lab's gate and its 10 s confirmation (TRACKER_TRACK) are MARVIN-Z's."""
TRACKER_DECIMATION = 2
"""The lab's tracker publishes every second mocap frame."""


def tracker_track(guidance: str) -> TrackSettings:
    """The tracker's track section for a campaign run under this guidance (`full` or `paper`)."""
    return PAPER_TRACKER_TRACK if guidance == "paper" else TRACKER_TRACK


def tracker_settings(guidance: str) -> dict[str, object]:
    """The same as settings (TOML shape), for the campaign's tracker service: `env_for(TrackerConfig, ...)`."""
    track = tracker_track(guidance)
    defaults = TrackSettings()
    return {
        "decimation": TRACKER_DECIMATION,
        "track": {
            name: getattr(track, name)
            for name in track.__struct_fields__
            if getattr(track, name) != getattr(defaults, name)
        },
    }


TRACKER_SETTINGS: dict[str, object] = tracker_settings("full")
"""The full stack's tracker settings (TOML shape)."""

IMU_DRIFT_MPS = 0.05
# The paper's "RealSense error" (test 5): depth noise 8x the D435i's, 30 % extra holes, a 10 cm bias.
DEPTH_ERROR_SCALE = 8.0
DEPTH_HOLE_RATE = 0.3
DEPTH_BIAS_M = 0.1
# The paper's OptiTrack failure (test 11): from t = 8 s Motive reads the target's foil as the drone.
GHOST_START_S = 8.0
LINK_LOSS_START_S = 15.0


WorldKind = Literal["lab", "ideal"]
WORLDS: tuple[str, ...] = ("lab", "ideal")

PI_NCS2_EXTRA_LATENCY_S = 0.2
"""How much later than this machine's detector a Raspberry Pi 4 with an Intel NCS2 (the paper's vision
board) publishes a frame's observation. The one measured figure found: YOLOv8s-pose at 640 x 640 on one
NCS2 (OpenVINO MYRIAD plugin, benchmark_app) runs at 6.13 FPS, about 160 ms a frame (openvinotoolkit/
openvino_notebooks issue 1141); YOLOv5s at 416 px is about 0.42 of that work (70 ms on the stick), and the
Pi 4's own share (resizing, the USB transfer, NMS and deprojection in Python on its Cortex-A72) is a
judgment of another 100-150 ms: about 0.2 s more than an x86 detector's tens of ms, erring hard."""
VISION_BOARD_EXTRA_LATENCY_S: dict[str, float] = {"x86": 0.0, "pi": PI_NCS2_EXTRA_LATENCY_S}
"""`--vision-board`: what runs the detector, and how much later than this machine it publishes."""


@dataclass(frozen=True)
class LabWorld:
    """How hard the simulated lab is, and where its target stands."""

    kind: WorldKind = "lab"
    """lab: drones, mocap and camera with the real lab's imperfections (sim/README.md lists each, with
    its source); ideal: drones that fly exactly, perfect mocap and calibration, for unit tests and debugging."""
    target_at_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """The target centroid's position in the world frame; nothing but vision tells guidance."""
    camera_fps: float = CAMERA_RATE_HZ
    """The synthetic camera's frame rate (the paper's ran at 2 FPS)."""
    calibration_seed: int = 0
    """Draws the lab's calibration errors (the camera's extrinsics): one calibration for a whole campaign,
    as a lab calibrates once, not before every test."""
    cameras: int = 1
    """Synthetic D435i cameras around the target (sim.camera.geometry.ring_poses), each with its own
    vision service; 1: the campaign's one camera."""
    vision_board: str = "x86"
    """What runs each camera's detector: x86 (this machine's detector latency only) or pi (the paper's
    Raspberry Pi 4 with an NCS2: every frame reaches vision PI_NCS2_EXTRA_LATENCY_S later, keeping its
    capture stamp, so guidance sees older data, as on the Pi)."""

    @property
    def frame_delay_s(self) -> float:
        """How long after its capture each frame reaches its vision service (the board's extra latency)."""
        return VISION_BOARD_EXTRA_LATENCY_S[self.vision_board]

    @property
    def lab(self) -> bool:
        return self.kind == "lab"

    def mockup(self) -> MockupGeometry:
        """The mock-up as built: every part a little off the drawing's (the nominal sizes guidance is given),
        per dimension, drawn once per campaign seed as the calibration is: each dimension up to
        MOCKUP_SIZE_ERROR_M or MOCKUP_SIZE_ERROR_SHARE of it off, whichever is smaller (the body's first,
        then the panels, their gap, the antenna, the thruster)."""
        drawing = MockupGeometry()
        rng = np.random.default_rng([self.calibration_seed, 0xB0D1])

        def built(*nominal: float) -> tuple[float, ...]:
            sizes = np.asarray(nominal)
            reach = np.minimum(MOCKUP_SIZE_ERROR_M, MOCKUP_SIZE_ERROR_SHARE * sizes)
            return tuple(float(v) for v in sizes + rng.uniform(-1.0, 1.0, sizes.size) * reach)

        return MockupGeometry(
            body_size_m=built(*drawing.body_size_m),  # type: ignore[arg-type]
            panel_size_m=built(*drawing.panel_size_m),  # type: ignore[arg-type]
            panel_gap_m=built(drawing.panel_gap_m)[0],
            antenna_size_m=built(*drawing.antenna_size_m),  # type: ignore[arg-type]
            thruster_size_m=built(*drawing.thruster_size_m),  # type: ignore[arg-type]
        )

    def placement(self) -> TargetPlacement:
        """Where the motion platform really holds the mock-up against where the operator meant it: the
        centroid a few cm off `target_at_m` and each gimbal a few degrees off its zero, drawn once per
        campaign seed as the mock-up is; none in the ideal world."""
        if not self.lab:
            return TargetPlacement()
        rng = np.random.default_rng([self.calibration_seed, 0x91AC])
        offset = rng.uniform(-PLACEMENT_OFFSET_M, PLACEMENT_OFFSET_M, 3)
        yaw, pitch, roll = rng.uniform(-PLACEMENT_ANGLE_DEG, PLACEMENT_ANGLE_DEG, 3)
        return TargetPlacement(
            offset_m=(float(offset[0]), float(offset[1]), float(offset[2])),
            yaw_deg=float(yaw),
            pitch_deg=float(pitch),
            roll_deg=float(roll),
        )

    def camera_pose_for_vision(self) -> CameraPose:
        """cam0's pose as its vision service is told it: the true one in the ideal world, the calibrated
        one (a few cm and a degree off, sim.camera.geometry.calibrated_pose) in the lab."""
        return self.camera_poses_for_vision()[0]

    def camera_ids(self) -> list[str]:
        return [f"cam{k}" for k in range(self.cameras)]

    def camera_poses(self) -> list[CameraPose]:
        """The cameras' true poses, cam0 first."""
        return ring_poses(self.cameras)

    def camera_poses_for_vision(self) -> list[CameraPose]:
        """Each camera's pose as its vision service is told it: each calibrated on its own (its own draw of
        the campaign seed, cam0's the one-camera lab's), the true ones in the ideal world."""
        poses = self.camera_poses()
        if not self.lab:
            return poses
        return [
            calibrated_pose(pose, np.random.default_rng([self.calibration_seed, 0xCA1B, *([k] if k else [])]))
            for k, pose in enumerate(poses)
        ]

    def __post_init__(self) -> None:
        if self.kind not in WORLDS:
            raise ValueError(f"Expected a world in {', '.join(WORLDS)}, got {self.kind!r}")
        if not 1 <= self.cameras <= MAX_CAMERAS:
            raise ValueError(f"Expected 1..{MAX_CAMERAS} cameras, got {self.cameras}")
        if self.vision_board not in VISION_BOARD_EXTRA_LATENCY_S:
            boards = ", ".join(VISION_BOARD_EXTRA_LATENCY_S)
            raise ValueError(f"Expected a vision board in {boards}, got {self.vision_board!r}")
        if not 0.5 <= self.camera_fps <= 30.0:
            raise ValueError(f"Expected a camera frame rate in 0.5..30 FPS, got {self.camera_fps:g}")
        if len(self.target_at_m) != 3 or max(abs(v) for v in self.target_at_m) > TARGET_REACH_M:
            raise ValueError(
                f"Expected the target within {TARGET_REACH_M:g} m of the lab centre on each axis, "
                f"got {self.target_at_m}"
            )


MOCKUP_SIZE_ERROR_M = 0.03
"""How far each of the lab mock-up's dimensions may differ from its drawing: a hand-built box of foam
board and foil, panels and parts cut by hand, measured with a tape."""
MOCKUP_SIZE_ERROR_SHARE = 0.25
"""... and at most this share of the dimension: a 2 cm thick panel or a 4 cm antenna is not 3 cm off."""
PLACEMENT_OFFSET_M = 0.03
"""How far, per axis, the target's centroid stands from where the operator meant it: a mock-up bolted
onto the motion platform by eye and tape (judgment, erring hard)."""
PLACEMENT_ANGLE_DEG = 3.0
"""How far each gimbal stands from its zero at the start (the platform homed by eye; judgment)."""


@dataclass(frozen=True)
class TargetPlacement:
    """The motion platform's error at the start: a centroid offset (world metres) and gimbal angles (deg)."""

    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    yaw_deg: float = 0.0
    pitch_deg: float = 0.0
    roll_deg: float = 0.0


TARGET_REACH_M = 1.0
"""How far from the lab centre the motion platform may stand: the drones' layouts and the camera's view
are drawn around the centre, and the floor is FLOOR_DEPTH_M below it."""


def parse_target_at(text: str) -> tuple[float, float, float]:
    """`X,Y,Z` in world metres; ValueError naming the form."""
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) != 3 or not all(abs(v) < float("inf") for v in values):
        raise ValueError(f"Expected --target-at X,Y,Z in metres, got {text!r}")
    return values  # type: ignore[return-value]


@dataclass(frozen=True)
class LabAddresses:
    drones: dict[str, tuple[str, int]]
    natnet_host: str
    natnet_command_port: int = 1510
    natnet_data_port: int = 1511


def addresses(drone_base: str = "127.0.0.2", natnet_host: str = "127.0.0.1") -> LabAddresses:
    """One IPv4 address per drone from `drone_base` up; ValueError naming both when they are not that."""
    try:
        first = ipaddress.IPv4Address(drone_base)
        drones = {drone_id: (str(first + index), TELLO_PORT) for index, drone_id in enumerate(DRONE_IDS)}
        ipaddress.IPv4Address(natnet_host)
    except ValueError:  # AddressValueError, and the overflow past 255.255.255.255
        raise ValueError(
            f"Expected a first drone address and a NatNet address in IPv4 with room for {len(DRONE_IDS)} drones, "
            f"got {drone_base!r} and {natnet_host!r}"
        ) from None
    return LabAddresses(drones=drones, natnet_host=natnet_host)


def build_world(scenario: Scenario, lab_world: LabWorld | None = None) -> World:
    lab_world = lab_world or LabWorld(kind="ideal")
    placed = lab_world.placement()
    target = Target(
        yaw_rate_dps=scenario.yaw_dps,
        pitch_rate_dps=scenario.pitch_dps,
        roll_rate_dps=scenario.roll_dps,
        position_m=tuple(float(a + d) for a, d in zip(lab_world.target_at_m, placed.offset_m, strict=True)),  # type: ignore[arg-type]
        yaw_rad=math.radians(placed.yaw_deg),
        pitch_rad=math.radians(placed.pitch_deg),
        roll_rad=math.radians(placed.roll_deg),
    )
    if lab_world.lab:
        target.geometry = lab_world.mockup()
    world = World(target=target, floor_depth_m=FLOOR_DEPTH_M)
    rng = np.random.default_rng(scenario.seed)
    # The lab's drones each fly differently: drawn from a stream of their own, so the ideal world's draws
    # (placement, drift) stay what they are.
    lab_rng = np.random.default_rng([scenario.seed, 0x7E11])
    if lab_world.lab:
        world.downwash = Downwash(np.random.default_rng([scenario.seed, 0xD0E7]))
    # The operator lays the Table 2 layouts out around the target, wherever it stands.
    tx, ty, tz = lab_world.target_at_m
    starts = scenario.start_positions()
    # Every Tello of the test shares the lab's one access point: the link's contention counts them.
    link = lab_link_params(len(starts))
    for drone_id, (x, y, hover_z) in starts.items():
        takeoff_height_m = max(0.3, hover_z + tz + FLOOR_DEPTH_M)
        params = (
            lab_drone_params(
                np.random.default_rng(lab_rng.integers(2**32)), takeoff_height_m=takeoff_height_m, link=link
            )
            if lab_world.lab
            else DroneParams(takeoff_height_m=takeoff_height_m)
        )
        world.drones[drone_id] = TelloDrone(
            drone_id,
            (x + tx, y + ty, -FLOOR_DEPTH_M),
            np.random.default_rng(rng.integers(2**32)),
            floor_z_m=-FLOOR_DEPTH_M,
            params=params,
        )
    return world


def build_lab(
    scenario: Scenario,
    config: RuntimeConfig,
    *,
    rate: float,
    drone_base: str = "127.0.0.2",
    natnet_address: str = "127.0.0.1",
    lab_world: LabWorld | None = None,
) -> SimLab:
    lab_world = lab_world or LabWorld(kind="ideal")
    world = build_world(scenario, lab_world)
    lab = SimLab(world, config, rate=rate)
    lab.open()
    where = addresses(drone_base, natnet_address)
    tello = lab.add(TelloSimulator(world, lab.lock, lab.clock, where.drones, seed=scenario.seed))
    natnet = lab.add(
        NatNetServer(
            world,
            lab.lock,
            lab.clock,
            command_address=(where.natnet_host, where.natnet_command_port),
            data_port=where.natnet_data_port,
            multicast=False,
            rate_hz=NATNET_RATE_HZ,
            seed=scenario.seed,
            realism=lab_mocap_realism(lab_world.calibration_seed) if lab_world.lab else None,
        )
    )
    cameras = [
        lab.add(
            SyntheticCamera(
                world,
                lab.lock,
                lab.clock,
                lab.context,
                camera_id,
                pose,
                CAMERA_INTRINSICS,
                lab_world.camera_fps,
                seed=camera_seed(scenario.seed, k),
                realism=lab_camera_realism() if lab_world.lab else None,
                phase_s=k / (lab_world.cameras * lab_world.camera_fps),
                publish_delay_s=lab_world.frame_delay_s,
            )
        )
        for k, (camera_id, pose) in enumerate(zip(lab_world.camera_ids(), lab_world.camera_poses(), strict=True))
    ]
    lab.step_hooks.append(FaultSchedule(scenario, world, tello, natnet, cameras[0]).apply)
    return lab


def lab_cameras(lab: SimLab) -> list[SyntheticCamera]:
    """The lab's synthetic cameras, cam0 first."""
    return [f for f in lab.frontends if isinstance(f, SyntheticCamera)]


def camera_seed(scenario_seed: int, index: int) -> int:
    """Camera `index`'s noise and glint seed: cam0 the scenario's own (the one-camera lab's), the others
    drawn from it."""
    if index == 0:
        return scenario_seed
    return int(np.random.default_rng([scenario_seed, 0xCA3E, index]).integers(2**31))


class FaultSchedule:
    """Turns the scenario's faults on (and, for the intermittent ones, off) on simulated time. The
    RealSense error is cam0's, as it was the one camera's: one faulty device among several."""

    def __init__(
        self, scenario: Scenario, world: World, tello: TelloSimulator, natnet: NatNetServer, camera: SyntheticCamera
    ) -> None:
        self.world, self.natnet = world, natnet
        self.ghosts = [f.drone for f in scenario.faults if f.kind == "ghost"]
        self.links = [f.drone for f in scenario.faults if f.kind == "link"]
        for fault in scenario.faults:
            if fault.kind == "imu":
                world.drones[fault.drone].faults.imu_drift_mps = IMU_DRIFT_MPS  # type: ignore[attr-defined]
            elif fault.kind == "depth":
                camera.faults.depth_error_scale = DEPTH_ERROR_SCALE
                camera.faults.depth_bias_m = DEPTH_BIAS_M
                camera.faults.hole_rate = DEPTH_HOLE_RATE

    def apply(self) -> None:
        t = self.world.time_s
        if self.ghosts:
            self.natnet.faults.ghost_drone = self.ghosts[0]
            self.natnet.faults.ghost_body = t >= GHOST_START_S
        if self.links and t >= LINK_LOSS_START_S:
            for drone_id in self.links:
                self.world.drones[drone_id].faults.link_lost = True  # type: ignore[attr-defined]
