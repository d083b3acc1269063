"""The campaign's ground truth: what counts as a contact, judged on the world, not on the services."""

from __future__ import annotations

import numpy as np

from sim.campaign.truth import TruthRecorder
from sim.drone import TelloDrone
from sim.world import World


def _hovering_at(world: World, where: np.ndarray) -> TruthRecorder:
    drone = TelloDrone("d1", tuple(map(float, where)), np.random.default_rng(0), floor_z_m=-world.floor_depth_m)
    drone.mode = "hovering"  # in the air, holding its position
    world.drones["d1"] = drone
    truth = TruthRecorder(world)
    world.step(0.01)
    truth.sample()
    return truth


def _near_a_panel(gap_m: float, axis: str) -> TruthRecorder:
    """The drone's centre `gap_m` from the +y panel's face (z, its thin axis) or its tip (y)."""
    world = World()
    part, center, rotation = next(p for p in world.target.parts_world() if p[0].part == "solar_panel")
    k = {"y": 1, "z": 2}[axis]
    return _hovering_at(world, center + rotation[:, k] * (part.half_extents_m[k] + gap_m))


def test_a_tello_touches_a_panel_by_its_box_9_cm_tall_and_18_cm_wide() -> None:
    # Above the panel the 9 cm tall guard reaches 4.5 cm down; beside its tip the 18 cm frame reaches 9 cm.
    assert [c.what for c in _near_a_panel(0.04, "z").found] == ["solar_panel"]
    assert _near_a_panel(0.05, "z").found == []
    assert [c.what for c in _near_a_panel(0.08, "y").found] == ["solar_panel"]
    assert _near_a_panel(0.10, "y").found == []


def test_a_contact_is_the_crash_it_caused_with_its_speed() -> None:
    truth = _near_a_panel(0.04, "z")
    assert [(c.drone_id, c.what) for c in truth.crashes] == [("d1", "solar_panel")]
    assert str(truth.found[0]) == "d1-solar_panel crash at 0.00 m/s, t=0.0 s"
    assert truth.crash_outcomes() == {"d1": "crash: solar_panel"}


def test_touching_the_body_near_a_port_is_no_longer_exempt() -> None:
    # 15 cm off the +x face's centre (inside the old 0.3 m zone), off its 10 cm docking fixture: a crash.
    world = World()
    truth = _hovering_at(world, np.array([0.25 + 0.085, 0.15, 0.0]))
    assert [c.what for c in truth.found] == ["body"]
