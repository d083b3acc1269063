"""`marvin view`: the lab's Foxglove scene, live, over Foxglove's WebSocket protocol (foxglove-sdk's server).

What a recording holds (services.record), served as it happens: every bus message on its key as JSON
with its JSON Schema (camera frames as `<key>/color` JPEG images), and the 3-D scene of services.scene
(protobuf Foxglove messages on `/marvin/...`). In Foxglove: Open connection > Foxglove WebSocket >
ws://HOST:PORT, then import deploy/foxglove/marvin-layout.json (Layouts > Import from file).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import threading
import time

import foxglove
import zenoh

from schemas.common import Message
from schemas.registry import SchemaError, decode_for_key
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.service import ServiceContext, install_signal_handlers
from services.record import json_record
from services.scene import SceneBuilder, SceneOutput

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
    parser.set_defaults(func=_run, runtime_flags=True)


def _run(args: argparse.Namespace) -> int:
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
            deadline = time.monotonic() + args.duration if args.duration else None
            while not ctx.stop.is_set():
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    break
                ctx.stop.wait(0.5 if left is None else min(0.5, left))
        finally:
            subscriber.undeclare()
            server.stop()
    print(f"served {scene.messages} bus messages ({scene.errors} failed to convert)", flush=True)
    return 0
