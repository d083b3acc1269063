"""NAT_FRAMEOFDATA (7) for the NatNet 3.0, 3.1, 4.0 and 4.1 layouts.

Order: frame number, marker sets, legacy unlabeled markers, rigid bodies, skeletons, assets (4.1+),
labeled markers, force plates, devices, suffix (timecode, timestamp, high-resolution stamps,
precision timestamp (4.1+), params) and an int32 end-of-data tag. From 4.1 every section count is
followed by an int32 byte count of the section; the decoder reads each section inside that count,
so a section can never run into the next one, and a count that disagrees with the contents is a
decode error (later 4.x versions may append fields, so there the rest of a section is skipped).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

import msgspec

from services.tracker_bridge.natnet.bodies import (
    MARKER,
    RIGID_BODY,
    AnalogDevice,
    Asset,
    Marker,
    MarkerSet,
    RigidBody,
    Skeleton,
    read_analog,
    read_asset,
    read_marker,
    read_marker_set,
    read_rigid_body,
    read_skeleton,
    write_analog,
    write_asset,
    write_marker,
    write_marker_set,
    write_rigid_body,
    write_skeleton,
)
from services.tracker_bridge.natnet.wire import (
    V4_1,
    NatNetDecodeError,
    Reader,
    Vec3f,
    Version,
    Writer,
    require_supported,
)

T = TypeVar("T")

PARAM_RECORDING = 0x01
PARAM_MODELS_CHANGED = 0x02


class FrameSuffix(msgspec.Struct, kw_only=True, frozen=True):
    timecode: int = 0
    timecode_subframe: int = 0
    timestamp_s: float = 0.0
    """Motive's software timestamp, seconds since it started."""
    stamp_mid_exposure: int = 0
    """Camera mid-exposure, in the server's high-resolution ticks (ServerInfo.clock_frequency_hz)."""
    stamp_data_received: int = 0
    stamp_transmit: int = 0
    precision_timestamp_s: int = 0
    """4.1+: e.g. PTP seconds; 0 when the server has none."""
    precision_timestamp_frac: int = 0
    params: int = 0

    @property
    def is_recording(self) -> bool:
        return bool(self.params & PARAM_RECORDING)

    @property
    def models_changed(self) -> bool:
        return bool(self.params & PARAM_MODELS_CHANGED)


class FrameOfData(msgspec.Struct, kw_only=True, frozen=True):
    frame_number: int
    marker_sets: list[MarkerSet] = []
    unlabeled_markers: list[Vec3f] = []
    rigid_bodies: list[RigidBody] = []
    skeletons: list[Skeleton] = []
    assets: list[Asset] = []
    """4.1+ only; always empty in older layouts."""
    labeled_markers: list[Marker] = []
    force_plates: list[AnalogDevice] = []
    devices: list[AnalogDevice] = []
    suffix: FrameSuffix = FrameSuffix()


def _read_section(r: Reader, version: Version, name: str, min_item: int, read: Callable[[Reader, str], T]) -> list[T]:
    count_at = r.offset
    count = r.i32(f"{name}_count")
    if count < 0:
        raise NatNetDecodeError(f"Expected a count >= 0 for {name}_count, got {count} - at offset {count_at}")
    section = r
    if version >= V4_1:
        size_at = r.offset
        size = r.i32(f"{name}_byte_count")
        if size < 0:
            raise NatNetDecodeError(f"Expected {name}_byte_count >= 0, got {size} - at offset {size_at}")
        section = r.sub(size, f"{name} section")
    if count * min_item > section.remaining:
        raise NatNetDecodeError(
            f"Expected {name}_count = {count} items of >= {min_item} bytes to fit in the "
            f"{section.remaining} bytes left - at offset {count_at}"
        )
    items = [read(section, f"{name}[{i}]") for i in range(count)]
    if section is not r and version == V4_1:
        section.finish(f"the {name} section (its byte count)")
    return items


def _write_section(w: Writer, version: Version, items: list[T], write: Callable[[Writer, T], None]) -> None:
    w.i32(len(items))
    at = w.begin_section() if version >= V4_1 else -1
    for item in items:
        write(w, item)
    if at >= 0:
        w.end_section(at)


def _read_vec3(r: Reader, field: str) -> Vec3f:
    return r.vec3(field)


def _read_suffix(r: Reader, version: Version) -> FrameSuffix:
    timecode = r.u32("suffix.timecode")
    subframe = r.u32("suffix.timecode_subframe")
    timestamp = r.f64("suffix.timestamp_s")
    mid = r.u64("suffix.stamp_mid_exposure")
    received = r.u64("suffix.stamp_data_received")
    transmit = r.u64("suffix.stamp_transmit")
    precision_s = precision_frac = 0
    if version >= V4_1:
        precision_s = r.u32("suffix.precision_timestamp_s")
        precision_frac = r.u32("suffix.precision_timestamp_frac")
    params = r.i16("suffix.params")
    return FrameSuffix(
        timecode=timecode,
        timecode_subframe=subframe,
        timestamp_s=timestamp,
        stamp_mid_exposure=mid,
        stamp_data_received=received,
        stamp_transmit=transmit,
        precision_timestamp_s=precision_s,
        precision_timestamp_frac=precision_frac,
        params=params,
    )


def _write_suffix(w: Writer, suffix: FrameSuffix, version: Version) -> None:
    w.u32(suffix.timecode)
    w.u32(suffix.timecode_subframe)
    w.f64(suffix.timestamp_s)
    w.u64(suffix.stamp_mid_exposure)
    w.u64(suffix.stamp_data_received)
    w.u64(suffix.stamp_transmit)
    if version >= V4_1:
        w.u32(suffix.precision_timestamp_s)
        w.u32(suffix.precision_timestamp_frac)
    w.i16(suffix.params)


def deserialize(payload: bytes | memoryview, version: Version) -> FrameOfData:
    require_supported(version)
    r = Reader(payload)
    frame_number = r.i32("frame_number")
    marker_sets = _read_section(r, version, "marker_sets", 5, read_marker_set)
    unlabeled = _read_section(r, version, "unlabeled_markers", 12, _read_vec3)
    bodies = _read_section(r, version, "rigid_bodies", RIGID_BODY.size, read_rigid_body)
    skeletons = _read_section(r, version, "skeletons", 8, read_skeleton)
    assets = _read_section(r, version, "assets", 12, read_asset) if version >= V4_1 else []
    labeled = _read_section(r, version, "labeled_markers", MARKER.size, read_marker)
    plates = _read_section(r, version, "force_plates", 8, read_analog)
    devices = _read_section(r, version, "devices", 8, read_analog)
    suffix = _read_suffix(r, version)
    if r.remaining >= 4:
        r.i32("end_of_data")
    if version <= V4_1:
        r.finish("the frame of data")
    return FrameOfData(
        frame_number=frame_number,
        marker_sets=marker_sets,
        unlabeled_markers=unlabeled,
        rigid_bodies=bodies,
        skeletons=skeletons,
        assets=assets,
        labeled_markers=labeled,
        force_plates=plates,
        devices=devices,
        suffix=suffix,
    )


def serialize(frame: FrameOfData, version: Version) -> bytes:
    require_supported(version)
    w = Writer()
    w.i32(frame.frame_number)
    _write_section(w, version, frame.marker_sets, write_marker_set)
    _write_section(w, version, frame.unlabeled_markers, Writer.vec3)
    _write_section(w, version, frame.rigid_bodies, write_rigid_body)
    _write_section(w, version, frame.skeletons, write_skeleton)
    if version >= V4_1:
        _write_section(w, version, frame.assets, write_asset)
    _write_section(w, version, frame.labeled_markers, write_marker)
    _write_section(w, version, frame.force_plates, write_analog)
    _write_section(w, version, frame.devices, write_analog)
    _write_suffix(w, frame.suffix, version)
    w.i32(0)  # end-of-data tag
    return w.bytes()
