"""APF -> everyone: mission events, per-cycle guidance records, and mission control."""

from __future__ import annotations

from typing import Annotated, Literal

import msgspec
from msgspec import Meta

from schemas.common import Finite, Id, Message, NonNegative, Quat, Seq, Stamp, Text, Vec3

Phase = Literal["waiting", "approaching", "docking", "docked", "inspection_orbit", "failed", "frozen"]
Outcome = Literal["docked", "inspection_orbit", "failed", "unfinished"]


class PhaseChanged(msgspec.Struct, tag="phase_changed", frozen=True, kw_only=True):
    chaser_id: Id
    previous: Phase
    phase: Phase
    reason: Text = ""


class Docked(msgspec.Struct, tag="docked", frozen=True, kw_only=True):
    chaser_id: Id
    port: Annotated[int, Meta(ge=0)]
    distance_m: NonNegative
    time_to_dock_s: NonNegative


class Frozen(msgspec.Struct, tag="frozen", frozen=True, kw_only=True):
    """Every chaser in `chaser_ids` is held (no commands) while `by` docks."""

    by: Id
    chaser_ids: list[Id]


class InspectionOrbit(msgspec.Struct, tag="inspection_orbit", frozen=True, kw_only=True):
    chaser_id: Id
    stuck_cycles: Annotated[int, Meta(ge=0)]
    dt_s: NonNegative


class Failed(msgspec.Struct, tag="failed", frozen=True, kw_only=True):
    chaser_id: Id
    reason: Text


class Hold(msgspec.Struct, tag="hold", frozen=True, kw_only=True):
    """Guidance sends nothing: inputs are stale or invalid."""

    reason: Text
    held: bool
    """True when the hold starts, False when it ends."""


class ChaserOutcome(msgspec.Struct, frozen=True, kw_only=True):
    chaser_id: Id
    outcome: Outcome
    reason: Text = ""
    time_to_dock_s: NonNegative | None = None
    min_separation_m: NonNegative | None = None


class MissionSummary(msgspec.Struct, tag="summary", frozen=True, kw_only=True):
    mission_id: Id
    duration_s: NonNegative
    chasers: list[ChaserOutcome]


Event = PhaseChanged | Docked | Frozen | InspectionOrbit | Failed | Hold | MissionSummary


class MissionEvent(Message, kw_only=True, frozen=True):
    mission_id: Id
    event: Event


class ChaserGuidance(msgspec.Struct, frozen=True, kw_only=True):
    chaser_id: Id
    phase: Phase
    position_m: Vec3
    acceleration_mps2: Vec3
    dt_s: NonNegative
    command: Annotated[tuple[int, int, int, int], Meta()] | None = None
    """(x_cm, y_cm, z_cm, speed_cmps) of the `go` sent this cycle in drone axes, if any."""


class GuidanceRecord(Message, kw_only=True, frozen=True):
    """One guidance cycle, for plots and recordings (APF frame)."""

    mission_id: Id
    cycle: Annotated[int, Meta(ge=0)]
    attractive_m: list[Vec3] = []
    repulsive_m: list[Vec3] = []
    ports_m: list[Vec3] = []
    centroid_m: Vec3 | None = None
    chasers: list[ChaserGuidance] = []
    inputs: dict[Text, Seq] = {}
    """What the cycle was computed from: per input stream, named by its key below the lab
    (`vision/<camera>/observation`, `tracker/chasers`, `tello/<drone>/status`, `tello/<drone>/reply`),
    the `header.seq` of the newest message of it the guidance core had been fed when the cycle ran. A
    recorder hears the same messages on its own subscription, in an order of its own, so its recording
    alone cannot say which side of a cycle a message fell on."""
    inputs_received_ns: dict[Text, Stamp] = {}
    """Per stream in `inputs`, when the APF received that newest message, on its clock: the receive time
    its staleness checks measured from."""
    cycle_ns: Stamp | None = None
    """The APF's clock when the cycle ran (`header.stamp_mono_ns` is when the record was published,
    after the cycle's commands). None from a producer of minor 2 or older."""


class MissionControl(Message, kw_only=True, frozen=True):
    """Starts or aborts a mission; the APF service answers with events."""

    mission_id: Id
    command: Literal["start", "abort"]
    chaser_ids: list[Id] = []
    preset: Literal["paper", "newer"] | msgspec.UnsetType = msgspec.UNSET
    """The docking preset for this mission. Unset (left off the wire, so a consumer of 1.0 reads its old
    default, "paper"): the one the APF service is configured with."""
    extra: dict[str, Finite] = {}


__all__ = [
    "ChaserGuidance",
    "ChaserOutcome",
    "Docked",
    "Event",
    "Failed",
    "Frozen",
    "GuidanceRecord",
    "Hold",
    "InspectionOrbit",
    "MissionControl",
    "MissionEvent",
    "MissionSummary",
    "Outcome",
    "Phase",
    "PhaseChanged",
]


class TargetMotion(Message, kw_only=True, frozen=True):
    """The APF's estimate of the target's motion from the fused detections of every camera: its centroid,
    attitude and rates in the APF frame, as of `capture_stamp_ns` (the newest frame that went into it).
    Consumers that act later propagate it with the rates (the APF does, to when its command will land)."""

    valid: bool
    """False while the estimator has too few frames (or lost the target): the fields then hold its last
    estimate, or the nominal pose before the first."""
    capture_stamp_ns: Stamp
    """Capture time of the newest frame in the estimate, on the cameras' clock (TargetObservation)."""
    centroid_m: Vec3
    velocity_mps: Vec3
    attitude_xyzw: Quat
    """Rotation target body -> APF (schemas.frames, `target`)."""
    angular_velocity_radps: Vec3
    """The body's angular velocity, APF frame."""
    attitude_sigma_rad: NonNegative = 0.0
    """One-sigma attitude uncertainty (the estimator's own)."""
    angular_velocity_sigma_radps: NonNegative = 0.0
    cameras: list[Id] = []
    """The cameras whose frames went into this estimate."""
