"""A typed publisher in one process, a typed subscriber in another, over real Zenoh (peer, loopback)."""

from __future__ import annotations

import subprocess
import sys
import threading
import time
import uuid
from pathlib import Path

import msgspec
import pytest

from schemas import EStop, encode
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from tests.waiting import wait_until

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]


def test_messages_arrive_intact_in_order_and_garbage_is_counted() -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    count = 200
    received: list[EStop] = []
    done = threading.Event()

    def on_estop(message: EStop, _key: str) -> None:
        received.append(message)
        if message.reason == "last":
            done.set()

    with ServiceContext.open("subscriber", RuntimeConfig(lab=lab, instance="s")) as ctx:
        ctx.bus.subscribe(ctx.keys.estop(), on_estop)
        child = subprocess.Popen([sys.executable, "-m", "tests.runtime.peer_publisher", lab, str(count)], cwd=ROOT)
        try:
            ready = ctx.session.declare_publisher(ctx.keys.prefix + "/test/ready")
            deadline = time.monotonic() + 30
            while not done.is_set() and time.monotonic() < deadline:
                ready.put(b"1")
                done.wait(0.2)
        finally:
            child.wait(timeout=30)
        assert child.returncode == 0
        assert done.is_set(), "publisher's messages never arrived"
        reasons = [m.reason for m in received]
        assert reasons == [f"m{i}" for i in range(count)] + ["last"]
        assert [m.header.seq for m in received] == list(range(count + 1))
        assert {m.header.source for m in received} == {"publisher/p"}
        assert ctx.health.count("bad_messages") == 1
        assert ctx.health.count(f"bad:{ctx.keys.estop()}") == 1


def test_a_queued_subscription_outlives_a_payload_nested_too_deep_and_refuses_wildcard_publishers() -> None:
    received: list[EStop] = []
    with ServiceContext.open("subscriber", RuntimeConfig(lab=f"t{uuid.uuid4().hex[:8]}", instance="s")) as ctx:
        ctx.bus.subscribe(ctx.keys.estop(), lambda m, _k: received.append(m), schema=EStop, queue=4)
        publisher = ctx.bus.publisher(ctx.keys.estop(), EStop)
        good = msgspec.msgpack.decode(encode(EStop(header=publisher.header(), engaged=True, sender="test", reason="x")))
        deep = msgspec.msgpack.encode({**good, "zz": None})[:-1] + b"\x91" * 2000 + b"\xc0"
        ctx.session.put(ctx.keys.estop(), deep)
        publisher.put(EStop(header=publisher.header(), engaged=True, sender="test", reason="after"))
        assert wait_until(lambda: [m.reason for m in received] == ["after"])
        assert ctx.health.count("bad_messages") == 1
        with pytest.raises(ValueError, match="concrete key"):
            ctx.bus.publisher(ctx.keys.status(), EStop)
