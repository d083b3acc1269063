"""marvin-tracker-bridge: the shell around BridgeSession and TrackerCore (config, sockets, Zenoh).

Publishes schemas.tracker.ChaserStates on keys.chasers() for every `decimation`-th mocap frame.
Health: counters from the session/core (`invalid`, `jump_rejected`, `reacquired`, `missing`,
`unknown_ids`, `bad_packets`, `model_requests`, ...), gauges `latency_ms` (mocap mid-exposure ->
publish: Motive's reported latency plus our decode and publish time), `frame_rate_hz`, and
`foreign_datagrams` (from another address than server_address, dropped unless accept_any_source).
When no frame arrives for t_stale the last states are republished with stale=True.
"""

from __future__ import annotations

import threading
from collections import Counter

import msgspec

from schemas.tracker import ChaserStates, RigidBodyState
from services.common.service import ServiceContext
from services.tracker_bridge import pcap
from services.tracker_bridge.bridge import BridgeSession, Published
from services.tracker_bridge.client import NatNetClient
from services.tracker_bridge.config import MODEL_REQUEST_INTERVAL_S, TrackerConfig, core_settings
from services.tracker_bridge.core import TrackerCore
from services.tracker_bridge.natnet.wire import Version

NAME = "tracker_bridge"


class TrackerBridge:
    """Everything between datagrams and the bus; `feed` is called from the receiver threads."""

    def __init__(self, ctx: ServiceContext[TrackerConfig]) -> None:
        config = ctx.config
        self.ctx = ctx
        self.core = TrackerCore(core_settings(config))
        forced = Version.parse(config.natnet_version) if config.natnet_version else None
        self.session = BridgeSession(
            self.core,
            forced_version=forced,
            request_model_definitions=self._request_model_definitions,
            model_request_interval_ns=round(MODEL_REQUEST_INTERVAL_S * 1e9),
            restart_gap_ns=round(config.track.t_stale_s * 1e9),
        )
        self.client: NatNetClient | None = None
        self._publisher = ctx.bus.publisher(ctx.keys.chasers(), ChaserStates)
        self._lock = threading.Lock()
        self._reported: Counter[str] = Counter()
        self._frames = 0
        self._last: tuple[list[RigidBodyState], RigidBodyState | None] = ([], None)
        self._last_arrival_ns: int | None = None
        self._rate_window: tuple[int, int] = (0, 0)
        self._started_ns = ctx.clock.now_ns()
        self._no_frames = False
        """Health says so: set by the watchdog, cleared by the next frame."""

    def _request_model_definitions(self) -> bool:
        return self.client is not None and self.client.request_model_definitions()

    def feed(self, packet: bytes, arrival_ns: int) -> None:
        with self._lock:
            published = self.session.handle(packet, arrival_ns)
            if self.client is not None:
                if self.session.needs_connect:
                    self.client.connected.clear()  # a restarted Motive: CONNECT again until it answers
                elif self.session.server_info is not None:
                    self.client.connected.set()
            if published is not None:
                self._on_frame(published)
            self._report_counters()

    def _on_frame(self, published: Published) -> None:
        self._frames += 1
        self._last_arrival_ns = published.arrival_ns
        if self._no_frames:
            self._no_frames = False
            self.ctx.health.set_state("running", "mocap frames again")
        result = published.result
        self._last = (result.chasers, result.target)
        if self._frames % self.ctx.config.decimation:
            return
        self._publish(result.chasers, result.target)
        latency_ms = published.system_latency_s * 1e3 + (self.ctx.clock.now_ns() - published.arrival_ns) * 1e-6
        self.ctx.health.gauge("latency_ms", latency_ms)
        self._gauge_rate(published.arrival_ns)

    def _gauge_rate(self, now_ns: int) -> None:
        start_ns, count = self._rate_window
        if count == 0:
            self._rate_window = (now_ns, 1)
        elif now_ns - start_ns >= 1_000_000_000:
            self.ctx.health.gauge("frame_rate_hz", count * 1e9 / (now_ns - start_ns))
            self._rate_window = (now_ns, 1)
        else:
            self._rate_window = (start_ns, count + 1)

    def _publish(self, chasers: list[RigidBodyState], target: RigidBodyState | None) -> None:
        header = self._publisher.header(frame_id="apf")
        self._publisher.put(ChaserStates(header=header, chasers=chasers, target=target))

    def _report_counters(self) -> None:
        for source in (self.session.stats, self.core.stats):
            for name, value in source.items():
                delta = value - self._reported[name]
                if delta > 0:
                    self.ctx.health.incr(name, delta)
                    self._reported[name] = value

    def _report_foreign(self) -> None:
        dropped = 0 if self.client is None else self.client.foreign_datagrams
        delta = dropped - self._reported["foreign_datagrams"]
        if delta > 0:
            self.ctx.health.incr("foreign_datagrams", delta)
            self._reported["foreign_datagrams"] = dropped

    def _foreign_hint(self) -> str:
        """Why no frames, where datagrams came from another address than the configured server's."""
        if self.client is None or not self.client.foreign_sources:
            return ""
        sources = ", ".join(sorted(self.client.foreign_sources))
        return f" (datagrams from {sources} dropped: not server_address {self.ctx.config.server_address})"

    def watchdog(self) -> None:
        """Republish the last states as stale while no frame arrives (Motive gone, cable out)."""
        period = self.ctx.config.track.t_stale_s
        while self.ctx.clock.sleep(period, self.ctx.stop):
            with self._lock:
                self._report_foreign()
                last = self._last_arrival_ns
                now = self.ctx.clock.now_ns()
                if last is None:
                    if not self._no_frames and now - self._started_ns >= period * 1e9:
                        self._no_frames = True  # Motive down, or not answering, since we started
                        self.ctx.health.set_state("degraded", "no mocap frames yet" + self._foreign_hint())
                    continue
                if now - last < period * 1e9:
                    continue
                chasers, target = self._last
                stale = [_as_stale(s) for s in chasers]
                self._publish(stale, _as_stale(target) if target is not None else None)
                self.ctx.health.incr("stale_publishes")
                self._no_frames = True
                self.ctx.health.set_state("degraded", "no mocap frames")


def _as_stale(state: RigidBodyState) -> RigidBodyState:
    return msgspec.structs.replace(state, stale=True, tracking_valid=False, velocity_mps=(0.0, 0.0, 0.0))


def replay(bridge: TrackerBridge, path: str) -> None:
    """Feed the server->client NatNet datagrams of a capture, at the recorded pace or at full speed."""
    config, clock = bridge.ctx.config, bridge.ctx.clock
    previous_ns: int | None = None
    count = 0
    for datagram in pcap.read(path):
        if bridge.ctx.stop.is_set():
            return
        if datagram.src[1] != config.command_port and datagram.dst[1] != config.data_port:
            continue
        pause_s = 0.0 if previous_ns is None or config.replay_max_speed else (datagram.time_ns - previous_ns) * 1e-9
        if pause_s > 0 and not clock.sleep(pause_s, bridge.ctx.stop):
            return
        previous_ns = datagram.time_ns
        bridge.feed(datagram.payload, clock.now_ns())
        count += 1
    bridge.ctx.log.info("replay finished: %d NatNet datagrams from %s", count, path)


def body(ctx: ServiceContext[TrackerConfig]) -> None:
    config = ctx.config
    bridge = TrackerBridge(ctx)
    ctx.announce()
    watchdog = threading.Thread(target=bridge.watchdog, name="stale-watchdog", daemon=True)
    watchdog.start()
    try:
        if config.replay:
            replay(bridge, config.replay)
            ctx.stop.set()
            return
        bridge.client = NatNetClient(
            server_address=config.server_address,
            command_port=config.command_port,
            data_port=config.data_port,
            multicast=config.multicast,
            multicast_group=config.multicast_group,
            local_address=config.local_address,
            clock=ctx.clock,
            on_packet=bridge.feed,
            accept_any_source=config.accept_any_source,
        )
        # Attached before it starts: Motive's first reply can be handled before start() returns.
        bridge.client.start()
        ctx.wait()
    finally:
        ctx.stop.set()
        if bridge.client is not None:
            bridge.client.close()
        watchdog.join(timeout=2.0)
