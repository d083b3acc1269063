"""A live D435i that resets: it falls silent, leaves librealsense's device list and comes back at a new USB
path. The live RealSense source looks it up afresh by serial on every open, and the service keeps running,
reporting the outage in its health, until the camera is back. The camera is the software-device recording
of tests/support, plugged into and pulled out of a librealsense context (UsbBus)."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import numpy as np
import pytest

from schemas.vision import CameraIntrinsics
from services.common.clock import ManualClock
from services.common.service import ServiceContext
from services.vision.config import VisionConfig
from services.vision.frames import Frame, SourceError
from tests.conftest import pyrealsense2_or_skip
from tests.waiting import wait_until

pytestmark = pytest.mark.integration

pyrealsense2_or_skip()
from services.vision.service import run_frames  # noqa: E402
from services.vision.sources import realsense as rs_source  # noqa: E402
from tests.support.realsense_recording import UsbBus, write_recording  # noqa: E402  (needs pyrealsense2)

W, H = 64, 48
K = CameraIntrinsics(width=W, height=H, fx=50.0, fy=50.0, ppx=32.0, ppy=24.0)
SERIAL = "843112071234"
BEFORE_RESET, AFTER_RESET = "/dev/bus/usb/002/007", "/dev/bus/usb/002/009"
FRAMES = 90
"""Frames in each camera's recording: 3 s of playback at 30 FPS, so a reader the machine's load holds up
still finds one (a 4-frame recording was over before a loaded reader asked)."""


def camera(tmp_path: Path, name: str, blue: int, serial: str, usb_port: str) -> Path:
    """A D435i-shaped recording whose every colour pixel has blue `blue`, so a frame names its camera."""
    colors = [np.full((H, W, 3), (blue, 0, 0), np.uint8)] * FRAMES
    depths = [np.full((H, W), 1500, np.uint16)] * FRAMES
    return write_recording(tmp_path / name, colors, depths, K, K, serial=serial, usb_port=usb_port)


def live(bus: UsbBus, serial: str = SERIAL) -> rs_source.RealSenseSource:
    settings = rs_source.RealSenseSettings(serial=serial, width=W, height=H, fps=30, timeout_ms=300)
    return rs_source.RealSenseSource(settings, "cam0", ManualClock(), context_factory=bus.context_factory)


FIRST_FRAME_WITHIN_S = 10.0
"""How long a plugged camera's recording may take to deliver its first frame: on a loaded machine the
playback thread can miss the source's own 300 ms wait, which is then no unplugging of the camera."""


def first_frame(source: rs_source.RealSenseSource) -> Frame:
    deadline = time.monotonic() + FIRST_FRAME_WITHIN_S
    while True:
        try:
            return next(iter(source.frames(threading.Event())))
        except SourceError:
            if time.monotonic() > deadline:
                raise


def test_the_source_finds_the_camera_again_at_its_new_usb_path(tmp_path: Path) -> None:
    bus = UsbBus()
    before = camera(tmp_path, "before.db3", 40, SERIAL, BEFORE_RESET)
    after = camera(tmp_path, "after.db3", 200, SERIAL, AFTER_RESET)
    source = live(bus)
    bus.plug(before)
    source.open()
    try:
        assert first_frame(source).color_bgr[0, 0, 0] == 40
        assert source.usb_port == BEFORE_RESET
        bus.unplug(before)
        with pytest.raises(SourceError, match="no frame for 300 ms"):
            list(source.frames(threading.Event()))
        source.close()
        with pytest.raises(SourceError, match=f"no RealSense camera with serial {SERIAL} connected"):
            source.open()
        bus.plug(after)
        source.open()
        assert first_frame(source).color_bgr[0, 0, 0] == 200
        assert source.usb_port == AFTER_RESET
    finally:
        source.close()


def test_another_camera_is_not_opened_in_place_of_the_configured_one(tmp_path: Path) -> None:
    bus = UsbBus()
    bus.plug(camera(tmp_path, "other.db3", 90, "999999999999", BEFORE_RESET))
    source = live(bus)
    with pytest.raises(SourceError, match=r"with serial 843112071234 connected \(connected: 999999999999\)"):
        source.open()
    assert source.usb_port == ""


class CountingPipeline:
    """Stands in for the detector's AsyncPipeline: run_frames only hands it frames. Keeps each frame's
    blue and the service's health as it was when the frame came, so a test reads the health at the moment
    the camera was back, not later (a recording falls silent after its frames: another outage)."""

    jobs = 1

    def __init__(self, ctx: ServiceContext[VisionConfig]) -> None:
        self._ctx = ctx
        self.frames: list[tuple[int, tuple[str, str, dict[str, int], dict[str, float]]]] = []

    def blues(self) -> list[int]:
        return [blue for blue, _health in self.frames]

    def submit(self, frame: Frame) -> None:
        self.frames.append((int(frame.color_bgr[0, 0, 0]), self._ctx.health.snapshot()))

    def wait_for_slot(self, stop: threading.Event) -> None:
        return None

    def wait_all(self) -> None:
        return None


def test_the_service_stays_up_through_a_camera_reset_and_reports_the_outage(tmp_path: Path) -> None:
    bus = UsbBus()
    before = camera(tmp_path, "before.db3", 40, SERIAL, BEFORE_RESET)
    after = camera(tmp_path, "after.db3", 200, SERIAL, AFTER_RESET)
    ctx = ServiceContext("vision", VisionConfig(source="realsense"))
    source, pipeline = live(bus), CountingPipeline(ctx)
    bus.plug(before)
    service = threading.Thread(target=run_frames, args=(ctx, source, pipeline), daemon=True)
    service.start()

    def camera_missing() -> bool:
        _state, detail, _counters, gauges = ctx.health.snapshot()
        return "no RealSense camera with serial" in detail and gauges.get("source_outage_s", 0.0) > 0.0

    try:
        assert wait_until(lambda: 40 in pipeline.blues(), 20.0), "the camera never delivered a frame"
        bus.unplug(before)
        assert wait_until(camera_missing, 20.0), "the missing camera was not reported"
        state, _detail, counters, _gauges = ctx.health.snapshot()
        assert state == "degraded" and service.is_alive()
        assert counters["source_outages"] >= 1 and counters["source_errors"] >= 2
        bus.plug(after)
        assert wait_until(lambda: 200 in pipeline.blues(), 20.0), "the camera was not reopened at its new path"
        state, _detail, counters, gauges = pipeline.frames[pipeline.blues().index(200)][1]
        assert state == "running"
        assert counters["source_reopens"] == counters["source_outages"] >= 1  # every outage ended
        assert gauges["source_outage_s"] == 0.0
        assert source.usb_port == AFTER_RESET
    finally:
        ctx.stop.set()
        service.join(timeout=10)
    assert not service.is_alive()
