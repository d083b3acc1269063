"""Ground truth the campaign judges by (not what the services believe): separations, contacts and crashes."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sim.collision import CHASER_PREFIX, Crash, DockingTouch
from sim.world import World

AIRBORNE_M = 0.05
"""A drone this far above the floor is in the air (its path and separations are recorded)."""


def _distance_to_box(point: np.ndarray, center: np.ndarray, rotation: np.ndarray, half: np.ndarray) -> float:
    local = rotation.T @ (point - center)
    outside = np.maximum(np.abs(local) - half, 0.0)
    return float(np.linalg.norm(outside))


@dataclass(frozen=True)
class Contact:
    """A touch that was not a docking touch, from the world's collision model (`sim.collision`). Only a flying
    drone's touches count, and each ends its flight: every contact is a crash."""

    time_s: float
    drones: tuple[str, ...]
    what: str
    """The part's class, "platform", "wall", "ceiling", "floor", or "chaser" (two drones)."""
    speed_mps: float
    """Speed relative to what was hit."""

    def __str__(self) -> str:
        return f"{'-'.join(self.drones)}-{self.what} crash at {self.speed_mps:.2f} m/s, t={self.time_s:.1f} s"


@dataclass
class TruthRecorder:
    """Called under the world lock after steps; samples every `period_s` of simulated time.

    Contacts come from the world's collision model, every step, not sampled: a chaser's box touching a part, the
    platform's post, a wall, the ceiling, the floor outside a landing, or another chaser, anything but a
    docking touch (a slow touch of a docking port, `docking_touches`). Each such touch crashes the drone
    (`crashes`). Two chasers touching are one contact (both crash). A docked chaser counts until it is down: it
    flies out of the target's way and lands in the lab, among the parts and the others.

    Separations (`min_pair_m`, centre to centre) and the closest approach to a panel (`min_panel_m`, centre to
    the panel's box) are sampled.
    """

    world: World
    period_s: float = 0.05
    min_pair_m: dict[str, float] = field(default_factory=dict)
    min_panel_m: dict[str, float] = field(default_factory=dict)
    found: list[Contact] = field(default_factory=list)
    paths: dict[str, list[tuple[float, float, float, float]]] = field(default_factory=dict)
    _next_s: float = 0.0
    _crashes_read: int = 0

    @property
    def contacts(self) -> list[str]:
        self._read_crashes()
        return [str(c) for c in self.found]

    @property
    def crashes(self) -> list[Crash]:
        """The world's crashes so far (each a `sim.collision.Crash`: time_s, drone_id, what, speed_mps)."""
        return list(self.world.crashes)

    @property
    def docking_touches(self) -> list[DockingTouch]:
        return list(self.world.docking_touches)

    def crash_outcomes(self) -> dict[str, str]:
        """Each crashed drone's failure as the campaign states it: "crash: <what it hit>"."""
        return {crash.drone_id: f"crash: {crash.what}" for crash in self.world.crashes}

    def sample(self) -> None:
        self._read_crashes()
        if self.world.time_s < self._next_s:
            return
        now = self.world.time_s
        self._next_s = now + self.period_s
        floor = -self.world.floor_depth_m
        airborne = {
            k: np.asarray(d.position_m, dtype=float)
            for k, d in self.world.drones.items()
            if d.position_m[2] - floor > AIRBORNE_M
        }
        for drone_id, position in airborne.items():
            self.paths.setdefault(drone_id, []).append((now, *map(float, position)))
        ids = sorted(airborne)
        for i, a in enumerate(ids):
            for b in ids[i + 1 :]:
                gap = float(np.linalg.norm(airborne[a] - airborne[b]))
                for k in (a, b):
                    self.min_pair_m[k] = min(self.min_pair_m.get(k, math.inf), gap)
        panels = [(p, c, r) for p, c, r in self.world.target.parts_world() if p.part == "solar_panel"]
        for drone_id, position in airborne.items():
            for part, center, rot in panels:
                gap = _distance_to_box(position, center, rot, np.asarray(part.half_extents_m))
                self.min_panel_m[drone_id] = min(self.min_panel_m.get(drone_id, math.inf), gap)

    def _read_crashes(self) -> None:
        crashes = self.world.crashes
        for crash in crashes[self._crashes_read :]:
            if crash.what.startswith(CHASER_PREFIX):
                pair = tuple(sorted((crash.drone_id, crash.what.removeprefix(CHASER_PREFIX))))
                self._contact(Contact(crash.time_s, pair, "chaser", crash.speed_mps))
            else:
                self._contact(Contact(crash.time_s, (crash.drone_id,), crash.what, crash.speed_mps))
        self._crashes_read = len(crashes)

    def _contact(self, contact: Contact) -> None:
        # One per pair is enough: both chasers of a touch report it.
        if not any(c.drones == contact.drones and c.what == contact.what for c in self.found):
            self.found.append(contact)
