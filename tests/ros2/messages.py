"""A short bus stream for the ROS 2 tests: the example messages of schemas.examples, varied so every
branch of the converter is taken (a stale and an untracked chaser, a detection with no valid point, a
guidance cycle without a centroid, a frame), plus messages no ROS topic carries."""

from __future__ import annotations

import msgspec

from schemas.common import Header, Message
from schemas.examples import EXAMPLES
from schemas.keys import Keys
from schemas.mission import GuidanceRecord, MissionEvent
from schemas.system import ClockTick
from schemas.tello import DroneStatus
from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import Detection, RgbdFrame, TargetObservation, TargetPoint

WALL0 = 1_797_000_000_000_000_000
"""Wall stamp of the first message; each later one is 10 ms on, as its monotonic stamp is."""


def _header(seq: int, frame_id: str = "apf") -> Header:
    mono = 1_000_000_000 + seq * 10_000_000
    return Header(stamp_mono_ns=mono, stamp_wall_ns=WALL0 + seq * 10_000_000, seq=seq, frame_id=frame_id, source="t/0")


def _body(chaser_id: str, seq: int, **changes: object) -> RigidBodyState:
    body = EXAMPLES[ChaserStates].chasers[0]  # type: ignore[attr-defined]
    return msgspec.structs.replace(
        body,
        id=chaser_id,
        position_m=(1.5 + 0.25 * seq, -0.5 if chaser_id == "d2" else 0.25, 0.125),
        orientation_xyzw=(0.0, 0.0, 0.38268343236508984, 0.9238795325112867),
        mocap_stamp_ns=_header(seq).stamp_mono_ns - 3_000_000,
        **changes,
    )


def stream(lab: str) -> list[tuple[str, Message]]:
    """(key, message) in publishing order."""
    keys = Keys(lab)
    out: list[tuple[str, Message]] = []
    for seq in range(3):
        bodies = [_body("d1", seq), _body("d2", seq, stale=seq == 1), _body("d3", seq, tracking_valid=seq != 2)]
        out.append((keys.chasers(), ChaserStates(header=_header(seq), chasers=bodies, target=None)))
    observation: TargetObservation = EXAMPLES[TargetObservation]  # type: ignore[assignment]
    blind = Detection(
        part="antenna", confidence=0.5, box_px=(0.0, 0.0, 1.0, 1.0), points=[TargetPoint(0.0, 0.0, 0.0, False)] * 5
    )
    off_centre = msgspec.structs.replace(
        observation.detections[0],
        part="body",
        points=[TargetPoint(0.0, 0.0, 0.0, False), *observation.detections[0].points[1:]],
    )
    out.append(
        (
            keys.observation("cam0"),
            msgspec.structs.replace(
                observation, header=_header(3), detections=[*observation.detections, blind, off_centre]
            ),
        )
    )
    out.append(
        (
            keys.observation("cam1"),
            msgspec.structs.replace(observation, header=_header(4), camera_id="cam1", camera_position_m=None),
        )
    )
    guidance: GuidanceRecord = EXAMPLES[GuidanceRecord]  # type: ignore[assignment]
    out.append((keys.guidance(), msgspec.structs.replace(guidance, header=_header(5))))
    out.append((keys.guidance(), msgspec.structs.replace(guidance, header=_header(6), cycle=4, centroid_m=None)))
    out.append((keys.events(), msgspec.structs.replace(EXAMPLES[MissionEvent], header=_header(7))))
    frame: RgbdFrame = EXAMPLES[RgbdFrame]  # type: ignore[assignment]
    out.append((keys.camera_frame("cam0"), msgspec.structs.replace(frame, header=_header(8, "camera"))))
    out.append((keys.clock(), ClockTick(header=_header(9, ""), sim_time_ns=_header(9).stamp_mono_ns)))
    out.append((keys.status("d3"), msgspec.structs.replace(EXAMPLES[DroneStatus], header=_header(10))))
    return out


def wall_of(header: Header, mono_ns: int) -> int:
    """What the ROS stamp of a monotonic stamp must be: written out here, not taken from the converter."""
    return header.stamp_wall_ns - header.stamp_mono_ns + mono_ns
