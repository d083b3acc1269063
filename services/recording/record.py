"""`marvin record`: every bus message of a running lab (or simulated lab) into MCAP files Foxglove opens.

Each bus message goes on a channel named by its key (`marvin/<lab>/...`), as JSON (msgspec's) with its
JSON Schema (the same export as schemas/json), message encoding `json`, schema encoding `jsonschema`.
A camera frame (RgbdFrame) goes on `<key>/color` as a foxglove.CompressedImage (JPEG, JSON); its depth is
left out to keep recordings small. Beside them, unless switched off, the 3-D scene of services.recording.foxglove_scene
(protobuf Foxglove messages on `/marvin/...` topics).

Times: `log_time` is when the recorder received the message (epoch ns, its wall clock);
`publish_time` is the message's own `header.stamp_wall_ns` (the publisher's wall clock), or its
`header.stamp_mono_ns` where the wall stamp is 0. Scene messages take the log time of the message they
were built from as both.

Rotation: with `max_bytes` or `max_duration_s` set the recording is a numbered series FILE-0001.mcap,
FILE-0002.mcap, ...; a part ends at the first message past either limit (a part's size grows by whole
chunks, so it may pass `max_bytes` by up to one chunk, a quarter of the limit at most).

`McapRecorder` does no argument parsing: the campaign constructs it on its bus, `marvin record` (this
module's `register`) on a bus opened from the runtime settings, like the operator commands.
"""

from __future__ import annotations

import argparse
import base64
import json
import logging
import os
import threading
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

import msgspec
import zenoh
from mcap.writer import CompressionType, Writer

from schemas.common import Message
from schemas.keys import Keys
from schemas.registry import SchemaError, decode_for_key
from schemas.vision import RgbdFrame
from services.common.bus import Bus
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.service import ServiceContext, install_signal_handlers

log = logging.getLogger("marvin.recorder")

COMPRESSED_IMAGE_SCHEMA: dict[str, Any] = {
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
_DEFAULT_CHUNK = 1024 * 1024
_MIN_CHUNK = 16 * 1024


@dataclass(frozen=True)
class JsonRecord:
    """One bus message as a recording (and the live view) carries it."""

    topic: str
    schema_name: str
    schema: dict[str, Any]
    data: bytes


_schemas: dict[type, dict[str, Any]] = {}


def json_record(key: str, message: Message, jpeg_quality: int = 70) -> JsonRecord | None:
    """The JSON channel of a bus message: its key with its Struct's JSON Schema, or for a camera frame the
    colour image as a foxglove.CompressedImage on `<key>/color`. None for a frame that would not encode."""
    if isinstance(message, RgbdFrame):
        return _color_record(key, message, jpeg_quality)
    schema = type(message)
    if schema not in _schemas:
        _schemas[schema] = msgspec.json.schema(schema)
    return JsonRecord(key, schema.__name__, _schemas[schema], msgspec.json.encode(message))


def _color_record(key: str, frame: RgbdFrame, jpeg_quality: int) -> JsonRecord | None:
    import cv2
    import numpy as np

    size = frame.intrinsics
    color = np.frombuffer(frame.color_bgr8, np.uint8).reshape(size.height, size.width, 3)
    ok, jpeg = cv2.imencode(".jpg", color, [cv2.IMWRITE_JPEG_QUALITY, jpeg_quality])
    if not ok:
        return None
    stamp_ns = frame.header.stamp_mono_ns
    image = {
        "timestamp": {"sec": stamp_ns // 1_000_000_000, "nsec": stamp_ns % 1_000_000_000},
        "frame_id": frame.camera_id,
        "data": base64.b64encode(jpeg.tobytes()).decode(),
        "format": "jpeg",
    }
    return JsonRecord(key + "/color", "foxglove.CompressedImage", COMPRESSED_IMAGE_SCHEMA, json.dumps(image).encode())


def publish_time_ns(message: Message) -> int:
    """The message's own stamp: its publisher's wall clock, or its monotonic clock where that is 0."""
    header = message.header
    return header.stamp_wall_ns or header.stamp_mono_ns


def part_path(path: Path, number: int) -> Path:
    """FILE.mcap -> FILE-0001.mcap for part 1."""
    return path.with_name(f"{path.stem}-{number:04d}{path.suffix or '.mcap'}")


@dataclass
class RecordingSummary:
    files: list[Path] = field(default_factory=list)
    messages: Counter[str] = field(default_factory=Counter)
    """Per topic (bus key, `<key>/color` or scene topic), messages written."""
    drops: Counter[str] = field(default_factory=Counter)
    """`decode`: payloads that are no valid message for their key; `write`: bus messages that failed to write;
    `scene`: bus messages whose scene failed to build or write (the message itself is recorded)."""
    bytes: int = 0

    @property
    def total(self) -> int:
        return sum(self.messages.values())

    def line(self) -> str:
        per_topic = ", ".join(f"{topic} {n}" for topic, n in sorted(self.messages.items()))
        files = ", ".join(str(p) for p in self.files) or "no file"
        return (
            f"recorded {self.total} messages to {files} ({self.bytes} bytes); "
            f"drops: decode {self.drops['decode']}, write {self.drops['write']}, scene {self.drops['scene']}; "
            f"per topic: {per_topic or 'none'}"
        )


class McapWriterParts:
    """MCAP output with rotation: registers schemas and channels per part, counts what it wrote."""

    def __init__(self, path: Path, *, max_bytes: int = 0, max_duration_s: float = 0.0) -> None:
        if max_bytes < 0 or max_duration_s < 0:
            raise ValueError(f"Expected max_bytes >= 0 and max_duration_s >= 0, got {max_bytes}, {max_duration_s}")
        self.path = Path(path)
        self.max_bytes = int(max_bytes)
        self.max_duration_ns = round(max_duration_s * 1e9)
        self.rotating = bool(self.max_bytes or self.max_duration_ns)
        self._chunk = min(_DEFAULT_CHUNK, max(_MIN_CHUNK, self.max_bytes // 4)) if self.max_bytes else _DEFAULT_CHUNK
        self.summary = RecordingSummary()
        self._file: IO[bytes] | None = None
        self._writer: Writer | None = None
        self._schemas: dict[tuple[str, str], int] = {}
        self._channels: dict[str, int] = {}
        self._part_started_ns = 0
        self._sequence = 0

    def _open(self, log_time_ns: int) -> Writer:
        number = len(self.summary.files) + 1
        path = part_path(self.path, number) if self.rotating else self.path
        path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(path, "wb")  # noqa: SIM115 - closed in _close_part
        self._writer = Writer(self._file, chunk_size=self._chunk, compression=CompressionType.ZSTD)
        self._writer.start(profile="", library="marvin-z")
        self._schemas.clear()
        self._channels.clear()
        self._part_started_ns = log_time_ns
        self.summary.files.append(path)
        return self._writer

    def _close_part(self) -> None:
        if self._writer is None or self._file is None:
            return
        self._writer.finish()
        self.summary.bytes += self._file.tell()
        self._file.close()
        self._writer = None
        self._file = None

    def write(
        self,
        topic: str,
        schema_name: str,
        schema_encoding: str,
        schema_data: bytes,
        message_encoding: str,
        data: bytes,
        log_time_ns: int,
        publish_time_ns: int,
    ) -> None:
        writer = self._writer
        if writer is not None and self.max_duration_ns and log_time_ns - self._part_started_ns >= self.max_duration_ns:
            self._close_part()
            writer = None
        if writer is None:
            writer = self._open(log_time_ns)
        channel = self._channels.get(topic)
        if channel is None:
            schema = self._schemas.get((schema_name, schema_encoding))
            if schema is None:
                schema = writer.register_schema(schema_name, schema_encoding, schema_data)
                self._schemas[(schema_name, schema_encoding)] = schema
            channel = writer.register_channel(topic, message_encoding, schema)
            self._channels[topic] = channel
        self._sequence += 1
        writer.add_message(
            channel, log_time=log_time_ns, data=data, publish_time=publish_time_ns, sequence=self._sequence
        )
        self.summary.messages[topic] += 1
        if self.max_bytes and self._file is not None and self._file.tell() >= self.max_bytes:
            self._close_part()

    def close(self) -> None:
        self._close_part()


class Recording:
    """Bus payloads in, MCAP out: decodes each by its key, writes its JSON channel and the scene's outputs.
    Thread-safe; no sockets (McapRecorder subscribes one to a bus)."""

    def __init__(
        self,
        path: Path,
        *,
        max_bytes: int = 0,
        max_duration_s: float = 0.0,
        scene: bool = True,
        jpeg_quality: int = 70,
    ) -> None:
        self.path = Path(path)
        self._parts = McapWriterParts(self.path, max_bytes=max_bytes, max_duration_s=max_duration_s)
        self._jpeg_quality = jpeg_quality
        self._scene = None
        if scene:
            from services.recording.foxglove_scene import SceneBuilder

            self._scene = SceneBuilder()
        self._lock = threading.Lock()
        self._closed = False
        self._reported: set[tuple[str, str]] = set()

    @property
    def summary(self) -> RecordingSummary:
        return self._parts.summary

    @property
    def messages(self) -> int:
        return self._parts.summary.total

    @property
    def dropped(self) -> int:
        return sum(self._parts.summary.drops.values())

    def add_payload(self, key: str, payload: bytes | memoryview, log_time_ns: int) -> None:
        try:
            message = decode_for_key(key, payload)
        except SchemaError:
            with self._lock:
                self._parts.summary.drops["decode"] += 1  # the services count malformed traffic; we keep valid data
            return
        self.add(key, message, log_time_ns)

    def add(self, key: str, message: Message, log_time_ns: int) -> None:
        with self._lock:
            if self._closed:
                return
            try:
                record = json_record(key, message, self._jpeg_quality)
                if record is not None:
                    self._parts.write(
                        record.topic,
                        record.schema_name,
                        "jsonschema",
                        json.dumps(record.schema).encode(),
                        "json",
                        record.data,
                        log_time_ns,
                        publish_time_ns(message),
                    )
            except Exception:
                self._parts.summary.drops["write"] += 1
                self._failed("recording", key)
            if self._scene is None:
                return
            try:
                for output in self._scene.on_message(key, message, log_time_ns):
                    self._write_scene(output)
            except Exception:
                self._parts.summary.drops["scene"] += 1
                self._failed("the scene of", key)

    def _failed(self, what: str, key: str) -> None:
        # Once per key with the traceback: a broken encoder fails on every message of its key.
        if (what, key) in self._reported:
            log.debug("%s %s failed", what, key, exc_info=True)
            return
        self._reported.add((what, key))
        log.exception("%s %s failed (further failures on it are counted, not logged)", what, key)

    def _write_scene(self, output: Any) -> None:
        if output.json_schema is not None:
            name, encoding, data = output.json_schema["title"], "jsonschema", json.dumps(output.json_schema).encode()
            payload, message_encoding = json.dumps(output.message).encode(), "json"
        else:
            schema = type(output.message).get_schema()
            name, encoding, data = schema.name, schema.encoding, bytes(schema.data)
            payload, message_encoding = output.message.encode(), "protobuf"
        self._parts.write(
            output.topic, name, encoding, data, message_encoding, payload, output.log_time_ns, output.log_time_ns
        )

    def close(self) -> RecordingSummary:
        with self._lock:
            if not self._closed:
                self._closed = True
                self._parts.close()
        return self._parts.summary


def _key_filter(prefix: str, topics: Sequence[str]) -> tuple[str, Callable[[str], bool] | None]:
    """One subscription key expression and, for several globs, the check each key must pass (one
    subscription per glob would deliver a key twice where two globs overlap)."""
    if not topics:
        return f"{prefix}/**", None
    exprs = [zenoh.KeyExpr(f"{prefix}/{t.strip('/')}") for t in topics]
    if len(exprs) == 1:
        return str(exprs[0]), None
    return f"{prefix}/**", lambda key: any(e.intersects(zenoh.KeyExpr(key)) for e in exprs)


class McapRecorder(Recording):
    """A Recording subscribed to `key_expr` (or, with `topics`, those key expressions under the lab's
    prefix) on a bus; `close` undeclares it and finishes the file."""

    def __init__(
        self,
        path: Path,
        bus: Bus,
        key_expr: str,
        *,
        topics: Sequence[str] = (),
        wall_ns: Callable[[], int] = time.time_ns,
        **options: Any,
    ) -> None:
        super().__init__(path, **options)
        prefix = key_expr.removesuffix("/**")
        expr, self._accept = _key_filter(prefix, topics) if topics else (key_expr, None)
        self._wall_ns = wall_ns
        self._subscription = bus.session.declare_subscriber(expr, self._on_sample)

    def _on_sample(self, sample: zenoh.Sample) -> None:
        received_ns = self._wall_ns()
        key = str(sample.key_expr)
        if self._accept is not None and not self._accept(key):
            return
        self.add_payload(key, sample.payload.to_bytes(), received_ns)

    def close(self) -> RecordingSummary:
        try:
            self._subscription.undeclare()
        except Exception:
            log.debug("recorder undeclare failed", exc_info=True)
        return super().close()


# ---- `marvin record` --------------------------------------------------------------------------------


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, required=True, metavar="FILE.mcap", help="the recording (or its series)")
    parser.add_argument("--duration", type=float, default=0.0, metavar="S", help="stop after S seconds (default: ^C)")
    parser.add_argument(
        "--topics",
        nargs="+",
        default=[],
        metavar="KEY",
        help="key expressions under marvin/<lab>/ (`*` one chunk, `**` any), e.g. 'apf/**' tracker/chasers "
        "(default: everything)",
    )
    parser.add_argument("--max-bytes", type=int, default=0, metavar="N", help="start a new part past N bytes")
    parser.add_argument("--max-duration", type=float, default=0.0, metavar="S", help="start a new part every S s")
    parser.add_argument("--no-scene", action="store_true", help="leave out the Foxglove 3-D scene channels")
    parser.set_defaults(func=_run, runtime_flags=True)


def _run(args: argparse.Namespace) -> int:
    if args.duration < 0 or args.max_bytes < 0 or args.max_duration < 0:
        raise ConfigError("Expected --duration, --max-bytes and --max-duration >= 0")
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin record")
    keys = Keys(config.lab)
    with ServiceContext.open("recorder", config) as ctx:
        install_signal_handlers(ctx.stop)
        recorder = McapRecorder(
            args.out,
            ctx.bus,
            keys.everything(),
            topics=args.topics,
            max_bytes=args.max_bytes,
            max_duration_s=args.max_duration,
            scene=not args.no_scene,
        )
        what = ", ".join(args.topics) if args.topics else "**"
        print(f"recording {keys.prefix}/{what} to {args.out}", flush=True)
        try:
            ctx.wait(args.duration)
        finally:
            summary = recorder.close()
    print(summary.line(), flush=True)
    return 0
