"""Hand-made messages of the simulated lab's scene, exact and noise-free, for driving a core without the lab.

The observation is what a camera on the APF +x side sees (the paper's single view): for each part of the
mock-up the face towards +x, with the centroid point P1 and four corners inset by `INSET` of the box
size, in the APF frame (`schemas.frames`). Chaser states and drone statuses carry exactly what they are
given. The APF tests and `bench/apf.py` build their inputs from these.
"""

from __future__ import annotations

import numpy as np

from schemas.common import Header
from schemas.frames import WORLD_TO_APF
from schemas.tello import DroneStatus
from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import Detection, TargetObservation, TargetPoint
from sim.world import MockupGeometry

INSET = 0.15
"""The corners' inset, a share of the box size on each side (as vision places them)."""

Quaternion = tuple[float, float, float, float]


def header(seq: int = 0, stamp_ns: int = 0) -> Header:
    return Header(stamp_mono_ns=stamp_ns, stamp_wall_ns=stamp_ns, seq=seq, frame_id="apf", source="scene/0")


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
    height_cm: int = 80,
) -> DroneStatus:
    """A gateway's status of a drone; height_cm: its state's `h` (80: a Tello's takeoff height)."""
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
        height_cm=height_cm if flying else 0,
    )
