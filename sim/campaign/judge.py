"""The truth judge: each dock guidance reports, scored from the simulated world instead of guidance's belief.

Guidance docks against its own estimate of the ports (inflated with the other nodes, a body face's width
off the truth at times). The judge looks at the world at the instant guidance says `Docked`: how far the
chaser's true centre is from the nearest true port (a +-x face centre of the mock-up as built), how far it
stands off that face, how fast it moves, and whether it stayed within the preset's range over the hold that
led to the event. A chaser is docked by the truth only when it was within range at the event and all
through the hold.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from services.apf.mission import DOCKING_PRESETS, MissionSettings
from sim.world import World

HISTORY_S = 5.0
"""Simulated seconds of the world the judge keeps: twice the longest hold (newer: 10 cycles of 0.25 s)."""
SAMPLE_PERIOD_S = 0.05
"""The judge samples the world this often (simulated): five samples over the paper's 0.25 s hold."""
FACES = ("+x", "-x")
"""The docking ports: the centres of the body's +x and -x faces (the paper's docking faces)."""


class CrashRecord(Protocol):
    """What the world records of a crash (`World.crashes`): who, what it hit, when (simulated seconds)."""

    @property
    def drone_id(self) -> str: ...

    @property
    def what(self) -> str: ...

    @property
    def time_s(self) -> float: ...


@dataclass(frozen=True)
class DockTruth:
    """The world at the instant guidance said a chaser docked."""

    drone_id: str
    preset: str
    time_s: float
    """World time of the event (simulated seconds)."""
    face: str
    """The true port nearest the chaser at the event ("+x" or "-x")."""
    distance_m: float
    """Chaser centre to that port (the face centre)."""
    standoff_m: float
    """Chaser centre to the face's plane along its outward normal (negative: inside the body)."""
    speed_mps: float
    """Norm of the chaser's true velocity."""
    closing_speed_mps: float
    """The chaser's true velocity towards the face (along the inward normal): positive while closing in."""
    range_m: float
    """The preset's docking range."""
    hold_s: float
    """The preset's hold: the span of its checks, (cycles - 1) times the mission's cycle (paper 0.25 s,
    newer 2.25 s)."""
    hold_max_distance_m: float
    """The farthest the chaser stood from the same port over the hold and at the event."""

    @property
    def in_range(self) -> bool:
        return self.distance_m < self.range_m

    @property
    def held(self) -> bool:
        return self.hold_max_distance_m < self.range_m

    @property
    def docked(self) -> bool:
        return self.in_range and self.held

    def reason(self) -> str:
        """Why the truth disagrees (empty when it agrees), with the numbers."""
        if not self.in_range:
            return f"truth: {self.distance_m:.2f} m from the port (range {self.range_m:g} m)"
        if not self.held:
            return (
                f"truth: {self.hold_max_distance_m:.2f} m from the port during the {self.hold_s:g} s hold "
                f"(range {self.range_m:g} m)"
            )
        return ""

    def to_json(self) -> dict:
        return {
            "preset": self.preset,
            "time_s": round(self.time_s, 3),
            "face": self.face,
            "distance_m": round(self.distance_m, 3),
            "standoff_m": round(self.standoff_m, 3),
            "speed_mps": round(self.speed_mps, 3),
            "closing_speed_mps": round(self.closing_speed_mps, 3),
            "range_m": self.range_m,
            "hold_s": self.hold_s,
            "hold_max_distance_m": round(self.hold_max_distance_m, 3),
            "docked": self.docked,
        }


@dataclass(frozen=True)
class _Sample:
    time_s: float
    ports: np.ndarray
    """(2, 3): the +x and -x face centres, world frame."""
    positions: dict[str, np.ndarray]


@dataclass
class DockingJudge:
    """Called under the world lock: `sample` after steps (a step hook, as TruthRecorder.sample), and
    `on_docked` when guidance reports a Docked event."""

    world: World
    cycle_s: float = field(default_factory=lambda: MissionSettings().cycle_s)
    """The guidance cycle the presets' hold counts in."""
    period_s: float = SAMPLE_PERIOD_S
    history_s: float = HISTORY_S
    docks: dict[str, DockTruth] = field(default_factory=dict)
    """Per chaser, the first Docked event guidance reported, as the truth saw it."""
    _history: deque[_Sample] = field(default_factory=deque)
    _next_s: float = -np.inf

    def _ports_and_normals(self) -> tuple[np.ndarray, np.ndarray]:
        target = self.world.target
        half_x = target.geometry.body_size_m[0] / 2
        ports = np.array([target.to_world(np.array([sign * half_x, 0.0, 0.0])) for sign in (1.0, -1.0)])
        normals = np.array([sign * target.rotation[:, 0] for sign in (1.0, -1.0)])
        return ports, normals

    def _now(self) -> _Sample:
        ports, _ = self._ports_and_normals()
        positions = {k: np.array(d.position_m, dtype=float) for k, d in self.world.drones.items()}
        return _Sample(self.world.time_s, ports, positions)

    def sample(self) -> None:
        now = self.world.time_s
        if now < self._next_s:
            return
        self._next_s = now + self.period_s
        self._history.append(self._now())
        while self._history and self._history[0].time_s < now - self.history_s:
            self._history.popleft()

    def on_docked(self, drone_id: str, preset: str) -> DockTruth:
        """The truth of guidance's `Docked` for `drone_id` now, judged at `preset`'s range and hold; the
        first per chaser is kept in `docks`."""
        range_m, cycles = DOCKING_PRESETS[preset]
        # n checks of the checker, one a cycle, span n - 1 cycles: from the first that found it in range to
        # the event. Before that nothing was claimed; over it the truth holds continuously, not at the checks.
        hold_s = (cycles - 1) * self.cycle_s
        drone = self.world.drones[drone_id]
        position = np.array(drone.position_m, dtype=float)
        velocity = np.array(drone.velocity_mps, dtype=float)
        ports, normals = self._ports_and_normals()
        distances = np.linalg.norm(ports - position, axis=1)
        port = int(np.argmin(distances))
        now = self.world.time_s
        held = [
            float(np.linalg.norm(s.ports[port] - s.positions[drone_id]))
            for s in self._history
            if s.time_s >= now - hold_s - 1e-9 and drone_id in s.positions
        ]
        record = DockTruth(
            drone_id=drone_id,
            preset=preset,
            time_s=now,
            face=FACES[port],
            distance_m=float(distances[port]),
            standoff_m=float((position - ports[port]) @ normals[port]),
            speed_mps=float(np.linalg.norm(velocity)),
            closing_speed_mps=float(-velocity @ normals[port]),
            range_m=range_m,
            hold_s=hold_s,
            hold_max_distance_m=max([float(distances[port]), *held]),
        )
        self.docks.setdefault(drone_id, record)
        return record


def first_crashes(crashes: Iterable[CrashRecord]) -> dict[str, CrashRecord]:
    """Per drone, its earliest crash (a crash ends a flight: any later record is of the fall)."""
    first: dict[str, CrashRecord] = {}
    for crash in sorted(crashes, key=lambda c: c.time_s):
        first.setdefault(crash.drone_id, crash)
    return first


def judged_outcome(
    guidance_outcome: str, guidance_reason: str, dock: DockTruth | None, crash: CrashRecord | None
) -> tuple[str, str]:
    """(outcome, reason) by the truth: docked only when guidance said so and the world agrees; a crash fails
    a chaser unless it came after the dock it had already made."""
    docked = guidance_outcome == "docked"
    if crash is not None and not (docked and dock is not None and dock.docked and crash.time_s > dock.time_s):
        return "failed", f"crash: {crash.what}"
    if not docked:
        return guidance_outcome, guidance_reason
    if dock is None:
        return "failed", "truth: no record of the dock"
    if not dock.docked:
        return "failed", dock.reason()
    return "docked", guidance_reason


def percentiles(values: Iterable[float]) -> dict[str, float | None]:
    """p50, p95 and max (nearest rank), None without any value."""
    ordered = sorted(values)
    if not ordered:
        return {"p50": None, "p95": None, "max": None}
    p50, p95 = (ordered[min(len(ordered) - 1, int(q * len(ordered)))] for q in (0.5, 0.95))
    return {"p50": round(p50, 3), "p95": round(p95, 3), "max": round(ordered[-1], 3)}


__all__ = [
    "FACES",
    "HISTORY_S",
    "SAMPLE_PERIOD_S",
    "CrashRecord",
    "DockTruth",
    "DockingJudge",
    "first_crashes",
    "judged_outcome",
    "percentiles",
]
