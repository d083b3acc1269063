"""Vision pipeline figures: FPS and per-stage time, overlapped (in-graph letterbox + AsyncInferQueue +
in-graph decode + NMS) against the synchronous single-request pipeline (host letterbox, numpy NMS), same
run, and the overlapped pipeline with decode + NMS on the host (OpenCV).

    .venv/bin/python bench/vision.py [--model PATH] [--frames 300] [--jobs 0] [--precision f32]

Frames: rendered by the simulated lab camera (sim.camera) at 848x480 when it is importable, else
drawn; fed from memory, so the source is never the limit. Publishing is real: a Zenoh session puts
each TargetObservation. Without a shipped model a TinyYolo with random weights (tools/, needs torch)
stands in at the same size. Goals: >= 60 FPS, p99 frame-to-publish < 25 ms, NMS + deprojection < 1 ms.
"""

from __future__ import annotations

import argparse
import itertools
import os
import sys
import tempfile
import threading
import time
import uuid
from pathlib import Path

import cv2
import msgspec
import numpy as np
import openvino as ov

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from schemas.vision import CameraIntrinsics, TargetObservation
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from services.vision.boxes import Boxes
from services.vision.config import shipped_model
from services.vision.detector import CompiledDetector, load_model
from services.vision.frames import Frame
from services.vision.governor import ROOM_SHARE
from services.vision.localise import DepthPolicy, Extrinsics, localise
from services.vision.pipeline import AsyncPipeline, FrameResult, Pipeline, StageTimes
from services.vision.postprocess import Letterbox, decode, nms_opencv, nms_reference
from services.vision.service import ObservationSink
from services.vision.settings import OvSettings

K = CameraIntrinsics(width=848, height=480, fx=615.0, fy=615.0, ppx=424.0, ppy=240.0)


def make_frames(n: int) -> tuple[list[Frame], str]:
    try:
        from sim.camera.geometry import recommended_pose
        from sim.camera.rig import LabCameraRig
        from sim.world import Target

        rig = LabCameraRig(K, recommended_pose())
        target = Target(yaw_rate_dps=5.0)
        frames = []
        for i in range(min(n, 60)):
            target.step(0.5)
            cap = rig.capture(target, [], i * 0.5)
            frames.append(Frame("cam0", i, 0, cap.color_bgr8, cap.depth_u16, 0.001, K))
        return frames, "sim.camera renders"
    except Exception as exc:  # the renderer is another engineer's part; fall back to drawn frames
        rng = np.random.default_rng(0)
        frames = []
        for i in range(min(n, 60)):
            img = rng.integers(0, 60, (480, 848, 3), dtype=np.uint8)
            cv2.rectangle(img, (350 + i, 180), (500 + i, 300), (40, 40, 200), -1)
            frames.append(Frame("cam0", i, 0, img, np.full((480, 848), 2500, np.uint16), 0.001, K))
        return frames, f"drawn frames ({type(exc).__name__}: {exc})"


def resolve_model(arg: str | None, size: int, tmp: Path) -> tuple[Path, str]:
    if arg:
        return Path(arg), "given"
    shipped = shipped_model()
    if shipped is not None:
        return shipped, "shipped"
    import torch

    from tools.yolo_model import TinyYolo, initialise_biases

    anchors = [[(10, 13), (16, 30), (33, 23)], [(30, 61), (62, 45), (59, 119)], [(116, 90), (156, 198), (373, 326)]]
    model = TinyYolo(4, anchors)
    initialise_biases(model, size * size)  # YOLOv5's objectness prior: few candidates, like a trained model
    model.eval()
    model.export_mode = True
    path = tmp / "tinyyolo_random.onnx"
    torch.onnx.export(
        model,
        (torch.zeros(1, 3, size, size),),
        str(path),
        opset_version=17,
        dynamo=False,
        input_names=["images"],
        output_names=["output0"],
    )
    return path, f"stand-in TinyYolo, random weights + YOLOv5 bias prior, {size} px (no shipped model yet)"


def pct(values: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(values), q)) if values else float("nan")


class Recorder:
    """Sink wrapper: publishes through the service's own ObservationSink and keeps stage figures."""

    def __init__(self, sink: ObservationSink) -> None:
        self.sink = sink
        self.latency_ms: list[float] = []
        self.results: list[FrameResult] = []
        self.publish_ms: list[float] = []
        self.submitted: dict[int, float] = {}
        self.done = threading.Condition()

    def __call__(self, result: FrameResult) -> None:
        t0 = time.perf_counter()
        self.sink(result)
        t1 = time.perf_counter()
        with self.done:
            self.publish_ms.append((t1 - t0) * 1e3)
            self.latency_ms.append((t1 - self.submitted[result.frame.seq]) * 1e3)
            self.results.append(result)
            self.done.notify_all()


def run_sync(
    detector: CompiledDetector,
    raw: ov.CompiledModel,
    frames: list[Frame],
    count: int,
    sink: ObservationSink,
    policy: DepthPolicy,
) -> dict[str, float]:
    """The paper-style loop: host letterbox, one request, numpy NMS, everything in sequence."""
    lb = Letterbox.fit((848, 480), detector.loaded.input_wh)
    stages: dict[str, list[float]] = {k: [] for k in ("preprocess", "inference", "nms", "deprojection", "publish")}
    latency: list[float] = []
    start = time.perf_counter()
    for i in range(count):
        frame = frames[i % len(frames)]
        t0 = time.perf_counter()
        resized = cv2.resize(frame.color_bgr, lb.resized_wh, interpolation=cv2.INTER_LINEAR)
        padded = cv2.copyMakeBorder(
            resized, lb.pad_top, lb.pad_bottom, lb.pad_left, lb.pad_right, cv2.BORDER_CONSTANT, value=(114, 114, 114)
        )
        tensor = np.ascontiguousarray(padded[:, :, ::-1].transpose(2, 0, 1))[None].astype(np.float32) / 255.0
        t1 = time.perf_counter()
        rows = raw(tensor)[0][0]
        t2 = time.perf_counter()
        kept = nms_reference(decode(rows, 0.25), 0.45, 100)
        boxes = Boxes(lb.to_source(kept.xyxy), kept.scores, kept.classes)
        t3 = time.perf_counter()
        dets = localise(boxes, frame.depth, frame.depth_scale_m, K, Extrinsics.identity(), policy)
        t4 = time.perf_counter()
        sink(FrameResult(frame, boxes, dets))
        t5 = time.perf_counter()
        for name, a, b in (
            ("preprocess", t0, t1),
            ("inference", t1, t2),
            ("nms", t2, t3),
            ("deprojection", t3, t4),
            ("publish", t4, t5),
        ):
            stages[name].append((b - a) * 1e3)
        latency.append((t5 - t0) * 1e3)
    wall = time.perf_counter() - start
    out = {f"{k}_ms": float(np.mean(v)) for k, v in stages.items()}
    out.update(fps=count / wall, p50_ms=pct(latency, 50), p99_ms=pct(latency, 99))
    return out


def stream_idle_ms(times: list[StageTimes]) -> list[float]:
    """Per consecutive pair of frames: from one inference's callback to the next one's start, in ms. With
    one inference at a time and every frame there at once, that is how long the stream waited for the host."""
    ordered = sorted(times, key=lambda t: t.started_ns)
    return [(b.started_ns - a.completed_ns) * 1e-6 for a, b in itertools.pairwise(ordered)]


def run_async(
    pipeline: Pipeline, frames: list[Frame], count: int, sink: ObservationSink, jobs: int, pace_hz: float | None
) -> dict[str, float]:
    """Unpaced: every frame is there at once, so the figure is the pipeline's rate. Paced: a camera
    delivers frame i at i / pace_hz; as in the service, the loop waits for a free slot, then takes the
    newest frame delivered (older ones are dropped) and latency runs from that frame's capture."""
    recorder = Recorder(sink)
    overlapped = AsyncPipeline(pipeline, recorder, jobs=jobs)
    recorder.submitted[frames[0].seq] = time.perf_counter()
    overlapped.submit(frames[0])  # compile + warm outside the timing
    overlapped.wait_all()
    recorder.latency_ms.clear(), recorder.results.clear(), recorder.publish_ms.clear()
    delivered = dropped = 0
    start = time.perf_counter()
    while delivered < count:
        overlapped.wait_for_slot()
        now = time.perf_counter()
        if pace_hz:
            newest = min(int((now - start) * pace_hz), count - 1)
            if newest < delivered:  # the camera has nothing new yet
                time.sleep(max(0.0, start + delivered / pace_hz - now))
                continue
            dropped += newest - delivered
            index, captured = newest, start + newest / pace_hz
        else:
            index, captured = delivered, now
        delivered = index + 1
        src = frames[index % len(frames)]
        frame = Frame(src.camera_id, 10_000 + index, 0, src.color_bgr, src.depth, src.depth_scale_m, src.intrinsics)
        recorder.submitted[frame.seq] = captured
        overlapped.submit(frame)
    overlapped.close()
    wall = time.perf_counter() - start
    times = [r.times for r in recorder.results]
    idle = stream_idle_ms(times)
    return {
        "fps": len(recorder.results) / wall,
        "dropped_pct": 100.0 * dropped / count,
        "jobs": float(overlapped.jobs),
        "trips": float(overlapped.governor.trips if overlapped.governor else 0),
        "beside_pct": 100.0 * float(np.mean([t.beside_another for t in times])),
        "alone_inference_ms": pct([t.inference_ns * 1e-6 for t in times if not t.beside_another], 50),
        "p50_ms": pct(recorder.latency_ms, 50),
        "p99_ms": pct(recorder.latency_ms, 99),
        "preprocess_ms": float(np.mean([t.preprocess_ns for t in times])) * 1e-6,
        "inference_ms": float(np.mean([t.inference_ns for t in times])) * 1e-6,
        "nms_ms": float(np.mean([t.nms_ns for t in times])) * 1e-6,
        "deprojection_ms": float(np.mean([t.localise_ns for t in times])) * 1e-6,
        "publish_ms": float(np.mean(recorder.publish_ms)),
        "nms_deproj_p99_ms": pct([(t.nms_ns + t.localise_ns) * 1e-6 for t in times], 99),
        "nms_deproj_p50_ms": pct([(t.nms_ns + t.localise_ns) * 1e-6 for t in times], 50),
        "nms_deproj_cpu_p99_ms": pct([t.postprocess_cpu_ns * 1e-6 for t in times], 99),
        "detections_per_frame": float(np.mean([len(r.detections) for r in recorder.results])),
        "stream_idle_p50_ms": pct(idle, 50),
        "stream_idle_p99_ms": pct(idle, 99),
    }


def nms_micro(repeats: int = 300) -> str:
    rng = np.random.default_rng(0)
    c = rng.uniform(0, 320, (100, 2))
    s = rng.uniform(8, 80, (100, 2))
    boxes = Boxes(np.concatenate([c - s / 2, c + s / 2], 1), rng.uniform(0.3, 1, 100), rng.integers(0, 4, 100))
    out = []
    for name, fn in (("cv2.dnn.NMSBoxesBatched", nms_opencv), ("numpy greedy reference", nms_reference)):
        t0 = time.perf_counter()
        for _ in range(repeats):
            fn(boxes, 0.45, 100)
        out.append(f"{name} {(time.perf_counter() - t0) / repeats * 1e3:.3f} ms")
    ten = Boxes(boxes.xyxy[:10] * 2.0, boxes.scores[:10], boxes.classes[:10])
    depth = np.full((480, 848), 2500, np.uint16)
    # A D435i colour stream reports inverse Brown-Conrady with zero coefficients, which deprojects as the
    # pinhole; one non-zero coefficient runs the 10 undistortion rounds (what zero ones cost before).
    lenses = {
        "pinhole": K,
        "D435i colour (inverse Brown-Conrady, zero coefficients)": msgspec.structs.replace(
            K, model="inverse_brown_conrady"
        ),
        "with a coefficient (10 undistortion rounds)": msgspec.structs.replace(
            K, model="inverse_brown_conrady", coeffs=(1e-9, 0.0, 0.0, 0.0, 0.0)
        ),
    }
    deproj = []
    for name, lens in lenses.items():
        t0 = time.perf_counter()
        for _ in range(repeats):
            localise(ten, depth, 0.001, lens, Extrinsics.identity(), DepthPolicy())
        deproj.append(f"{name} {(time.perf_counter() - t0) / repeats * 1e3:.3f} ms")
    return "NMS, 100 candidates: " + ", ".join(out) + "\nlocalise 10 boxes (50 points): " + ", ".join(deproj)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model")
    parser.add_argument("--size", type=int, default=320, help="stand-in model size when none is shipped")
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument(
        "--jobs", type=int, default=0, help="inferences running at once; 0: governed (services/vision/governor.py)"
    )
    parser.add_argument("--precision", default="f32")
    parser.add_argument("--hint", default="latency")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        model_path, origin = resolve_model(args.model, args.size, Path(tmp))
        core = ov.Core()
        loaded = load_model(core, model_path)
        settings = OvSettings(hint=args.hint, precision=args.precision)  # type: ignore[arg-type]
        detector = CompiledDetector(core, loaded, settings)
        host_settings = msgspec.structs.replace(settings, nms_in_graph=False)
        host_nms = Pipeline(CompiledDetector(core, loaded, host_settings), DepthPolicy(), Extrinsics.identity())
        raw = core.compile_model(loaded.model, "CPU", settings.properties())
        frames, frames_origin = make_frames(args.frames)
        policy = DepthPolicy()
        pipeline = Pipeline(detector, policy, Extrinsics.identity())
        print(f"model: {model_path.name} ({origin}), input {loaded.input_wh}, {loaded.num_rows} rows")
        print(f"frames: 848x480, {frames_origin}; OpenVINO {ov.__version__}, {settings.properties()}")
        # The figures depend on the CPU kind (AMX against AVX2 only was 4.4x in inference): name it.
        caps = ", ".join(core.get_property("CPU", "OPTIMIZATION_CAPABILITIES"))
        print(f"cpu: {core.get_property('CPU', 'FULL_DEVICE_NAME')} ({caps}), {os.cpu_count()} cores")
        print(nms_micro())
        lab = f"bench{uuid.uuid4().hex[:6]}"
        with ServiceContext.open("vision", RuntimeConfig(lab=lab)) as ctx:
            sink = ObservationSink(
                ctx.bus.publisher(ctx.keys.observation("cam0"), TargetObservation), ctx.clock, ctx.health
            )
            raw(np.zeros((1, 3, loaded.input_wh[1], loaded.input_wh[0]), np.float32))
            sync = run_sync(detector, raw, frames, args.frames, sink, policy)
            fast = run_async(pipeline, frames, args.frames, sink, args.jobs, None)
            paced = run_async(pipeline, frames, args.frames, sink, args.jobs, 60.0)
            streams = int(detector.runtime_properties((848, 480))["NUM_STREAMS"])
            alone = run_async(pipeline, frames, args.frames, sink, streams, 60.0)
            beside = run_async(pipeline, frames, args.frames, sink, streams + 1, 60.0)
            host = run_async(host_nms, frames, args.frames, sink, args.jobs, 60.0)
    policy = "governed" if args.jobs == 0 else f"--jobs {args.jobs}"  # not "N running": a fixed row's name
    rows = {
        "sync, 1 request (baseline)": sync,
        f"async, {policy}, unpaced": fast,
        f"async, {policy}, 60 Hz camera": paced,
        f"async, {streams} running, 60 Hz camera": alone,
        f"async, {streams + 1} running, 60 Hz camera": beside,
        f"async, {policy}, 60 Hz, host NMS": host,
    }
    cols = ["fps", "p50_ms", "p99_ms", "dropped_pct", "beside_pct", "trips", "inference_ms", "nms_ms"]
    cols += ["deprojection_ms", "preprocess_ms", "publish_ms"]
    print(f"{'pipeline':<40}" + "".join(f"{c:>16}" for c in cols))
    for name, r in rows.items():
        print(f"{name:<40}" + "".join(f"{r.get(c, float('nan')):>16.2f}" for c in cols))
    print(
        f"governed = the default (jobs 0): one inference per stream ({streams}), one more while the inferences "
        f"that ran alone take under {ROOM_SHARE} of the frame period, held back after a run of inferences side by side "
        f"(trips); {streams} and {streams + 1} running are fixed counts. "
        "beside_pct: inferences that ran beside another. At 60 Hz the loop takes the newest frame when a slot "
        "is free; latency from capture."
    )
    print(f"speed-up over the synchronous pipeline: {fast['fps'] / sync['fps']:.2f}x")
    print(
        f"goals: FPS >= 60: {fast['fps']:.1f} {'met' if fast['fps'] >= 60 else 'MISSED'}; "
        f"p99 frame-to-publish < 25 ms at 60 Hz: {paced['p99_ms']:.1f} {'met' if paced['p99_ms'] < 25 else 'MISSED'}; "
        f"NMS + deprojection p99 < 1 ms: {paced['nms_deproj_p99_ms']:.3f} "
        f"{'met' if paced['nms_deproj_p99_ms'] < 1 else 'MISSED'}"
    )
    print(
        f"NMS + deprojection at 60 Hz: wall p50 {paced['nms_deproj_p50_ms']:.3f} ms, "
        f"p99 {paced['nms_deproj_p99_ms']:.3f} ms; "
        f"CPU time of the callback thread p99 {paced['nms_deproj_cpu_p99_ms']:.3f} ms "
        "(wall minus CPU = time the OS ran other threads instead)"
    )
    print(
        f"the same at 60 Hz with decode + NMS on the host (OpenCV) instead of in the graph: "
        f"p50 {host['nms_deproj_p50_ms']:.3f} ms, p99 {host['nms_deproj_p99_ms']:.3f} ms, "
        f"inference {host['inference_ms']:.2f} ms (in-graph: {paced['inference_ms']:.2f} ms)"
    )
    print(f"detections per frame (async): {fast['detections_per_frame']:.1f}")
    print(
        f"stream idle between inferences, unpaced (callback to next start: the submitter's wake-up and host "
        f"resize): p50 {fast['stream_idle_p50_ms']:.2f} ms, p99 {fast['stream_idle_p99_ms']:.2f} ms"
    )
    print("preprocess = host u8 resize (OpenCV); BGR->RGB, pad, scale, layout run in-graph inside inference")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
