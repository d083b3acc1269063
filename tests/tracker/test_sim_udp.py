"""Bridge (client + session + core) against the simulated Motive over real UDP, and interop with the
independent `natnet` client from PyPI. Unique 127.0.1.x addresses and free ports per test."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from schemas.frames import WORLD_TO_APF
from services.tracker_bridge import pcap
from services.tracker_bridge.bridge import BridgeSession, Published
from services.tracker_bridge.client import NatNetClient
from services.tracker_bridge.config import TrackerConfig, core_settings
from services.tracker_bridge.core import TrackerCore, TrackSettings
from sim.natnet import NatNetServer
from sim.world import World
from tests.tracker.helpers import KinematicBody, SteppedLab, free_udp_port, loopback_address

pytestmark = pytest.mark.integration

V_D1 = np.array([0.4, -0.2, 0.1])


def _lab() -> SteppedLab:
    world = World()
    world.drones["d1"] = KinematicBody("d1", np.array([-2.0, 1.0, 0.0]), V_D1.copy())
    world.drones["d2"] = KinematicBody("d2", np.array([1.5, -1.0, 0.3]))
    return SteppedLab(world)


class _Recorder:
    """Runs a BridgeSession on the client's packets and keeps what it published."""

    def __init__(self, lab: SteppedLab, server: NatNetServer, multicast: bool) -> None:
        self.core = TrackerCore(core_settings(TrackerConfig(track=TrackSettings(confirm_frames=3, t_stale_s=0.2))))
        self.session = BridgeSession(
            self.core, request_model_definitions=lambda: self.client.request_model_definitions()
        )
        self.published: list[Published] = []
        self.lock = threading.Lock()
        self.client = NatNetClient(
            server_address=server.command_address[0], command_port=server.command_address[1],
            data_port=server.data_port, multicast=multicast, multicast_group=server.multicast_group,
            local_address="127.0.0.1", clock=lab.clock, on_packet=self.feed,
        )  # fmt: skip

    def feed(self, packet: bytes, arrival_ns: int) -> None:
        with self.lock:
            result = self.session.handle(packet, arrival_ns)
            if self.session.server_info is not None:
                self.client.connected.set()
            if result is not None:
                self.published.append(result)


def _server(lab: SteppedLab, multicast: bool) -> NatNetServer:
    return NatNetServer(lab.world, lab.lock, lab.clock, command_address=(loopback_address(), 0),
                        data_port=free_udp_port(), multicast=multicast)  # fmt: skip


@pytest.mark.parametrize("multicast", [False, True], ids=["unicast", "multicast"])
def test_bridge_tracks_the_simulated_world_ghost_rejected_stale_marked(multicast: bool) -> None:
    lab = _lab()
    with _server(lab, multicast) as server:
        recorder = _Recorder(lab, server, multicast)
        recorder.client.start()
        try:
            lab.run(1.0)
            with recorder.lock:
                frames = list(recorder.published)
            assert recorder.session.server_info is not None and recorder.session.have_model_definitions
            last = frames[-1].result
            states = {s.id: s for s in last.chasers}
            assert set(states) == {"d1", "d2"}
            # The world moved on after the frame: compare with the truth at the frame's mocap time.
            t_frame = states["d1"].mocap_stamp_ns * 1e-9
            truth = WORLD_TO_APF @ (np.array([-2.0, 1.0, 0.0]) + V_D1 * t_frame)
            np.testing.assert_allclose(states["d1"].position_m, truth, atol=2e-3)
            np.testing.assert_allclose(states["d1"].velocity_mps, WORLD_TO_APF @ V_D1, atol=0.02)
            np.testing.assert_allclose(states["d2"].velocity_mps, (0, 0, 0), atol=1e-3)

            server.faults.ghost_body, server.faults.ghost_drone, server.faults.ghost_frames = True, "d2", 2
            lab.run(0.2)
            assert recorder.core.stats["jump_rejected"] >= 1
            with recorder.lock:
                d2_positions = [s.position_m for p in recorder.published[len(frames):] for s in p.result.chasers
                                if s.id == "d2"]  # fmt: skip
            assert all(np.linalg.norm(np.subtract(p, WORLD_TO_APF @ np.array([1.5, -1.0, 0.3]))) < 1e-3
                       for p in d2_positions)  # fmt: skip

            server.faults.tracking_lost = {"d1"}
            lab.run(0.4)
            with recorder.lock:
                d1 = next(s for s in recorder.published[-1].result.chasers if s.id == "d1")
            assert d1.stale and not d1.tracking_valid and recorder.core.stats["invalid"] > 0
        finally:
            recorder.client.close()


def test_independent_natnet_client_reads_the_simulator() -> None:
    natnet = pytest.importorskip("natnet")
    lab = _lab()
    with _server(lab, multicast=False) as server:
        frames: list = []
        client = natnet.NatNetClient(server_ip_address=server.command_address[0], local_ip_address="127.0.0.1",
                                     command_port=server.command_address[1], data_port=server.data_port,
                                     use_multicast=False)  # fmt: skip
        client.on_data_frame_received_event.handlers.append(frames.append)
        pump = threading.Thread(target=lab.run, args=(0.6,))
        pump.start()
        client.connect(timeout=5.0)
        client.run_async()
        pump.join()
        time.sleep(0.05)
        client.shutdown()
    assert len(frames) > 10
    last = frames[-1]
    by_id = {b.id_num: b for b in last.rigid_bodies}
    t = last.suffix.stamp_camera_mid_exposure * 1e-9
    motive = np.array(by_id[1].pos)
    world = np.array([-2.0, 1.0, 0.0]) + V_D1 * t
    np.testing.assert_allclose(motive, (world[0], world[2], -world[1]), atol=1e-4)
    assert by_id[1].tracking_valid and by_id[2].rot == (0.0, 0.0, 0.0, 1.0)


def test_replay_of_a_capture_gives_the_same_states(tmp_path) -> None:
    lab = _lab()
    with _server(lab, multicast=False) as server:
        recorder = _Recorder(lab, server, multicast=False)
        captured: list[pcap.Datagram] = []
        live = recorder.feed

        def tap(packet: bytes, arrival_ns: int) -> None:
            captured.append(pcap.Datagram(arrival_ns, server.command_address, ("127.0.0.1", 40000), packet))
            live(packet, arrival_ns)

        recorder.client.on_packet = tap
        recorder.client.start()
        try:
            lab.run(0.5)
        finally:
            recorder.client.close()
    path = tmp_path / "natnet.pcap"
    pcap.write(path, captured)
    datagrams = list(pcap.read(path))
    assert [d.payload for d in datagrams] == [d.payload for d in captured]
    settings = TrackerConfig(track=TrackSettings(confirm_frames=3, t_stale_s=0.2))
    replay = BridgeSession(TrackerCore(core_settings(settings)))
    results = [r for d in datagrams if (r := replay.handle(d.payload, d.time_ns)) is not None]
    assert results[-1].result.chasers == recorder.published[-1].result.chasers
