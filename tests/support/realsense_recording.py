"""Synthetic RealSense recordings, written through librealsense's own recorder, for the playback tests;
and a USB bus of such recordings, on which a "camera" is plugged in and pulled out for the live source.

Imports pyrealsense2: a test imports this after skipping where `services.vision.sources.realsense` cannot.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pyrealsense2 as rs

from schemas.vision import CameraIntrinsics


def _rs_intrinsics(intr: CameraIntrinsics) -> Any:
    out = rs.intrinsics()
    out.width, out.height, out.fx, out.fy, out.ppx, out.ppy = (
        intr.width,
        intr.height,
        intr.fx,
        intr.fy,
        intr.ppx,
        intr.ppy,
    )
    out.model = getattr(rs.distortion, intr.model)
    out.coeffs = list(intr.coeffs)
    return out


def _video_stream(kind: Any, fmt: Any, uid: int, bpp: int, intr: CameraIntrinsics, fps: int) -> Any:
    stream = rs.video_stream()
    stream.type, stream.index, stream.uid, stream.fmt, stream.bpp, stream.fps = kind, 0, uid, fmt, bpp, fps
    stream.width, stream.height, stream.intrinsics = intr.width, intr.height, _rs_intrinsics(intr)
    return stream


def write_recording(
    path: Path | str,
    colors_bgr: list[np.ndarray],
    depths: list[np.ndarray],
    color_intrinsics: CameraIntrinsics,
    depth_intrinsics: CameraIntrinsics,
    depth_to_color_m: tuple[float, float, float] = (0.015, 0.0, 0.0),
    depth_units_m: float = 0.001,
    fps: int = 30,
    color_format: str = "bgr8",
    serial: str = "",
    usb_port: str = "",
) -> Path:
    """Record synthetic frames through a pyrealsense2 software device (a D435-shaped pair of
    sensors, unaligned depth with its own intrinsics) into a `.db3` that playback reads like a camera's;
    the file goes through librealsense's own recorder.
    `colors_bgr` hold pixels in `color_format` (a librealsense format name; yuyv: H x W x 2 bytes).
    `serial` and `usb_port`: the camera info a device loaded from the file reports (serial number,
    physical port), as a D435i reports its own."""
    color_fmt = getattr(rs.format, color_format)
    color_bpp = int(np.asarray(colors_bgr[0]).shape[2]) if np.ndim(colors_bgr[0]) == 3 else 1
    device = rs.software_device()
    device.register_info(rs.camera_info.name, "Intel RealSense D435I")
    for field, value in ((rs.camera_info.serial_number, serial), (rs.camera_info.physical_port, usb_port)):
        if value:
            device.register_info(field, value)
    depth_sensor, color_sensor = device.add_sensor("Stereo Module"), device.add_sensor("RGB Camera")
    depth_profile = depth_sensor.add_video_stream(
        _video_stream(rs.stream.depth, rs.format.z16, 0, 2, depth_intrinsics, fps)
    )
    color_profile = color_sensor.add_video_stream(
        _video_stream(rs.stream.color, color_fmt, 1, color_bpp, color_intrinsics, fps)
    )
    depth_sensor.add_read_only_option(rs.option.depth_units, depth_units_m)
    extrinsics = rs.extrinsics()
    extrinsics.rotation, extrinsics.translation = [1, 0, 0, 0, 1, 0, 0, 0, 1], list(depth_to_color_m)
    depth_profile.register_extrinsics_to(color_profile, extrinsics)
    device.create_matcher(rs.matchers.default)
    recorder = rs.recorder(str(path), device)
    syncer = rs.syncer()
    depth_sensor.open(depth_profile)
    color_sensor.open(color_profile)
    depth_sensor.start(syncer)
    color_sensor.start(syncer)
    for n, (color, depth) in enumerate(zip(colors_bgr, depths, strict=True)):
        for sensor, profile, pixels, bpp in (
            (depth_sensor, depth_profile, np.ascontiguousarray(depth, dtype=np.uint16), 2),
            (color_sensor, color_profile, np.ascontiguousarray(color, dtype=np.uint8), color_bpp),
        ):
            frame = rs.software_video_frame()
            frame.pixels, frame.bpp, frame.stride = pixels, bpp, pixels.shape[1] * bpp
            frame.timestamp, frame.frame_number = n * 1000.0 / fps, n
            frame.domain = rs.timestamp_domain.hardware_clock
            frame.profile = profile.as_video_stream_profile()
            if sensor is depth_sensor:
                frame.depth_units = depth_units_m
            sensor.on_video_frame(frame)
        syncer.wait_for_frames(1000)
    for sensor in (depth_sensor, color_sensor):
        sensor.stop()
        sensor.close()
    del recorder  # the recorder writes and closes the file when released
    return Path(path)


class UsbBus:
    """The cameras librealsense can see, as its own device list: a recording `plug`ged in is a device in
    `context` (serial and port as recorded) that streams its frames once and then falls silent, as a
    camera does when it resets; `unplug` takes it off the list. A live source given
    `context_factory=bus.context_factory` finds, opens and loses cameras through librealsense itself."""

    def __init__(self) -> None:
        self.context = rs.context()
        self._plugged: dict[str, Any] = {}
        """The loaded devices: the context lists a loaded device only while something holds it."""

    def context_factory(self) -> Any:
        return self.context

    def plug(self, recording: Path) -> None:
        self._plugged[str(recording)] = self.context.load_device(str(recording))

    def unplug(self, recording: Path) -> None:
        self.context.unload_device(str(recording))
        del self._plugged[str(recording)]
