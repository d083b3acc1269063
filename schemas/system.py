"""Cross-cutting messages: e-stop, service health, and the simulated clock."""

from __future__ import annotations

from typing import Annotated, Literal

import msgspec
from msgspec import Meta

from schemas.common import Finite, Id, Message, NonNegative, Seq, SourceId, Stamp, Text

Reason = Annotated[str, Meta(min_length=1, max_length=1024)]
"""Why, in words a person wrote or a service chose: never empty on an e-stop or its release."""


class EStop(Message, kw_only=True, frozen=True):
    """Engages the e-stop: every gateway sends `emergency` to every drone at once, bypassing queues, and
    refuses commands until an `EStopRelease`. Nothing about it is defaulted: a payload engages only by
    saying so, who pressed it and why; anything else on the key is malformed (minor 2, see the README)."""

    engaged: bool
    """Must be present and true: releasing is `EStopRelease`, on its own key."""
    sender: Id
    """Who pressed it: the operator (`user@host`) or the service that decided it."""
    reason: Reason

    def __post_init__(self) -> None:
        if self.engaged is not True:
            # Raised inside decoding, msgspec reports it as a ValidationError, so the bus counts it as malformed.
            raise ValueError("Expected `engaged` true (releasing is EStopRelease, on its own key) - at `$.engaged`")


class EStopRelease(Message, kw_only=True, frozen=True):
    """Releases the e-stop on every gateway: commands are taken again (the drones stay where they fell)."""

    sender: Id
    reason: Reason


class EStopFailure(msgspec.Struct, kw_only=True, frozen=True):
    """A drone the gateway could not send `emergency` to, and why (the socket's error)."""

    drone_id: Id
    detail: Text


DroneDown = Literal["confirmed down", "unconfirmed"]
"""`confirmed down`: the drone's own state, heard since the e-stop, shows it on the floor; `unconfirmed`:
anything else (the detail says why: link down, still airborne after N s, no state since the e-stop)."""


class EStopDrone(msgspec.Struct, kw_only=True, frozen=True):
    """Where one drone of the answering gateway stands under the e-stop."""

    drone_id: Id
    down: DroneDown
    detail: Text = ""


class EStopAck(Message, kw_only=True, frozen=True):
    """A gateway's answer to one EStop or EStopRelease, published once it has acted on every drone, and
    again (the same message answered) each time one of its drones' `drones` entry changes.

    A repeat of the same message (same source and seq) acts on no drone twice and is answered with the
    drones as they stand now. On its own key the gateway also answers a query with its latest ack: what it
    latched (a restarted gateway asks its peers)."""

    answers_source: SourceId
    """`header.source` of the EStop / EStopRelease answered."""
    answers_seq: Seq
    """`header.seq` of the EStop / EStopRelease answered."""
    action: Literal["engaged", "released"]
    sent_to: list[Id]
    """Drones `emergency` was sent to (engaged), or released (released)."""
    failed: list[EStopFailure] = []
    """Drones it could not send `emergency` to."""
    sent_mono_ns: Stamp
    """When it acted, on the gateway's clock (as `header.stamp_mono_ns`)."""
    sent_wall_ns: Stamp
    """When it acted, on the gateway's wall clock."""
    drones: list[EStopDrone] = []
    """Engaged: every drone this gateway owns, confirmed down or not and why (minor 4; empty from an older
    gateway, which confirms nothing)."""
    answers_wall_ns: Stamp = 0
    """`header.stamp_wall_ns` of the message answered: the newest e-stop or release wins when a restarted
    gateway reconciles what it kept with what its peers latched (minor 4)."""
    sender: Annotated[str, Meta(max_length=64)] = ""
    """`sender` of the message answered (minor 4)."""
    reason: Text = ""
    """`reason` of the message answered (minor 4)."""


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
