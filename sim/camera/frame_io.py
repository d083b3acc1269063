"""RgbdFrame <-> images: numpy views of a frame, and PNG files for `marvin vision detect IMAGE --depth DEPTH.png`.

Colour is written as an 8-bit BGR PNG, depth as a 16-bit single-channel PNG in the frame's depth units
(depth_scale_m per unit, 0.001 m for a D435i: the value is millimetres), 0 = no depth.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from schemas.vision import RgbdFrame


def frame_arrays(frame: RgbdFrame) -> tuple[np.ndarray, np.ndarray]:
    """(H, W, 3) uint8 BGR and (H, W) uint16 depth views of a frame (read-only, no copy)."""
    h, w = frame.intrinsics.height, frame.intrinsics.width
    color = np.frombuffer(frame.color_bgr8, np.uint8).reshape(h, w, 3)
    depth = np.frombuffer(frame.depth_u16, "<u2").reshape(h, w)
    return color, depth


def write_frame_png(frame: RgbdFrame, color_path: Path | str, depth_path: Path | str) -> None:
    color, depth = frame_arrays(frame)
    for path, image in ((color_path, color), (depth_path, depth.astype(np.uint16))):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        if not cv2.imwrite(str(path), image):
            raise OSError(f"Expected to write a PNG, got a failure from OpenCV - at {path}")


def read_depth_png(path: Path | str) -> np.ndarray:
    """A 16-bit depth PNG -> (H, W) uint16; ValueError naming the file if it is not one."""
    depth = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if depth is None:
        raise ValueError(f"Expected a readable PNG, got nothing - at {path}")
    if depth.dtype != np.uint16 or depth.ndim != 2:
        raise ValueError(f"Expected a single-channel 16-bit depth PNG, got {depth.dtype} x {depth.shape} - at {path}")
    return depth
