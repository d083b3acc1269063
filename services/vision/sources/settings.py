"""The RealSense source's settings, importable without pyrealsense2 (the vision config reads them on any
board)."""

from __future__ import annotations

from typing import Annotated

import msgspec
from msgspec import Meta


class RealSenseSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The D435i: stream size and rate, recording and playback, librealsense's depth filters."""

    width: Annotated[int, Meta(ge=1)] = 848
    """Colour and depth stream width (pixels)."""
    height: Annotated[int, Meta(ge=1)] = 480
    """Colour and depth stream height (pixels)."""
    fps: Annotated[int, Meta(ge=1, le=300)] = 60
    """Stream rate the camera is asked for."""
    serial: str = ""
    """Empty: the first camera found."""
    playback_path: str = ""
    """`source = "playback"`: the `.bag` or `.db3` recording to play (every frame, not real time)."""
    record_path: str = ""
    """`source = "realsense"`: also record the raw streams here (`.db3`)."""
    spatial_filter: bool = False
    """librealsense's spatial (edge-preserving) depth filter."""
    temporal_filter: bool = False
    """librealsense's temporal depth filter."""
    hole_filling: bool = False
    """librealsense's hole-filling depth filter."""
    timeout_ms: Annotated[int, Meta(ge=1, le=60000)] = 1000
    """No frame for this long: the camera is gone (unplugged) and the source says so."""
