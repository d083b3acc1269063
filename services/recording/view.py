"""`marvin view`: the lab's Foxglove scene, live, over Foxglove's WebSocket protocol (foxglove-sdk's server).

What a recording holds (services.recording.record), served as it happens: every bus message on its key as
JSON with its JSON Schema (camera frames as `<key>/color` JPEG images), and the 3-D scene of
services.recording.foxglove_scene (protobuf Foxglove messages on `/marvin/...`). In Foxglove: Open
connection > Foxglove WebSocket > ws://HOST:PORT, then import deploy/foxglove/marvin-layout.json (Layouts >
Import from file); the same layout opens a recording (Open local file > FILE.mcap).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import threading
import time
from pathlib import Path

import foxglove
import zenoh

from schemas.common import Message
from schemas.registry import SchemaError, decode_for_key
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.service import ServiceContext, install_signal_handlers
from services.recording.foxglove_scene import SceneBuilder, SceneOutput
from services.recording.record import json_record

log = logging.getLogger("marvin.view")


class LiveScene:
    """Bus messages in, Foxglove channels of `context` out: one channel per topic, made on its first message.
    Thread-safe; the server (or any other sink of the context) is the caller's."""

    def __init__(self, context: foxglove.Context, builder: SceneBuilder | None = None, jpeg_quality: int = 70) -> None:
        self.context = context
        self.builder = builder or SceneBuilder()
        self._jpeg_quality = jpeg_quality
        self._channels: dict[str, foxglove.Channel] = {}
        self._lock = threading.Lock()
        self.messages = 0
        self.errors = 0

    def _channel(self, topic: str, encoding: str, schema: foxglove.Schema) -> foxglove.Channel:
        channel = self._channels.get(topic)
        if channel is None:
            channel = foxglove.Channel(topic, schema=schema, message_encoding=encoding, context=self.context)
            self._channels[topic] = channel
        return channel

    def on_message(self, key: str, message: Message, log_time_ns: int) -> None:
        with self._lock:
            try:
                record = json_record(key, message, self._jpeg_quality)
                if record is not None:
                    schema = foxglove.Schema(
                        name=record.schema_name, encoding="jsonschema", data=json.dumps(record.schema).encode()
                    )
                    self._channel(record.topic, "json", schema).log(record.data, log_time=log_time_ns)
                for output in self.builder.on_message(key, message, log_time_ns):
                    self._log_scene(output)
                self.messages += 1
            except Exception:
                self.errors += 1
                log.debug("viewing %s failed", key, exc_info=True)

    def _log_scene(self, output: SceneOutput) -> None:
        if output.json_schema is not None:
            schema = foxglove.Schema(
                name=output.json_schema["title"], encoding="jsonschema", data=json.dumps(output.json_schema).encode()
            )
            self._channel(output.topic, "json", schema).log(
                json.dumps(output.message).encode(), log_time=output.log_time_ns
            )
            return
        channel = self._channel(output.topic, "protobuf", type(output.message).get_schema())
        channel.log(output.message.encode(), log_time=output.log_time_ns)


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--host", default="127.0.0.1", help="address to serve on (0.0.0.0: every interface)")
    parser.add_argument("--port", type=int, default=8765, help="WebSocket port (0: any free one, printed)")
    parser.add_argument("--duration", type=float, default=0.0, metavar="S", help="stop after S seconds (default: ^C)")
    parser.add_argument(
        "--write-layout", type=Path, default=None, metavar="FILE", help=f"write the Foxglove layout ({LAYOUT_PATH})"
    )
    parser.set_defaults(func=_run, runtime_flags=True)


def write_layout(path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(json.loads(layout()), indent=2) + "\n")


def _run(args: argparse.Namespace) -> int:
    if args.write_layout is not None:
        write_layout(args.write_layout)
        print(f"layout written to {args.write_layout}")
        return 0
    if not 0 <= args.port <= 65535 or args.duration < 0:
        raise ConfigError("Expected --port in [0, 65535] and --duration >= 0")
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin view")
    context = foxglove.Context()
    scene = LiveScene(context)
    with ServiceContext.open("view", config) as ctx:
        install_signal_handlers(ctx.stop)

        def on_sample(sample: zenoh.Sample) -> None:
            received_ns = time.time_ns()
            key = str(sample.key_expr)
            try:
                message = decode_for_key(key, sample.payload.to_bytes())
            except SchemaError:
                ctx.health.incr("bad_messages")
                return
            scene.on_message(key, message, received_ns)

        server = foxglove.start_server(name=f"marvin-z {config.lab}", host=args.host, port=args.port, context=context)
        subscriber = ctx.session.declare_subscriber(ctx.keys.everything(), on_sample)
        print(f"serving {ctx.keys.prefix}/** on ws://{args.host}:{server.port} (Foxglove WebSocket)", flush=True)
        try:
            ctx.wait(args.duration)
        finally:
            subscriber.undeclare()
            server.stop()
    print(f"served {scene.messages} bus messages ({scene.errors} failed to convert)", flush=True)
    return 0


# ---- the Foxglove layout ------------------------------------------------------------------------------

LAYOUT_PATH = "deploy/foxglove/marvin-layout.json"
"""The shipped layout (`marvin view --write-layout` writes it; a test checks it is this function's)."""


def layout(lab: str = "lab", camera_id: str = "cam0", chaser_ids: tuple[str, ...] = ("d1", "d2", "d3")) -> str:
    """A Foxglove layout (JSON) for the scene: the 3-D panel on the scene topics in the apf frame, the
    camera image with its detections drawn over it, the mission log and each chaser's distance to the
    nearest port. Only the image is named by lab and camera (its topic is the bus key's); pick another
    in the image panel's settings."""
    import foxglove.layouts as fl

    from services.recording.foxglove_scene import DISTANCE_TOPIC, LOG_TOPIC, SCENE_TOPIC, detections_topic

    image_topic = f"marvin/{lab}/sim/camera/{camera_id}/frame/color"
    three_d = fl.ThreeDeePanel(
        title="MARVIN-Z scene (apf frame)",
        config=fl.ThreeDeeConfig(
            follow_tf="apf",
            topics={SCENE_TOPIC: fl.BaseRendererSceneUpdateTopicSettings(visible=True)},
        ),
    )
    image = fl.ImagePanel(
        title="camera and detections",
        config=fl.ImageConfig(
            image_mode=fl.ImageModeConfig(
                image_topic=image_topic,
                annotations={detections_topic(camera_id): fl.ImageAnnotationSettings(visible=True)},
                synchronize=True,
            )
        ),
    )
    log_panel = fl.LogPanel(title="mission events", config=fl.LogConfig(topic_to_render=LOG_TOPIC))
    plot = fl.PlotPanel(
        title="distance to the nearest port (m)",
        config=fl.PlotConfig(
            paths=[fl.PlotSeries(value=f"{DISTANCE_TOPIC}.to_port_m.{cid}") for cid in chaser_ids], show_legend=True
        ),
    )
    content = fl.SplitContainer(
        direction="row",
        items=[
            fl.SplitItem(proportion=3, content=three_d),
            fl.SplitItem(
                proportion=2,
                content=fl.SplitContainer(
                    direction="column",
                    items=[fl.SplitItem(content=image), fl.SplitItem(content=plot), fl.SplitItem(content=log_panel)],
                ),
            ),
        ],
    )
    return fl.Layout(content=content).to_json()
