"""The scene builder: the target model as guidance built it, each chaser with its trail, heading and latest
move, detections drawn over their own image, events as log lines, and the frames between world, apf and
the cameras. Pure: messages in, Foxglove messages out."""

from __future__ import annotations

import math

import numpy as np
from foxglove import messages as fg

from schemas import ChaserStates, Detection, DroneCommand, Go, GuidanceRecord, Header, RigidBodyState, TargetPoint
from schemas.examples import EXAMPLES
from schemas.frames import WORLD_TO_APF, apf_from_body, quaternion_xyzw
from schemas.mission import Failed, MissionEvent
from schemas.vision import RgbdFrame, TargetObservation
from services.recording.foxglove_scene import (
    DISTANCE_TOPIC,
    LOG_TOPIC,
    SCENE_TOPIC,
    TF_TOPIC,
    SceneBuilder,
    SceneSettings,
    detections_topic,
    look_at,
)

LAB = "marvin/lab"


def _header(t: int = 1) -> Header:
    return Header(stamp_mono_ns=t, stamp_wall_ns=t, seq=0, source="test/0", frame_id="apf")


def _rotate(q: object, v: np.ndarray) -> np.ndarray:
    """v turned by q: a tuple (x, y, z, w) or a decoded protobuf Quaternion."""
    x, y, z, w = q if isinstance(q, tuple) else (q.x, q.y, q.z, q.w)
    u = np.array([x, y, z])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


def _decode(message: object) -> object:
    """Through the published protobuf schema, as a viewer reads it."""
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    schema = type(message).get_schema()
    pool = descriptor_pool.DescriptorPool()
    for proto in descriptor_pb2.FileDescriptorSet.FromString(bytes(schema.data)).file:
        pool.Add(proto)
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName(schema.name))
    return cls.FromString(message.encode())


def _body(cid: str, x: float, yaw: float = 0.0) -> RigidBodyState:
    return RigidBodyState(
        id=cid,
        position_m=(x, 0.5, -1.0),
        velocity_mps=(0.0, 0.0, 0.0),
        orientation_xyzw=(0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)),
        tracking_valid=True,
        mocap_stamp_ns=1,
    )


def test_target_model_box_nodes_ports_and_distance() -> None:
    centroid = (0.2, 0.0, -1.0)
    half = np.array([0.25, 0.2, 0.2])
    inflation = 1.75
    ports = [(0.2 + inflation * 0.25, 0.0, -1.0), (0.2 - inflation * 0.25, 0.0, -1.0)]
    attractive = [*ports, (0.2, inflation * 0.2, -1.0 + inflation * 0.2)]
    record = GuidanceRecord(
        header=_header(),
        mission_id="m",
        cycle=3,
        attractive_m=attractive,
        repulsive_m=[(0.2, 1.0, -1.0)],
        ports_m=ports,
        centroid_m=centroid,
        chasers=[EXAMPLES[GuidanceRecord].chasers[0]],
    )
    builder = SceneBuilder(SceneSettings(inflation=inflation))
    outputs = builder.on_message(f"{LAB}/apf/guidance", record, 5_000)
    scene = next(o.message for o in outputs if o.topic == SCENE_TOPIC)
    decoded = _decode(scene)
    (entity,) = decoded.entities
    assert entity.id == "target" and entity.frame_id == "apf"
    assert len(entity.spheres) == 3 + 1 + 2 + 1  # attractive, repulsive, ports, centroid
    (box,) = entity.cubes
    assert np.allclose([box.size.x, box.size.y, box.size.z], 2 * half)
    assert np.allclose([box.pose.position.x, box.pose.position.y, box.pose.position.z], centroid)
    distance = next(o for o in outputs if o.topic == DISTANCE_TOPIC)
    chaser = record.chasers[0]
    expected = min(np.linalg.norm(np.subtract(chaser.position_m, p)) for p in ports)
    assert math.isclose(distance.message["to_port_m"][chaser.chaser_id], expected)
    assert distance.json_schema is not None and distance.message["timestamp"] == {"sec": 0, "nsec": 5_000}


def test_chaser_trail_heading_and_latest_move() -> None:
    builder = SceneBuilder(SceneSettings(trail_length=3))
    yaw = 0.5
    for k in range(5):
        states = ChaserStates(header=_header(), chasers=[_body("d1", 0.1 * k, yaw)])
        outputs = builder.on_message(f"{LAB}/tracker/chasers", states, 1_000 + k)
    go = Go(x_cm=30, y_cm=-20, z_cm=0, speed_cmps=40)
    command = DroneCommand(header=_header(), drone_id="d1", command_id=9, action=go)
    outputs = builder.on_message(f"{LAB}/apf/cmd/d1", command, 2_000)
    (entity,) = _decode(next(o.message for o in outputs if o.topic == SCENE_TOPIC)).entities
    assert entity.id == "chaser/d1"
    (trail,) = entity.lines
    assert [round(p.x, 6) for p in trail.points] == [0.2, 0.3, 0.4]  # the last three fixes only
    heading, move = entity.arrows
    assert np.allclose(_rotate(heading.pose.orientation, np.array([1.0, 0, 0])), [math.cos(yaw), math.sin(yaw), 0])
    want = apf_from_body(yaw, np.array([0.3, -0.2, 0.0]))
    assert np.allclose(_rotate(move.pose.orientation, np.array([1.0, 0, 0])), want / np.linalg.norm(want))
    assert math.isclose(move.shaft_length + move.head_length, float(np.linalg.norm(want)), rel_tol=1e-6)
    assert "go 30 -20 0 @40" in entity.texts[0].text


def test_detections_are_stamped_as_their_image_and_camera_frames() -> None:
    builder = SceneBuilder()
    frame = msgspec_replace(EXAMPLES[RgbdFrame], frame_seq=17, header=_header(123_456))
    builder.on_message(f"{LAB}/sim/camera/cam0/frame", frame, 10)
    detection = Detection(
        part="solar_panel",
        confidence=0.9,
        box_px=(10.0, 20.0, 50.0, 60.0),
        points=[TargetPoint(0.0, 1.0, -1.0, True)]
        + [
            TargetPoint(0.0, 1.0 + dy, -1.0 + dz, True)
            for dy, dz in ((-0.07, -0.07), (0.07, -0.07), (0.07, 0.07), (-0.07, 0.07))
        ],
    )
    observation = TargetObservation(
        header=_header(),
        camera_id="cam0",
        frame_seq=17,
        capture_stamp_ns=999,
        detections=[detection],
        camera_position_m=(3.0, 0.0, -1.0),
    )
    outputs = builder.on_message(f"{LAB}/vision/cam0/observation", observation, 20)
    annotations = next(o.message for o in outputs if o.topic == detections_topic("cam0"))
    decoded = _decode(annotations)
    assert (decoded.timestamp.seconds, decoded.timestamp.nanos) == (0, 123_456)  # the frame's, not the capture's
    assert [(p.x, p.y) for p in decoded.points[0].points] == [(10, 20), (50, 20), (50, 60), (10, 60)]
    assert decoded.texts[0].text == "solar_panel 0.90"
    faces = _decode(next(o.message for o in outputs if o.topic == SCENE_TOPIC)).entities[0]
    corners = np.array([(p.x, p.y, p.z) for p in faces.lines[0].points])
    assert np.allclose(np.abs(corners[:, 1:] - [1.0, -1.0]), 0.1)  # 0.07 inset by 0.15 each side -> 0.1
    transforms = [o.message for o in outputs if o.topic == TF_TOPIC]
    camera = next(t for m in transforms for t in _decode(m).transforms if t.child_frame_id == "camera/cam0")
    assert camera.parent_frame_id == "apf" and (camera.translation.x, camera.translation.z) == (3.0, -1.0)
    # No model yet: the camera looks at the APF origin; its optical axis (z) points there.
    assert np.allclose(
        _rotate(camera.rotation, np.array([0, 0, 1.0])), [-1.0, 0.0, 1.0 / 3.0] / np.linalg.norm([-1.0, 0, 1 / 3])
    )


def test_world_to_apf_events_and_helpers() -> None:
    builder = SceneBuilder()
    event = MissionEvent(header=_header(), mission_id="m", event=Failed(chaser_id="d2", reason="link lost"))
    outputs = builder.on_message(f"{LAB}/apf/events", event, 7)
    (log,) = [_decode(o.message) for o in outputs if o.topic == LOG_TOPIC]
    assert log.message == "d2 failed: link lost" and log.level == fg.LogLevel.Error.value
    (world,) = [t for o in outputs if o.topic == TF_TOPIC for t in _decode(o.message).transforms]
    assert (world.parent_frame_id, world.child_frame_id) == ("world", "apf")
    # A point in apf, put into the world by the transform, is WORLD_TO_APF.T of it.
    assert np.allclose(_rotate(world.rotation, np.array([0.3, 0.4, 0.5])), WORLD_TO_APF.T @ [0.3, 0.4, 0.5])
    # world -> apf is sent again only after world_every_s of log time.
    assert not any(o.topic == TF_TOPIC for o in builder.on_message(f"{LAB}/apf/events", event, 8))
    for matrix in (np.eye(3), WORLD_TO_APF, np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])):
        q = quaternion_xyzw(matrix)
        assert np.allclose(_rotate(q, np.array([0.1, 0.2, 0.3])), matrix @ [0.1, 0.2, 0.3])
    q = look_at((0.0, 0.0, 0.0), (0.0, 2.0, 0.0))
    assert np.allclose(_rotate(q, np.array([0, 0, 1.0])), [0, 1, 0])
    assert np.allclose(_rotate(q, np.array([0, 1.0, 0])), [0, 0, 1])  # image down is APF down (+z)


def msgspec_replace(message, **changes):
    import msgspec

    return msgspec.structs.replace(message, **changes)
