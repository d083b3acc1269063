"""Vision -> APF: labelled 3-D points of the target, and raw RGB-D frames from the simulated camera."""

from __future__ import annotations

from typing import Annotated, Literal

import msgspec
from msgspec import Meta

from schemas.common import Finite, Id, Message, NonNegative, Seq, Stamp, Unit, Vec3

PartClass = Literal["body", "solar_panel", "antenna", "thruster"]
PART_CLASSES: tuple[str, ...] = ("body", "solar_panel", "antenna", "thruster")
"""Detector class order (class index -> name)."""

CORNER_INSET = 0.15
"""Where P2..P5 sit in a detection's box: each is a corner of the box moved inwards by this fraction of
the box's width and height (P1 is the box centre). Vision places them there so they land on the part,
not on what lies behind its edges; a consumer that rebuilds the part's full face scales P2..P5 back out
from P1 by 1 / (1 - 2 CORNER_INSET). Part of the contract: both sides import it, neither keeps a copy."""

PixelBox = Annotated[tuple[Finite, Finite, Finite, Finite], Meta()]
"""(x1, y1, x2, y2) in pixels of the colour image."""


class TargetPoint(msgspec.Struct, frozen=True, array_like=True):
    """One deprojected image point. Invalid points carry zeros that must not be used."""

    x_m: Finite
    y_m: Finite
    z_m: Finite
    valid: bool


class Detection(msgspec.Struct, kw_only=True, frozen=True):
    part: PartClass
    confidence: Unit
    box_px: PixelBox
    points: Annotated[list[TargetPoint], Meta(min_length=5, max_length=5)]
    """P1 centroid, then P2..P5 the box corners moved in by CORNER_INSET (top-left, top-right, bottom-right,
    bottom-left)."""


class TargetObservation(Message, kw_only=True, frozen=True):
    """One camera frame's detections; points are in the frame named by `header.frame_id` (`apf`)."""

    camera_id: Id
    frame_seq: Seq
    capture_stamp_ns: Stamp
    """Capture time on the publisher's clock."""
    latency_ns: Stamp = 0
    """Capture -> publish."""
    detections: Annotated[list[Detection], Meta(max_length=300)] = []
    camera_position_m: Vec3 | None = None
    """The camera's optical centre in the points' frame, as its extrinsics say: a consumer reads each point's
    view ray from it (guidance finds the body's centroid behind the faces it sees). None: not known. Minor 1."""


class CameraIntrinsics(msgspec.Struct, kw_only=True, frozen=True):
    width: Annotated[int, Meta(ge=1, le=8192)]
    height: Annotated[int, Meta(ge=1, le=8192)]
    fx: Annotated[float, Meta(gt=0.0, le=1e6)]
    fy: Annotated[float, Meta(gt=0.0, le=1e6)]
    ppx: Finite
    ppy: Finite
    model: Literal["none", "brown_conrady", "inverse_brown_conrady", "modified_brown_conrady"] = "none"
    coeffs: Annotated[tuple[Finite, Finite, Finite, Finite, Finite], Meta()] = (0.0, 0.0, 0.0, 0.0, 0.0)


class RgbdFrame(Message, kw_only=True, frozen=True):
    """Colour (BGR8, row-major) and aligned depth (uint16 little-endian, row-major) of one capture."""

    camera_id: Id
    frame_seq: Seq
    capture_stamp_ns: Stamp
    intrinsics: CameraIntrinsics
    depth_scale_m: Annotated[float, Meta(gt=0.0, le=1.0)]
    """Metres per depth unit (D435i: 0.001)."""
    color_bgr8: bytes
    depth_u16: bytes

    def __post_init__(self) -> None:
        pixels = self.intrinsics.width * self.intrinsics.height
        if len(self.color_bgr8) != 3 * pixels:
            raise ValueError(f"Expected {3 * pixels} colour bytes, got {len(self.color_bgr8)} - at `$.color_bgr8`")
        if len(self.depth_u16) != 2 * pixels:
            raise ValueError(f"Expected {2 * pixels} depth bytes, got {len(self.depth_u16)} - at `$.depth_u16`")


__all__ = [
    "PART_CLASSES",
    "CameraIntrinsics",
    "Detection",
    "NonNegative",
    "PartClass",
    "RgbdFrame",
    "TargetObservation",
    "TargetPoint",
]
