"""Cross-cutting messages: e-stop, service health, and the simulated clock."""

from __future__ import annotations

from typing import Annotated, Literal

from msgspec import Meta

from schemas.common import Finite, Id, Message, NonNegative, Stamp, Text


class EStop(Message, kw_only=True, frozen=True):
    """Engaged: every gateway sends `emergency` to every drone at once, bypassing queues."""

    engaged: bool = True
    reason: Text = ""


class ServiceHealth(Message, kw_only=True, frozen=True):
    service: Id
    instance: Id
    state: Literal["starting", "running", "degraded", "stopping"]
    uptime_s: NonNegative
    counters: dict[str, Annotated[int, Meta(ge=0)]] = {}
    """Monotonic counters: messages in/out, dropped (bad) messages per topic, errors."""
    gauges: dict[str, Finite] = {}
    """Current values: latencies in ms, rates in Hz."""
    detail: Text = ""


class ClockTick(Message, kw_only=True, frozen=True):
    """Simulated time, published by the simulated lab; services on a bus clock follow it."""

    sim_time_ns: Stamp
    rate: Annotated[float, Meta(gt=0.0, le=10000.0)] = 1.0
    """Simulated seconds per wall second."""
