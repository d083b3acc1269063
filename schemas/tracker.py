"""Tracker bridge -> APF: chaser (and optional target) rigid-body states in the APF frame."""

from __future__ import annotations

from typing import Annotated

import msgspec
from msgspec import Meta

from schemas.common import Id, Message, NonNegative, Quat, Stamp, Vec3


class RigidBodyState(msgspec.Struct, kw_only=True, frozen=True):
    id: Id
    """Chaser id (e.g. `d1`) or `target`."""
    position_m: Vec3
    velocity_mps: Vec3
    orientation_xyzw: Quat
    tracking_valid: bool
    """Motive's tracking-valid flag and the bridge's gates both passed for this frame."""
    stale: bool = False
    """No valid sample for longer than t_stale: the pose is the last good one and must not be flown on."""
    mean_marker_error_m: NonNegative = 0.0
    mocap_stamp_ns: Stamp
    """Mid-exposure time of the mocap frame, on the publisher's clock."""
    frame_number: Annotated[int, Meta(ge=0)] = 0


class ChaserStates(Message, kw_only=True, frozen=True):
    """One mocap frame (or decimated frame) of every configured body."""

    chasers: Annotated[list[RigidBodyState], Meta(max_length=1024)] = []
    target: RigidBodyState | None = None
