"""OpenVINO detector: model checks, in-graph letterbox against OpenCV's, real inference on drawn parts."""

from __future__ import annotations

import itertools
import re
import threading
from pathlib import Path

import cv2
import numpy as np
import openvino as ov
import pytest

from schemas.vision import CameraIntrinsics
from services.common.clock import ManualClock
from services.vision.detector import CompiledDetector, ModelError, append_nms, load_model
from services.vision.frames import Frame
from services.vision.localise import DepthPolicy, Extrinsics
from services.vision.pipeline import AsyncPipeline, FrameResult, Pipeline, StageTimes
from services.vision.postprocess import Letterbox, decode, from_selected, nms_reference
from services.vision.settings import OvSettings, Thresholds
from tests.vision.grid_model import write_grid_model

pytestmark = pytest.mark.integration

K = CameraIntrinsics(width=848, height=480, fx=615.0, fy=615.0, ppx=424.0, ppy=240.0)
RED, BLUE = (0, 0, 255), (255, 0, 0)


def scene(squares: list[tuple[int, int, int, tuple[int, int, int]]]) -> np.ndarray:
    image = np.zeros((480, 848, 3), np.uint8)
    for x, y, size, colour in squares:
        image[y : y + size, x : x + size] = colour
    return image


def test_input_size_is_read_from_the_model(detector: CompiledDetector) -> None:
    assert detector.loaded.input_wh == (320, 320) and detector.loaded.num_rows == 400


@pytest.mark.parametrize(
    ("kwargs", "got"), [({"num_classes": 2}, "[1,100,7]"), ({"transpose_output": True}, "[1,9,100]")]
)
def test_unexpected_output_shape_is_refused(tmp_path: Path, kwargs: dict[str, object], got: str) -> None:
    path = write_grid_model(tmp_path / "bad.onnx", size_hw=(160, 160), **kwargs)
    with pytest.raises(ModelError, match=r"Expected output 1 x N x 9 .* got " + re.escape(got)):
        load_model(ov.Core(), path)


def test_missing_or_garbage_model_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ModelError, match="no such file"):
        load_model(ov.Core(), tmp_path / "none.onnx")
    (tmp_path / "junk.onnx").write_bytes(b"not a model")
    with pytest.raises(ModelError, match="Expected an ONNX or OpenVINO IR model"):
        load_model(ov.Core(), tmp_path / "junk.onnx")


def test_a_dynamic_model_that_cannot_take_the_input_size_is_refused_with_a_clear_message(tmp_path: Path) -> None:
    import openvino.opset13 as ops

    # Pooled by 8 and reshaped to rows of 9: a 64 x 64 input gives 192 values, not a whole number of rows.
    images = ops.parameter([1, 3, -1, -1], np.float32, name="images")
    pooled = ops.avg_pool(images, [8, 8], [0, 0], [0, 0], [8, 8], exclude_pad=True)
    rows = ops.reshape(pooled, ops.constant(np.array([1, -1, 9], np.int64)), special_zero=False)
    ov.save_model(ov.Model([rows], [images], "dynamic"), str(tmp_path / "dynamic.xml"))
    with pytest.raises(ModelError, match=r"Expected a model that takes 1 x 3 x 64 x 64, got \[1,3,\?,\?\]"):
        load_model(ov.Core(), tmp_path / "dynamic.xml", input_size=64)
    assert load_model(ov.Core(), tmp_path / "dynamic.xml", input_size=72).num_rows == 27


def test_in_graph_nms_lists_a_row_whose_best_classes_tie_once_as_the_host_does() -> None:
    import openvino.opset13 as ops

    from services.vision.detector import LoadedModel

    head = np.zeros((1, 4, 9), np.float32)
    head[0, 0] = [32, 32, 20, 20, 0.9, 1.0, 1.0, 0.1, 0.0]  # body and solar_panel both saturated
    images = ops.parameter([1, 3, 64, 64], np.float32, name="images")
    no_op = ops.multiply(ops.reduce_sum(images, [0, 1, 2, 3], keep_dims=False), ops.constant(np.float32(0.0)))
    loaded = LoadedModel(ov.Model([ops.add(ops.constant(head), no_op)], [images], "tie"), Path("tie"), (64, 64), 4)
    found = {
        in_graph: CompiledDetector(ov.Core(), loaded, OvSettings(nms_in_graph=in_graph)).detect(
            np.zeros((64, 64, 3), np.uint8)
        )[0]
        for in_graph in (True, False)
    }
    assert found[True].classes.tolist() == found[False].classes.tolist() == [0]


def test_ir_model_loads_like_onnx(tmp_path: Path, grid_model_path: Path) -> None:
    ov.save_model(ov.convert_model(str(grid_model_path)), str(tmp_path / "grid.xml"))
    core = ov.Core()
    settings = OvSettings(threads=1, nms_in_graph=False)
    ir = CompiledDetector(core, load_model(core, tmp_path / "grid.xml"), settings)
    image = scene([(400, 200, 64, RED)])
    onnx_rows, _ = CompiledDetector(core, load_model(core, grid_model_path), settings).infer(image)
    ir_rows, _ = ir.infer(image)
    assert np.allclose(onnx_rows, ir_rows, atol=2e-2)  # IR weights are FP16 by default


def test_in_graph_letterbox_matches_opencv_letterbox(
    host_nms_detector: CompiledDetector, grid_model_path: Path
) -> None:
    rng = np.random.default_rng(0)
    image = cv2.resize(rng.integers(0, 256, (60, 106, 3), dtype=np.uint8), (848, 480), interpolation=cv2.INTER_NEAREST)
    rows, lb = host_nms_detector.infer(image)
    # Reference: OpenCV letterbox on the host, raw model without preprocessing.
    resized = cv2.resize(image, lb.resized_wh, interpolation=cv2.INTER_LINEAR)
    padded = cv2.copyMakeBorder(
        resized, lb.pad_top, lb.pad_bottom, lb.pad_left, lb.pad_right, cv2.BORDER_CONSTANT, value=(114, 114, 114)
    )
    tensor = padded[:, :, ::-1].transpose(2, 0, 1)[None].astype(np.float32) / 255.0
    raw = ov.Core().compile_model(str(grid_model_path), "CPU", {"INFERENCE_PRECISION_HINT": "f32"})
    reference = raw(tensor)[0][0]
    assert np.abs(rows[:, 4:] - reference[:, 4:]).max() < 0.05


def test_drawn_parts_are_found_where_they_are(detector: CompiledDetector) -> None:
    pipeline = Pipeline(detector, DepthPolicy(), Extrinsics.identity())
    image = scene([(400, 170, 130, RED), (100, 300, 130, BLUE)])
    frame = Frame("cam0", 0, 0, image, np.full((480, 848), 2000, np.uint16), 0.001, K)
    result = pipeline.process(frame)
    parts = {d.part for d in result.detections}
    assert parts == {"body", "solar_panel"}
    # The grid model answers one box per covered cell; each must lie on its own square.
    half_cell_px = 8 / Letterbox.fit((848, 480), (320, 320)).scale_xy[0]
    for det in result.detections:
        x0, y0 = (400, 170) if det.part == "body" else (100, 300)
        bx, by = (det.box_px[0] + det.box_px[2]) / 2, (det.box_px[1] + det.box_px[3]) / 2
        assert x0 - half_cell_px < bx < x0 + 130 + half_cell_px and y0 - half_cell_px < by < y0 + 130 + half_cell_px
        assert det.points[0].valid and det.points[0].z_m == pytest.approx(2.0)


def test_async_pipeline_gives_the_sync_results(detector: CompiledDetector) -> None:
    pipeline = Pipeline(detector, DepthPolicy(), Extrinsics.identity())
    frames = [
        Frame("cam0", i, i, scene([(50 + 60 * i, 100, 100, RED)]), np.full((480, 848), 1500, np.uint16), 0.001, K)
        for i in range(6)
    ]
    results: dict[int, FrameResult] = {}
    lock = threading.Lock()

    def sink(result: FrameResult) -> None:
        with lock:
            results[result.frame.seq] = result

    overlapped = AsyncPipeline(pipeline, sink, jobs=2)
    for frame in frames:
        overlapped.submit(frame)
    overlapped.close()
    assert sorted(results) == list(range(6))
    for frame in frames:
        expected = pipeline.process(frame)
        assert results[frame.seq].detections == expected.detections
        assert results[frame.seq].times.inference_ns > 0


def _frame(seq: int) -> Frame:
    return Frame("cam0", seq, seq, scene([(400, 170, 130, RED)]), np.full((480, 848), 1500, np.uint16), 0.001, K)


def test_with_one_job_each_inference_starts_after_the_last_one_ended(detector: CompiledDetector) -> None:
    """The stamps the bench's stream-idle figure reads: started before the callback, and with jobs=1 the
    next start only after the previous callback began."""
    results: list[FrameResult] = []
    pipeline = Pipeline(detector, DepthPolicy(), Extrinsics.identity())
    overlapped = AsyncPipeline(pipeline, results.append, jobs=1)
    for seq in range(5):
        overlapped.wait_for_slot()
        overlapped.submit(_frame(seq))
    overlapped.close()
    times = sorted((r.times for r in results), key=lambda t: t.started_ns)
    assert len(times) == 5
    assert all(0 < t.started_ns < t.completed_ns for t in times)
    assert all(b.started_ns >= a.completed_ns for a, b in itertools.pairwise(times))
    assert pipeline.process(_frame(9)).times.started_ns == 0  # the synchronous path starts no request


def test_a_slot_frees_when_inference_ends_not_when_the_sink_returns(detector: CompiledDetector) -> None:
    """jobs=1: the next frame may start while the last one is still being post-processed and published."""
    release, published = threading.Event(), []

    def slow_sink(result: FrameResult) -> None:
        release.wait(10.0)
        published.append(result.frame.seq)

    overlapped = AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), slow_sink, jobs=1)
    giving_up = threading.Event()
    timer = threading.Timer(5.0, giving_up.set)
    timer.start()
    try:
        overlapped.submit(_frame(0))
        assert overlapped.wait_for_slot(giving_up), "the slot stayed taken while the sink ran"
        assert not published  # frame 0 is still in its sink
    finally:
        timer.cancel()
        release.set()
        overlapped.close()
    assert published == [0]


@pytest.mark.parametrize(("hint", "streams"), [("latency", 1), ("throughput", 2)])
def test_jobs_zero_runs_one_inference_per_stream_plus_a_governed_one(
    grid_model_path: Path, hint: str, streams: int
) -> None:
    core = ov.Core()
    settings = OvSettings(hint=hint, streams=streams, threads=streams)  # type: ignore[arg-type]
    pipeline = Pipeline(
        CompiledDetector(core, load_model(core, grid_model_path), settings), DepthPolicy(), Extrinsics.identity()
    )
    results: list[FrameResult] = []
    overlapped = AsyncPipeline(pipeline, results.append, jobs=0)
    for seq in range(3):
        overlapped.submit(_frame(seq))
        overlapped.wait_for_slot()
    overlapped.close()
    assert overlapped.governor is not None and overlapped.governor.streams == streams
    assert overlapped.jobs == streams  # three frames tell it neither the period nor the inference
    assert pipeline.detector.runtime_properties((848, 480))["NUM_STREAMS"] == str(streams)
    assert sorted(r.frame.seq for r in results) == [0, 1, 2]


def test_the_governed_pipeline_feeds_its_governor_and_follows_it(detector: CompiledDetector) -> None:
    clock = ManualClock()  # a 20 Hz camera without waiting for it
    pipeline = Pipeline(detector, DepthPolicy(), Extrinsics.identity(), perf_ns=clock.now_ns)
    overlapped = AsyncPipeline(pipeline, lambda _r: None, jobs=0)
    for seq in range(20):
        clock.set_ns(seq * 50_000_000)
        overlapped.wait_for_slot()
        overlapped.submit(_frame(seq))
        overlapped.wait_all()  # each runs alone
    governor = overlapped.governor
    assert governor is not None and governor.frame_period_ns == pytest.approx(50e6)
    alone = governor.alone_inference_ns
    assert alone is not None and 0 < alone < 35e6  # OpenVINO's own latency of the grid model
    assert overlapped.jobs == 2
    for _ in range(8):  # JobsGovernor's default run: eight completions in a row, each beside another
        overlapped._running += 1
        overlapped._release_slot(StageTimes(beside_another=True, inference_ns=int(alone)))
    assert governor.trips == 1 and overlapped.jobs == 1
    results: list[FrameResult] = []
    overlapped._sink = results.append
    overlapped.submit(_frame(20))  # one at a time now: it waits for nothing and still runs
    overlapped.close()
    assert [r.frame.seq for r in results] == [20]


def test_fixed_jobs_have_no_governor(detector: CompiledDetector) -> None:
    overlapped = AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), lambda _r: None, jobs=2)
    overlapped.submit(_frame(0))
    overlapped.close()
    assert overlapped.governor is None and overlapped.jobs == 2


def test_one_at_a_time_no_inference_is_marked_beside_another(detector: CompiledDetector) -> None:
    results: list[FrameResult] = []
    overlapped = AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), results.append, jobs=1)
    for seq in range(6):
        overlapped.wait_for_slot()
        overlapped.submit(_frame(seq))
    overlapped.close()
    assert len(results) == 6 and not any(r.times.beside_another for r in results)


def test_inferences_that_ran_at_the_same_time_are_both_marked() -> None:
    """Marked on start, under the slot lock: any two whose start-to-callback spans cross are both marked.
    The shipped detector on one thread takes far longer than a frame's resize, so three submitted back to
    back do run at the same time (the grid model is too quick to be sure of it)."""
    model = Path(__file__).resolve().parents[2] / "services" / "vision" / "models" / "marvin_det.xml"
    if not model.exists():
        pytest.skip(f"no shipped model at {model}")
    core = ov.Core()
    detector = CompiledDetector(core, load_model(core, model), OvSettings(precision="f32", threads=1))
    results: list[FrameResult] = []
    overlapped = AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), results.append, jobs=3)
    for seq in range(9):
        overlapped.submit(_frame(seq))
    overlapped.close()
    spans = [(r.times.started_ns, r.times.completed_ns, r.times.beside_another) for r in results]
    assert len(spans) == 9
    crossed = [
        any(s < end and start < e for j, (s, e, _b) in enumerate(spans) if j != i)
        for i, (start, end, _beside) in enumerate(spans)
    ]
    assert any(crossed)
    assert all(beside for (_s, _e, beside), met in zip(spans, crossed, strict=True) if met)


def test_wait_for_slot_gives_up_when_stopped(detector: CompiledDetector) -> None:
    overlapped = AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), lambda _r: None, jobs=1)
    stop = threading.Event()
    stop.set()
    overlapped._running = 1  # a slot taken by an inference that has not ended
    assert overlapped.wait_for_slot(stop) is False
    overlapped._running = 0
    assert overlapped.wait_for_slot(stop) is True


def test_runtime_properties_name_the_precision_as_a_setting_would(detector: CompiledDetector) -> None:
    assert detector.runtime_properties((848, 480))["INFERENCE_PRECISION_HINT"] == "f32"


def test_negative_jobs_are_refused(detector: CompiledDetector) -> None:
    with pytest.raises(ValueError, match="jobs >= 0"):
        AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), lambda _r: None, jobs=-1)


def test_rejects_a_non_bgr_image(detector: CompiledDetector) -> None:
    with pytest.raises(ValueError, match="H x W x 3 uint8"):
        detector.detect(np.zeros((480, 848), np.uint8))


def test_in_graph_and_host_nms_give_the_same_detections(
    detector: CompiledDetector, host_nms_detector: CompiledDetector
) -> None:
    image = scene([(400, 170, 130, RED), (100, 300, 130, BLUE), (620, 60, 90, RED)])
    frame = Frame("cam0", 0, 0, image, np.full((480, 848), 2000, np.uint16), 0.001, K)
    in_graph = Pipeline(detector, DepthPolicy(), Extrinsics.identity()).process(frame)
    on_host = Pipeline(host_nms_detector, DepthPolicy(), Extrinsics.identity()).process(frame)
    assert len(in_graph.detections) >= 3
    assert [d.part for d in in_graph.detections] == [d.part for d in on_host.detections]
    assert np.allclose(in_graph.boxes.xyxy, on_host.boxes.xyxy, atol=1e-3)
    assert np.allclose(in_graph.boxes.scores, on_host.boxes.scores, atol=1e-6)


def test_an_in_graph_nms_detector_has_no_raw_rows(detector: CompiledDetector) -> None:
    with pytest.raises(ValueError, match="nms_in_graph=False"):
        detector.infer(scene([]))


def head_rows(rng: np.random.Generator, n: int) -> np.ndarray:
    """YOLOv5-like head rows: mostly background, a few clusters of overlapping confident boxes."""
    rows = np.zeros((n, 9), np.float32)
    rows[:, :2] = rng.uniform(0, 320, (n, 2))
    rows[:, 2:4] = rng.uniform(4, 80, (n, 2))
    rows[:, 4] = rng.uniform(0, 1, n) ** 6
    rows[:, 5:] = rng.uniform(0, 1, (n, 4))
    for centre in rng.integers(0, n, int(rng.integers(1, 12))):
        members = rng.integers(0, n, 15)
        rows[members, :4] = rows[centre, :4] + rng.normal(0, 3, (15, 4))
        rows[members, 4] = rng.uniform(0.3, 1.0, 15)
    rows[:, 2:4] = np.abs(rows[:, 2:4]) + 1
    return rows


@pytest.mark.parametrize("seed", range(8))
def test_in_graph_nms_matches_the_reference_on_random_rows(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n, thresholds = 1200, Thresholds(conf=float(rng.uniform(0.2, 0.4)), iou=float(rng.uniform(0.3, 0.6)))
    thresholds = Thresholds(thresholds.conf, thresholds.iou, max_detections=int(rng.choice([5, 100])))
    rows_in = ov.opset13.parameter([1, n, 9], ov.Type.f32)
    graph = append_nms(ov.Model([rows_in], [rows_in]), thresholds)
    compiled = ov.Core().compile_model(graph, "CPU", {"INFERENCE_NUM_THREADS": 1, "INFERENCE_PRECISION_HINT": "f32"})
    rows = head_rows(rng, n)
    result = compiled({0: rows[None]})
    ours = from_selected(result[0][: int(result[1][0])])
    reference = nms_reference(decode(rows, thresholds.conf), thresholds.iou, thresholds.max_detections)
    assert len(ours) == len(reference) > 0
    assert np.array_equal(ours.classes, reference.classes)
    assert np.allclose(ours.xyxy, reference.xyxy, atol=1e-3)
    assert np.allclose(ours.scores, reference.scores, atol=1e-6)
