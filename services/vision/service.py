"""The vision service shell: config -> model -> source -> async pipeline -> TargetObservation on Zenoh.

A bad model or setting stops the start with one line naming it (exit 2). A lost camera, a stalled
synthetic stream or the end of a recording is reported (health `degraded`, a log line) while the
bus stays up; a live camera is reopened every RECONNECT_S.
"""

from __future__ import annotations

import threading

import msgspec
import openvino as ov

from schemas.vision import TargetObservation
from services.common.bus import TypedPublisher
from services.common.clock import Clock, WallClock
from services.common.config import ConfigError
from services.common.health import Health
from services.common.service import ServiceContext
from services.vision.config import (
    VisionConfig,
    extrinsics_of,
    resolve_model_path,
)
from services.vision.detector import CompiledDetector, ModelError, load_model
from services.vision.frames import FrameSource, SourceEndedError, SourceError
from services.vision.pipeline import AsyncPipeline, FrameResult, Pipeline

SERVICE_NAME = "vision"
RECONNECT_S = 1.0
"""A live camera that failed is opened again this often: a USB device re-enumerates within about a second,
and trying more often only fills the log."""


def build_pipeline(config: VisionConfig) -> Pipeline:
    """Everything that can refuse the start: model shape, extrinsics, depth settings."""
    core = ov.Core()
    try:
        loaded = load_model(core, resolve_model_path(config), config.input_size)
    except ModelError as exc:
        raise ConfigError(f"setting `model_path`: {exc}") from None
    detector = CompiledDetector(core, loaded, config.detector, config.thresholds)
    return Pipeline(detector, config.depth, extrinsics_of(config))


class ObservationSink:
    """FrameResult -> one TargetObservation on the camera's observation key; health figures."""

    def __init__(
        self,
        publisher: TypedPublisher[TargetObservation],
        clock: Clock,
        health: Health,
        camera_position_m: tuple[float, float, float] | None = None,
    ) -> None:
        self._publisher = publisher
        self._camera_position_m = camera_position_m
        self._clock = clock
        self._health = health

    def __call__(self, result: FrameResult) -> None:
        frame = result.frame
        now = self._clock.now_ns()
        latency_ns = max(0, now - frame.capture_stamp_ns)
        self._publisher.put(
            TargetObservation(
                header=self._publisher.header(frame_id="apf"),
                camera_id=frame.camera_id,
                frame_seq=frame.seq,
                capture_stamp_ns=frame.capture_stamp_ns,
                latency_ns=latency_ns,
                detections=result.detections[:300],
                camera_position_m=self._camera_position_m,
            )
        )
        h, t = self._health, result.times
        h.incr("observations")
        h.incr("detections", len(result.detections))
        h.incr("invalid_points", sum(not p.valid for d in result.detections for p in d.points))
        if frame.depth is None:
            h.incr("frames_without_depth")
        h.gauge("latency_ms", latency_ns * 1e-6)
        h.gauge("inference_ms", t.inference_ns * 1e-6)
        h.gauge("nms_ms", t.nms_ns * 1e-6)
        h.gauge("localise_ms", t.localise_ns * 1e-6)
        if t.beside_another:
            h.incr("inferences_beside_another")  # a long run of these trips the governor's backstop


def make_source(ctx: ServiceContext[VisionConfig]) -> FrameSource:
    config = ctx.config
    if config.source == "synthetic":
        from services.vision.sources.synthetic import BusFrameSource

        def on_stall(stalled: bool, detail: str) -> None:
            ctx.health.set_state("degraded" if stalled else "running", detail)

        key = ctx.keys.camera_frame(config.camera_id)

        def on_drop() -> None:
            ctx.health.incr("frames_dropped")  # replaced by a newer one while the detector was busy

        # A stall is timed in real time: on the bus clock, the lab that sends the frames also sends the
        # ticks, so a lab that died would stop the very clock that should notice it.
        return BusFrameSource(ctx.bus, key, WallClock(), stall_s=config.stall_s, on_stall=on_stall, on_drop=on_drop)
    if config.source == "playback" and not config.realsense.playback_path:
        raise ConfigError(
            "setting `realsense.playback_path`: Expected a .bag or .db3 file for source=playback, got none"
        )
    try:
        from services.vision.sources.realsense import RealSenseSource
    except ImportError as exc:
        raise ConfigError(f"setting `source`: {config.source} needs pyrealsense2: {exc}") from None
    settings = config.realsense
    if config.source != "playback":
        settings = msgspec.structs.replace(settings, playback_path="")
    return RealSenseSource(settings, config.camera_id, ctx.clock)


def run_frames(ctx: ServiceContext[VisionConfig], source: FrameSource, pipeline: AsyncPipeline) -> None:
    """Feed the pipeline until stop; report source trouble and retry a live source.

    An outage (from the first failure to the next successful open) counts once in `source_outages`, its
    length so far is the `source_outage_s` gauge, and its end counts in `source_reopens`, so a camera that
    reset and came back shows in the health record after it is over."""
    wall: Clock = WallClock()  # reconnect pacing is about the real device, not simulated time
    stop: threading.Event = ctx.stop
    outage_since_ns: int | None = None
    while not stop.is_set():
        try:
            source.open()
            if outage_since_ns is not None:
                outage_s = (wall.now_ns() - outage_since_ns) * 1e-9
                ctx.log.info("%s open again after %.1f s", source.name, outage_s)
                ctx.health.incr("source_reopens")
                ctx.health.gauge("source_outage_s", 0.0)
                outage_since_ns = None
            ctx.health.set_state("running", f"reading {source.name}")
            for frame in source.frames(stop):
                ctx.health.incr("frames")
                pipeline.submit(frame)
                ctx.health.gauge("inference_jobs", pipeline.jobs)
                # the next frame is taken only when its inference can start: the freshest, not one queued
                pipeline.wait_for_slot(stop)
        except SourceEndedError as exc:
            pipeline.wait_all()
            ctx.log.warning("%s; the service stays up", exc)
            ctx.health.set_state("degraded", str(exc))
            ctx.health.incr("source_ended")
            ctx.wait()
        except SourceError as exc:
            ctx.log.warning("source trouble: %s; retrying in %.1f s", exc, RECONNECT_S)
            ctx.health.set_state("degraded", str(exc))
            ctx.health.incr("source_errors")
            if outage_since_ns is None:
                outage_since_ns = wall.now_ns()
                ctx.health.incr("source_outages")
            ctx.health.gauge("source_outage_s", (wall.now_ns() - outage_since_ns) * 1e-9)
            source.close()
            if not source.live:
                ctx.wait()
            wall.sleep(RECONNECT_S, stop)
        finally:
            if stop.is_set():
                source.close()


def body(ctx: ServiceContext[VisionConfig]) -> None:
    pipeline = build_pipeline(ctx.config)
    publisher = ctx.bus.publisher(ctx.keys.observation(ctx.config.camera_id), TargetObservation)
    where = pipeline.extrinsics.translation_m
    sink = ObservationSink(publisher, ctx.clock, ctx.health, (float(where[0]), float(where[1]), float(where[2])))

    def on_error(detail: str) -> None:
        ctx.health.incr("postprocess_errors")

    overlapped = AsyncPipeline(pipeline, sink, jobs=ctx.config.jobs, on_error=on_error)
    source = make_source(ctx)
    ctx.announce()
    ctx.log.info(
        "model %s input %s, source %s",
        pipeline.detector.loaded.path,
        pipeline.detector.loaded.input_wh,
        source.name,
    )
    try:
        run_frames(ctx, source, overlapped)
    finally:
        source.close()
        overlapped.close()
