"""Shared field types and the message header.

Units live in field names (`_m`, `_mps`, `_cm`, `_ns`, `_pct`); frames are named in `frame_id`.
Every float on the bus is finite: NaN and inf fail the range checks below at decode time.
"""

from __future__ import annotations

from typing import Annotated

import msgspec
from msgspec import Meta

SCHEMA_MAJOR = 1
"""Bumped only for a wire-incompatible change; a consumer rejects any other major."""
SCHEMA_MINOR = 4
"""Bumped when optional fields are appended (older consumers ignore them), or when one message is made
stricter and its older form must be refused (schemas/README.md, "Evolution rules")."""

# A bound this wide never limits a real value but rejects NaN and +-inf at decode time.
_FINITE_LIMIT = 1e15

LAB_LIMIT_M = 1e4
"""No point of a lab (a body, a target point) is farther than this from its origin: a coordinate past it
is a corrupt solve or deprojection. Producers treat such a point as invalid, so what they derive from it
(an inflated target model, a distance squared) can never leave the bus's +-1e15."""

Finite = Annotated[float, Meta(ge=-_FINITE_LIMIT, le=_FINITE_LIMIT)]
NonNegative = Annotated[float, Meta(ge=0.0, le=_FINITE_LIMIT)]
Unit = Annotated[float, Meta(ge=0.0, le=1.0)]
Percent = Annotated[int, Meta(ge=0, le=100)]
Stamp = Annotated[int, Meta(ge=0)]
Seq = Annotated[int, Meta(ge=0)]
# Ids are checked for length only: a regex per string would double the decode cost, and every key
# chunk is already validated where keys are built (schemas.keys).
Id = Annotated[str, Meta(min_length=1, max_length=64)]
Text = Annotated[str, Meta(max_length=1024)]
SourceId = Annotated[str, Meta(min_length=1, max_length=128)]

Vec3 = Annotated[tuple[Finite, Finite, Finite], Meta()]
"""(x, y, z); the frame is the message's `frame_id` unless the field name says otherwise."""
Quat = Annotated[tuple[Finite, Finite, Finite, Finite], Meta()]
"""(qx, qy, qz, qw)."""


class Header(msgspec.Struct, kw_only=True, frozen=True):
    """Carried by every message on the bus."""

    major: Annotated[int, Meta(ge=0)] = SCHEMA_MAJOR
    minor: Annotated[int, Meta(ge=0)] = SCHEMA_MINOR
    stamp_mono_ns: Stamp
    """Publisher's injectable clock (simulated time in the simulated lab)."""
    stamp_wall_ns: Stamp
    """Publisher's wall clock, for correlating logs across boards."""
    seq: Seq
    """Per-publisher sequence number, starting at 0."""
    frame_id: Annotated[str, Meta(max_length=32)] = ""
    """Frame of the spatial fields: `apf`, `camera`, `motive`, `drone`, or empty."""
    source: SourceId
    """`<service>/<instance>` of the publisher."""


class Message(msgspec.Struct, kw_only=True, frozen=True):
    """Base of every bus message: a header first, payload fields after."""

    header: Header
