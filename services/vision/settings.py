"""The vision service's settings sections for the detector, importable on any board: no OpenCV, OpenVINO or
pyrealsense2 here, so `marvin settings` and the config load where the vision extra is not installed."""

from __future__ import annotations

from typing import Annotated, Any, Literal

import msgspec
from msgspec import Meta

Hint = Literal["latency", "throughput", "cumulative_throughput"]
Precision = Literal["f32", "bf16", "f16", "auto"]


RESIZE_IN_GRAPH = False
"""False: OpenCV resizes the u8 frame on the host (cheaper: the graph would convert the full-size frame to
f32 before resizing); the rest of the letterbox stays in the graph. A property of the graph, not a lab's
choice."""


class OvSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The detector's OpenVINO plugin knobs."""

    hint: Hint = "latency"
    """OpenVINO performance hint."""
    threads: Annotated[int, Meta(ge=0, le=256)] = 0
    """Inference threads; 0: the plugin's choice."""
    streams: Annotated[int, Meta(ge=0, le=64)] = 0
    """Inference streams; 0: the plugin's choice (1 under the latency hint)."""
    precision: Precision = "f32"
    """The CPU plugin would pick bf16 where the CPU has it; f32 keeps results reproducible; auto: the
    plugin's default."""
    device: str = "CPU"
    """OpenVINO device the model is compiled for."""
    nms_in_graph: bool = True
    """True: decode + class-aware NMS run in the graph (`append_nms`); False: on the host with OpenCV."""

    @property
    def resize_in_graph(self) -> bool:
        return RESIZE_IN_GRAPH

    def properties(self) -> dict[str, Any]:
        props: dict[str, Any] = {"PERFORMANCE_HINT": self.hint.upper()}
        if self.threads > 0:
            props["INFERENCE_NUM_THREADS"] = self.threads
        if self.streams > 0:
            props["NUM_STREAMS"] = self.streams
        if self.precision != "auto":
            props["INFERENCE_PRECISION_HINT"] = self.precision
        return props


Fraction = Annotated[float, Meta(ge=0.0, le=1.0)]


class Thresholds(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """Which of the detector's boxes are kept."""

    conf: Fraction = 0.25
    """Least confidence of a detection."""
    iou: Fraction = 0.45
    """Non-maximum suppression: of two boxes of one class overlapping more than this, the weaker goes."""
    max_detections: Annotated[int, Meta(ge=1, le=300)] = 100
    """At most this many detections per frame."""
