"""The vision service end to end over real Zenoh sessions: RgbdFrames in, TargetObservations out."""

from __future__ import annotations

import threading
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

from schemas.common import Header
from schemas.vision import CameraIntrinsics, RgbdFrame, TargetObservation
from services.common.clock import WallClock
from services.common.config import ConfigError, RuntimeConfig
from services.common.health import Health
from services.common.service import ServiceContext
from services.vision.boxes import Boxes
from services.vision.config import MODELS_DIR, VisionConfig, resolve_model_path
from services.vision.frames import Frame
from services.vision.localise import CameraPose
from services.vision.pipeline import FrameResult, StageTimes
from services.vision.service import ObservationSink, body, build_pipeline
from services.vision.settings import OvSettings
from tests.vision.grid_model import write_grid_model

pytestmark = pytest.mark.integration

K = CameraIntrinsics(width=848, height=480, fx=615.0, fy=615.0, ppx=424.0, ppy=240.0)
# Camera 3 m in front of the target on APF -x, looking along APF +x (cam x -> APF y, y -> z, z -> x).
CAMERA_TO_APF = [[0.0, 0.0, 1.0, -3.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
WAIT_S = 30.0
"""Upper bound for a frame to come back on a loaded 2-core machine; not a timing assertion."""


def rgbd(seq: int, depth_m: float | None, ctx: ServiceContext[RuntimeConfig]) -> RgbdFrame:
    color = np.zeros((480, 848, 3), np.uint8)
    color[180:300, 364:484] = (0, 0, 255)  # body: red, centred on the optical axis
    color[200:280, 120:320] = (255, 0, 0)  # panels: blue, either side
    color[200:280, 528:728] = (255, 0, 0)
    depth = np.zeros((480, 848), np.uint16) if depth_m is None else np.full((480, 848), int(depth_m * 1000), np.uint16)
    header = ctx.bus.publisher(ctx.keys.camera_frame("cam0"), RgbdFrame).header(frame_id="camera")
    return RgbdFrame(
        header=header,
        camera_id="cam0",
        frame_seq=seq,
        capture_stamp_ns=ctx.clock.now_ns(),
        intrinsics=K,
        depth_scale_m=0.001,
        color_bgr8=color.tobytes(),
        depth_u16=depth.tobytes(),
    )


@contextmanager
def running_service(model: Path) -> Iterator[tuple[ServiceContext[RuntimeConfig], list[TargetObservation]]]:
    lab = f"t{uuid.uuid4().hex[:8]}"
    config = VisionConfig(
        lab=lab, model_path=str(model), extrinsics=CameraPose(matrix=CAMERA_TO_APF), detector=OvSettings(threads=1)
    )
    received: list[TargetObservation] = []
    arrived = threading.Condition()

    def on_observation(message: TargetObservation, _key: str) -> None:
        with arrived:
            received.append(message)
            arrived.notify_all()

    with ServiceContext.open("vision", config) as service, ServiceContext.open("camera", RuntimeConfig(lab=lab)) as cam:
        cam.bus.subscribe(cam.keys.observation("cam0"), on_observation, schema=TargetObservation)
        worker = threading.Thread(target=body, args=(service,), daemon=True)
        worker.start()
        try:
            yield cam, received
        finally:
            service.stop.set()
            worker.join(timeout=10)
    assert not worker.is_alive()


def send_until_observed(cam: ServiceContext[RuntimeConfig], received: list[TargetObservation], depth_m: float | None):
    publisher = cam.bus.publisher(cam.keys.camera_frame("cam0"), RgbdFrame)
    stop = threading.Event()
    seq = 0
    # Frames are sent until one comes back: the subscriber may still be matching when the first goes out.
    while not received and seq < WAIT_S / 0.2:
        publisher.put(rgbd(seq, depth_m, cam))
        seq += 1
        stop.wait(0.2)
    assert received, "no observation came back"
    return received[0]


def test_service_detects_and_localises_over_zenoh(tmp_path: Path) -> None:
    model = write_grid_model(tmp_path / "grid.onnx", size_hw=(320, 320))
    with running_service(model) as (cam, received):
        obs = send_until_observed(cam, received, 2.0)
    assert obs.header.frame_id == "apf" and obs.camera_id == "cam0"
    assert obs.latency_ns >= 0 and obs.capture_stamp_ns > 0
    parts = [d.part for d in obs.detections]
    assert "body" in parts and "solar_panel" in parts
    for det in obs.detections:
        assert all(p.valid for p in det.points)
        xyz = np.array([[p.x_m, p.y_m, p.z_m] for p in det.points])
        assert np.allclose(xyz[:, 0], -1.0, atol=1e-6)  # the plane 2 m in front of a camera at x = -3 m
        if det.part == "body":
            assert np.all(np.abs(xyz[:, 1:]) < 0.25)  # around the optical axis
        else:
            assert np.all(np.abs(xyz[:, 1]) > 0.25)  # panels to the sides (body ends at 0.2 m)
    panel_sides = {np.sign(d.points[0].y_m) for d in obs.detections if d.part == "solar_panel"}
    assert panel_sides == {-1.0, 1.0}


def test_frames_without_depth_publish_invalid_points(tmp_path: Path) -> None:
    model = write_grid_model(tmp_path / "grid.onnx", size_hw=(320, 320))
    with running_service(model) as (cam, received):
        obs = send_until_observed(cam, received, None)
    assert obs.detections
    assert not any(p.valid for d in obs.detections for p in d.points)


def test_model_with_wrong_output_is_refused_at_start(tmp_path: Path) -> None:
    model = write_grid_model(tmp_path / "bad.onnx", size_hw=(160, 160), num_classes=3)
    with pytest.raises(ConfigError, match=r"setting `model_path`: Expected output 1 x N x 9"):
        build_pipeline(VisionConfig(model_path=str(model)))


def test_bad_extrinsics_are_refused_at_start(tmp_path: Path) -> None:
    model = write_grid_model(tmp_path / "grid.onnx", size_hw=(160, 160))
    with pytest.raises(ConfigError, match=r"extrinsics\.matrix"):
        build_pipeline(VisionConfig(model_path=str(model), extrinsics=CameraPose(matrix=[[1.0, 0.0], [0.0, 1.0]])))


def test_main_exits_2_with_one_line_for_a_bad_model(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from services.vision.__main__ import main

    lab = f"t{uuid.uuid4().hex[:8]}"
    assert main(["--lab", lab, "--model-path", str(tmp_path / "missing.onnx")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_the_default_model_is_the_384x640_detector_not_its_lighter_export() -> None:
    if not (MODELS_DIR / "marvin_det.xml").exists():
        pytest.skip("no shipped model")
    assert resolve_model_path(VisionConfig()) == MODELS_DIR / "marvin_det.xml"
    light = MODELS_DIR / "marvin_det_256x448.xml"
    assert resolve_model_path(VisionConfig(model_path=str(light))) == light


class _Publisher:
    """What ObservationSink uses of a TypedPublisher: header and put."""

    def __init__(self) -> None:
        self.sent: list[TargetObservation] = []

    def header(self, frame_id: str) -> Header:
        return Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=len(self.sent), frame_id=frame_id, source="vision/test")

    def put(self, message: TargetObservation) -> None:
        self.sent.append(message)


def test_the_sink_counts_inferences_that_ran_beside_another() -> None:
    health, publisher = Health(), _Publisher()
    sink = ObservationSink(publisher, WallClock(), health)  # type: ignore[arg-type]
    frame = Frame("cam0", 1, 0, np.zeros((480, 848, 3), np.uint8), None, 0.001, K)
    empty = Boxes(np.zeros((0, 4)), np.zeros(0), np.zeros(0, np.int64))
    for beside in (True, False, True):
        sink(FrameResult(frame, empty, [], StageTimes(inference_ns=9_000_000, beside_another=beside)))
    assert len(publisher.sent) == 3
    assert health.count("inferences_beside_another") == 2
    assert health.count("frames_without_depth") == 3
    assert health.snapshot()[3]["inference_ms"] == pytest.approx(9.0)
