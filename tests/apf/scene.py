"""Hand-made inputs for the APF tests: observations of the lab mock-up and an ideal point-mass lab.

The observation is what a camera on the APF +x side sees (the paper's single view): for each part the
face towards +x, with the centroid point P1 and four corners inset by 15 % of the box size, in the APF
frame (y and z of the world flipped, see sim/world.py).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from schemas.common import Header
from schemas.tello import CommandReply, DroneStatus, Go, Land, Takeoff
from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import CORNER_INSET, Detection, TargetObservation, TargetPoint
from services.apf.guidance import Guidance, GuidanceSettings
from services.tracker_bridge.config import DEFAULT_MOTIVE_TO_APF
from services.tracker_bridge.core import CoreSettings, TrackerCore
from sim.natnet.frames import to_motive_quaternion
from sim.world import WORLD_TO_APF, MockupGeometry, quaternion_xyzw, rotation_zyx

INSET = CORNER_INSET
FLOOR_APF_Z = 1.0
"""The lab floor, 1 m below the centroid (APF z points down)."""


def header(seq: int = 0, stamp_ns: int = 0) -> Header:
    return Header(stamp_mono_ns=stamp_ns, stamp_wall_ns=stamp_ns, seq=seq, frame_id="apf", source="test/0")


def face_points(center_world: np.ndarray, half: np.ndarray) -> list[TargetPoint]:
    """P1..P5 of the +x face of a box, in the APF frame."""
    face_x = center_world[0] + half[0]
    corner = (1.0 - 2.0 * INSET) * half
    points = [(face_x, 0.0, 0.0)] + [
        (face_x, sy * corner[1], sz * corner[2]) for sy, sz in ((1, 1), (-1, 1), (-1, -1), (1, -1))
    ]
    out = []
    for x, dy, dz in points:
        world = np.array([x, center_world[1] + dy, center_world[2] + dz])
        apf = WORLD_TO_APF @ world
        out.append(TargetPoint(float(apf[0]), float(apf[1]), float(apf[2]), True))
    return out


def mockup_observation(
    geometry: MockupGeometry | None = None, camera_id: str = "cam0", seq: int = 0, stamp_ns: int = 0
) -> TargetObservation:
    geometry = geometry or MockupGeometry()
    detections = []
    for part in geometry.parts():
        points = face_points(np.array(part.center_m), np.array(part.half_extents_m))
        detections.append(Detection(part=part.part, confidence=0.9, box_px=(0.0, 0.0, 10.0, 10.0), points=points))
    return TargetObservation(
        header=header(seq, stamp_ns),
        camera_id=camera_id,
        frame_seq=seq,
        capture_stamp_ns=stamp_ns,
        detections=detections,
    )


Quaternion = tuple[float, float, float, float]


def mocap_orientation(yaw_deg: float, pitch_deg: float = 0.0, roll_deg: float = 0.0) -> Quaternion:
    """The orientation the APF service receives for a drone turned by yaw_deg in the lab's world frame
    (anticlockwise seen from above; 0 faces the world's +x): the simulated lab's body quaternion, in
    Motive's axes as NatNet sends it, through the tracker bridge's default Motive -> APF transform."""
    world = quaternion_xyzw(rotation_zyx(math.radians(yaw_deg), math.radians(pitch_deg), math.radians(roll_deg)))
    bridge = TrackerCore(CoreSettings(bodies={}, rotation=tuple(DEFAULT_MOTIVE_TO_APF)))
    return bridge.quat_to_apf(to_motive_quaternion(world))


def flown_apf_m(yaw_deg: float, go: Go) -> np.ndarray:
    """The APF displacement (m) a Tello turned by yaw_deg in the world flies for `go`: x forward,
    y left, z up of its own body, as the real drone (and the `lab` world's) does."""
    body = np.array([go.x_cm, go.y_cm, go.z_cm], dtype=float) / 100
    return WORLD_TO_APF @ (rotation_zyx(math.radians(yaw_deg), 0.0, 0.0) @ body)


def chaser_states(
    positions: dict[str, np.ndarray],
    stamp_ns: int = 0,
    valid: bool = True,
    orientations: dict[str, Quaternion] | None = None,
    velocities: dict[str, np.ndarray] | None = None,
) -> ChaserStates:
    orientations, velocities = orientations or {}, velocities or {}
    bodies = [
        RigidBodyState(
            id=cid,
            position_m=tuple(float(v) for v in p),
            velocity_mps=tuple(float(v) for v in velocities.get(cid, (0.0, 0.0, 0.0))),
            orientation_xyzw=orientations.get(cid, (0.0, 0.0, 0.0, 1.0)),
            tracking_valid=valid,
            mocap_stamp_ns=stamp_ns,
        )
        for cid, p in positions.items()
    ]
    return ChaserStates(header=header(0, stamp_ns), chasers=bodies)


def status(
    drone_id: str,
    flying: bool = True,
    busy: bool = False,
    battery: int = 90,
    link_up: bool = True,
    last_command_id: int = -1,
) -> DroneStatus:
    return DroneStatus(
        header=header(),
        drone_id=drone_id,
        link_up=link_up,
        sdk_mode=True,
        flying=flying,
        busy=busy,
        battery_pct=battery,
        state_packets=10,
        last_command_id=last_command_id,
    )


def box_distance(point: np.ndarray, center: np.ndarray, half: np.ndarray) -> float:
    """Euclidean distance from a point to an axis-aligned box (0 inside)."""
    return float(np.linalg.norm(np.maximum(np.abs(point - center) - half, 0.0)))


@dataclass
class PointMassLab:
    """Ideal drones: a Go is applied at once as a displacement in the drone's body frame (turned by
    its yaw in the world, 0 unless yaw_deg says), Land drops the drone to the floor."""

    starts: dict[str, tuple[float, float, float]]
    settings: GuidanceSettings = field(default_factory=GuidanceSettings)
    geometry: MockupGeometry = field(default_factory=MockupGeometry)
    yaw_deg: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.guidance = Guidance(self.settings, itertools.count(1))
        self.positions = {cid: np.array(p, dtype=float) for cid, p in self.starts.items()}
        self.flying = dict.fromkeys(self.starts, False)
        self.paths: dict[str, list[np.ndarray]] = {cid: [p.copy()] for cid, p in self.positions.items()}
        self.events: list = []
        self.min_separation_m = np.inf
        self.commands = 0

    def run(self, max_s: float = 300.0) -> None:
        g, cycle_s = self.guidance, self.settings.mission.cycle_s
        out = g.start("m1", list(self.starts), 0.0)
        self._apply(out.commands, 0.0)
        now = 0.0
        while g.running and now < max_s:
            now += cycle_s
            g.on_observation(mockup_observation(self.geometry), now)
            orientations = {cid: mocap_orientation(yaw) for cid, yaw in self.yaw_deg.items()}
            g.on_chasers(chaser_states(self.positions, orientations=orientations), now)
            for cid in self.starts:
                g.on_status(status(cid, flying=self.flying[cid]), now)
            out = g.cycle(now)
            self.events += out.events
            self._apply(out.commands, now)
            self._check_separation()

    def _apply(self, commands: list, now: float) -> None:
        for command in commands:
            cid, action = command.drone_id, command.action
            if isinstance(action, Takeoff):
                self.flying[cid] = True
            elif isinstance(action, Go):
                self.commands += 1
                self.positions[cid] = self.positions[cid] + flown_apf_m(self.yaw_deg.get(cid, 0.0), action)
            elif isinstance(action, Land):
                self.flying[cid] = False
                self.positions[cid] = np.array([*self.positions[cid][:2], FLOOR_APF_Z])
            self.paths[cid].append(self.positions[cid].copy())
            reply = CommandReply(header=header(), drone_id=cid, command_id=command.command_id, outcome="ok")
            self.guidance.on_reply(reply, now)

    def _check_separation(self) -> None:
        up = [p for cid, p in self.positions.items() if self.flying[cid]]
        for a, b in itertools.combinations(up, 2):
            self.min_separation_m = min(self.min_separation_m, float(np.linalg.norm(a - b)))

    def panel_clearance_m(self) -> float:
        """Smallest distance of any recorded drone position to a solar panel box (APF frame)."""
        panels = [p for p in self.geometry.parts() if p.part == "solar_panel"]
        best = np.inf
        for path in self.paths.values():
            for point in path:
                for panel in panels:
                    center = WORLD_TO_APF @ np.array(panel.center_m)
                    best = min(best, box_distance(point, center, np.array(panel.half_extents_m)))
        return best
