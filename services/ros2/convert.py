"""Bus message -> ROS 2 messages: the one mapping the bag exporter and the live bridge share. Pure: no
sockets, no clock; an image encoder is injected where raw frames must become JPEG.

Topics and types:

- `/marvin/chasers`                        geometry_msgs/msg/PoseArray, every validly tracked chaser
- `/marvin/chasers/<id>`                   geometry_msgs/msg/PoseStamped, one chaser
- `/marvin/target`                         visualization_msgs/msg/MarkerArray, the target model guidance built
- `/marvin/cameras/<camera>/detections`    vision_msgs/msg/Detection3DArray
- `/marvin/cameras/<camera>/image/compressed`  sensor_msgs/msg/CompressedImage
- `/marvin/events`                         std_msgs/msg/String, the mission event as JSON
- `/tf`                                    tf2_msgs/msg/TFMessage: world -> apf -> each camera, apf -> each chaser

Frames (schemas/frames.py): `world` is the lab, z up; `apf` is the world turned 180 deg about x with the
same origin, and is the frame of every spatial field on the bus; each chaser's frame is named by its id
and each camera's by its camera id. A camera's orientation is not on the bus, so its frame carries the
camera's position with the apf frame's axes.

Stamps are the publisher's wall clock (epoch, as ROS time is) at the moment the data was taken: a bus
message carries its publisher's monotonic stamp and wall stamp taken together, so a capture or mocap
stamp on the monotonic clock maps to wall time by their difference (`wall_ns`). Chasers that are not
validly tracked, or stale, are left out of the poses and the tree (their pose must not be used); a
detection none of whose points deprojected is left out of its array.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import msgspec
import numpy as np
from rosbags.typesys.store import Typestore

from schemas.common import Header, Message
from schemas.frames import WORLD_TO_APF, quaternion_xyzw
from schemas.mission import GuidanceRecord, MissionEvent
from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import Detection, RgbdFrame, TargetObservation
from services.ros2.rmw_zenoh import Qos

ROOT = "/marvin"
TF_TOPIC = "/tf"
WORLD_FRAME = "world"
APF_FRAME = "apf"

POSE_ARRAY = "geometry_msgs/msg/PoseArray"
POSE_STAMPED = "geometry_msgs/msg/PoseStamped"
MARKER_ARRAY = "visualization_msgs/msg/MarkerArray"
DETECTIONS = "vision_msgs/msg/Detection3DArray"
COMPRESSED_IMAGE = "sensor_msgs/msg/CompressedImage"
STRING = "std_msgs/msg/String"
TF_MESSAGE = "tf2_msgs/msg/TFMessage"

MARKER_SCALE_M = 0.08
"""Diameter of the spheres drawn for the target model's nodes and ports."""
_MARKER_COLOURS = {  # namespace -> RGBA
    "attractive": (0.2, 0.8, 0.2, 1.0),
    "repulsive": (0.9, 0.2, 0.2, 1.0),
    "ports": (0.2, 0.4, 1.0, 1.0),
    "centroid": (1.0, 1.0, 1.0, 1.0),
}

TF_DEPTH = 100
"""tf2's own broadcasters keep 100 transforms; every other topic keeps rclcpp's usual 10."""
TOPIC_DEPTH = 10


def offered_qos(topic: str) -> Qos:
    """The QoS a topic is offered with, live (the bridge's publishers and their tokens) and in exported bags:
    reliable and volatile, as rclcpp's default publisher and tf2's broadcaster offer theirs."""
    return Qos(depth=TF_DEPTH if topic == TF_TOPIC else TOPIC_DEPTH)


JpegEncoder = Callable[[RgbdFrame], bytes | None]
"""Colour of a raw frame -> JPEG bytes (None: not encodable)."""


@dataclass(frozen=True)
class RosMessage:
    """One ROS message for one topic, as a rosbags message object of `msgtype`."""

    topic: str
    msgtype: str
    message: Any


def ros_name(value: str) -> str:
    """An id as a ROS name token: letters, digits and `_`, not starting with a digit (bus ids may carry
    `.` and `-`, which ROS names do not allow)."""
    token = re.sub(r"[^A-Za-z0-9_]", "_", value)
    return token if token and not token[0].isdigit() else f"_{token}"


def chaser_topic(chaser_id: str) -> str:
    return f"{ROOT}/chasers/{ros_name(chaser_id)}"


def detections_topic(camera_id: str) -> str:
    return f"{ROOT}/cameras/{ros_name(camera_id)}/detections"


def image_topic(camera_id: str) -> str:
    return f"{ROOT}/cameras/{ros_name(camera_id)}/image/compressed"


def wall_ns(header: Header, mono_ns: int) -> int:
    """A stamp on the publisher's monotonic clock -> its wall clock, by the header's pair of stamps."""
    return max(0, header.stamp_wall_ns + (mono_ns - header.stamp_mono_ns))


APF_IN_WORLD_XYZW = quaternion_xyzw(WORLD_TO_APF.T)
"""The apf frame's orientation in the world (p_world = WORLD_TO_APF.T @ p_apf): 180 deg about x."""


class Converter:
    """Bus messages -> `RosMessage`s, built with one typestore's classes."""

    def __init__(self, store: Typestore, encode_jpeg: JpegEncoder | None = None) -> None:
        self._types = store.types
        self._encode_jpeg = encode_jpeg

    def convert(self, message: Message) -> list[RosMessage]:
        """Every ROS message one bus message maps to; [] for a message no ROS topic carries."""
        if isinstance(message, ChaserStates):
            return self.chasers(message)
        if isinstance(message, TargetObservation):
            return self.observation(message)
        if isinstance(message, GuidanceRecord):
            return [self.target_model(message)]
        if isinstance(message, MissionEvent):
            return [self.event(message)]
        if isinstance(message, RgbdFrame):
            jpeg = self._encode_jpeg(message) if self._encode_jpeg is not None else None
            if jpeg is None:
                return []
            return [self.image(message.camera_id, wall_ns(message.header, message.capture_stamp_ns), "jpeg", jpeg)]
        return []

    # --- building blocks -------------------------------------------------------------------------

    def _header(self, stamp_ns: int, frame_id: str) -> Any:
        t = self._types
        stamp = t["builtin_interfaces/msg/Time"](sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
        return t["std_msgs/msg/Header"](stamp=stamp, frame_id=frame_id)

    def _point(self, xyz: Sequence[float]) -> Any:
        return self._types["geometry_msgs/msg/Point"](x=float(xyz[0]), y=float(xyz[1]), z=float(xyz[2]))

    def _vector(self, xyz: Sequence[float]) -> Any:
        return self._types["geometry_msgs/msg/Vector3"](x=float(xyz[0]), y=float(xyz[1]), z=float(xyz[2]))

    def _quaternion(self, xyzw: Sequence[float]) -> Any:
        x, y, z, w = (float(v) for v in xyzw)
        return self._types["geometry_msgs/msg/Quaternion"](x=x, y=y, z=z, w=w)

    def _pose(self, xyz: Sequence[float], xyzw: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> Any:
        return self._types["geometry_msgs/msg/Pose"](position=self._point(xyz), orientation=self._quaternion(xyzw))

    def _transform(self, header: Any, child: str, xyz: Sequence[float], xyzw: Sequence[float]) -> Any:
        t = self._types
        transform = t["geometry_msgs/msg/Transform"](translation=self._vector(xyz), rotation=self._quaternion(xyzw))
        return t["geometry_msgs/msg/TransformStamped"](header=header, child_frame_id=child, transform=transform)

    def _tf(self, transforms: list[Any]) -> RosMessage:
        return RosMessage(TF_TOPIC, TF_MESSAGE, self._types[TF_MESSAGE](transforms=transforms))

    # --- per bus message -------------------------------------------------------------------------

    def chasers(self, message: ChaserStates) -> list[RosMessage]:
        """The tracked chasers' poses (array and one topic each) and their frames in the tree."""
        t = self._types
        frame = message.header.frame_id or APF_FRAME
        bodies = [b for b in message.chasers if b.tracking_valid and not b.stale]
        stamp = wall_ns(message.header, max((b.mocap_stamp_ns for b in bodies), default=message.header.stamp_mono_ns))
        header = self._header(stamp, frame)
        out = [RosMessage(f"{ROOT}/chasers", POSE_ARRAY, t[POSE_ARRAY](header=header, poses=self._poses(bodies)))]
        transforms = [self._transform(self._header(stamp, WORLD_FRAME), frame, (0.0, 0.0, 0.0), APF_IN_WORLD_XYZW)]
        for body in bodies:
            body_header = self._header(wall_ns(message.header, body.mocap_stamp_ns), frame)
            pose = self._pose(body.position_m, body.orientation_xyzw)
            out.append(RosMessage(chaser_topic(body.id), POSE_STAMPED, t[POSE_STAMPED](header=body_header, pose=pose)))
            transforms.append(self._transform(body_header, ros_name(body.id), body.position_m, body.orientation_xyzw))
        out.append(self._tf(transforms))
        return out

    def _poses(self, bodies: list[RigidBodyState]) -> list[Any]:
        return [self._pose(b.position_m, b.orientation_xyzw) for b in bodies]

    def observation(self, message: TargetObservation) -> list[RosMessage]:
        """One camera frame's detections, and the camera's frame in the tree where its position is known."""
        t = self._types
        frame = message.header.frame_id or APF_FRAME
        header = self._header(wall_ns(message.header, message.capture_stamp_ns), frame)
        detections = [d for d in (self._detection(header, d) for d in message.detections) if d is not None]
        out = [
            RosMessage(
                detections_topic(message.camera_id), DETECTIONS, t[DETECTIONS](header=header, detections=detections)
            )
        ]
        if message.camera_position_m is not None:
            camera = self._transform(
                header, ros_name(message.camera_id), message.camera_position_m, (0.0, 0.0, 0.0, 1.0)
            )
            out.append(self._tf([camera]))
        return out

    def _detection(self, header: Any, detection: Detection) -> Any | None:
        """A detection's box around its deprojected points, centred on its centroid (P1) when that is
        valid, else on the valid points' mean; None when no point deprojected."""
        t = self._types
        valid = np.array([(p.x_m, p.y_m, p.z_m) for p in detection.points if p.valid], dtype=np.float64)
        if len(valid) == 0:
            return None
        centroid = detection.points[0]
        centre = (centroid.x_m, centroid.y_m, centroid.z_m) if centroid.valid else tuple(valid.mean(axis=0))
        size = valid.max(axis=0) - valid.min(axis=0)
        pose = self._pose(centre)
        hypothesis = t["vision_msgs/msg/ObjectHypothesisWithPose"](
            hypothesis=t["vision_msgs/msg/ObjectHypothesis"](
                class_id=detection.part, score=float(detection.confidence)
            ),
            pose=t["geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=np.zeros(36, dtype=np.float64)),
        )
        bbox = t["vision_msgs/msg/BoundingBox3D"](center=self._pose(centre), size=self._vector(size))
        return t["vision_msgs/msg/Detection3D"](header=header, results=[hypothesis], bbox=bbox, id="")

    def target_model(self, message: GuidanceRecord) -> RosMessage:
        """The attractive and repulsive nodes, the ports and the centroid guidance used this cycle."""
        header = self._header(message.header.stamp_wall_ns, message.header.frame_id or APF_FRAME)
        markers = [
            self._spheres(header, 0, "attractive", message.attractive_m),
            self._spheres(header, 1, "repulsive", message.repulsive_m),
            self._spheres(header, 2, "ports", message.ports_m),
            self._centroid(header, message.centroid_m),
        ]
        return RosMessage(f"{ROOT}/target", MARKER_ARRAY, self._types[MARKER_ARRAY](markers=markers))

    def _marker(self, header: Any, marker_id: int, ns: str, kind: int, action: int, **fields: Any) -> Any:
        t = self._types
        marker = t["visualization_msgs/msg/Marker"]
        r, g, b, a = _MARKER_COLOURS[ns]
        values: dict[str, Any] = {
            "header": header,
            "ns": ns,
            "id": marker_id,
            "type": kind,
            "action": action,
            "pose": self._pose((0.0, 0.0, 0.0)),
            "scale": self._vector((MARKER_SCALE_M,) * 3),
            "color": t["std_msgs/msg/ColorRGBA"](r=r, g=g, b=b, a=a),
            "lifetime": t["builtin_interfaces/msg/Duration"](sec=0, nanosec=0),
            "frame_locked": False,
            "points": [],
            "colors": [],
            "texture_resource": "",
            "texture": t[COMPRESSED_IMAGE](header=self._header(0, ""), format="", data=np.zeros(0, dtype=np.uint8)),
            "uv_coordinates": [],
            "text": "",
            "mesh_resource": "",
            "mesh_file": t["visualization_msgs/msg/MeshFile"](filename="", data=np.zeros(0, dtype=np.uint8)),
            "mesh_use_embedded_materials": False,
        }
        values.update(fields)
        return marker(**values)

    def _spheres(self, header: Any, marker_id: int, ns: str, points: list[tuple[float, float, float]]) -> Any:
        kind = self._types["visualization_msgs/msg/Marker"].SPHERE_LIST
        add = self._types["visualization_msgs/msg/Marker"].ADD
        return self._marker(header, marker_id, ns, kind, add, points=[self._point(p) for p in points])

    def _centroid(self, header: Any, centroid: tuple[float, float, float] | None) -> Any:
        marker = self._types["visualization_msgs/msg/Marker"]
        if centroid is None:  # guidance has no centroid this cycle: take the last one away
            return self._marker(header, 3, "centroid", marker.SPHERE, marker.DELETE)
        return self._marker(header, 3, "centroid", marker.SPHERE, marker.ADD, pose=self._pose(centroid))

    def event(self, message: MissionEvent) -> RosMessage:
        """The event as JSON (its `type` tag names the kind), with the mission it belongs to."""
        text = msgspec.json.encode({"mission_id": message.mission_id, "event": message.event}).decode()
        return RosMessage(f"{ROOT}/events", STRING, self._types[STRING](data=text))

    def image(self, camera_id: str, stamp_ns: int, fmt: str, data: bytes) -> RosMessage:
        """One camera frame, already compressed (`fmt` as sensor_msgs names it: `jpeg`, `png`)."""
        header = self._header(stamp_ns, ros_name(camera_id))
        image = self._types[COMPRESSED_IMAGE](header=header, format=fmt, data=np.frombuffer(data, dtype=np.uint8))
        return RosMessage(image_topic(camera_id), COMPRESSED_IMAGE, image)
