"""One RGB-D frame as every source delivers it, and the FrameSource protocol they all satisfy.

Sources: `sources.synthetic.BusFrameSource` (RgbdFrame over Zenoh from the simulated camera),
`sources.realsense.RealSenseSource` (live D435i, or playback of a .bag / .db3 recording).
The pipeline never learns which one it reads.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from schemas.vision import CameraIntrinsics, RgbdFrame


class SourceError(RuntimeError):
    """The source failed (camera unplugged, file unreadable); it may recover on `open` again."""


class SourceEndedError(SourceError):
    """A recording reached its end; nothing more will come from this source."""


@dataclass(frozen=True)
class Frame:
    """Colour BGR8 (H, W, 3), depth uint16 (H, W) aligned to colour (None: no depth stream)."""

    camera_id: str
    seq: int
    capture_stamp_ns: int
    """On the service's clock (simulated time under the simulated lab)."""
    color_bgr: np.ndarray
    depth: np.ndarray | None
    depth_scale_m: float
    """Metres per depth unit."""
    intrinsics: CameraIntrinsics
    """Of the colour stream, which the depth is aligned to."""

    def __post_init__(self) -> None:
        h, w = self.intrinsics.height, self.intrinsics.width
        if self.color_bgr.shape != (h, w, 3) or self.color_bgr.dtype != np.uint8:
            raise ValueError(f"Expected colour ({h}, {w}, 3) uint8, got {self.color_bgr.shape} {self.color_bgr.dtype}")
        if self.depth is not None and (self.depth.shape != (h, w) or self.depth.dtype != np.uint16):
            raise ValueError(f"Expected depth ({h}, {w}) uint16, got {self.depth.shape} {self.depth.dtype}")

    @classmethod
    def from_message(cls, message: RgbdFrame) -> Frame:
        """Zero-copy views onto the message's buffers (read-only)."""
        h, w = message.intrinsics.height, message.intrinsics.width
        color = np.frombuffer(message.color_bgr8, dtype=np.uint8).reshape(h, w, 3)
        depth = np.frombuffer(message.depth_u16, dtype="<u2").reshape(h, w).astype(np.uint16, copy=False)
        return cls(
            camera_id=message.camera_id,
            seq=message.frame_seq,
            capture_stamp_ns=message.capture_stamp_ns,
            color_bgr=color,
            depth=depth,
            depth_scale_m=message.depth_scale_m,
            intrinsics=message.intrinsics,
        )


class FrameSource(Protocol):
    """`open` connects (raises SourceError); `frames` yields until `stop` is set or the source ends.

    `frames` raises SourceEndedError at the end of a recording and SourceError when the device is lost;
    the service reports either and calls `open` again where reconnecting makes sense (`live`).
    """

    name: str
    live: bool
    """True when reconnecting can help (a camera); False for a recording that has ended."""

    def open(self) -> None: ...

    def frames(self, stop: threading.Event) -> Iterator[Frame]: ...

    def close(self) -> None: ...
