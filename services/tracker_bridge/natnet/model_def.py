"""NAT_MODELDEF (5): data descriptions. Rigid bodies (names and ids) are what the bridge needs.

Each dataset is an int32 type (0 marker set, 1 rigid body, 2 skeleton, 3 force plate, 4 device,
5 camera, 6 asset) and, from 4.1, an int32 byte count. Marker sets, rigid bodies and skeletons
are decoded; every other type is kept as raw bytes: skipped by its byte count in 4.1+, or walked
field by field in older layouts where the format gives no size (an unknown type there is an error,
since nothing after it can be located).
"""

from __future__ import annotations

import msgspec

from services.tracker_bridge.natnet.wire import (
    V4_0,
    V4_1,
    V4_2,
    NatNetDecodeError,
    Quat4f,
    Reader,
    Vec3f,
    Version,
    Writer,
    require_supported,
)

MARKER_SET, RIGID_BODY, SKELETON, FORCE_PLATE, DEVICE, CAMERA, ASSET = range(7)


class RigidBodyMarker(msgspec.Struct, kw_only=True, frozen=True):
    position: Vec3f
    active_label: int = 0
    name: str = ""
    """4.0+ only."""


class RigidBodyDescription(msgspec.Struct, kw_only=True, frozen=True):
    name: str
    id: int
    parent_id: int = -1
    offset: Vec3f = (0.0, 0.0, 0.0)
    orientation: Quat4f | None = None
    """4.2+ only."""
    markers: list[RigidBodyMarker] = []


class MarkerSetDescription(msgspec.Struct, kw_only=True, frozen=True):
    name: str
    marker_names: list[str] = []


class SkeletonDescription(msgspec.Struct, kw_only=True, frozen=True):
    name: str
    id: int
    rigid_bodies: list[RigidBodyDescription] = []


class SkippedDataset(msgspec.Struct, kw_only=True, frozen=True):
    """A dataset type the bridge does not use, kept byte for byte so serialize(deserialize(b)) == b."""

    type: int
    raw: bytes


Dataset = MarkerSetDescription | RigidBodyDescription | SkeletonDescription | SkippedDataset


class ModelDefinitions(msgspec.Struct, kw_only=True, frozen=True):
    datasets: list[Dataset] = []

    @property
    def rigid_bodies(self) -> list[RigidBodyDescription]:
        return [d for d in self.datasets if isinstance(d, RigidBodyDescription)]

    def rigid_body_names(self) -> dict[int, str]:
        return {d.id: d.name for d in self.rigid_bodies}


def _read_rigid_body(r: Reader, version: Version, field: str) -> RigidBodyDescription:
    name = r.cstring(f"{field}.name")
    body_id = r.i32(f"{field}.id")
    parent = r.i32(f"{field}.parent_id")
    offset = r.vec3(f"{field}.offset")
    orientation = r.quat(f"{field}.orientation") if version >= V4_2 else None
    n = r.count(f"{field}.marker_count", 16)
    positions = [r.vec3(f"{field}.markers[{i}].position") for i in range(n)]
    labels = [r.i32(f"{field}.markers[{i}].active_label") for i in range(n)]
    names = [r.cstring(f"{field}.markers[{i}].name") for i in range(n)] if version >= V4_0 else [""] * n
    markers = [
        RigidBodyMarker(position=p, active_label=a, name=m) for p, a, m in zip(positions, labels, names, strict=True)
    ]
    return RigidBodyDescription(
        name=name, id=body_id, parent_id=parent, offset=offset, orientation=orientation, markers=markers
    )


def _write_rigid_body(w: Writer, d: RigidBodyDescription, version: Version) -> None:
    w.cstring(d.name)
    w.i32(d.id)
    w.i32(d.parent_id)
    w.vec3(d.offset)
    if version >= V4_2:
        w.quat(d.orientation or (0.0, 0.0, 0.0, 1.0))
    w.i32(len(d.markers))
    for m in d.markers:
        w.vec3(m.position)
    for m in d.markers:
        w.i32(m.active_label)
    if version >= V4_0:
        for m in d.markers:
            w.cstring(m.name)


def _read_marker_set(r: Reader, field: str) -> MarkerSetDescription:
    name = r.cstring(f"{field}.name")
    n = r.count(f"{field}.marker_count", 1)
    return MarkerSetDescription(name=name, marker_names=[r.cstring(f"{field}.marker_names[{i}]") for i in range(n)])


def _read_skeleton(r: Reader, version: Version, field: str) -> SkeletonDescription:
    name = r.cstring(f"{field}.name")
    skeleton_id = r.i32(f"{field}.id")
    n = r.count(f"{field}.rigid_body_count", 25)
    bodies = [_read_rigid_body(r, version, f"{field}.rigid_bodies[{i}]") for i in range(n)]
    return SkeletonDescription(name=name, id=skeleton_id, rigid_bodies=bodies)


def _walk_unsized(r: Reader, kind: int, field: str) -> None:
    """Advance over a pre-4.1 force plate, device or camera description (no byte count there)."""
    if kind == FORCE_PLATE:
        r.i32(f"{field}.id")
        r.cstring(f"{field}.serial_number")
        r.skip(4 * (2 + 3 + 144 + 12) + 8, f"{field}.geometry")  # size, origin, cal matrix, corners, types
    elif kind == DEVICE:
        r.i32(f"{field}.id")
        r.cstring(f"{field}.name")
        r.cstring(f"{field}.serial_number")
        r.skip(8, f"{field}.types")
    elif kind == CAMERA:
        r.cstring(f"{field}.name")
        r.skip(28, f"{field}.pose")
        return
    else:
        raise NatNetDecodeError(f"Expected a dataset type 0..5 before NatNet 4.1, got {kind} - at offset {r.offset}")
    n = r.count(f"{field}.channel_count", 1)
    for i in range(n):
        r.cstring(f"{field}.channel_names[{i}]")


def _read_dataset(r: Reader, version: Version, kind: int, field: str) -> Dataset:
    if kind == MARKER_SET:
        return _read_marker_set(r, field)
    if kind == RIGID_BODY:
        return _read_rigid_body(r, version, field)
    if kind == SKELETON:
        return _read_skeleton(r, version, field)
    start = r.offset
    if version >= V4_1:
        r.skip(r.remaining, field)
    else:
        _walk_unsized(r, kind, field)
    return SkippedDataset(type=kind, raw=r.raw_between(start, r.offset))


def deserialize(payload: bytes | memoryview, version: Version) -> ModelDefinitions:
    require_supported(version)
    r = Reader(payload)
    count = r.count("dataset_count", 4)
    datasets: list[Dataset] = []
    for i in range(count):
        field = f"datasets[{i}]"
        kind = r.i32(f"{field}.type")
        if version >= V4_1:
            size_at = r.offset
            size = r.i32(f"{field}.byte_count")
            if size < 0:
                raise NatNetDecodeError(f"Expected {field}.byte_count >= 0, got {size} - at offset {size_at}")
            section = r.sub(size, field)
            datasets.append(_read_dataset(section, version, kind, field))
            if version == V4_1:
                section.finish(f"{field} (its byte count)")
        else:
            datasets.append(_read_dataset(r, version, kind, field))
    if version <= V4_1:
        r.finish("the model definitions")
    return ModelDefinitions(datasets=datasets)


def _write_dataset(w: Writer, d: Dataset, version: Version) -> None:
    if isinstance(d, MarkerSetDescription):
        w.cstring(d.name)
        w.i32(len(d.marker_names))
        for name in d.marker_names:
            w.cstring(name)
    elif isinstance(d, RigidBodyDescription):
        _write_rigid_body(w, d, version)
    elif isinstance(d, SkeletonDescription):
        w.cstring(d.name)
        w.i32(d.id)
        w.i32(len(d.rigid_bodies))
        for body in d.rigid_bodies:
            _write_rigid_body(w, body, version)
    else:
        w.raw(d.raw)


def _dataset_type(d: Dataset) -> int:
    if isinstance(d, MarkerSetDescription):
        return MARKER_SET
    if isinstance(d, RigidBodyDescription):
        return RIGID_BODY
    if isinstance(d, SkeletonDescription):
        return SKELETON
    return d.type


def serialize(defs: ModelDefinitions, version: Version) -> bytes:
    require_supported(version)
    w = Writer()
    w.i32(len(defs.datasets))
    for d in defs.datasets:
        w.i32(_dataset_type(d))
        at = w.begin_section() if version >= V4_1 else -1
        _write_dataset(w, d, version)
        if at >= 0:
            w.end_section(at)
    return w.bytes()
