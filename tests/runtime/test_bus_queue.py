"""A queued subscription on one local Zenoh session: what a slow handler loses, and what the counters say.

The consumer is held on an Event, never timed: the queue's content while it waits is fixed by the count
of messages published, so the drops are exact.
"""

from __future__ import annotations

import threading
import uuid
from collections.abc import Iterator

import pytest
import zenoh

from schemas import EStop
from services.common.bus import Bus
from services.common.clock import WallClock
from services.common.health import Health
from tests.waiting import wait_until


@pytest.fixture
def bus() -> Iterator[Bus]:
    conf = zenoh.Config()
    conf.insert_json5("scouting/multicast/enabled", "false")
    conf.insert_json5("listen/endpoints", "[]")
    with zenoh.open(conf) as session:
        bus = Bus(session, "test/q", WallClock(), Health())
        try:
            yield bus
        finally:
            bus.close()


def _key() -> str:
    return f"marvin/t{uuid.uuid4().hex[:8]}/estop"


class HeldHandler:
    """Takes the first message and holds it until released, so everything after it queues."""

    def __init__(self) -> None:
        self.reasons: list[str] = []
        self.holding = threading.Event()
        self.release = threading.Event()

    def __call__(self, message: EStop, _key: str) -> None:
        self.reasons.append(message.reason)
        if len(self.reasons) == 1:
            self.holding.set()
            self.release.wait(10)


@pytest.mark.parametrize("overflow", [0, 1, 6])
def test_a_full_queue_drops_the_oldest_and_counts_each_drop(bus: Bus, overflow: int) -> None:
    capacity = 4
    key = _key()
    handler = HeldHandler()
    bus.subscribe(key, handler, schema=EStop, queue=capacity)
    publisher = bus.publisher(key, EStop)

    def put(reason: str) -> None:
        publisher.put(EStop(header=publisher.header(), engaged=True, sender="test", reason=reason))

    put("held")
    assert wait_until(handler.holding.is_set)
    queued = [f"m{i}" for i in range(capacity + overflow)]
    for reason in queued:
        put(reason)
    assert wait_until(lambda: bus.health.count("received") == 1 + len(queued))
    # The last arrival's push may still be under way once `received` counts it; its drop is its end.
    assert wait_until(lambda: bus.health.count("queue_dropped") == overflow)
    assert handler.reasons == ["held"]

    handler.release.set()
    assert wait_until(lambda: len(handler.reasons) == 1 + capacity)
    assert handler.reasons == ["held", *queued[overflow:]]
    assert bus.health.count("queue_dropped") == overflow
    assert bus.health.count("received") == 1 + len(queued)
    assert bus.health.count("bad_messages") == 0


def test_a_malformed_payload_or_a_failing_handler_costs_one_message_and_the_queue_keeps_order(bus: Bus) -> None:
    key = _key()
    reasons: list[str] = []

    def on_estop(message: EStop, _key: str) -> None:
        if message.reason == "boom":
            raise RuntimeError("handler bug")
        reasons.append(message.reason)

    bus.subscribe(key, on_estop, schema=EStop, queue=64)
    publisher = bus.publisher(key, EStop)
    expected = [f"m{i}" for i in range(20)]
    for index, reason in enumerate(expected):
        publisher.put(EStop(header=publisher.header(), engaged=True, sender="test", reason=reason))
        if index == 5:
            bus.session.put(key, b"\xc1 not msgpack")
        if index == 12:
            publisher.put(EStop(header=publisher.header(), engaged=True, sender="test", reason="boom"))

    assert wait_until(lambda: len(reasons) == len(expected))
    assert reasons == expected
    assert bus.health.count("received") == len(expected) + 2
    assert bus.health.count("bad_messages") == 1
    assert bus.health.count(f"bad:{key}") == 1
    assert bus.health.count("handler_errors") == 1
    assert bus.health.count("queue_dropped") == 0
