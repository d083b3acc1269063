"""Frame-of-data records: rigid bodies, skeletons, assets (4.1+), markers and analog channels."""

from __future__ import annotations

import struct

import msgspec

from services.tracker_bridge.natnet.wire import Quat4f, Reader, Vec3f, Writer

# id, position xyz, quaternion xyzw, mean marker error, params: 38 bytes (NatNet 3.0+).
RIGID_BODY = struct.Struct("<i3f4ffh")
# id, position xyz, size, params, residual: 26 bytes (NatNet 3.0+ labeled and asset markers).
MARKER = struct.Struct("<i3ffhf")
TRACKING_VALID = 0x01


class RigidBody(msgspec.Struct, kw_only=True, frozen=True):
    id: int
    position: Vec3f
    """Motive frame, metres."""
    orientation: Quat4f
    """(qx, qy, qz, qw) in the Motive frame."""
    mean_error_m: float = 0.0
    params: int = TRACKING_VALID

    @property
    def tracking_valid(self) -> bool:
        return bool(self.params & TRACKING_VALID)


class Skeleton(msgspec.Struct, kw_only=True, frozen=True):
    id: int
    rigid_bodies: list[RigidBody] = []


class Marker(msgspec.Struct, kw_only=True, frozen=True):
    """A labeled marker or an asset marker; id packs model id (high 16 bits) and marker id."""

    id: int
    position: Vec3f
    size: float = 0.0
    params: int = 0
    residual: float = 0.0


class Asset(msgspec.Struct, kw_only=True, frozen=True):
    id: int
    rigid_bodies: list[RigidBody] = []
    markers: list[Marker] = []


class MarkerSet(msgspec.Struct, kw_only=True, frozen=True):
    name: str
    markers: list[Vec3f] = []


class AnalogDevice(msgspec.Struct, kw_only=True, frozen=True):
    """A force plate or a peripheral device: per channel, the analog sub-frames of this mocap frame."""

    id: int
    channels: list[list[float]] = []


def read_rigid_body(r: Reader, field: str) -> RigidBody:
    body_id, x, y, z, qx, qy, qz, qw, error, params = r.unpack(RIGID_BODY, field)
    return RigidBody(id=body_id, position=(x, y, z), orientation=(qx, qy, qz, qw), mean_error_m=error, params=params)


def write_rigid_body(w: Writer, body: RigidBody) -> None:
    w.pack(RIGID_BODY, body.id, *body.position, *body.orientation, body.mean_error_m, body.params)


def read_marker(r: Reader, field: str) -> Marker:
    marker_id, x, y, z, size, params, residual = r.unpack(MARKER, field)
    return Marker(id=marker_id, position=(x, y, z), size=size, params=params, residual=residual)


def write_marker(w: Writer, marker: Marker) -> None:
    w.pack(MARKER, marker.id, *marker.position, marker.size, marker.params, marker.residual)


def read_skeleton(r: Reader, field: str) -> Skeleton:
    skeleton_id = r.i32(f"{field}.id")
    count = r.count(f"{field}.rigid_body_count", RIGID_BODY.size)
    return Skeleton(
        id=skeleton_id, rigid_bodies=[read_rigid_body(r, f"{field}.rigid_bodies[{i}]") for i in range(count)]
    )


def write_skeleton(w: Writer, skeleton: Skeleton) -> None:
    w.i32(skeleton.id)
    w.i32(len(skeleton.rigid_bodies))
    for body in skeleton.rigid_bodies:
        write_rigid_body(w, body)


def read_asset(r: Reader, field: str) -> Asset:
    asset_id = r.i32(f"{field}.id")
    n_bodies = r.count(f"{field}.rigid_body_count", RIGID_BODY.size)
    bodies = [read_rigid_body(r, f"{field}.rigid_bodies[{i}]") for i in range(n_bodies)]
    n_markers = r.count(f"{field}.marker_count", MARKER.size)
    markers = [read_marker(r, f"{field}.markers[{i}]") for i in range(n_markers)]
    return Asset(id=asset_id, rigid_bodies=bodies, markers=markers)


def write_asset(w: Writer, asset: Asset) -> None:
    w.i32(asset.id)
    w.i32(len(asset.rigid_bodies))
    for body in asset.rigid_bodies:
        write_rigid_body(w, body)
    w.i32(len(asset.markers))
    for marker in asset.markers:
        write_marker(w, marker)


def read_marker_set(r: Reader, field: str) -> MarkerSet:
    name = r.cstring(f"{field}.name")
    count = r.count(f"{field}.marker_count", 12)
    return MarkerSet(name=name, markers=[r.vec3(f"{field}.markers[{i}]") for i in range(count)])


def write_marker_set(w: Writer, marker_set: MarkerSet) -> None:
    w.cstring(marker_set.name)
    w.i32(len(marker_set.markers))
    for marker in marker_set.markers:
        w.vec3(marker)


def read_analog(r: Reader, field: str) -> AnalogDevice:
    device_id = r.i32(f"{field}.id")
    n_channels = r.count(f"{field}.channel_count", 4)
    channels = []
    for c in range(n_channels):
        n_frames = r.count(f"{field}.channels[{c}].frame_count", 4)
        channels.append(list(r.floats(n_frames, f"{field}.channels[{c}].values")))
    return AnalogDevice(id=device_id, channels=channels)


def write_analog(w: Writer, device: AnalogDevice) -> None:
    w.i32(device.id)
    w.i32(len(device.channels))
    for channel in device.channels:
        w.i32(len(channel))
        w.floats(channel)
