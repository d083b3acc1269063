"""The service shell end to end: simulator -> UDP -> marvin-tracker-bridge body -> Zenoh ChaserStates."""

from __future__ import annotations

import json
import struct
import threading
import time
import uuid

import numpy as np
import pytest

from schemas.frames import WORLD_TO_APF
from schemas.tracker import ChaserStates
from services.cli import main as marvin
from services.common.config import ZenohSettings
from services.common.service import ServiceContext
from services.tracker_bridge.config import TrackerConfig
from services.tracker_bridge.core import TrackSettings
from services.tracker_bridge.natnet import Version
from services.tracker_bridge.service import NAME, body
from sim.natnet import NatNetServer
from sim.world import World
from tests.tracker.helpers import KinematicBody, SteppedLab, free_udp_port, loopback_address
from tests.tracker.test_codec import hand_built_frame
from tests.waiting import wait_until

pytestmark = pytest.mark.integration


def test_service_publishes_chaser_states_with_latency_gauge() -> None:
    world = World()
    world.drones["d1"] = KinematicBody("d1", np.array([-1.0, 0.5, 0.2]))
    lab = SteppedLab(world)
    with NatNetServer(world, lab.lock, lab.clock, command_address=(loopback_address(), 0),
                      data_port=free_udp_port(), multicast=False) as server:  # fmt: skip
        config = TrackerConfig(
            lab=f"t{uuid.uuid4().hex[:8]}", zenoh=ZenohSettings(multicast_scouting=False),
            server_address=server.command_address[0], command_port=server.command_address[1], multicast=False,
            local_address="127.0.0.1", track=TrackSettings(confirm_frames=2), decimation=2,
        )  # fmt: skip
        received: list[ChaserStates] = []
        with ServiceContext.open(NAME, config, clock=lab.clock) as ctx:
            ctx.bus.subscribe(ctx.keys.chasers(), lambda m, _k: received.append(m), schema=ChaserStates)
            runner = threading.Thread(target=body, args=(ctx,))
            runner.start()
            try:
                lab.run(0.5)
                time.sleep(0.1)
            finally:
                ctx.stop.set()
                runner.join(timeout=5)
            _, _, counters, gauges = ctx.health.snapshot()
    assert not runner.is_alive()
    assert len(received) > 10
    d1 = received[-1].chasers[0]
    assert received[-1].header.frame_id == "apf" and d1.id == "d1" and d1.tracking_valid
    np.testing.assert_allclose(d1.position_m, WORLD_TO_APF @ np.array([-1.0, 0.5, 0.2]), atol=1e-5)
    assert "latency_ms" in gauges and gauges["latency_ms"] >= 0
    assert counters.get("rx:frameofdata", 0) >= 2 * len(received) - 2  # decimation 2


def test_decode_cli_prints_every_field(tmp_path, capsys) -> None:
    path = tmp_path / "frame.bin"
    path.write_bytes(hand_built_frame(Version(3, 0)))
    assert marvin(["tracker", "decode", str(path), "--natnet-version", "3.0", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["message"] == "FRAMEOFDATA" and out["body"]["rigid_bodies"][0]["id"] == 7
    path.write_bytes(struct.pack("<HH", 7, 2) + b"\x01\x00")
    assert marvin(["tracker", "decode", str(path), "--natnet-version", "3.0"]) == 1
    assert "frame_number" in capsys.readouterr().err


def test_health_says_when_motive_never_answered_and_when_its_frames_come_back() -> None:
    from services.common.clock import ManualClock
    from services.tracker_bridge.natnet import SUPPORTED_VERSIONS
    from services.tracker_bridge.service import TrackerBridge

    clock = ManualClock()
    config = TrackerConfig(
        lab=f"t{uuid.uuid4().hex[:8]}",
        zenoh=ZenohSettings(multicast_scouting=False),
        track=TrackSettings(t_stale_s=0.5),
    )
    with ServiceContext.open(NAME, config, clock=clock) as ctx:
        bridge = TrackerBridge(ctx)
        watchdog = threading.Thread(target=bridge.watchdog)
        watchdog.start()
        try:
            for _ in range(4):  # no frame at all for 2 s
                assert wait_until(lambda: bool(clock._deadlines), 5.0)
                clock.advance(0.5)
            assert wait_until(lambda: ctx.health.snapshot()[:2] == ("degraded", "no mocap frames yet"), 5.0)
            bridge.feed(hand_built_frame(SUPPORTED_VERSIONS[-1]), clock.now_ns())
            assert ctx.health.snapshot()[:2] == ("running", "mocap frames again")
        finally:
            ctx.stop.set()
            watchdog.join(timeout=5)


def test_health_names_the_address_whose_datagrams_were_dropped_when_no_frame_came_from_the_server() -> None:
    import socket

    from services.common.clock import ManualClock
    from services.tracker_bridge.client import NatNetClient
    from services.tracker_bridge.natnet import SUPPORTED_VERSIONS
    from services.tracker_bridge.service import TrackerBridge

    clock, server_ip, motive_elsewhere = ManualClock(), loopback_address(), loopback_address()
    config = TrackerConfig(
        lab=f"t{uuid.uuid4().hex[:8]}",
        zenoh=ZenohSettings(multicast_scouting=False),
        track=TrackSettings(t_stale_s=0.5),
        server_address=server_ip,
    )
    with ServiceContext.open(NAME, config, clock=clock) as ctx:
        bridge = TrackerBridge(ctx)
        bridge.client = NatNetClient(
            server_address=server_ip, command_port=free_udp_port(), data_port=free_udp_port(), multicast=False,
            multicast_group=config.multicast_group, local_address="127.0.0.1", clock=clock, on_packet=bridge.feed,
        )  # fmt: skip
        bridge.client.start()
        watchdog = threading.Thread(target=bridge.watchdog)
        watchdog.start()
        try:
            assert bridge.client._command is not None
            with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as other:
                other.bind((motive_elsewhere, 0))
                port = bridge.client._command.getsockname()[1]
                other.sendto(hand_built_frame(SUPPORTED_VERSIONS[-1]), ("127.0.0.1", port))
            assert wait_until(lambda: bridge.client is not None and bridge.client.foreign_datagrams == 1, 5.0)

            def degraded() -> bool:
                clock.advance(0.1)  # the watchdog and the client's housekeeping both sleep on it
                return ctx.health.snapshot()[0] == "degraded"

            assert wait_until(degraded, 5.0)
            detail = ctx.health.snapshot()[1]
            assert detail.startswith("no mocap frames yet")
            assert motive_elsewhere in detail and server_ip in detail
            assert ctx.health.snapshot()[2].get("foreign_datagrams") == 1
        finally:
            ctx.stop.set()
            watchdog.join(timeout=5)
            bridge.client.close()
