"""Ground truth the campaign judges by (not what the services believe): separations and contacts."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sim.world import World

CONTACT_CHASER_M = 0.25
"""Two chasers closer than this (centre to centre) have touched."""
DRONE_RADIUS_M = 0.07
"""Half the diagonal of a Tello Talent's 98 x 92.5 mm footprint (prop guards included)."""
PANEL_CONTACT_M = DRONE_RADIUS_M
"""A chaser centre this close to any part's box (body, panel, antenna, thruster) has touched it;
docked chasers are exempt (docking is the contact the mission wants)."""
AIRBORNE_M = 0.05


def _distance_to_box(point: np.ndarray, center: np.ndarray, rotation: np.ndarray, half: np.ndarray) -> float:
    local = rotation.T @ (point - center)
    outside = np.maximum(np.abs(local) - half, 0.0)
    return float(np.linalg.norm(outside))


@dataclass
class TruthRecorder:
    """Called under the world lock after steps; samples every `period_s` of simulated time."""

    world: World
    period_s: float = 0.05
    min_pair_m: dict[str, float] = field(default_factory=dict)
    min_panel_m: dict[str, float] = field(default_factory=dict)
    contacts: list[str] = field(default_factory=list)
    paths: dict[str, list[tuple[float, float, float, float]]] = field(default_factory=dict)
    retired: set[str] = field(default_factory=set)
    """Docked chasers: attached to the target (and then landing from it), no longer judged for contact."""
    _next_s: float = 0.0

    def retire(self, drone_id: str) -> None:
        self.retired.add(drone_id)

    def sample(self) -> None:
        if self.world.time_s < self._next_s:
            return
        self._next_s = self.world.time_s + self.period_s
        floor = -self.world.floor_depth_m
        airborne = {
            k: np.asarray(d.position_m, dtype=float)
            for k, d in self.world.drones.items()
            if d.position_m[2] - floor > AIRBORNE_M
        }
        for drone_id, position in airborne.items():
            self.paths.setdefault(drone_id, []).append((self.world.time_s, *map(float, position)))
        airborne = {k: p for k, p in airborne.items() if k not in self.retired}
        ids = sorted(airborne)
        for i, a in enumerate(ids):
            for b in ids[i + 1 :]:
                gap = float(np.linalg.norm(airborne[a] - airborne[b]))
                for k in (a, b):
                    self.min_pair_m[k] = min(self.min_pair_m.get(k, math.inf), gap)
                if gap < CONTACT_CHASER_M:
                    self._contact(f"{a}-{b} {gap:.2f} m at t={self.world.time_s:.1f} s")
        parts = [(p.part, c, r, np.asarray(p.half_extents_m)) for p, c, r in self.world.target.parts_world()]
        for drone_id, position in airborne.items():
            gaps = {part: math.inf for part, *_ in parts}
            for part, c, r, h in parts:
                gaps[part] = min(gaps[part], _distance_to_box(position, c, r, h))
            self.min_panel_m[drone_id] = min(
                self.min_panel_m.get(drone_id, math.inf), gaps.get("solar_panel", math.inf)
            )
            for part, gap in gaps.items():
                if gap < PANEL_CONTACT_M:
                    self._contact(f"{drone_id}-{part} {gap:.2f} m at t={self.world.time_s:.1f} s")

    def _contact(self, text: str) -> None:
        # One line per pair is enough; a hover next to a panel would otherwise flood the list.
        pair = text.split(" ", 1)[0]
        if not any(c.startswith(pair + " ") for c in self.contacts):
            self.contacts.append(text)
