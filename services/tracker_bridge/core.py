"""The bridge's pure core: NatNet frames -> guarded, filtered chaser states in the APF frame.

No sockets, no clock: the caller passes each frame with its mocap time (seconds on Motive's clock,
from the mid-exposure stamp) and its mid-exposure time on the publisher's clock.

Per configured body, every frame:
- Motive's tracking-valid flag cleared, or the body absent -> no sample (counted `invalid`).
- A sample farther than min(v_max * dt, max_jump) + margin from the last good one is rejected
  (`jump_rejected`); the cap stops the gate from opening wide during a dropout:
  the paper's foil misread teleports a chaser's id onto the target.
- A body's first fix needs `acquire_frames` mutually consistent samples; one that reappears beyond
  the gate after samples were turned away needs `confirm_frames` (`reacquired`): a ghost that lasts
  less than that never gets in. After a plain pause (nothing turned away) a body resumes at once if it
  is where it could have flown meanwhile (`resumed`).
- No good sample for t_stale -> published with stale=True (last good pose, zero velocity).
- Velocity: finite difference on mocap time, exponentially smoothed (tau), restarted after a gap.
- Mocap time running back by more than t_stale (Motive restarted, a recording replayed from its
  start) is a new clock, not a late frame: every body acquires its fix again (`clock_reset`).
- A position farther than LAB_LIMIT_M (schemas.common) from the origin is no solve of a body in a lab (`invalid`).
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field
from typing import Annotated

import msgspec
from msgspec import Meta

from schemas.common import LAB_LIMIT_M
from schemas.tracker import RigidBodyState
from services.tracker_bridge.natnet.frame import FrameOfData
from services.tracker_bridge.natnet.model_def import ModelDefinitions

Vec = tuple[float, float, float]
TARGET_ID = "target"


Positive = Annotated[float, Meta(gt=0.0, le=1e6)]
Frames = Annotated[int, Meta(ge=1, le=10000)]


class TrackSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """How raw rigid-body samples become tracks: the jump gate, (re)acquisition, velocity, staleness."""

    v_max_mps: Positive = 3.0
    """Jump gate: a sample farther than v_max * dt + jump_margin_m from the last good one is rejected."""
    jump_margin_m: Annotated[float, Meta(ge=0.0, le=10.0)] = 0.05
    """The gate's allowance for mocap noise on top of v_max * dt."""
    max_jump_m: Annotated[float, Meta(gt=0.0, le=100.0)] = 0.5
    """However long the gap, a live track never moves further than this in one sample (a dropout
    must not open the gate for a ghost at the target's foil)."""
    t_stale_s: Positive = 0.5
    """A body without a good sample for this long is published as stale."""
    confirm_frames: Frames = 12
    """A body that reappears beyond the gate is accepted after this many mutually consistent frames."""
    acquire_frames: Frames = 3
    """A body's first fix needs this many mutually consistent frames (confirm_frames is for reappearing)."""
    velocity_tau_s: Annotated[float, Meta(ge=0.0, le=10.0)] = 0.04
    """Time constant of the exponential filter on finite-difference velocity; 0 = raw difference."""
    max_gap_s: Positive = 0.25
    """A gap in good samples longer than this restarts the velocity estimate."""


class CoreSettings(msgspec.Struct, frozen=True, kw_only=True):
    """Everything the core reads: which bodies, the Motive -> APF transform, and the track rules."""

    bodies: dict[str, str]
    """Motive rigid body name -> chaser id."""
    target_body: str = ""
    rotation: tuple[float, ...] = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
    translation: Vec = (0.0, 0.0, 0.0)
    track: TrackSettings = TrackSettings()


@dataclass
class _Track:
    position: Vec = (0.0, 0.0, 0.0)
    orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    velocity: Vec = (0.0, 0.0, 0.0)
    t_s: float = -math.inf
    error_m: float = 0.0
    has_fix: bool = False
    rejected: bool = False
    """A sample was turned away since the last good one (a ghost may be about)."""
    samples: int = 0
    candidate: list[tuple[Vec, float]] = field(default_factory=list)


def _distance(a: Vec, b: Vec) -> float:
    return math.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2)


def mocap_time_s(frame: FrameOfData, clock_frequency_hz: int) -> float:
    """Mid-exposure in seconds of Motive's clock; the software timestamp when stamps are absent."""
    suffix = frame.suffix
    if clock_frequency_hz > 0 and suffix.stamp_mid_exposure > 0:
        return suffix.stamp_mid_exposure / clock_frequency_hz
    return suffix.timestamp_s


def system_latency_s(frame: FrameOfData, clock_frequency_hz: int) -> float:
    """Motive's own latency: mid-exposure -> transmit (0 when the server sends no stamps)."""
    suffix = frame.suffix
    if clock_frequency_hz <= 0 or suffix.stamp_mid_exposure <= 0 or suffix.stamp_transmit < suffix.stamp_mid_exposure:
        return 0.0
    return (suffix.stamp_transmit - suffix.stamp_mid_exposure) / clock_frequency_hz


@dataclass
class FrameResult:
    chasers: list[RigidBodyState]
    target: RigidBodyState | None
    unknown_ids: set[int]


class TrackerCore:
    def __init__(self, settings: CoreSettings) -> None:
        self.settings = settings
        self.names: dict[int, str] = {}
        self.stats: Counter[str] = Counter()
        self._tracks: dict[str, _Track] = {}
        self._wanted = dict(settings.bodies)
        if settings.target_body:
            self._wanted[settings.target_body] = TARGET_ID

    def set_model_definitions(self, defs: ModelDefinitions) -> None:
        self.names = defs.rigid_body_names()

    # transforms ------------------------------------------------------------------------------
    def to_apf(self, p: Vec) -> Vec:
        r, t = self.settings.rotation, self.settings.translation
        return (
            r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + t[0],
            r[3] * p[0] + r[4] * p[1] + r[5] * p[2] + t[1],
            r[6] * p[0] + r[7] * p[1] + r[8] * p[2] + t[2],
        )

    def quat_to_apf(self, q: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        """R Q R^T is the rotation about R @ axis by the same angle: only the vector part turns."""
        r = self.settings.rotation
        x = r[0] * q[0] + r[1] * q[1] + r[2] * q[2]
        y = r[3] * q[0] + r[4] * q[1] + r[5] * q[2]
        z = r[6] * q[0] + r[7] * q[1] + r[8] * q[2]
        w = q[3]
        norm = math.sqrt(x * x + y * y + z * z + w * w)
        if not math.isfinite(norm) or norm < 1e-9:
            return (0.0, 0.0, 0.0, 1.0)
        sign = 1.0 if w >= 0 else -1.0
        return (sign * x / norm, sign * y / norm, sign * z / norm, sign * w / norm)

    # frames ----------------------------------------------------------------------------------
    def process(self, frame: FrameOfData, t_s: float, stamp_ns: int) -> FrameResult:
        seen: dict[str, tuple[Vec, tuple[float, float, float, float], float]] = {}
        unknown: set[int] = set()
        for body in frame.rigid_bodies:
            name = self.names.get(body.id)
            if name is None:
                unknown.add(body.id)
                continue
            if name not in self._wanted:
                continue
            if (
                not body.tracking_valid
                or not all(math.isfinite(v) for v in (*body.position, *body.orientation))
                or not all(abs(v) <= LAB_LIMIT_M for v in body.position)
            ):
                self.stats["invalid"] += 1
                continue
            seen[name] = (self.to_apf(body.position), self.quat_to_apf(body.orientation), body.mean_error_m)
        chasers: list[RigidBodyState] = []
        target = None
        for name, out_id in self._wanted.items():
            track = self._tracks.setdefault(name, _Track())
            sample = seen.get(name)
            accepted = sample is not None and self._update(track, sample, t_s)
            if sample is None and track.has_fix:
                self.stats["missing"] += 1
            if not track.has_fix:
                continue
            state = self._state(track, out_id, accepted, t_s, stamp_ns, frame.frame_number)
            if out_id == TARGET_ID:
                target = state
            else:
                chasers.append(state)
        if unknown:
            self.stats["unknown_ids"] += 1
        return FrameResult(chasers=chasers, target=target, unknown_ids=unknown)

    def _update(self, track: _Track, sample: tuple[Vec, tuple[float, float, float, float], float], t_s: float) -> bool:
        s = self.settings.track
        position, orientation, error = sample
        dt = t_s - track.t_s
        if track.has_fix and dt < -s.t_stale_s:
            self.stats["clock_reset"] += 1
            track.has_fix, track.samples, track.rejected, track.t_s = False, 0, False, -math.inf
            track.candidate.clear()
            dt = math.inf
        if track.has_fix and dt <= 0:
            # The same mocap instant again (a resent or bunched frame): still the fix it was, if it agrees.
            self.stats["duplicate"] += 1
            return dt == 0 and track.samples > 0 and _distance(position, track.position) <= s.jump_margin_m
        live = track.has_fix and dt <= s.t_stale_s
        if live and _distance(position, track.position) <= min(s.v_max_mps * dt, s.max_jump_m) + s.jump_margin_m:
            self._accept(track, position, orientation, error, t_s, dt)
            track.candidate.clear()
            return True
        if live:
            self.stats["jump_rejected"] += 1
            track.rejected = True
        elif (
            track.has_fix
            and not track.rejected
            and _distance(position, track.position) <= s.v_max_mps * dt + s.jump_margin_m
        ):
            # Nothing was turned away: the stream or Motive's solve paused, and the body is where it
            # could have flown meanwhile. Resume at once (a long confirmation is for suspected ghosts).
            self.stats["resumed"] += 1
            self._accept(track, position, orientation, error, t_s, dt)
            track.candidate.clear()
            return True
        if track.candidate:
            last_p, last_t = track.candidate[-1]
            gap = t_s - last_t
            if gap <= 0 or _distance(position, last_p) > s.v_max_mps * gap + s.jump_margin_m:
                track.candidate.clear()
        track.candidate.append((position, t_s))
        if len(track.candidate) < (s.confirm_frames if track.has_fix else s.acquire_frames):
            return False
        if track.has_fix:
            self.stats["reacquired"] += 1
        track.has_fix = True
        track.samples = 0
        track.candidate.clear()
        self._accept(track, position, orientation, error, t_s, math.inf)
        return True

    def _accept(
        self, track: _Track, p: Vec, q: tuple[float, float, float, float], error: float, t_s: float, dt: float
    ) -> None:
        s = self.settings.track
        if dt > s.max_gap_s or track.samples == 0:
            velocity: Vec = (0.0, 0.0, 0.0)
            track.samples = 1
        else:
            raw = ((p[0] - track.position[0]) / dt, (p[1] - track.position[1]) / dt, (p[2] - track.position[2]) / dt)
            alpha = 1.0 if s.velocity_tau_s <= 0 or track.samples == 1 else 1.0 - math.exp(-dt / s.velocity_tau_s)
            v = track.velocity
            velocity = (v[0] + alpha * (raw[0] - v[0]), v[1] + alpha * (raw[1] - v[1]), v[2] + alpha * (raw[2] - v[2]))
            track.samples += 1
        track.position, track.orientation, track.velocity = p, q, velocity
        track.t_s, track.error_m = t_s, error
        track.rejected = False

    def _state(
        self, track: _Track, out_id: str, accepted: bool, t_s: float, stamp_ns: int, frame_number: int
    ) -> RigidBodyState:
        stale = (t_s - track.t_s) > self.settings.track.t_stale_s
        return RigidBodyState(
            id=out_id,
            position_m=track.position,
            velocity_mps=(0.0, 0.0, 0.0) if stale else track.velocity,
            orientation_xyzw=track.orientation,
            tracking_valid=accepted,
            stale=stale,
            mean_marker_error_m=min(max(0.0, track.error_m), LAB_LIMIT_M) if math.isfinite(track.error_m) else 0.0,
            mocap_stamp_ns=max(0, stamp_ns),
            frame_number=max(0, frame_number),
        )
