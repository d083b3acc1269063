"""The RealSense code path without a camera: a pyrealsense2 software device records synthetic
frames to .db3 through librealsense's recorder; RealSenseSource plays them back."""

from __future__ import annotations

import itertools
import threading
from pathlib import Path

import numpy as np
import pytest

from schemas.vision import CameraIntrinsics
from services.common.clock import ManualClock
from services.vision.deproject import deproject, project
from services.vision.frames import Frame, SourceEndedError, SourceError
from tests.conftest import pyrealsense2_or_skip

pytestmark = pytest.mark.integration

pyrealsense2_or_skip()
from services.vision.sources import realsense as rs_source  # noqa: E402
from tests.support.realsense_recording import write_recording  # noqa: E402  (needs pyrealsense2: after the skip)

W, H = 160, 120
COLOR_K = CameraIntrinsics(
    width=W, height=H, fx=140.0, fy=141.0, ppx=79.0, ppy=61.0, model="inverse_brown_conrady", coeffs=(0.02, 0, 0, 0, 0)
)
DEPTH_K = CameraIntrinsics(width=W, height=H, fx=120.0, fy=120.0, ppx=81.0, ppy=58.0)
BASELINE_M = (0.015, 0.0, 0.0)
DEPTH_UNITS = 0.0001


def depth_image() -> np.ndarray:
    """Two planes: 1.2 m on the left half of the depth image, 2.5 m on the right."""
    depth = np.full((H, W), round(2.5 / DEPTH_UNITS), np.uint16)
    depth[:, : W // 2] = round(1.2 / DEPTH_UNITS)
    return depth


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    colors = [np.full((H, W, 3), (10, 20, 100 + n), np.uint8) for n in range(6)]
    path = tmp_path_factory.mktemp("rs") / "synthetic.db3"
    return write_recording(path, colors, [depth_image()] * 6, COLOR_K, DEPTH_K, BASELINE_M, DEPTH_UNITS)


@pytest.fixture(scope="module")
def played(recording: Path) -> tuple[list[Frame], str]:
    return play(recording)


def play(path: Path) -> tuple[list[Frame], str]:
    settings = rs_source.RealSenseSettings(playback_path=str(path), timeout_ms=200)
    source = rs_source.RealSenseSource(settings, "cam0", ManualClock())
    source.open()
    frames: list[Frame] = []
    try:
        frames.extend(source.frames(threading.Event()))
        ended = ""
    except SourceEndedError as exc:
        ended = str(exc)
    finally:
        source.close()
    return frames, ended


def test_playback_delivers_every_frame_then_reports_the_end(played: tuple[list[Frame], str]) -> None:
    frames, ended = played
    assert [f.color_bgr[0, 0, 2] for f in frames] == [100, 101, 102, 103, 104, 105]
    assert [f.seq for f in frames] == list(range(6))
    assert "end of recording after 6 frames" in ended


def test_intrinsics_and_depth_scale_are_what_was_injected(played: tuple[list[Frame], str]) -> None:
    frame = played[0][0]
    k = frame.intrinsics
    assert (k.width, k.height, k.model) == (W, H, "inverse_brown_conrady")
    assert np.allclose([k.fx, k.fy, k.ppx, k.ppy], [140.0, 141.0, 79.0, 61.0])
    assert np.allclose(k.coeffs, COLOR_K.coeffs, atol=1e-7)
    assert frame.depth_scale_m == pytest.approx(DEPTH_UNITS, rel=1e-5)
    assert frame.color_bgr.shape == (H, W, 3) and frame.depth is not None and frame.depth.shape == (H, W)


def test_depth_is_aligned_to_colour(played: tuple[list[Frame], str]) -> None:
    frame = played[0][0]
    assert frame.depth is not None
    z = frame.depth.astype(float) * frame.depth_scale_m
    v, u = np.nonzero(z > 0)
    assert len(u) > 0.8 * W * H
    # Every aligned colour pixel, deprojected with the colour model and moved into the depth camera,
    # must land on a depth pixel of the injected image with that same depth (edges excluded).
    points_color = deproject(frame.intrinsics, np.stack([u, v], axis=1).astype(float), z[v, u])
    uv_depth = project(DEPTH_K, points_color - np.asarray(BASELINE_M))
    cols, rows = np.rint(uv_depth[:, 0]).astype(int), np.rint(uv_depth[:, 1]).astype(int)
    inside = (cols >= 0) & (cols < W) & (rows >= 0) & (rows < H) & (np.abs(cols - W // 2) > 2)
    injected = depth_image()[rows[inside], cols[inside]] * DEPTH_UNITS
    assert np.allclose(z[v, u][inside], injected, atol=2 * DEPTH_UNITS)
    assert {round(x, 1) for x in np.unique(np.round(z[v, u], 1))} <= {1.2, 2.5}


def test_deprojection_of_played_back_frames_matches_the_scene(played: tuple[list[Frame], str]) -> None:
    frame = played[0][0]
    assert frame.depth is not None
    u, v = W - 20, H // 2  # right half: the 2.5 m plane of the depth camera
    z = frame.depth[v, u] * frame.depth_scale_m
    point = deproject(frame.intrinsics, np.array([[u, v]], dtype=float), np.array([z]))[0]
    assert point[2] == pytest.approx(2.5, abs=1e-3)
    rs = rs_source.rs
    ri = rs.intrinsics()
    ri.width, ri.height, ri.fx, ri.fy, ri.ppx, ri.ppy = W, H, 140.0, 141.0, 79.0, 61.0
    ri.model, ri.coeffs = rs.distortion.inverse_brown_conrady, list(COLOR_K.coeffs)
    assert np.allclose(point, rs.rs2_deproject_pixel_to_point(ri, [float(u), float(v)], float(z)), atol=1e-5)


def test_missing_recording_is_a_source_error(tmp_path: Path) -> None:
    source = rs_source.RealSenseSource(
        rs_source.RealSenseSettings(playback_path=str(tmp_path / "none.db3")), "cam0", ManualClock()
    )
    with pytest.raises(SourceError, match="no such file"):
        source.open()


def _record(tmp_path: Path, name: str, colors: list[np.ndarray], color_format: str) -> Path:
    return write_recording(
        tmp_path / name,
        colors,
        [depth_image()] * len(colors),
        COLOR_K,
        DEPTH_K,
        BASELINE_M,
        DEPTH_UNITS,
        color_format=color_format,
    )


@pytest.mark.parametrize("color_format", ["rgb8", "rgba8", "bgra8"])
def test_colour_recorded_in_another_byte_order_plays_back_as_bgr(tmp_path: Path, color_format: str) -> None:
    bgr = np.zeros((H, W, 3), np.uint8)
    bgr[:, :, 0], bgr[:, :, 1], bgr[:, :, 2] = 30, 60, 200
    pixels = {
        "rgb8": bgr[:, :, ::-1],
        "rgba8": np.dstack([bgr[:, :, ::-1], np.full((H, W), 255, np.uint8)]),
        "bgra8": np.dstack([bgr, np.full((H, W), 7, np.uint8)]),
    }[color_format]
    frames, ended = play(_record(tmp_path, f"{color_format}.db3", [pixels] * 3, color_format))
    assert len(frames) == 3 and "end of recording" in ended
    assert frames[0].color_bgr.shape == (H, W, 3) and tuple(frames[0].color_bgr[5, 5]) == (30, 60, 200)


def test_yuyv_colour_plays_back_as_bgr(tmp_path: Path) -> None:
    yuyv = np.empty((H, W, 2), np.uint8)
    yuyv[:, :, 0], yuyv[:, 0::2, 1], yuyv[:, 1::2, 1] = 120, 128, 128  # grey: Y 120, no chroma
    frames, _ended = play(_record(tmp_path, "yuyv.db3", [yuyv] * 2, "yuyv"))
    assert len(frames) == 2 and frames[0].color_bgr.shape == (H, W, 3)
    assert np.all(np.abs(frames[0].color_bgr.astype(int) - 120) <= 2)


def test_colour_in_a_format_the_service_cannot_read_is_a_source_error_not_a_crash(tmp_path: Path) -> None:
    path = _record(tmp_path, "y8.db3", [np.full((H, W), 90, np.uint8)] * 2, "y8")
    source = rs_source.RealSenseSource(rs_source.RealSenseSettings(playback_path=str(path)), "cam0", ManualClock())
    source.open()
    try:
        with pytest.raises(SourceError, match="Expected colour in one of"):
            next(source.frames(threading.Event()))
    finally:
        source.close()


def test_the_capture_stamp_is_taken_before_filtering_and_alignment(recording: Path) -> None:
    clock = ManualClock(start_ns=5_000_000_000)
    settings = rs_source.RealSenseSettings(playback_path=str(recording), timeout_ms=200, spatial_filter=True)
    source = rs_source.RealSenseSource(settings, "cam0", clock)

    class SlowAlign:
        def __init__(self, align: object) -> None:
            self.align = align

        def process(self, frameset: object) -> object:
            clock.set_ns(clock.now_ns() + 40_000_000)  # alignment (and filtering) take 40 ms
            return self.align.process(frameset)  # type: ignore[attr-defined]

    source._align = SlowAlign(source._align)
    source.open()
    try:
        stamps = [f.capture_stamp_ns for f in itertools.islice(source.frames(threading.Event()), 3)]
    finally:
        source.close()
    assert stamps == [5_000_000_000 + 40_000_000 * n for n in range(3)]


def test_a_reopened_recording_goes_to_a_new_file(tmp_path: Path) -> None:
    first = tmp_path / "lab.db3"
    assert rs_source.unused_path(first) == first
    first.write_bytes(b"an earlier recording")
    (tmp_path / "lab-1.db3").write_bytes(b"and another")
    assert rs_source.unused_path(first) == tmp_path / "lab-2.db3"
    assert first.read_bytes() == b"an earlier recording"
