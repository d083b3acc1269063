"""Parse + publish cost per NatNet frame, 10 rigid bodies at 240 Hz, as a fraction of one core.

    .venv/bin/python bench/tracker.py [--frames 4000]

Stages (same frames each): decode only; decode + core (guards, transform, velocity); decode + core +
encode ChaserStates with the registry codec (what goes on the wire); and the last plus a real
Zenoh put (peer session, no subscriber). Baseline in the same run: the `natnet` PyPI parser on the
same datagrams, when installed.
"""

from __future__ import annotations

import argparse
import time
import uuid

from schemas.registry import encode as encode_message
from schemas.tracker import ChaserStates
from services.common.config import ZenohSettings
from services.tracker_bridge.bridge import BridgeSession
from services.tracker_bridge.config import TrackerConfig, core_settings
from services.tracker_bridge.core import TrackerCore
from services.tracker_bridge.natnet import MessageId, ModelDefinitions, RigidBodyDescription, encode
from services.tracker_bridge.natnet.bodies import RigidBody
from services.tracker_bridge.natnet.frame import FrameOfData, FrameSuffix
from services.tracker_bridge.natnet.wire import V4_1

RATE_HZ, BODIES = 240.0, 10


def frames(count: int) -> list[bytes]:
    out = []
    for n in range(count):
        t = n / RATE_HZ
        bodies = [RigidBody(id=i + 1, position=(0.1 * i + 0.3 * t, 1.0, -0.2 * t), orientation=(0.0, 0.0, 0.0, 1.0))
                  for i in range(BODIES)]  # fmt: skip
        suffix = FrameSuffix(stamp_mid_exposure=round(t * 1e9), stamp_transmit=round(t * 1e9) + 4_000_000)
        out.append(encode(MessageId.FRAMEOFDATA, FrameOfData(frame_number=n, rigid_bodies=bodies, suffix=suffix), V4_1))
    return out


def session() -> BridgeSession:
    names = {f"d{i + 1}": f"d{i + 1}" for i in range(BODIES)}
    config = TrackerConfig(bodies=names)
    core = TrackerCore(core_settings(config))
    core.set_model_definitions(ModelDefinitions(datasets=[RigidBodyDescription(name=n, id=i + 1)
                                                          for i, n in enumerate(names)]))  # fmt: skip
    s = BridgeSession(core)
    s.have_model_definitions = True
    return s


def timed(label: str, packets: list[bytes], step) -> float:
    start = time.perf_counter()
    for packet in packets:
        step(packet)
    per_frame = (time.perf_counter() - start) / len(packets)
    print(f"{label:<38} {per_frame * 1e6:8.1f} us/frame   {per_frame * RATE_HZ * 100:6.2f} % of one core at 240 Hz")
    return per_frame


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--frames", type=int, default=4000)
    packets = frames(parser.parse_args().frames)
    from services.tracker_bridge.natnet import codec

    print(f"{len(packets)} frames, {BODIES} rigid bodies, {len(packets[0])} bytes each")
    try:
        from natnet.data_frame import DataFrame
        from natnet.packet_buffer import PacketBuffer
        from natnet.version import Version as PyPIVersion

        def pypi(packet: bytes) -> None:
            buffer = PacketBuffer(packet)
            buffer.read_uint16(), buffer.read_uint16()
            DataFrame.read_from_buffer(buffer, PyPIVersion(4, 1))

        timed("baseline: natnet (PyPI) parse", packets, pypi)
    except ImportError:
        print("baseline: natnet (PyPI) not installed")
    timed("decode", packets, lambda p: codec.decode(p, V4_1))
    s1 = session()
    timed("decode + core", packets, lambda p: s1.handle(p, 0))
    s2 = session()
    from schemas.common import Header

    def to_wire(packet: bytes) -> bytes:
        published = s2.handle(packet, 0)
        assert published is not None
        header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, frame_id="apf", source="tracker_bridge/0")
        return encode_message(ChaserStates(header=header, chasers=published.result.chasers))

    timed("decode + core + ChaserStates encode", packets, to_wire)
    try:
        from services.common.service import ServiceContext

        config = TrackerConfig(lab=f"bench{uuid.uuid4().hex[:6]}", zenoh=ZenohSettings(multicast_scouting=False))
        with ServiceContext.open("tracker_bridge", config) as ctx:
            publisher = ctx.bus.publisher(ctx.keys.chasers(), ChaserStates)
            s3 = session()

            def publish(packet: bytes) -> None:
                published = s3.handle(packet, 0)
                assert published is not None
                publisher.put(ChaserStates(header=publisher.header("apf"), chasers=published.result.chasers))

            timed("decode + core + Zenoh publish", packets, publish)
    except Exception as exc:  # the bench still reports the pure stages without a Zenoh session
        print(f"Zenoh stage skipped: {exc}")


if __name__ == "__main__":
    main()
