"""Records every bus message of a test to MCAP, in a form Foxglove opens: JSON messages with their
JSON Schema (the same export as schemas/json). Colour frames go on a `.../color` channel as
foxglove.CompressedImage (JPEG); their depth is left out to keep recordings small."""

from __future__ import annotations

import base64
import json
import logging
import threading
from pathlib import Path
from typing import Any

import msgspec
from mcap.writer import CompressionType, Writer

from schemas.registry import SchemaError, decode_for_key, schema_for_key
from schemas.vision import RgbdFrame
from services.common.bus import Bus

log = logging.getLogger("marvin.recorder")

_COMPRESSED_IMAGE_SCHEMA = {
    "title": "foxglove.CompressedImage",
    "type": "object",
    "properties": {
        "timestamp": {
            "type": "object",
            "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}},
        },
        "frame_id": {"type": "string"},
        "data": {"type": "string", "contentEncoding": "base64"},
        "format": {"type": "string"},
    },
}


class McapRecorder:
    """Subscribes to `marvin/<lab>/**`; thread-safe writes; `close` finishes the file."""

    def __init__(self, path: Path, bus: Bus, key_expr: str, *, jpeg_quality: int = 70) -> None:
        self.path = path
        self._file = open(path, "wb")  # noqa: SIM115 - closed in close()
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile="", library="marvin-z")
        self._lock = threading.Lock()
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._sequence = 0
        self._jpeg_quality = jpeg_quality
        self.messages = 0
        self.dropped = 0
        self._closed = False
        self._subscription = bus.session.declare_subscriber(key_expr, self._on_sample)

    def _schema_id(self, name: str, schema: dict[str, Any]) -> int:
        if name not in self._schemas:
            self._schemas[name] = self._writer.register_schema(name, "jsonschema", json.dumps(schema).encode())
        return self._schemas[name]

    def _channel(self, topic: str, schema_name: str, schema: dict[str, Any]) -> int:
        if topic not in self._channels:
            schema_id = self._schema_id(schema_name, schema)
            self._channels[topic] = self._writer.register_channel(topic, "json", schema_id)
        return self._channels[topic]

    def _on_sample(self, sample: Any) -> None:
        key = str(sample.key_expr)
        try:
            message = decode_for_key(key, sample.payload.to_bytes())
        except SchemaError:
            self.dropped += 1  # malformed traffic is the services' to count; the recording keeps valid data
            return
        stamp = message.header.stamp_mono_ns
        try:
            with self._lock:
                if self._closed:
                    return
                if isinstance(message, RgbdFrame):
                    self._write_frame(key, message, stamp)
                    return
                schema = schema_for_key(key)
                channel = self._channel(key, schema.__name__, msgspec.json.schema(schema))
                self._write(channel, stamp, msgspec.json.encode(message))
        except Exception:
            log.exception("recording %s failed", key)

    def _write(self, channel: int, stamp_ns: int, data: bytes) -> None:
        self._sequence += 1
        self._writer.add_message(channel, log_time=stamp_ns, data=data, publish_time=stamp_ns, sequence=self._sequence)
        self.messages += 1

    def _write_frame(self, key: str, frame: RgbdFrame, stamp_ns: int) -> None:
        import cv2
        import numpy as np

        size = frame.intrinsics
        color = np.frombuffer(frame.color_bgr8, np.uint8).reshape(size.height, size.width, 3)
        ok, jpeg = cv2.imencode(".jpg", color, [cv2.IMWRITE_JPEG_QUALITY, self._jpeg_quality])
        if not ok:
            return
        image = {
            "timestamp": {"sec": stamp_ns // 1_000_000_000, "nsec": stamp_ns % 1_000_000_000},
            "frame_id": frame.camera_id,
            "data": base64.b64encode(jpeg.tobytes()).decode(),
            "format": "jpeg",
        }
        channel = self._channel(key + "/color", "foxglove.CompressedImage", _COMPRESSED_IMAGE_SCHEMA)
        self._write(channel, stamp_ns, json.dumps(image).encode())

    def close(self) -> None:
        with self._lock:
            if self._closed:
                return
            self._closed = True
        try:
            self._subscription.undeclare()
        except Exception:
            log.debug("recorder undeclare failed", exc_info=True)
        with self._lock:
            self._writer.finish()
            self._file.close()
