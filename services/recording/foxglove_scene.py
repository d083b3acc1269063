"""The Foxglove 3-D scene of a lab: bus messages in, Foxglove messages out. No I/O, no clock.

`SceneBuilder.on_message(key, message, log_time_ns)` returns what the message changes, as `SceneOutput`s
(a topic, a Foxglove message or a JSON dict, and the log time). The recorder writes them into every
recording (services.recording.record) and `marvin view` serves them live (services.recording.view), so
both show the same scene. Topics (independent of the lab, so one Foxglove layout fits every lab):

/marvin/scene                       SceneUpdate: entity `target` (the model as guidance built it: the body box,
                                    attractive nodes green, repulsive red, ports blue; from GuidanceRecord),
                                    `target/faces/<camera>` (each detected face as seen, panels orange, body
                                    grey; from TargetObservation), `chaser/<id>` (position, trail of the last
                                    `trail_length` fixes, heading arrow, the latest commanded move as a
                                    cyan arrow and a label; from ChaserStates and DroneCommand)
/marvin/tf                          FrameTransforms: world -> apf, apf -> camera/<id>
/marvin/log                         Log: mission events, refused or failed commands
/marvin/camera/<id>/detections      ImageAnnotations: each detection's box and label, stamped as the image
                                    of the frame it was found in (the `.../frame/color` CompressedImage)
/marvin/distance                    JSON: per chaser, its distance to the nearest port and to the centroid

Every entity is in the `apf` frame (schemas/frames.py) and stamped with its message's log time (when it
was received), the time base Foxglove plays a recording on.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from foxglove import messages as fg

from schemas.common import Message
from schemas.frames import WORLD_TO_APF, apf_from_body, quaternion_xyzw, yaw_from_quaternion
from schemas.mission import (
    Docked,
    Failed,
    Frozen,
    GuidanceRecord,
    Hold,
    InspectionOrbit,
    MissionEvent,
    MissionSummary,
    PhaseChanged,
)
from schemas.tello import CommandReply, DroneCommand, Go
from schemas.tracker import ChaserStates
from schemas.vision import RgbdFrame, TargetObservation

SCENE_TOPIC = "/marvin/scene"
TF_TOPIC = "/marvin/tf"
LOG_TOPIC = "/marvin/log"
DISTANCE_TOPIC = "/marvin/distance"
APF_FRAME = "apf"
WORLD_FRAME = "world"


def detections_topic(camera_id: str) -> str:
    return f"/marvin/camera/{camera_id}/detections"


def camera_frame(camera_id: str) -> str:
    return f"camera/{camera_id}"


DISTANCE_SCHEMA: dict[str, Any] = {
    "title": "marvin.ChaserDistance",
    "type": "object",
    "properties": {
        "timestamp": {
            "type": "object",
            "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}},
        },
        "to_port_m": {"type": "object", "additionalProperties": {"type": "number"}},
        "to_centroid_m": {"type": "object", "additionalProperties": {"type": "number"}},
    },
}
"""The schema of /marvin/distance: a plot reads `/marvin/distance.to_port_m.d1`."""


@dataclass(frozen=True)
class SceneOutput:
    topic: str
    message: Any
    """A Foxglove message (foxglove.messages, protobuf) or a dict (JSON, with `json_schema`)."""
    log_time_ns: int
    json_schema: dict[str, Any] | None = None


@dataclass(frozen=True)
class SceneSettings:
    trail_length: int = 200
    """Fixes kept per chaser trail (the tracker publishes at tens of Hz: some seconds of flight)."""
    inflation: float = 1.75
    """The target model's inflation (ModelSettings.inflation): the body box is the span of the attractive
    nodes shrunk back by it about the centroid."""
    world_every_s: float = 1.0
    """world -> apf is sent again this often (of log time), so a viewer that joins or seeks late has it."""
    camera_poses: Mapping[str, Sequence[Sequence[float]]] = field(default_factory=dict)
    """Per camera, its 4x4 camera-to-APF matrix (the vision service's extrinsics), when known. Otherwise the
    camera frame sits at TargetObservation.camera_position_m, looking at the target's centroid."""


_GREEN = fg.Color(r=0.1, g=0.8, b=0.2, a=1.0)
_RED = fg.Color(r=0.9, g=0.1, b=0.1, a=1.0)
_BLUE = fg.Color(r=0.1, g=0.3, b=1.0, a=1.0)
_GREY = fg.Color(r=0.6, g=0.6, b=0.6, a=0.35)
_CYAN = fg.Color(r=0.0, g=0.9, b=0.9, a=1.0)
_WHITE = fg.Color(r=1.0, g=1.0, b=1.0, a=1.0)
_CHASER_COLORS = (
    fg.Color(r=0.95, g=0.85, b=0.1, a=1.0),
    fg.Color(r=0.8, g=0.3, b=0.9, a=1.0),
    fg.Color(r=0.2, g=0.9, b=0.6, a=1.0),
    fg.Color(r=1.0, g=0.5, b=0.5, a=1.0),
)
_PART_RGB = {"body": (0.6, 0.6, 0.6), "solar_panel": (1.0, 0.55, 0.0)}
_OTHER_PART_RGB = (0.9, 0.1, 0.1)


def _part_color(part: str, alpha: float) -> fg.Color:
    r, g, b = _PART_RGB.get(part, _OTHER_PART_RGB)
    return fg.Color(r=r, g=g, b=b, a=alpha)


_NODE_SIZE_M = 0.05
_PORT_SIZE_M = 0.09
_CHASER_SIZE_M = 0.18
"""A Tello's span."""


def stamp(ns: int) -> fg.Timestamp:
    return fg.Timestamp(int(ns) // 1_000_000_000, int(ns) % 1_000_000_000)


def _vec(p: Sequence[float]) -> fg.Vector3:
    return fg.Vector3(x=float(p[0]), y=float(p[1]), z=float(p[2]))


def _point(p: Sequence[float]) -> fg.Point3:
    return fg.Point3(x=float(p[0]), y=float(p[1]), z=float(p[2]))


def _quat(q: Sequence[float]) -> fg.Quaternion:
    return fg.Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3]))


_IDENTITY = (0.0, 0.0, 0.0, 1.0)


def _pose(position: Sequence[float], orientation: Sequence[float] = _IDENTITY) -> fg.Pose:
    return fg.Pose(position=_vec(position), orientation=_quat(orientation))


def _yaw_quaternion(yaw_rad: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw_rad / 2.0), math.cos(yaw_rad / 2.0))


def look_at(camera_m: Sequence[float], target_m: Sequence[float]) -> tuple[float, float, float, float]:
    """The rotation (APF) of an optical frame (z forward, x right, y down in the image) at `camera_m` that
    looks at `target_m` with its image's up as close to the APF's up (-z) as the view allows."""
    forward = np.asarray(target_m, dtype=np.float64) - np.asarray(camera_m, dtype=np.float64)
    norm = float(np.linalg.norm(forward))
    if norm < 1e-9:
        return _IDENTITY
    z = forward / norm
    down = np.array([0.0, 0.0, 1.0])  # APF z points down
    x = np.cross(down, z)
    if np.linalg.norm(x) < 1e-6:  # looking straight up or down: any right will do
        x = np.cross(np.array([1.0, 0.0, 0.0]), z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return quaternion_xyzw(np.column_stack([x, y, z]))


def face_corners(points: Sequence[Any], inset: float = 0.15) -> np.ndarray | None:
    """A detection's face as four 3-D corners from P1 (centre) and P2..P5 (inset corners), or None when a
    corner or the centre is not valid: vision puts P2..P5 at (1 - 2 inset) of the half extents."""
    if not all(p.valid for p in points):
        return None
    pts = np.array([(p.x_m, p.y_m, p.z_m) for p in points], dtype=np.float64)
    return pts[0] + (pts[1:] - pts[0]) / (1.0 - 2.0 * inset)


class SceneBuilder:
    """Remembers what the scene needs between messages (trails, latest moves, the model's centroid)."""

    def __init__(self, settings: SceneSettings | None = None) -> None:
        self.settings = settings or SceneSettings()
        self._trails: dict[str, deque[tuple[float, float, float]]] = {}
        self._moves: dict[str, DroneCommand] = {}
        self._chasers: dict[str, tuple[tuple[float, float, float], float]] = {}
        """Per chaser, its last position (APF) and heading."""
        self._colors: dict[str, fg.Color] = {}
        self._centroid: np.ndarray | None = None
        self._ports: np.ndarray = np.zeros((0, 3))
        self._frame_stamps: dict[str, deque[tuple[int, int]]] = {}
        """Per camera, (frame_seq, image timestamp) of its recent frames, to stamp detections as their image."""
        self._world_sent_ns: int | None = None

    def on_message(self, key: str, message: Message, log_time_ns: int) -> list[SceneOutput]:
        out: list[SceneOutput] = []
        if self._world_sent_ns is None or log_time_ns - self._world_sent_ns >= self.settings.world_every_s * 1e9:
            self._world_sent_ns = log_time_ns
            out.append(SceneOutput(TF_TOPIC, self._world_transform(log_time_ns), log_time_ns))
        if isinstance(message, GuidanceRecord):
            out += self._on_guidance(message, log_time_ns)
        elif isinstance(message, TargetObservation):
            out += self._on_observation(message, log_time_ns)
        elif isinstance(message, ChaserStates):
            out += self._on_chasers(message, log_time_ns)
        elif isinstance(message, DroneCommand):
            out += self._on_command(message, log_time_ns)
        elif isinstance(message, MissionEvent):
            out.append(SceneOutput(LOG_TOPIC, self._event_log(message, log_time_ns), log_time_ns))
        elif isinstance(message, CommandReply) and message.outcome != "ok":
            text = f"{message.drone_id} command {message.command_id}: {message.outcome} {message.detail}".strip()
            log = fg.Log(timestamp=stamp(log_time_ns), level=fg.LogLevel.Warning, message=text, name="gateway")
            out.append(SceneOutput(LOG_TOPIC, log, log_time_ns))
        elif isinstance(message, RgbdFrame):
            seen = self._frame_stamps.setdefault(message.camera_id, deque(maxlen=64))
            seen.append((message.frame_seq, message.header.stamp_mono_ns))
        return out

    # ---- the frames ------------------------------------------------------------------------------

    @staticmethod
    def _world_transform(log_time_ns: int) -> fg.FrameTransforms:
        return fg.FrameTransforms(
            transforms=[
                fg.FrameTransform(
                    timestamp=stamp(log_time_ns),
                    parent_frame_id=WORLD_FRAME,
                    child_frame_id=APF_FRAME,
                    translation=_vec((0.0, 0.0, 0.0)),
                    # The APF frame is the world turned 180 deg about x, both origins shared (schemas/frames.py).
                    rotation=_quat(quaternion_xyzw(WORLD_TO_APF.T)),
                )
            ]
        )

    def _camera_transform(self, observation: TargetObservation, log_time_ns: int) -> fg.FrameTransforms | None:
        pose = self.settings.camera_poses.get(observation.camera_id)
        if pose is not None:
            matrix = np.asarray(pose, dtype=np.float64)
            translation, rotation = matrix[:3, 3], quaternion_xyzw(matrix[:3, :3])
        elif observation.camera_position_m is not None:
            translation = np.asarray(observation.camera_position_m)
            aim = self._centroid if self._centroid is not None else np.zeros(3)
            rotation = look_at(translation, aim)
        else:
            return None
        return fg.FrameTransforms(
            transforms=[
                fg.FrameTransform(
                    timestamp=stamp(log_time_ns),
                    parent_frame_id=APF_FRAME,
                    child_frame_id=camera_frame(observation.camera_id),
                    translation=_vec(translation),
                    rotation=_quat(rotation),
                )
            ]
        )

    # ---- the target ------------------------------------------------------------------------------

    def _on_guidance(self, record: GuidanceRecord, log_time_ns: int) -> list[SceneOutput]:
        out: list[SceneOutput] = []
        if record.centroid_m is not None:
            self._centroid = np.asarray(record.centroid_m, dtype=np.float64)
            self._ports = np.asarray(record.ports_m, dtype=np.float64).reshape(-1, 3)
            out.append(
                SceneOutput(SCENE_TOPIC, fg.SceneUpdate(entities=[self._target(record, log_time_ns)]), log_time_ns)
            )
        distances = self._distances(record)
        if distances is not None:
            out.append(
                SceneOutput(
                    DISTANCE_TOPIC, distances | {"timestamp": _json_stamp(log_time_ns)}, log_time_ns, DISTANCE_SCHEMA
                )
            )
        return out

    def _target(self, record: GuidanceRecord, log_time_ns: int) -> fg.SceneEntity:
        centroid = np.asarray(record.centroid_m, dtype=np.float64)
        spheres = [
            fg.SpherePrimitive(pose=_pose(p), size=_vec((_NODE_SIZE_M,) * 3), color=_GREEN) for p in record.attractive_m
        ]
        spheres += [
            fg.SpherePrimitive(pose=_pose(p), size=_vec((_NODE_SIZE_M,) * 3), color=_RED) for p in record.repulsive_m
        ]
        spheres += [
            fg.SpherePrimitive(pose=_pose(p), size=_vec((_PORT_SIZE_M,) * 3), color=_BLUE) for p in record.ports_m
        ]
        spheres.append(fg.SpherePrimitive(pose=_pose(centroid), size=_vec((0.03,) * 3), color=_WHITE))
        cubes = []
        half = self.body_half_extents(record)
        if half is not None:
            cubes.append(fg.CubePrimitive(pose=_pose(centroid), size=_vec(2.0 * half), color=_GREY))
        texts = [
            fg.TextPrimitive(
                pose=_pose(p), billboard=True, font_size=14.0, scale_invariant=True, color=_BLUE, text=f"port {k}"
            )
            for k, p in enumerate(record.ports_m)
        ]
        return fg.SceneEntity(
            timestamp=stamp(log_time_ns),
            frame_id=APF_FRAME,
            id="target",
            spheres=spheres,
            cubes=cubes,
            texts=texts,
            metadata=[
                fg.KeyValuePair(key="mission_id", value=record.mission_id),
                fg.KeyValuePair(key="cycle", value=str(record.cycle)),
            ],
        )

    def body_half_extents(self, record: GuidanceRecord) -> np.ndarray | None:
        """The body box guidance built: the attractive nodes (body points, the mirrored face, the adjacent
        face centres and the ports, all inflated about the centroid) shrunk back by the inflation."""
        if record.centroid_m is None or not record.attractive_m:
            return None
        centroid = np.asarray(record.centroid_m, dtype=np.float64)
        nodes = np.asarray(record.attractive_m, dtype=np.float64).reshape(-1, 3)
        half = np.abs(nodes - centroid).max(axis=0) / self.settings.inflation
        return half if np.isfinite(half).all() and (half > 0).all() else None

    def _distances(self, record: GuidanceRecord) -> dict[str, Any] | None:
        if record.centroid_m is None or not record.chasers:
            return None
        centroid = np.asarray(record.centroid_m, dtype=np.float64)
        to_port: dict[str, float] = {}
        to_centroid: dict[str, float] = {}
        for chaser in record.chasers:
            p = np.asarray(chaser.position_m, dtype=np.float64)
            to_centroid[chaser.chaser_id] = float(np.linalg.norm(p - centroid))
            if len(self._ports):
                to_port[chaser.chaser_id] = float(np.linalg.norm(self._ports - p, axis=1).min())
        return {"to_port_m": to_port, "to_centroid_m": to_centroid}

    def _on_observation(self, observation: TargetObservation, log_time_ns: int) -> list[SceneOutput]:
        out: list[SceneOutput] = []
        transform = self._camera_transform(observation, log_time_ns)
        if transform is not None:
            out.append(SceneOutput(TF_TOPIC, transform, log_time_ns))
        lines = []
        for detection in observation.detections:
            corners = face_corners(detection.points)
            if corners is None:
                continue
            lines.append(
                fg.LinePrimitive(
                    type=fg.LinePrimitiveLineType.LineLoop,
                    pose=_pose((0.0, 0.0, 0.0)),
                    thickness=0.01,
                    points=[_point(c) for c in corners],
                    color=_part_color(detection.part, 0.9),
                )
            )
        faces = fg.SceneEntity(
            timestamp=stamp(log_time_ns), frame_id=APF_FRAME, id=f"target/faces/{observation.camera_id}", lines=lines
        )
        out.append(SceneOutput(SCENE_TOPIC, fg.SceneUpdate(entities=[faces]), log_time_ns))
        out.append(SceneOutput(detections_topic(observation.camera_id), self._annotations(observation), log_time_ns))
        return out

    def image_stamp_ns(self, observation: TargetObservation) -> int:
        """The timestamp of the image the detections were found in, so Foxglove draws them over that image:
        its frame's header stamp where that frame was seen, else the capture stamp."""
        for seq, image_ns in self._frame_stamps.get(observation.camera_id, ()):
            if seq == observation.frame_seq:
                return image_ns
        return observation.capture_stamp_ns

    def _annotations(self, observation: TargetObservation) -> fg.ImageAnnotations:
        when = stamp(self.image_stamp_ns(observation))
        boxes, labels = [], []
        for detection in observation.detections:
            x1, y1, x2, y2 = detection.box_px
            outline = _part_color(detection.part, 1.0)
            boxes.append(
                fg.PointsAnnotation(
                    timestamp=when,
                    type=fg.PointsAnnotationType.LineLoop,
                    points=[fg.Point2(x=x1, y=y1), fg.Point2(x=x2, y=y1), fg.Point2(x=x2, y=y2), fg.Point2(x=x1, y=y2)],
                    outline_color=outline,
                    thickness=2.0,
                )
            )
            labels.append(
                fg.TextAnnotation(
                    timestamp=when,
                    position=fg.Point2(x=x1, y=max(0.0, y1 - 4.0)),
                    text=f"{detection.part} {detection.confidence:.2f}",
                    font_size=12.0,
                    text_color=outline,
                    background_color=fg.Color(r=0.0, g=0.0, b=0.0, a=0.5),
                )
            )
        return fg.ImageAnnotations(timestamp=when, points=boxes, texts=labels)

    # ---- the chasers -----------------------------------------------------------------------------

    def _on_chasers(self, states: ChaserStates, log_time_ns: int) -> list[SceneOutput]:
        entities = []
        for body in states.chasers:
            if not body.tracking_valid or body.stale:
                continue
            position = (float(body.position_m[0]), float(body.position_m[1]), float(body.position_m[2]))
            trail = self._trails.setdefault(body.id, deque(maxlen=self.settings.trail_length))
            trail.append(position)
            self._chasers[body.id] = (position, yaw_from_quaternion(body.orientation_xyzw))
            entities.append(self._chaser(body.id, log_time_ns))
        if not entities:
            return []
        return [SceneOutput(SCENE_TOPIC, fg.SceneUpdate(entities=entities), log_time_ns)]

    def _on_command(self, command: DroneCommand, log_time_ns: int) -> list[SceneOutput]:
        self._moves[command.drone_id] = command
        if command.drone_id not in self._chasers:
            return []
        return [
            SceneOutput(
                SCENE_TOPIC, fg.SceneUpdate(entities=[self._chaser(command.drone_id, log_time_ns)]), log_time_ns
            )
        ]

    def _color(self, chaser_id: str) -> fg.Color:
        if chaser_id not in self._colors:
            self._colors[chaser_id] = _CHASER_COLORS[len(self._colors) % len(_CHASER_COLORS)]
        return self._colors[chaser_id]

    def _chaser(self, chaser_id: str, log_time_ns: int) -> fg.SceneEntity:
        position, yaw = self._chasers[chaser_id]
        color = self._color(chaser_id)
        heading = _yaw_quaternion(yaw)
        arrows = [
            fg.ArrowPrimitive(
                pose=_pose(position, heading),
                shaft_length=0.15,
                shaft_diameter=0.02,
                head_length=0.06,
                head_diameter=0.05,
                color=color,
            )
        ]
        label = chaser_id
        command = self._moves.get(chaser_id)
        if command is not None:
            action = command.action
            if isinstance(action, Go):
                move = apf_from_body(yaw, np.array([action.x_cm, action.y_cm, action.z_cm], dtype=np.float64) / 100.0)
                length = float(np.linalg.norm(move))
                if length > 1e-6:
                    arrows.append(
                        fg.ArrowPrimitive(
                            pose=_pose(position, _direction_quaternion(move / length)),
                            shaft_length=max(0.0, length - 0.05),
                            shaft_diameter=0.012,
                            head_length=min(0.05, length),
                            head_diameter=0.04,
                            color=_CYAN,
                        )
                    )
                label += f" go {action.x_cm} {action.y_cm} {action.z_cm} @{action.speed_cmps}"
            else:
                label += f" {type(action).__name__.lower()}"
        trail = self._trails.get(chaser_id, ())
        lines = []
        if len(trail) >= 2:
            lines.append(
                fg.LinePrimitive(
                    type=fg.LinePrimitiveLineType.LineStrip,
                    pose=_pose((0.0, 0.0, 0.0)),
                    thickness=0.01,
                    points=[_point(p) for p in trail],
                    color=color,
                )
            )
        return fg.SceneEntity(
            timestamp=stamp(log_time_ns),
            frame_id=APF_FRAME,
            id=f"chaser/{chaser_id}",
            cubes=[
                fg.CubePrimitive(
                    pose=_pose(position, heading), size=_vec((_CHASER_SIZE_M, _CHASER_SIZE_M, 0.05)), color=color
                )
            ],
            arrows=arrows,
            lines=lines,
            texts=[
                fg.TextPrimitive(
                    pose=_pose((position[0], position[1], position[2] - 0.15)),
                    billboard=True,
                    font_size=14.0,
                    scale_invariant=True,
                    color=color,
                    text=label,
                )
            ],
        )

    # ---- the log ---------------------------------------------------------------------------------

    @staticmethod
    def _event_log(message: MissionEvent, log_time_ns: int) -> fg.Log:
        event = message.event
        level = fg.LogLevel.Info
        if isinstance(event, PhaseChanged):
            text = f"{event.chaser_id}: {event.previous} -> {event.phase} {event.reason}".strip()
        elif isinstance(event, Docked):
            text = (
                f"{event.chaser_id} docked at port {event.port} "
                f"({event.distance_m:.2f} m, {event.time_to_dock_s:.1f} s)"
            )
        elif isinstance(event, Frozen):
            text = f"{', '.join(event.chaser_ids)} frozen while {event.by} docks"
        elif isinstance(event, InspectionOrbit):
            text = f"{event.chaser_id}: inspection orbit after {event.stuck_cycles} stuck cycles"
            level = fg.LogLevel.Warning
        elif isinstance(event, Failed):
            text = f"{event.chaser_id} failed: {event.reason}"
            level = fg.LogLevel.Error
        elif isinstance(event, Hold):
            text = f"hold {'starts' if event.held else 'ends'}: {event.reason}"
            level = fg.LogLevel.Warning if event.held else fg.LogLevel.Info
        elif isinstance(event, MissionSummary):
            outcomes = ", ".join(f"{c.chaser_id} {c.outcome}" for c in event.chasers)
            text = f"mission {event.mission_id} ended after {event.duration_s:.1f} s: {outcomes}"
        else:
            text = repr(event)
        return fg.Log(timestamp=stamp(log_time_ns), level=level, message=text, name=f"apf {message.mission_id}")


def _direction_quaternion(direction: np.ndarray) -> tuple[float, float, float, float]:
    """The rotation taking +x onto the unit vector `direction` (an arrow points along its pose's x)."""
    x = np.array([1.0, 0.0, 0.0])
    axis = np.cross(x, direction)
    s = float(np.linalg.norm(axis))
    c = float(np.dot(x, direction))
    if s < 1e-9:
        return _IDENTITY if c > 0 else (0.0, 0.0, 1.0, 0.0)
    axis /= s
    angle = math.atan2(s, c)
    half = math.sin(angle / 2.0)
    return (float(axis[0] * half), float(axis[1] * half), float(axis[2] * half), math.cos(angle / 2.0))


def _json_stamp(ns: int) -> dict[str, int]:
    return {"sec": int(ns) // 1_000_000_000, "nsec": int(ns) % 1_000_000_000}


__all__ = [
    "DISTANCE_SCHEMA",
    "DISTANCE_TOPIC",
    "LOG_TOPIC",
    "SCENE_TOPIC",
    "TF_TOPIC",
    "SceneBuilder",
    "SceneOutput",
    "SceneSettings",
    "detections_topic",
    "face_corners",
    "look_at",
]
