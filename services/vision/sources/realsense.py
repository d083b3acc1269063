"""Intel RealSense (D435i) frames through pyrealsense2: live camera, or playback of a recording.

The only module that imports pyrealsense2, and only when a RealSense source is built, so the
service runs from synthetic frames where no wheel exists (aarch64 + Python 3.11).

Live: colour (bgr8) and depth (z16) at the configured size and rate; optional depth filters in
Intel's order (depth -> disparity, spatial, temporal, disparity -> depth, hole filling), then depth
aligned to colour; optional recording (librealsense 2.59 writes rosbag2 `.db3`).
Playback (`.bag` or `.db3`): not real time, every frame, no repeat; the end raises SourceEndedError.
Depth scale comes from each depth frame (`get_units`), intrinsics with distortion from the colour
stream profile. A lost camera raises SourceError; the service reports it and calls `open` again.
Colour in rgb8, bgra8, rgba8 or yuyv (a recording from another tool) is turned to bgr8; any other
format, or a frame librealsense cannot process, is a SourceError, never a crash.
A frame's capture stamp is taken when librealsense hands the frameset over, before filtering and
alignment; live, less the age the camera's own clock gives it (global or system time domain).
A reopened live camera records to a new file (`name-1.db3`, ...), never over the last one.
Every live open looks the camera up afresh (a new librealsense context, the device by serial): after a
reset or a replug the D435i re-enumerates at a new USB path, and a camera that is not back yet is a
SourceError naming what is connected, so the service keeps retrying until it is.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from schemas.vision import CameraIntrinsics
from services.common.clock import Clock
from services.vision.frames import Frame, SourceEndedError, SourceError
from services.vision.sources.settings import RealSenseSettings

try:
    import pyrealsense2 as rs
except ImportError as exc:  # libusb-1.0 missing, or no wheel for this platform
    raise ImportError(f"pyrealsense2 not importable ({exc}); install the `realsense` extra and libusb-1.0-0") from exc

log = logging.getLogger("marvin.vision.realsense")

_MODELS = {
    rs.distortion.none: "none",
    rs.distortion.brown_conrady: "brown_conrady",
    rs.distortion.inverse_brown_conrady: "inverse_brown_conrady",
    rs.distortion.modified_brown_conrady: "modified_brown_conrady",
}


_TO_BGR = {
    rs.format.bgr8: None,
    rs.format.rgb8: cv2.COLOR_RGB2BGR,
    rs.format.bgra8: cv2.COLOR_BGRA2BGR,
    rs.format.rgba8: cv2.COLOR_RGBA2BGR,
    rs.format.yuyv: cv2.COLOR_YUV2BGR_YUYV,
}
_HOST_TIME_DOMAINS = (rs.timestamp_domain.global_time, rs.timestamp_domain.system_time)
_MAX_FRAME_AGE_MS = 1000.0
"""An age past this is a clock the host does not share, not a frame that waited."""


def intrinsics_from_rs(intr: Any) -> CameraIntrinsics:
    model = _MODELS.get(intr.model)
    if model is None:
        raise SourceError(f"Expected a Brown-Conrady family colour distortion, got {intr.model}")
    return CameraIntrinsics(
        width=intr.width,
        height=intr.height,
        fx=intr.fx,
        fy=intr.fy,
        ppx=intr.ppx,
        ppy=intr.ppy,
        model=model,  # type: ignore[arg-type]
        coeffs=tuple(float(c) for c in intr.coeffs[:5]),  # type: ignore[arg-type]
    )


def _depth_filters(settings: RealSenseSettings) -> list[Any]:
    chain: list[Any] = []
    if settings.spatial_filter or settings.temporal_filter:
        chain.append(rs.disparity_transform(True))
        if settings.spatial_filter:
            chain.append(rs.spatial_filter())
        if settings.temporal_filter:
            chain.append(rs.temporal_filter())
        chain.append(rs.disparity_transform(False))
    if settings.hole_filling:
        chain.append(rs.hole_filling_filter())
    return chain


def _info(device: Any, field: Any) -> str:
    return str(device.get_info(field)) if device.supports(field) else ""


def find_camera(context: Any, serial: str) -> Any:
    """The connected device with `serial` (empty: the first one) in `context`'s current device list."""
    devices = list(context.query_devices())
    for device in devices:
        if not serial or _info(device, rs.camera_info.serial_number) == serial:
            return device
    seen = ", ".join(_info(d, rs.camera_info.serial_number) or "?" for d in devices) or "none"
    wanted = f" with serial {serial}" if serial else ""
    raise SourceError(
        f"no RealSense camera{wanted} connected (connected: {seen}); unplugged, re-enumerating after a reset,"
        " or its USB device not readable by this user (docs/lab.md: the udev rules)"
    )


class RealSenseSource:
    def __init__(
        self,
        settings: RealSenseSettings,
        camera_id: str,
        clock: Clock,
        *,
        context_factory: Callable[[], Any] | None = None,
    ) -> None:
        """`context_factory`: the librealsense context a live open looks the camera up in, made anew for
        each open so its device list is the one after any re-enumeration (default `rs.context`)."""
        self.settings = settings
        self.camera_id = camera_id
        self.live = not settings.playback_path
        self.name = f"playback:{settings.playback_path}" if not self.live else f"realsense:{settings.serial or 'any'}"
        self._clock = clock
        self._pipeline: Any = None
        self._align = rs.align(rs.stream.color)
        self._filters = _depth_filters(settings)
        self._seq = 0
        self._intrinsics: CameraIntrinsics | None = None
        self._playback: Any = None
        self._context_factory: Callable[[], Any] = context_factory or rs.context
        self.usb_port = ""
        """Where the live camera was last opened (librealsense's physical port: the USB device path)."""

    def _live_config(self, serial: str) -> Any:
        config = rs.config()
        s = self.settings
        if serial:
            config.enable_device(serial)
        config.enable_stream(rs.stream.color, s.width, s.height, rs.format.bgr8, s.fps)
        config.enable_stream(rs.stream.depth, s.width, s.height, rs.format.z16, s.fps)
        if s.record_path:
            path = unused_path(Path(s.record_path))
            log.info("recording %s to %s", self.name, path)
            config.enable_record_to_file(str(path))
        return config

    def open(self) -> None:
        self.close()
        try:
            self._open_live() if self.live else self._open_playback()
        except RuntimeError as exc:
            self.close()
            raise SourceError(f"cannot start {self.name}: {exc}") from None
        log.info("opened %s: colour %s", self.name, self._intrinsics)

    def _open_live(self) -> None:
        context = self._context_factory()
        device = find_camera(context, self.settings.serial)
        serial, port = _info(device, rs.camera_info.serial_number), _info(device, rs.camera_info.physical_port)
        if self.usb_port and port != self.usb_port:
            log.info("camera %s re-enumerated: now at %s (was %s)", serial, port, self.usb_port)
        pipeline = rs.pipeline(context)
        # The pipeline is pinned to the device just found, so a second camera plugged in meanwhile is not
        # opened in its place.
        profile = pipeline.start(self._live_config(serial))
        self._pipeline = pipeline
        self.usb_port = port
        color = profile.get_stream(rs.stream.color).as_video_stream_profile()
        self._intrinsics = intrinsics_from_rs(color.get_intrinsics())

    def _open_playback(self) -> None:
        path = Path(self.settings.playback_path)
        if not path.is_file():
            raise SourceError(f"Expected a .bag or .db3 recording, got {str(path)!r}: no such file")
        pipeline, config = rs.pipeline(), rs.config()
        config.enable_device_from_file(str(path), repeat_playback=False)
        # Resolve first and pause: started directly, the file plays while the pipeline is still
        # starting its sensors one by one, and a short recording lost its first frames. The
        # pipeline reuses the resolved (paused, non-real-time) device; resumed, every frame arrives.
        resolved = config.resolve(rs.pipeline_wrapper(pipeline))
        playback = resolved.get_device().as_playback()
        playback.set_real_time(False)
        playback.pause()
        profile = pipeline.start(config)
        self._pipeline = pipeline
        self._playback = profile.get_device().as_playback()
        self._playback.set_real_time(False)
        color = profile.get_stream(rs.stream.color).as_video_stream_profile()
        self._intrinsics = intrinsics_from_rs(color.get_intrinsics())
        self._playback.resume()

    def frames(self, stop: threading.Event) -> Iterator[Frame]:
        if self._pipeline is None:
            raise SourceError(f"Expected an open source, got a closed one - at {self.name}")
        while not stop.is_set():
            try:
                ok, frameset = self._pipeline.try_wait_for_frames(self.settings.timeout_ms)
            except RuntimeError as exc:
                raise SourceError(f"{self.name}: {exc}") from None
            if ok:
                frame = self._to_frame(frameset, self._capture_stamp_ns(frameset))
                if frame is not None:
                    yield frame
            elif self.live:
                raise SourceError(f"{self.name}: no frame for {self.settings.timeout_ms} ms (camera unplugged?)")
            elif self._playback.current_status() == rs.playback_status.stopped:
                raise SourceEndedError(f"{self.name}: end of recording after {self._seq} frames")

    def _capture_stamp_ns(self, frameset: Any) -> int:
        """Now on the service clock, less the colour frame's age where the camera stamps it in host time."""
        arrived_ns = self._clock.now_ns()
        if not self.live:
            return arrived_ns  # a recording's stamps are of another day
        try:
            color = frameset.get_color_frame()
            if not color or color.get_frame_timestamp_domain() not in _HOST_TIME_DOMAINS:
                return arrived_ns
            age_ms = time.time() * 1000.0 - color.get_timestamp()
        except RuntimeError:
            return arrived_ns
        return arrived_ns - round(age_ms * 1e6) if 0.0 <= age_ms <= _MAX_FRAME_AGE_MS else arrived_ns

    def _to_frame(self, frameset: Any, capture_stamp_ns: int) -> Frame | None:
        try:
            # A processing block given a frameset filters its depth frame and returns a frameset again,
            # so the filtered depth is what gets aligned.
            for step in self._filters:
                frameset = step.process(frameset).as_frameset()
            aligned = self._align.process(frameset)
            color = aligned.get_color_frame()
            if not color:
                return None
            profile = color.get_profile().as_video_stream_profile()
            intrinsics = intrinsics_from_rs(profile.get_intrinsics())
            image = _as_bgr(np.asanyarray(color.get_data()), profile.format(), profile.width(), profile.height())
            depth = aligned.get_depth_frame()
            depth_image = np.array(np.asanyarray(depth.get_data()), dtype=np.uint16) if depth else None
            scale = float(depth.get_units()) if depth else 0.001
            frame = Frame(
                camera_id=self.camera_id,
                seq=self._seq,
                capture_stamp_ns=capture_stamp_ns,
                color_bgr=image,
                depth=depth_image,
                depth_scale_m=scale,
                intrinsics=intrinsics,
            )
        except (RuntimeError, ValueError) as exc:
            raise SourceError(f"{self.name}: frame {self._seq} unusable: {exc}") from None
        self._seq += 1
        return frame

    def close(self) -> None:
        if self._pipeline is not None:
            try:
                self._pipeline.stop()
            except RuntimeError:
                log.debug("pipeline stop failed", exc_info=True)
        self._pipeline, self._playback = None, None


def _as_bgr(pixels: np.ndarray, fmt: Any, width: int, height: int) -> np.ndarray:
    if fmt not in _TO_BGR:
        raise SourceError(f"Expected colour in one of {', '.join(str(f) for f in _TO_BGR)}, got {fmt}")
    code = _TO_BGR[fmt]
    if code is None:
        return np.ascontiguousarray(pixels)
    if fmt == rs.format.yuyv:
        pixels = pixels.view(np.uint8).reshape(height, width, 2)
    return cv2.cvtColor(pixels, code)


def unused_path(path: Path) -> Path:
    """`path`, or the first of `stem-1.ext`, `stem-2.ext`, ... that does not exist yet."""
    candidate, n = path, 0
    while candidate.exists():
        n += 1
        candidate = path.with_name(f"{path.stem}-{n}{path.suffix}")
    return candidate
