"""The live view: foxglove-sdk's server, fed by LiveScene, read by a client of Foxglove's WebSocket protocol
(foxglove.sdk.v1, the successor of foxglove.websocket.v1): it advertises the scene channel with its protobuf
schema, and a subscribed client receives a binary message frame that the advertised schema decodes."""

from __future__ import annotations

import asyncio
import base64
import json
import math
import struct

import foxglove
import pytest

from schemas import ChaserStates, Header, RigidBodyState
from services.recording.foxglove_scene import SCENE_TOPIC
from services.recording.view import LiveScene

websockets = pytest.importorskip("websockets")
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory  # noqa: E402

LAB = "marvin/lab"


def _chasers(x: float) -> ChaserStates:
    body = RigidBodyState(
        id="d1",
        position_m=(x, 0.5, -1.0),
        velocity_mps=(0.0, 0.0, 0.0),
        orientation_xyzw=(0.0, 0.0, 0.0, 1.0),
        tracking_valid=True,
        mocap_stamp_ns=1,
    )
    return ChaserStates(
        header=Header(stamp_mono_ns=1, stamp_wall_ns=2, seq=0, source="tracker_bridge/0"), chasers=[body]
    )


def _message_class(channel: dict) -> type:
    pool = descriptor_pool.DescriptorPool()
    for proto in descriptor_pb2.FileDescriptorSet.FromString(base64.b64decode(channel["schema"])).file:
        pool.Add(proto)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(channel["schemaName"]))


async def _client(port: int, scene: LiveScene) -> tuple[dict, int, object, dict]:
    # foxglove-sdk 0.30 speaks `foxglove.sdk.v1`, the successor of `foxglove.websocket.v1` with the same
    # advertise / subscribe / MessageData frames; the Foxglove app offers both, and so does this client.
    protocols = ["foxglove.sdk.v1", "foxglove.websocket.v1"]
    async with websockets.connect(f"ws://127.0.0.1:{port}", subprotocols=protocols) as ws:
        assert ws.subprotocol in protocols
        channels: dict[str, dict] = {}
        while SCENE_TOPIC not in channels or f"{LAB}/tracker/chasers" not in channels:
            frame = await asyncio.wait_for(ws.recv(), 5.0)
            if isinstance(frame, str):
                op = json.loads(frame)
                if op["op"] == "advertise":
                    channels.update({c["topic"]: c for c in op["channels"]})
        channel = channels[SCENE_TOPIC]
        await ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": 7, "channelId": channel["id"]}]}))
        await asyncio.sleep(0.3)  # the server takes the subscription before the next message is logged
        scene.on_message(f"{LAB}/tracker/chasers", _chasers(1.25), 5_000_000_123)
        while True:
            frame = await asyncio.wait_for(ws.recv(), 5.0)
            if isinstance(frame, bytes) and frame[0] == 0x01:  # MessageData
                subscription, log_time = struct.unpack_from("<IQ", frame, 1)
                return (
                    channel,
                    subscription,
                    _message_class(channel).FromString(frame[13:]),
                    channels | {"_log_time": log_time},
                )


def test_live_view_serves_the_scene_over_the_foxglove_websocket_protocol() -> None:
    context = foxglove.Context()
    scene = LiveScene(context)
    scene.on_message(f"{LAB}/tracker/chasers", _chasers(1.0), 4_000_000_000)  # makes the channels
    server = foxglove.start_server(name="marvin-z test", host="127.0.0.1", port=0, context=context)
    try:
        channel, subscription, update, seen = asyncio.run(_client(server.port, scene))
    finally:
        server.stop()
    assert channel["encoding"] == "protobuf" and channel["schemaName"] == "foxglove.SceneUpdate"
    assert seen[f"{LAB}/tracker/chasers"]["encoding"] == "json"  # the bus message beside, as in a recording
    assert subscription == 7 and seen["_log_time"] == 5_000_000_123
    (entity,) = update.entities
    assert entity.id == "chaser/d1" and entity.frame_id == "apf"
    assert math.isclose(entity.cubes[0].pose.position.x, 1.25)
    assert [round(p.x, 6) for p in entity.lines[0].points] == [1.0, 1.25]  # the trail so far


def test_shipped_layout_is_the_generated_one() -> None:
    from pathlib import Path

    from services.recording.view import LAYOUT_PATH, layout

    shipped = json.loads((Path(__file__).resolve().parents[2] / LAYOUT_PATH).read_text())
    assert shipped == json.loads(layout())
    panels = json.dumps(shipped)
    for topic in (SCENE_TOPIC, "/marvin/log", "/marvin/distance.to_port_m.d1", "/marvin/camera/cam0/detections"):
        assert topic in panels
