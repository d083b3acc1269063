"""Hand-made inputs for the APF tests: the lab mock-up's messages (`sim.sample_messages`, re-exported here for the
tests), the orientation and flight of a yawed drone, and an ideal point-mass lab.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from schemas.frames import WORLD_TO_APF, quaternion_xyzw
from schemas.tello import CommandReply, Go, Land, Takeoff
from schemas.vision import CORNER_INSET
from services.apf.guidance import Guidance
from services.apf.settings import GuidanceSettings
from services.tracker_bridge.config import DEFAULT_MOTIVE_TO_APF
from services.tracker_bridge.core import CoreSettings, TrackerCore
from sim.natnet.frames import to_motive_quaternion
from sim.sample_messages import Quaternion, chaser_states, header, mockup_observation, status
from sim.world import MockupGeometry, rotation_zyx

INSET = CORNER_INSET
FLOOR_APF_Z = 1.0
"""The lab floor, 1 m below the centroid (APF z points down)."""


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
