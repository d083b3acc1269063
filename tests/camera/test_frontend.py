"""SyntheticCamera publishes valid RgbdFrames over real Zenoh, following the simulated clock."""

from __future__ import annotations

import threading
import uuid

import numpy as np
import pytest

from schemas.system import ClockTick
from schemas.vision import RgbdFrame
from services.common.clock import ManualClock
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from sim.camera.frame_io import frame_arrays, read_depth_png, write_frame_png
from sim.camera.frontend import SyntheticCamera
from sim.camera.geometry import D435I_COLOR_848X480
from sim.world import World

pytestmark = pytest.mark.integration

RATE_HZ = 15.0


def _collect_frames(
    camera: SyntheticCamera, clock: ManualClock, frames: list, arrived: threading.Condition, want: int
) -> None:
    # Peers discover each other by scouting: frames before that are lost, so keep time moving until enough arrive.
    for _ in range(400):
        with arrived:
            if len(frames) >= want:
                return
        clock.advance(1.0 / RATE_HZ)
        with arrived:
            arrived.wait_for(lambda: len(frames) >= want, timeout=0.05)
    raise AssertionError(f"Expected {want} frames, got {len(frames)}; camera stats {dict(camera.stats)}")


def test_camera_publishes_rgbd_frames_over_zenoh(tmp_path) -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    clock = ManualClock()
    world, lock = World(), threading.RLock()
    frames: list[RgbdFrame] = []
    arrived = threading.Condition()

    def on_frame(frame: RgbdFrame, _key: str) -> None:
        with arrived:
            frames.append(frame)
            arrived.notify_all()

    with (
        ServiceContext.open("sim-camera", RuntimeConfig(lab=lab), clock=clock) as cam_ctx,
        ServiceContext.open("vision-probe", RuntimeConfig(lab=lab), clock=clock) as probe,
    ):
        probe.bus.subscribe(probe.keys.camera_frame("cam0"), on_frame, schema=RgbdFrame, queue=4)
        camera = SyntheticCamera(world, lock, clock, cam_ctx, "cam0", rate_hz=RATE_HZ)
        camera.start()
        try:
            _collect_frames(camera, clock, frames, arrived, 3)
        finally:
            camera.close()
    # (A disconnected camera is test_disconnected_camera_publishes_nothing's.)
    frame = frames[-1]
    assert frame.camera_id == "cam0" and frame.intrinsics == D435I_COLOR_848X480
    assert frame.depth_scale_m == 0.001 and frame.header.frame_id == "camera"
    seqs = [f.frame_seq for f in frames]
    assert seqs == sorted(seqs) and len(set(seqs)) == len(seqs)
    period_ns = round(1e9 / RATE_HZ)
    assert all(
        f.capture_stamp_ns % period_ns < 1000 or period_ns - f.capture_stamp_ns % period_ns < 1000 for f in frames
    )
    color, depth = frame_arrays(frame)
    assert color.shape == (480, 848, 3) and depth.shape == (480, 848)
    # The mock-up is in view near the image centre with depth about 3.2 m.
    centre = depth[200:280, 384:464]
    assert np.median(centre[centre > 0]) == np.clip(np.median(centre[centre > 0]), 2900, 3300)
    write_frame_png(frame, tmp_path / "c.png", tmp_path / "d.png")
    assert np.array_equal(read_depth_png(tmp_path / "d.png"), depth)


def test_disconnected_camera_publishes_nothing() -> None:
    clock = ManualClock()
    sent: list[RgbdFrame] = []

    class Recorder:
        """The TypedPublisher interface, recording instead of sending (this test is about the fault only)."""

        def header(self, frame_id: str = ""):
            from schemas.common import Header

            return Header(stamp_mono_ns=clock.now_ns(), stamp_wall_ns=0, seq=0, frame_id=frame_id, source="t/0")

        def put(self, message: RgbdFrame) -> None:
            sent.append(message)

    camera = SyntheticCamera(World(), threading.RLock(), clock, Recorder(), rate_hz=RATE_HZ)
    camera.faults.disconnected = True
    camera.start()
    try:
        pause = threading.Event()
        for _ in range(200):  # one period at a time, so no frame is skipped as late
            if camera.stats["suppressed"] >= 3:
                break
            clock.advance(1.0 / RATE_HZ)
            pause.wait(0.02)
    finally:
        camera.close()
    assert camera.stats["suppressed"] >= 3 and not sent


def _cli(argv: list[str]) -> int:
    import argparse

    from sim.camera import cli

    parser = argparse.ArgumentParser()
    cli.register(parser)
    args = parser.parse_args(argv)
    return args.func(args)


def test_cli_snapshot_writes_colour_and_16_bit_depth(tmp_path) -> None:
    prefix = tmp_path / "snap"
    assert _cli(["--lab", f"t{uuid.uuid4().hex[:8]}", "--snapshot", str(prefix)]) == 0
    depth = read_depth_png(f"{prefix}_depth.png")
    assert depth.shape == (480, 848) and depth.max() > 0


def test_cli_refuses_a_degenerate_pose(capsys) -> None:
    assert _cli(["--position-m", "0,0,0", "--look-at", "0,0,0"]) == 2
    assert "Expected target_m away from eye_m" in capsys.readouterr().out


def test_the_cli_camera_sends_its_clock_so_a_vision_service_on_the_bus_clock_shares_it() -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    ticks: list[ClockTick] = []
    frames: list[RgbdFrame] = []
    with ServiceContext.open("vision-probe", RuntimeConfig(lab=lab)) as probe:
        probe.bus.subscribe(probe.keys.clock(), lambda m, _k: ticks.append(m), schema=ClockTick)
        probe.bus.subscribe(probe.keys.camera_frame("cam0"), lambda m, _k: frames.append(m), schema=RgbdFrame)
        assert _cli(["--lab", lab, "--duration", "2.5", "--rate-hz", "4", "--rate", "2"]) == 0
    assert len(ticks) > 10 and frames
    times = [t.sim_time_ns for t in ticks]
    assert times == sorted(times) and times[-1] > 2e9  # 2.5 s at twice real time
    # Frames are stamped on the clock sent (on the service's own clock they would be hours off).
    assert abs(frames[-1].capture_stamp_ns - times[-1]) < 0.5e9


def test_a_pi_class_board_delivers_each_frame_late_with_its_capture_stamp() -> None:
    from schemas.common import Header
    from sim.camera.geometry import scaled_intrinsics
    from tests.waiting import wait_until

    clock = ManualClock()
    arrivals: list[tuple[int, int]] = []

    class Recorder:
        def header(self, frame_id: str = "") -> Header:
            return Header(stamp_mono_ns=clock.now_ns(), stamp_wall_ns=0, seq=0, frame_id=frame_id, source="t/0")

        def put(self, message: RgbdFrame) -> None:
            arrivals.append((clock.now_ns(), message.capture_stamp_ns))

    small = scaled_intrinsics(D435I_COLOR_848X480, 106, 60)
    for delay_s in (0.0, 0.2):
        arrivals.clear()
        clock = ManualClock()
        camera = SyntheticCamera(
            World(), threading.RLock(), clock, Recorder(), intrinsics=small, rate_hz=2.0, publish_delay_s=delay_s
        )
        camera.start()
        try:
            if delay_s == 0:
                # The x86 board: the frame of t = 0 leaves at t = 0.
                assert wait_until(lambda: len(arrivals) == 1)
                assert arrivals[0] == (0, 0)
                continue
            threading.Event().wait(0.3)  # time for the render of t = 0
            clock.advance(0.15)
            threading.Event().wait(0.3)
            assert arrivals == []  # captured, not yet through the Pi's detector
            clock.advance(0.05)
            assert wait_until(lambda: len(arrivals) == 1)
            arrived_ns, captured_ns = arrivals[0]
            assert captured_ns == 0 and arrived_ns == round(0.2e9)  # old data, stamped when it was taken
        finally:
            camera.close()
    with pytest.raises(ValueError, match="publish_delay_s"):
        SyntheticCamera(World(), threading.RLock(), ManualClock(), Recorder(), publish_delay_s=-0.1)
