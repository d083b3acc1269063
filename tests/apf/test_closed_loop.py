"""Closed loop: the pure core flies ideal point-mass drones (each Go applied as a displacement).

Layouts after the paper's Table 2 (Scattered, R-bar, V-bar), 1.5-2.5 m from the lab mock-up
(sim.world.MockupGeometry: 0.5 x 0.4 x 0.4 m body, panels along +-y). Every chaser must dock with
the paper's preset, no two chasers may come within 0.25 m, and no chaser path may come within
KEEP_OUT_M of an inflated repulsive (panel, antenna, thruster) node or touch a panel.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from services.apf.mission import MissionSettings
from services.apf.model import build_target_model
from services.apf.settings import GuidanceSettings
from tests.apf.scene import PointMassLab, mockup_observation

LAYOUTS = {
    "scattered": {"d1": (1.9, 0.7, -0.6), "d2": (-1.7, 0.5, -0.4), "d3": (1.6, -0.4, 0.5)},
    "r_bar": {"d1": (0.5, 0.0, -1.6), "d2": (-0.5, 0.2, -1.9), "d3": (0.6, -0.4, -2.3)},
    "v_bar": {"d1": (1.5, 0.0, 0.0), "d2": (2.0, 0.3, -0.3), "d3": (-1.8, 0.0, -0.2)},
}
MIN_SEPARATION_M = 0.25
KEEP_OUT_M = 0.1
"""About the Tello's half width (18 cm wide, 9 cm tall)."""
PANEL_CLEARANCE_M = 0.09


def sampled(path: list[np.ndarray], steps: int = 8) -> np.ndarray:
    """Points along every straight move, not only its ends."""
    points = [a + (b - a) * t for a, b in itertools.pairwise(path) for t in np.linspace(0, 1, steps)]
    return np.array(points or path)


def fly(layout: dict, **mission) -> PointMassLab:
    lab = PointMassLab(layout, settings=GuidanceSettings(mission=MissionSettings(**mission)))
    lab.run(max_s=120.0)
    assert lab.guidance.summary is not None, "the mission must end"
    return lab


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_paper_layouts_dock_every_chaser_without_contact(name: str) -> None:
    lab = fly(LAYOUTS[name])
    outcomes = {c.chaser_id: c.outcome for c in lab.guidance.summary.chasers}
    assert outcomes == dict.fromkeys(LAYOUTS[name], "docked")
    assert lab.min_separation_m >= MIN_SEPARATION_M
    for c in lab.guidance.summary.chasers:
        assert c.time_to_dock_s is not None and c.time_to_dock_s > 0
    repulsive = build_target_model([mockup_observation()]).repulsive
    for cid, path in lab.paths.items():
        points = sampled(path)
        nearest = np.linalg.norm(points[:, None, :] - repulsive[None, :, :], axis=2).min()
        assert nearest > KEEP_OUT_M, f"{cid} passed {nearest:.3f} m from an inflated repulsive node"
    assert lab.panel_clearance_m() > PANEL_CLEARANCE_M


def test_orbit_mode_two_dock_and_the_third_holds_an_inspection_orbit() -> None:
    lab = fly(LAYOUTS["v_bar"], mode="orbit")
    outcomes = sorted(c.outcome for c in lab.guidance.summary.chasers)
    assert outcomes == ["docked", "docked", "inspection_orbit"]
    assert lab.min_separation_m >= MIN_SEPARATION_M


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_newer_preset_ends_every_mission_docked_or_in_orbit(name: str) -> None:
    lab = fly(LAYOUTS[name], preset="newer")
    outcomes = [c.outcome for c in lab.guidance.summary.chasers]
    assert set(outcomes) <= {"docked", "inspection_orbit"} and outcomes.count("docked") >= 2
    assert lab.min_separation_m >= MIN_SEPARATION_M
