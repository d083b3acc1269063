"""The synthetic camera source over a real Zenoh session: a busy detector gets the newest frame."""

from __future__ import annotations

import threading
import time
import uuid

import pytest

from schemas.vision import RgbdFrame
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from services.vision.sources.synthetic import BusFrameSource
from tests.vision.test_service import rgbd
from tests.waiting import wait_until

pytestmark = pytest.mark.integration


def test_a_detector_that_was_busy_gets_the_newest_frame_not_the_oldest() -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    with (
        ServiceContext.open("vision", RuntimeConfig(lab=lab)) as vision,
        ServiceContext.open("camera", RuntimeConfig(lab=lab)) as camera,
    ):
        key = vision.keys.camera_frame("cam0")
        reported: list[int] = []
        source = BusFrameSource(vision.bus, key, vision.clock, on_drop=lambda: reported.append(1))
        source.open()
        publisher = camera.bus.publisher(key, RgbdFrame)
        stop = threading.Event()
        try:
            deadline = time.monotonic() + 30.0
            seq = 0
            while source.dropped < 2 and time.monotonic() < deadline:  # the detector is busy meanwhile
                publisher.put(rgbd(seq, 1.5, camera))
                seq += 1
                time.sleep(0.05)
            newest_sent = seq - 1

            def newest_buffered() -> bool:
                with source._cond:
                    return bool(source._buffer) and source._buffer[-1].seq == newest_sent

            assert wait_until(newest_buffered, 10.0), "the last frame never landed"
            frame = next(source.frames(stop))
        finally:
            stop.set()
            source.close()
    assert source.dropped >= 2 and len(reported) == source.dropped
    assert frame.seq == newest_sent


def test_a_service_on_the_bus_clock_notices_a_camera_that_stopped_with_its_clock() -> None:
    from services.common.clock import BusClock
    from services.vision.config import VisionConfig
    from services.vision.service import make_source

    config = VisionConfig(lab=f"t{uuid.uuid4().hex[:8]}", source="synthetic", stall_s=0.3)
    with ServiceContext.open("vision", config, clock=BusClock()) as ctx:  # no lab: the clock never moves
        source = make_source(ctx)
        source.open()
        stop = threading.Event()
        reader = threading.Thread(target=lambda: list(source.frames(stop)))
        reader.start()
        try:
            assert wait_until(lambda: ctx.health.snapshot()[0] == "degraded", 5.0), "the stall went unnoticed"
            assert "no frame on" in ctx.health.snapshot()[1]
        finally:
            stop.set()
            reader.join(timeout=5)
            source.close()
