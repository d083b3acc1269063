"""Per-chaser mission state machine (SPEC section 3: docking checker, inspection orbit, failures).

Phases: waiting (taking off) -> approaching <-> inspection_orbit, approaching -> docking -> docked,
any -> failed. Terminal: docked, failed, and an inspection orbit that is `settled` (stuck past the
timeout, or every port taken in orbit mode). Pure: times are plain seconds from the caller's clock,
and every transition returns the mission events it causes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Annotated, Literal

import msgspec
import numpy as np
from msgspec import Meta

from schemas.mission import (
    ChaserOutcome,
    Docked,
    Event,
    Failed,
    InspectionOrbit,
    Outcome,
    Phase,
    PhaseChanged,
)

MissionMode = Literal["lab", "orbit"]
Preset = Literal["paper", "newer"]

DOCKING_PRESETS: dict[str, tuple[float, int]] = {"paper": (0.5, 2), "newer": (0.3, 10)}
"""preset -> (r_dock_m, n_dock cycles): the paper's values and those of its newer version."""


STUCK_RESET_M = 0.4
"""Movement away from where a chaser got stuck that ends its inspection orbit (dt back to cycle_s): more
than one diagonal minimum move (0.35 m), so a chaser rocking between two points stays in orbit. Tied to
the Tello's minimum move, not to a lab."""
MAX_DT_DOUBLINGS = 3
"""How often a stuck chaser's dt doubles (the paper's boost out of a weak field): 8 x cycle_s at most, a
longer step than the tracker's gate would believe. Part of the algorithm, not of a lab."""

Seconds = Annotated[float, Meta(gt=0.0, le=1e5)]


class MissionSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The mission: cycle, docking checker, inspection orbit and the rules that fail a chaser."""

    cycle_s: Annotated[float, Meta(ge=0.01, le=10.0)] = 0.25
    """Guidance cycle: one command per chaser at most this often (the paper's 4 Hz)."""
    preset: Preset = "paper"
    """Docking checker: paper 0.5 m / 2 cycles, newer 0.3 m / 10 cycles (a MissionControl may name another)."""
    mode: MissionMode = "lab"
    """lab: a docked chaser lands and frees its port; orbit: it stays and occupies the port."""
    stuck_cycles: Annotated[int, Meta(ge=1, le=10000)] = 8
    """All-zero commands in a row before a chaser is marked inspection_orbit (and its dt doubles)."""
    stuck_timeout_s: Seconds = 15.0
    """Continuous time in inspection orbit after which the chaser ends there."""
    t_stale_s: Seconds = 1.0
    """A chaser state older than this is not moved on."""
    t_fail_s: Seconds = 3.0
    """Lost tracking (mocap frames arrive, without the chaser) or its drone's link down for longer than
    this fails the chaser."""
    t_outage_s: Seconds = 10.0
    """A feed silent altogether (no drone status: the gateway is down; no mocap frame: the tracker bridge
    is down) for longer than this fails the chaser. Shorter, guidance holds: it sends nothing on stale
    data, so a service its supervisor restarts within a few seconds is held through. 10 s: a Tello lands
    itself 15 s after its last command, and a gateway that is down sends none, so failing at 10 s leaves
    the restarted gateway 5 s to carry the chaser's Land before the drone comes down on its own."""
    takeoff_timeout_s: Seconds = 20.0
    """A chaser not airborne this long after its takeoff was sent fails."""
    battery_min_pct: Annotated[int, Meta(ge=0, le=100)] = 10
    """A chaser whose battery reads below this is landed and fails."""
    max_command_errors: Annotated[int, Meta(ge=1, le=1000)] = 2
    """Consecutive `error` / `timeout` replies that fail a chaser."""
    pending_timeout_s: Seconds = 10.0
    """A command with no reply for this long no longer blocks the next one."""
    mission_timeout_s: Seconds = 420.0
    """The mission ends (every chaser still flying lands) after this long."""
    land_at_end: bool = True
    """Land every chaser still flying when the mission ends."""
    reversal_is_stuck: bool = True
    """A command that exactly undoes the previous one (the chaser rocks between two points, the discrete
    field's version of the paper's mock Lagrange point) counts as a stuck cycle. MARVIN-Z's: the paper
    counts only a field too weak for a minimum move; off under `guidance = "paper"`."""

    def __post_init__(self) -> None:
        for name in (
            "cycle_s",
            "stuck_timeout_s",
            "t_stale_s",
            "t_fail_s",
            "t_outage_s",
            "takeoff_timeout_s",
            "mission_timeout_s",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"Expected {name} > 0, got {value} - at MissionSettings.{name}")
        if self.stuck_cycles < 1 or self.max_command_errors < 1:
            raise ValueError(
                "Expected stuck_cycles >= 1, max_command_errors >= 1, got "
                f"{self.stuck_cycles}, {self.max_command_errors} - at MissionSettings"
            )

    @property
    def r_dock_m(self) -> float:
        return DOCKING_PRESETS[self.preset][0]

    @property
    def n_dock(self) -> int:
        return DOCKING_PRESETS[self.preset][1]


TERMINAL: frozenset[str] = frozenset({"docked", "failed"})
AIRBORNE: frozenset[str] = frozenset({"approaching", "docking", "inspection_orbit"})


@dataclass
class ChaserProgress:
    """Everything the mission remembers about one chaser."""

    chaser_id: str
    dt_s: float
    phase: Phase = "waiting"
    phase_since_s: float = 0.0
    settled: bool = False
    """An inspection orbit that is final."""
    reason: str = ""
    stuck_cycles: int = 0
    stuck_anchor: np.ndarray | None = None
    dt_doublings: int = 0
    dock_cycles: int = 0
    dock_port: int | None = None
    docked_port: int | None = None
    time_to_dock_s: float | None = None
    min_separation_m: float = math.inf
    command_errors: int = 0
    last_error: str = ""
    last_go: tuple[int, int, int] | None = None
    pending_id: int | None = None
    pending_since_s: float = 0.0
    landing_sent: bool = False
    landing_spot: tuple[float, float] | None = None
    """Lab mode: the APF x, y a docked chaser will come down at (the end of its move there, or where it
    was told to land); the others keep their landings clear of it."""
    departures: int = 0
    """Lab mode: moves a docked chaser made to where it may land (out of the target's swept circle,
    clear of the others)."""
    path: list[tuple[float, float, float]] = field(default_factory=list)

    @property
    def finished(self) -> bool:
        return self.phase in TERMINAL or (self.phase == "inspection_orbit" and self.settled)

    def enter(self, phase: Phase, now_s: float, reason: str) -> list[Event]:
        if phase == self.phase:
            return []
        previous, self.phase, self.phase_since_s = self.phase, phase, now_s
        self.reason = reason
        return [PhaseChanged(chaser_id=self.chaser_id, previous=previous, phase=phase, reason=reason[:1024])]

    def fail(self, now_s: float, reason: str) -> list[Event]:
        if self.phase == "failed":
            return []
        self.dock_cycles, self.dock_port = 0, None
        return [*self.enter("failed", now_s, reason), Failed(chaser_id=self.chaser_id, reason=reason[:1024])]

    def outcome(self, mission_over_reason: str = "") -> ChaserOutcome:
        outcome: Outcome
        if self.phase == "docked":
            outcome = "docked"
        elif self.phase == "failed":
            outcome = "failed"
        elif self.phase == "inspection_orbit":
            outcome = "inspection_orbit"
        else:
            outcome = "unfinished"
        reason = self.reason if outcome != "unfinished" else (mission_over_reason or self.reason)
        separation = self.min_separation_m if math.isfinite(self.min_separation_m) else None
        return ChaserOutcome(
            chaser_id=self.chaser_id,
            outcome=outcome,
            reason=reason[:1024],
            time_to_dock_s=self.time_to_dock_s,
            min_separation_m=separation,
        )


def note_stuck(progress: ChaserProgress, position: np.ndarray, now_s: float, settings: MissionSettings) -> list[Event]:
    """One all-zero command: count it; a full streak starts (or deepens) an inspection orbit."""
    progress.stuck_cycles += 1
    if progress.stuck_cycles % settings.stuck_cycles != 0:
        return []
    events: list[Event] = []
    if progress.phase == "approaching":
        progress.stuck_anchor = position.copy()
        events += progress.enter("inspection_orbit", now_s, f"stuck for {progress.stuck_cycles} cycles")
    if progress.phase == "inspection_orbit" and progress.dt_doublings < MAX_DT_DOUBLINGS:
        # Boost the position change: the field is too weak here for a minimum move (the paper's fix).
        progress.dt_doublings += 1
        progress.dt_s = settings.cycle_s * 2.0**progress.dt_doublings
        events.append(
            InspectionOrbit(chaser_id=progress.chaser_id, stuck_cycles=progress.stuck_cycles, dt_s=progress.dt_s)
        )
    return events


def note_moved(progress: ChaserProgress) -> None:
    """A command was produced: the stuck streak is broken (dt stays until the chaser has really moved)."""
    progress.stuck_cycles = 0


def check_orbit_exit(
    progress: ChaserProgress, position: np.ndarray, now_s: float, settings: MissionSettings
) -> list[Event]:
    """Leave a (non-final) inspection orbit on real movement, or settle in it after the timeout."""
    if progress.phase != "inspection_orbit" or progress.settled:
        return []
    anchor = progress.stuck_anchor
    if anchor is not None and float(np.linalg.norm(position - anchor)) > STUCK_RESET_M:
        progress.dt_s, progress.dt_doublings, progress.stuck_cycles = settings.cycle_s, 0, 0
        progress.stuck_anchor = None
        return progress.enter("approaching", now_s, "moved out of the inspection orbit")
    if now_s - progress.phase_since_s >= settings.stuck_timeout_s:
        progress.settled = True
        progress.reason = f"stuck for {now_s - progress.phase_since_s:.1f} s"
        return [
            PhaseChanged(
                chaser_id=progress.chaser_id,
                previous="inspection_orbit",
                phase="inspection_orbit",
                reason=f"final: {progress.reason}",
            )
        ]
    return []


def assign_ports(
    positions: dict[str, np.ndarray], ports: np.ndarray, free: list[bool], r_dock_m: float
) -> dict[str, tuple[int, float]]:
    """Docking checker: chaser -> (port, distance) for chasers within r_dock of a free port.

    Each free port goes to its nearest chaser; a chaser takes its nearest free port.
    """
    if not positions or len(ports) == 0:
        return {}
    ids = list(positions)
    stacked = np.array([positions[i] for i in ids])
    distance = np.linalg.norm(stacked[:, None, :] - ports[None, :, :], axis=2)
    distance[:, ~np.asarray(free, dtype=bool)] = np.inf
    claims: dict[str, tuple[int, float]] = {}
    taken: set[int] = set()
    for flat in np.argsort(distance, axis=None):
        row, port = divmod(int(flat), len(ports))
        d = float(distance[row, port])
        if d >= r_dock_m:
            break
        if ids[row] in claims or port in taken:
            continue
        claims[ids[row]] = (port, d)
        taken.add(port)
    return claims


def dock_progress(
    progress: ChaserProgress, claim: tuple[int, float] | None, now_s: float, started_s: float, settings: MissionSettings
) -> list[Event]:
    """Advance one chaser's docking count; returns events (Docked when n_dock cycles are reached)."""
    if claim is None:
        if progress.phase == "docking":
            progress.dock_cycles, progress.dock_port = 0, None
            return progress.enter("approaching", now_s, "left the docking range")
        return []
    port, distance = claim
    events: list[Event] = []
    if progress.phase != "docking" or progress.dock_port != port:
        progress.dock_cycles, progress.dock_port = 0, port
        if progress.phase == "inspection_orbit":
            progress.dt_s, progress.dt_doublings, progress.stuck_anchor = settings.cycle_s, 0, None
        events += progress.enter("docking", now_s, f"within {settings.r_dock_m} m of port {port}")
    progress.dock_cycles += 1
    if progress.dock_cycles >= settings.n_dock:
        progress.docked_port = port
        progress.time_to_dock_s = max(0.0, now_s - started_s)
        events += progress.enter("docked", now_s, f"port {port}")
        events.append(
            Docked(chaser_id=progress.chaser_id, port=port, distance_m=distance, time_to_dock_s=progress.time_to_dock_s)
        )
    return events


__all__ = [
    "AIRBORNE",
    "DOCKING_PRESETS",
    "TERMINAL",
    "ChaserProgress",
    "MissionMode",
    "MissionSettings",
    "Preset",
    "assign_ports",
    "check_orbit_exit",
    "dock_progress",
    "note_moved",
    "note_stuck",
]
