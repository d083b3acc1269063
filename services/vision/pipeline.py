"""Frame -> detections -> 3-D points, synchronously or through an AsyncInferQueue.

Async: `submit` starts the frame's inference as soon as fewer than `jobs` inferences run (by
default one per stream of the compiled model, and one more while `governor.JobsGovernor` finds that
inference leaves room for it); the request's callback frees that slot first, then
decodes, suppresses, localises and calls `sink` on OpenVINO's callback thread, so post-processing of
one frame overlaps the next frame's inference. A caller that waits with `wait_for_slot` before taking
its next frame gets one that starts at once: no frame waits behind another for the same stream.
With more than one inference running results may complete out of order; each carries its frame
sequence and capture stamp, so consumers order by those.

A queue must outlive the ends of its callback tasks. `wait_all` returns once each request is done, while
OpenVINO's stream thread is still dropping its copies of the request and the callback. Freeing the queue
and the compiled model then either deadlocks (this thread holds the GIL and joins the stream thread,
which waits for the GIL to drop the Python callback) or ends the process (the stream thread drops the
last reference to its own executor and joins itself: "terminate called after throwing std::system_error:
Resource deadlock avoided"). Both were seen: the abort in the test suite, the hang in a loop of
pipelines (gdb: ~CPUStreamsExecutor joining a thread in PyEval_AcquireThread). So `close` waits for every
callback to return, then retires the queues: they are kept for RETIRE_S, and freed by a later `close`.
"""

from __future__ import annotations

import atexit
import logging
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import openvino as ov

from schemas.vision import Detection
from services.vision.boxes import Boxes
from services.vision.detector import CompiledDetector
from services.vision.frames import Frame
from services.vision.governor import JobsGovernor
from services.vision.localise import DepthPolicy, Extrinsics, localise
from services.vision.postprocess import Letterbox

log = logging.getLogger("marvin.vision.pipeline")


@dataclass
class StageTimes:
    """Per-frame stage durations in nanoseconds (`inference` is OpenVINO's own request latency)."""

    preprocess_ns: int = 0
    inference_ns: int = 0
    nms_ns: int = 0
    localise_ns: int = 0
    publish_ns: int = 0
    postprocess_cpu_ns: int = 0
    """CPU time of this thread in NMS + localisation. The wall figures above also count time the OS gave
    other threads; comparing the two tells preemption from work: a wall tail well above the CPU tail is the
    next inference's threads preempting this one on a machine with few cores, a matching tail is work."""
    started_ns: int = 0
    """perf_ns when the async inference was started (0 on the synchronous path)."""
    completed_ns: int = 0
    """perf_ns when its callback began: the next frame's started_ns minus this is the stream's idle time."""
    beside_another: bool = False
    """Another inference ran during some part of this one (async path)."""


@dataclass(frozen=True)
class FrameResult:
    frame: Frame
    boxes: Boxes
    detections: list[Detection]
    times: StageTimes = field(default_factory=StageTimes)


Sink = Callable[[FrameResult], None]
"""Receives every processed frame; its own duration is recorded as the publish stage by the caller."""


class Pipeline:
    def __init__(
        self,
        detector: CompiledDetector,
        policy: DepthPolicy,
        extrinsics: Extrinsics,
        *,
        perf_ns: Callable[[], int] = time.perf_counter_ns,
        cpu_ns: Callable[[], int] = time.thread_time_ns,
    ) -> None:
        # perf_ns and cpu_ns only measure stage durations for health and the bench; no decision depends on them.
        self.detector = detector
        self.policy = policy
        self.extrinsics = extrinsics
        self._perf_ns = perf_ns
        self._cpu_ns = cpu_ns

    def finish(
        self, frame: Frame, outputs: Sequence[np.ndarray], letterbox: Letterbox, times: StageTimes
    ) -> FrameResult:
        """Kept boxes (read back from the in-graph NMS, or decoded + suppressed here) -> source pixels,
        then localise: the post-inference half of both paths."""
        c0, t0 = self._cpu_ns(), self._perf_ns()
        kept = self.detector.boxes(outputs)
        boxes = Boxes(letterbox.to_source(kept.xyxy), kept.scores, kept.classes)
        t1 = self._perf_ns()
        detections = localise(boxes, frame.depth, frame.depth_scale_m, frame.intrinsics, self.extrinsics, self.policy)
        times.nms_ns, times.localise_ns = t1 - t0, self._perf_ns() - t1
        times.postprocess_cpu_ns = self._cpu_ns() - c0
        return FrameResult(frame, boxes, detections, times)

    def process(self, frame: Frame) -> FrameResult:
        """Synchronous: one request, one frame, nothing overlapped."""
        t0 = self._perf_ns()
        compiled, letterbox, tensor = self.detector.prepare(frame.color_bgr)
        t1 = self._perf_ns()
        outputs = compiled(tensor).to_tuple()
        times = StageTimes(preprocess_ns=t1 - t0, inference_ns=self._perf_ns() - t1)
        return self.finish(frame, outputs, letterbox, times)


class AsyncPipeline:
    """The overlapped path the service runs; `close` waits for requests in flight.

    `jobs`: inferences running at once. 0: governed, NUM_STREAMS of the compiled model, and one more
    while inference leaves room for it (`JobsGovernor`). A fixed count above the streams lets a frame start
    beside a busy stream instead of waiting for it, which adds a whole inference of latency once the
    detector is slower than the camera (docs/decisions/0004). The queue holds one request more than the
    limit so a finished frame's post-processing never holds a stream back."""

    def __init__(self, pipeline: Pipeline, sink: Sink, jobs: int = 0, on_error: Callable[[str], None] | None = None):
        if jobs < 0:
            raise ValueError(f"Expected jobs >= 0 (0: governed), got {jobs}")
        self.pipeline = pipeline
        self._sink = sink
        self._jobs = jobs
        self._on_error = on_error or (lambda _msg: None)
        self._queues: dict[tuple[int, int], tuple[ov.AsyncInferQueue, Letterbox]] = {}
        self._lock = threading.Lock()
        self._slots = threading.Condition()
        self._running = 0
        self._unfinished = 0
        """Frames submitted whose callback has not returned (`close` waits for none)."""
        self._in_flight: dict[int, StageTimes] = {}
        """id -> times of the inferences running now, to mark the ones that run side by side."""
        self._limit = max(1, jobs)
        """Until the first frame compiles a model, a jobs=0 pipeline admits one inference."""
        self.governor: JobsGovernor | None = None
        """jobs=0: set when the first frame compiles the model (its stream count is known then)."""

    def _queue_for(self, frame_wh: tuple[int, int]) -> tuple[ov.AsyncInferQueue, Letterbox]:
        entry = self._queues.get(frame_wh)
        if entry is None:
            compiled, letterbox = self.pipeline.detector.compiled_for(frame_wh)
            streams = max(1, int(compiled.get_property("NUM_STREAMS")))
            with self._slots:
                if not self._jobs and self.governor is None:
                    self.governor = JobsGovernor(streams)
                self._limit = self.governor.limit if self.governor else self._jobs
            ceiling = streams + 1 if self.governor else self._jobs
            queue = ov.AsyncInferQueue(compiled, ceiling + 1)
            queue.set_callback(self._on_done)
            entry = (queue, letterbox)
            self._queues[frame_wh] = entry
            props = self.pipeline.detector.runtime_properties(frame_wh)
            how = f"{streams}, {streams + 1} while inference leaves room" if self.governor else str(self._jobs)
            log.info("compiled for %dx%d frames: %s; inferences at a time: %s", *frame_wh, dict(props), how)
        return entry

    @property
    def jobs(self) -> int:
        """Inferences allowed to run at once now (for jobs=0 known once the first frame compiled the
        model, and then the governor's present limit)."""
        return self._limit

    def wait_for_slot(self, stop: threading.Event | None = None, poll_s: float = 0.05) -> bool:
        """Block until an inference could start now (False: `stop` was set first)."""
        with self._slots:
            return self._wait_locked(stop, poll_s)

    def _wait_locked(self, stop: threading.Event | None, poll_s: float | None) -> bool:
        """Under `_slots`: wait until fewer than `jobs` run (poll_s None: no wake-up to look at `stop`)."""
        while self._running >= self._limit:
            if stop is not None and stop.is_set():
                return False
            self._slots.wait(poll_s)
        return True

    def _release_slot(self, times: StageTimes | None = None) -> None:
        with self._slots:
            self._running -= 1
            if times is not None:
                self._in_flight.pop(id(times), None)
                if self.governor is not None:
                    trips = self.governor.trips
                    self.governor.completed(times.beside_another, times.inference_ns)
                    if self.governor.trips != trips:
                        log.info(
                            "inferences kept running side by side: one per stream for the next %d",
                            self.governor.held_for,
                        )
                    self._follow_governor()
            self._slots.notify_all()

    def _follow_governor(self) -> None:
        """Under `_slots`: take the governor's limit, noting a change in the debug log."""
        assert self.governor is not None
        limit = self.governor.limit
        if limit != self._limit:
            log.debug(
                "%d inference(s) at a time (alone %s ns, frame period %s ns)",
                limit,
                self.governor.alone_inference_ns,
                self.governor.frame_period_ns,
            )
            self._limit = limit

    def submit(self, frame: Frame) -> None:
        """Start the frame's inference, first waiting for a free slot if `jobs` already run."""
        perf = self.pipeline._perf_ns
        t0 = perf()
        _, _, tensor = self.pipeline.detector.prepare(frame.color_bgr)
        queue, letterbox = self._queue_for((frame.color_bgr.shape[1], frame.color_bgr.shape[0]))
        times = StageTimes(preprocess_ns=perf() - t0)
        with self._slots:
            self._wait_locked(None, None)
            self._running += 1
            self._unfinished += 1
            if self._in_flight:
                times.beside_another = True
                for running in self._in_flight.values():
                    running.beside_another = True
            self._in_flight[id(times)] = times
            if self.governor is not None:
                self.governor.submitted(frame.seq, perf())
                self._follow_governor()
        try:
            times.started_ns = perf()
            queue.start_async({0: tensor}, (frame, letterbox, times))
        except BaseException:
            with self._slots:
                self._in_flight.pop(id(times), None)
            self._release_slot()
            self._callback_returned()
            raise

    def _on_done(self, request: ov.InferRequest, userdata: tuple[Frame, Letterbox, StageTimes]) -> None:
        try:
            self._post_process(request, userdata)
        finally:
            self._callback_returned()

    def _callback_returned(self) -> None:
        with self._slots:
            self._unfinished -= 1
            self._slots.notify_all()

    def _post_process(self, request: ov.InferRequest, userdata: tuple[Frame, Letterbox, StageTimes]) -> None:
        frame, letterbox, times = userdata
        times.completed_ns = self.pipeline._perf_ns()
        try:
            times.inference_ns = int(request.latency * 1e6)  # before the release: the governor reads it
        finally:
            self._release_slot(times)  # the stream is free: the next frame may start while this one is post-processed
        try:
            outputs = [tensor.data for tensor in request.output_tensors]
            result = self.pipeline.finish(frame, outputs, letterbox, times)
            t0 = self.pipeline._perf_ns()
            with self._lock:
                self._sink(result)
            times.publish_ns = self.pipeline._perf_ns() - t0
        except Exception as exc:  # a callback that raises would be swallowed by OpenVINO
            log.exception("post-processing failed for frame %s", frame.seq)
            self._on_error(f"{type(exc).__name__}: {exc}")

    def wait_all(self) -> None:
        for queue, _ in list(self._queues.values()):
            queue.wait_all()

    def close(self, timeout_s: float = 10.0) -> None:
        """Wait for every submitted frame, its callback included; then retire OpenVINO's queues (see the
        module's docstring)."""
        self.wait_all()
        with self._slots:
            if not self._slots.wait_for(lambda: self._unfinished == 0, timeout_s):
                log.warning("%d frame callback(s) still running after %.0f s at close", self._unfinished, timeout_s)
        queues = [queue for queue, _ in self._queues.values()]
        self._queues.clear()
        _retire(queues)


RETIRE_S = 1.0
"""How long a closed pipeline's queues (and through their requests, the compiled model) stay alive: the
stream threads finish their tasks in microseconds; a second covers a loaded machine."""
_retired: list[tuple[float, list[ov.AsyncInferQueue]]] = []
_retired_lock = threading.Lock()


def _retire(queues: list[ov.AsyncInferQueue]) -> None:
    now = time.monotonic()
    with _retired_lock:
        expired = [entry for entry in _retired if now - entry[0] >= RETIRE_S]
        _retired[:] = [entry for entry in _retired if now - entry[0] < RETIRE_S]
        if queues:
            _retired.append((now, queues))
    expired.clear()  # freed here, on the closing thread, long after their last callback ended


@atexit.register
def _free_retired_before_exit() -> None:
    """Free what is still retired while the interpreter can run the stream threads' last GIL-holding
    step: left to the interpreter's own teardown, a queue closed just before exit could hang it."""
    with _retired_lock:
        newest = max((closed_at for closed_at, _ in _retired), default=None)
    if newest is not None:
        time.sleep(max(0.0, RETIRE_S - (time.monotonic() - newest)))
    with _retired_lock:
        _retired.clear()
