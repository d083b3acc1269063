"""No move takes a drone below MIN_HEIGHT_CM: the field knows no floor, and under a target 1 m up it flew
chasers down 20 cm a move until they sat on it, read height 0 and were failed "down on its own"."""

from __future__ import annotations

import itertools

import numpy as np

from schemas.tello import Go
from services.apf.guidance import Guidance
from services.apf.integrate import MIN_HEIGHT_CM, above_floor
from services.apf.settings import GuidanceSettings
from sim.sample_messages import chaser_states, mockup_observation, status

ABOVE_THE_PORT = np.array([1.0, 0.0, -0.8])
"""In front of the +x port and 0.8 m above it (APF z points down): the field pulls the chaser down."""


def test_a_downward_part_that_would_end_below_the_floor_margin_is_dropped() -> None:
    commands = np.array([[20, 0, -20, 100], [0, 0, -20, 100], [20, 20, -20, 100], [0, 0, 20, 100]])
    heights = np.array([MIN_HEIGHT_CM + 19, MIN_HEIGHT_CM + 19, MIN_HEIGHT_CM + 20, 0.0])
    kept, moving = above_floor(commands, np.ones(4, dtype=bool), heights)
    assert kept.tolist() == [[20, 0, 0, 100], [0, 0, 0, 0], [20, 20, -20, 100], [0, 0, 20, 100]]
    assert moving.tolist() == [True, False, True, True]
    unknown, _ = above_floor(commands, np.ones(4, dtype=bool), np.full(4, np.nan))
    assert (unknown == commands).all()


def _first_go(height_cm: int, mode: str) -> Go:
    guidance = Guidance(GuidanceSettings(guidance=mode), itertools.count(1))
    guidance.start("m", ["d1"], 0.0)
    guidance.on_observation(mockup_observation(), 1.0)
    guidance.on_chasers(chaser_states({"d1": ABOVE_THE_PORT}), 1.0)
    guidance.on_status(status("d1", last_command_id=guidance.last_issued_id, height_cm=height_cm), 1.0)
    gos = [c.action for c in guidance.cycle(1.0).commands if isinstance(c.action, Go)]
    assert len(gos) == 1
    return gos[0]


def test_guidance_never_flies_a_low_chaser_into_the_floor() -> None:
    for mode in ("full", "paper"):
        assert _first_go(150, mode).z_cm == -20, "high enough: the field's move down as it is"
        low = _first_go(MIN_HEIGHT_CM + 10, mode)
        assert low.z_cm == 0 and (low.x_cm, low.y_cm) != (0, 0)


def test_a_go_left_under_the_minimum_move_by_the_floor_rule_is_no_go() -> None:
    # A scaled-up diagonal (7, 7, -20) near the floor: without its z it is no move a Tello accepts.
    kept, moving = above_floor(np.array([[7, 7, -20, 100]]), np.array([True]), np.array([35.0]))
    assert not moving[0] and (kept[0] == 0).all()
