"""NatNet codec: hand-built packets per version, symmetric round trips, malformed and fuzzed input."""

from __future__ import annotations

import random
import struct

import pytest

from services.tracker_bridge.natnet import (
    SUPPORTED_VERSIONS,
    FrameOfData,
    MessageId,
    ModelDefinitions,
    NatNetDecodeError,
    ServerInfo,
    Version,
    decode,
    encode,
)
from services.tracker_bridge.natnet.bodies import AnalogDevice, Asset, Marker, MarkerSet, RigidBody, Skeleton
from services.tracker_bridge.natnet.commands import Connect, connect_packet
from services.tracker_bridge.natnet.frame import FrameSuffix
from services.tracker_bridge.natnet.model_def import (
    MarkerSetDescription,
    RigidBodyDescription,
    RigidBodyMarker,
    SkeletonDescription,
    SkippedDataset,
)

V30, V31, V40, V41 = SUPPORTED_VERSIONS


def _section(version: Version, count: int, body: bytes) -> bytes:
    """A frame section as Motive lays it out: count, then (4.1+) the byte count."""
    return struct.pack("<i", count) + (struct.pack("<i", len(body)) if version >= V41 else b"") + body


def hand_built_frame(version: Version) -> bytes:
    """Written with struct only, independent of the codec's Writer."""
    body1 = struct.pack("<i3f4ffh", 7, 1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0, 0.25, 1)
    body2 = struct.pack("<i3f4ffh", 8, -1.0, 0.5, 0.0, 0.5, 0.5, 0.5, 0.5, 0.0, 0)
    payload = struct.pack("<i", 42)
    payload += _section(version, 1, b"all\x00" + struct.pack("<i3f", 1, 0.5, 0.5, 0.5))
    payload += _section(version, 0, b"")
    payload += _section(version, 2, body1 + body2)
    payload += _section(version, 1, struct.pack("<ii", 3, 1) + struct.pack("<i3f4ffh", 0x30001, *[0.0] * 6, 1.0, 0, 1))
    if version >= V41:
        asset = (
            struct.pack("<ii", 5, 1) + body1 + struct.pack("<i", 1) + struct.pack("<i3ffhf", 9, 0, 0, 1, 0.5, 2, 0.5)
        )
        payload += _section(version, 1, asset)
    payload += _section(version, 1, struct.pack("<i3ffhf", 0x10002, 1.0, 1.0, 1.0, 0.5, 4, 0.125))
    payload += _section(version, 1, struct.pack("<iii2fi1f", 1, 2, 2, 1.0, 2.0, 1, 3.0))
    payload += _section(version, 0, b"")
    payload += struct.pack("<IIdQQQ", 11, 2, 1.5, 1000, 1500, 2000)
    if version >= V41:
        payload += struct.pack("<II", 77, 88)
    payload += struct.pack("<hi", 2, 0)
    return struct.pack("<HH", 7, len(payload)) + payload


@pytest.mark.parametrize("version", SUPPORTED_VERSIONS, ids=str)
def test_hand_built_frame_decodes_every_field(version: Version) -> None:
    packet = hand_built_frame(version)
    message_id, frame = decode(packet, version)
    assert message_id == MessageId.FRAMEOFDATA
    assert isinstance(frame, FrameOfData)
    assert frame.frame_number == 42
    assert frame.marker_sets == [MarkerSet(name="all", markers=[(0.5, 0.5, 0.5)])]
    first, second = frame.rigid_bodies
    assert (first.id, first.position, first.orientation, first.mean_error_m) == (7, (1, 2, 3), (0, 0, 0, 1), 0.25)
    assert first.tracking_valid and not second.tracking_valid
    assert frame.skeletons[0].id == 3 and frame.skeletons[0].rigid_bodies[0].id == 0x30001
    assert (len(frame.assets) == 1) == (version >= V41)
    assert frame.labeled_markers == [Marker(id=0x10002, position=(1, 1, 1), size=0.5, params=4, residual=0.125)]
    assert frame.force_plates == [AnalogDevice(id=1, channels=[[1.0, 2.0], [3.0]])]
    s = frame.suffix
    assert (s.timecode, s.timecode_subframe, s.timestamp_s) == (11, 2, 1.5)
    assert (s.stamp_mid_exposure, s.stamp_data_received, s.stamp_transmit) == (1000, 1500, 2000)
    assert (s.precision_timestamp_s, s.precision_timestamp_frac) == ((77, 88) if version >= V41 else (0, 0))
    assert s.models_changed and not s.is_recording
    assert encode(message_id, frame, version) == packet  # serialize(deserialize(b)) == b


def test_a_41_frame_read_with_the_30_layout_fails_clearly() -> None:
    with pytest.raises(NatNetDecodeError, match="at offset"):
        decode(hand_built_frame(V41), V30)


def _full_frame(version: Version) -> FrameOfData:
    body = RigidBody(id=1, position=(1.0, 2.0, 3.0), orientation=(0.0, 0.0, 0.0, 1.0), mean_error_m=0.125)
    marker = Marker(id=4, position=(1.0, 1.0, 1.0), size=0.5, params=2, residual=0.5)
    return FrameOfData(
        frame_number=5,
        marker_sets=[MarkerSet(name="all", markers=[(1.0, 2.0, 3.0)])],
        unlabeled_markers=[(0.5, 0.25, 0.0)],
        rigid_bodies=[body],
        skeletons=[Skeleton(id=3, rigid_bodies=[body])],
        assets=[Asset(id=9, rigid_bodies=[body], markers=[marker])] if version >= V41 else [],
        labeled_markers=[marker],
        force_plates=[AnalogDevice(id=1, channels=[[1.0, 2.0], [3.0]])],
        devices=[AnalogDevice(id=2, channels=[])],
        suffix=FrameSuffix(
            timestamp_s=1.5,
            stamp_mid_exposure=100,
            stamp_transmit=300,
            params=1,
            precision_timestamp_s=7 if version >= V41 else 0,
        ),
    )


def _model_defs(version: Version) -> ModelDefinitions:
    names = version >= V40
    return ModelDefinitions(
        datasets=[
            MarkerSetDescription(name="all", marker_names=["a", "b"]),
            RigidBodyDescription(name="d1", id=1, markers=[RigidBodyMarker(position=(0, 0.5, 0), name="m" * names)]),
            SkeletonDescription(name="sk", id=2, rigid_bodies=[RigidBodyDescription(name="hip", id=1)]),
            SkippedDataset(type=5, raw=b"cam\x00" + struct.pack("<7f", 0, 0, 0, 0, 0, 0, 1)),
        ]
    )


@pytest.mark.parametrize("version", SUPPORTED_VERSIONS, ids=str)
def test_round_trips(version: Version) -> None:
    for message_id, message in (
        (MessageId.FRAMEOFDATA, _full_frame(version)),
        (MessageId.MODELDEF, _model_defs(version)),
    ):
        packet = encode(message_id, message, version)
        assert decode(packet, version) == (message_id, message)
        assert encode(message_id, decode(packet, version)[1], version) == packet
    defs = decode(encode(MessageId.MODELDEF, _model_defs(version), version), version)[1]
    assert isinstance(defs, ModelDefinitions) and defs.rigid_body_names() == {1: "d1"}


def test_41_model_definitions_skip_unknown_dataset_types_by_size() -> None:
    payload = struct.pack("<i", 2) + struct.pack("<ii", 42, 3) + b"xyz"
    payload += struct.pack("<ii", 1, 0)
    rb = b"d2\x00" + struct.pack("<ii3fi", 2, -1, 0, 0, 0, 0)
    payload = payload[:-4] + struct.pack("<i", len(rb)) + rb
    _, defs = decode(struct.pack("<HH", 5, len(payload)) + payload, V41)
    assert isinstance(defs, ModelDefinitions)
    assert defs.datasets[0] == SkippedDataset(type=42, raw=b"xyz")
    assert defs.rigid_body_names() == {2: "d2"}
    with pytest.raises(NatNetDecodeError, match=r"type 0\.\.5"):
        decode(struct.pack("<HHii", 5, 8, 1, 42), V30)


def test_server_info_and_connect() -> None:
    info = ServerInfo(app_name="Motive", app_version=(3, 1, 0, 0), natnet_version=(4, 1, 0, 0),
                      clock_frequency_hz=10_000_000, data_port=1511, is_multicast=True,
                      multicast_address="239.255.42.99", connection_info_valid=True)  # fmt: skip
    packet = encode(MessageId.SERVERINFO, info, V41)
    assert len(packet) == 4 + 256 + 8 + 15
    assert decode(packet, Version(0, 0)) == (MessageId.SERVERINFO, info)
    assert info.version == V41
    assert decode(connect_packet((4, 1, 0, 0)), V41)[1] == Connect(requested_version=(4, 1, 0, 0))
    # OptiTrack's sample client sends size-0 requests with a stray NUL: accepted.
    assert decode(b"\x0a\x00\x00\x00\x00", V41)[0] == MessageId.KEEPALIVE


@pytest.mark.parametrize(
    ("packet", "field"),
    [
        (b"\x07\x00", "header"),
        (struct.pack("<HH", 7, 10) + b"\x00" * 4, "payload of 10 bytes"),
        (struct.pack("<HHii", 7, 8, 1, -3), "marker_sets_count"),
        (struct.pack("<HHii", 7, 8, 1, 1_000_000), "marker_sets_count = 1000000"),
        (struct.pack("<HHiii", 7, 12, 1, 0, 0), "rigid_bodies_count"),
        (struct.pack("<HH", 1, 10) + b"Motive\x00\x00\x00\x00", "server_info.app_name"),
        (struct.pack("<HH", 99, 0), "known NatNet message id"),
    ],
)
def test_malformed_packets_name_the_field(packet: bytes, field: str) -> None:
    with pytest.raises(NatNetDecodeError, match=field.replace("(", r"\(").replace("[", r"\[")):
        decode(packet, V30)


def test_lying_41_byte_count_is_caught() -> None:
    packet = bytearray(hand_built_frame(V41))
    # The rigid-body section's byte count sits after frame number, 2 sections and its own count.
    at = 4 + 4 + 8 + (4 + 16) + 8 + 4
    assert struct.unpack_from("<i", packet, at)[0] == 76
    struct.pack_into("<i", packet, at, 70)
    with pytest.raises(NatNetDecodeError, match="rigid_bodies"):
        decode(bytes(packet), V41)


def test_fuzzed_packets_raise_only_decode_errors() -> None:
    """>= 10 000 cases: truncations, bit flips and random bytes of valid packets, all versions."""
    rng = random.Random(20260101)
    seeds = [(v, encode(MessageId.FRAMEOFDATA, _full_frame(v), v)) for v in SUPPORTED_VERSIONS]
    seeds += [(v, encode(MessageId.MODELDEF, _model_defs(v), v)) for v in SUPPORTED_VERSIONS]
    seeds += [(v, hand_built_frame(v)) for v in SUPPORTED_VERSIONS]
    outcomes = {"ok": 0, "error": 0}
    for case in range(10_500):
        version, packet = seeds[case % len(seeds)]
        data = bytearray(packet)
        mode = case % 3
        if mode == 0:
            data = data[: rng.randrange(len(data))]
        elif mode == 1:
            for _ in range(rng.randint(1, 4)):
                data[rng.randrange(4, len(data))] = rng.randrange(256)
        else:
            data = bytearray(data[:4]) + bytearray(rng.randbytes(rng.randrange(len(data))))
        struct.pack_into("<H", data, 2, min(len(data) - 4, 0xFFFF)) if mode and len(data) >= 4 else None
        try:
            decode(bytes(data), version)
            outcomes["ok"] += 1
        except NatNetDecodeError:
            outcomes["error"] += 1
    assert outcomes["error"] > 1000 and outcomes["ok"] + outcomes["error"] == 10_500
