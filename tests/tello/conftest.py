"""A simulated lab of 3 Tello drones on 127.0.0.2-4 (ephemeral ports) and the gateway, over real UDP and Zenoh."""

from __future__ import annotations

import threading
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from schemas.tello import CommandReply, DroneStatus
from services.common.clock import ManualClock
from services.common.service import ServiceContext
from services.tello_gateway.config import GatewayConfig
from services.tello_gateway.core import SafetySettings
from services.tello_gateway.service import TelloGateway
from sim.lab import run_world
from sim.tello.simulator import TelloSimulator
from sim.world import World
from tests.waiting import wait_until

DRONES = ("d1", "d2", "d3")
RATE = 5.0
"""Simulated seconds per real second in these tests."""


@dataclass
class Lab:
    world: World
    lock: threading.RLock
    clock: ManualClock
    sim: TelloSimulator
    gateway: TelloGateway
    ctx: ServiceContext[GatewayConfig]
    replies: list[CommandReply] = field(default_factory=list)
    statuses: dict[str, DroneStatus] = field(default_factory=dict)

    def reply_for(self, command_id: int) -> CommandReply | None:
        return next((r for r in list(self.replies) if r.command_id == command_id), None)

    def wait_reply(self, command_id: int, timeout_s: float = 15.0) -> CommandReply:
        assert wait_until(lambda: self.reply_for(command_id) is not None, timeout_s), f"no reply to {command_id}"
        reply = self.reply_for(command_id)
        assert reply is not None
        return reply


@pytest.fixture
def lab(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[Lab]:
    overrides = getattr(request, "param", {})
    world, lock, clock, stop = World(), threading.RLock(), ManualClock(), threading.Event()
    addresses = {d: (f"127.0.0.{i + 2}", 0) for i, d in enumerate(DRONES)}
    sim = TelloSimulator(world, lock, clock, addresses, state_port=9)
    sim.start()
    stepper = threading.Thread(target=run_world, args=(world, lock, clock, 0.01, RATE, stop), daemon=True)
    stepper.start()
    drones = {d: "{}:{}".format(*sim.bound_address(d)) for d in DRONES}
    config = GatewayConfig(
        lab=f"t{uuid.uuid4().hex[:8]}",
        drones=drones,
        state_port=0,
        listen_host="127.0.0.1",
        state_dir=str(tmp_path / "state"),
        safety=SafetySettings(**{"watchdog_s": 0.0, "command_timeout_s": 0.0, **overrides}),
    )
    try:
        with ServiceContext.open("tello_gateway", config, clock=clock) as ctx:
            gateway = TelloGateway(config, clock, ctx.bus, ctx.keys, ctx.health)
            gateway.start()
            sim.state_port = gateway.state_address[1]
            result = Lab(world, lock, clock, sim, gateway, ctx)
            ctx.bus.subscribe(ctx.keys.reply("*"), lambda m, _k: result.replies.append(m), schema=CommandReply)
            ctx.bus.subscribe(
                ctx.keys.status("*"), lambda m, _k: result.statuses.__setitem__(m.drone_id, m), schema=DroneStatus
            )
            try:
                ready = lambda: len(result.statuses) == 3 and all(s.sdk_mode for s in result.statuses.values())  # noqa: E731
                assert wait_until(ready)
                yield result
            finally:
                gateway.close()
    finally:
        stop.set()
        stepper.join(timeout=2.0)
        sim.close()
