"""The final approach (services/apf/final_approach.py): measured moves in to a stand-off off a free port's
face, and, in closed loop, docks that the newer checker (0.3 m for ten cycles) accepts at the face."""

from __future__ import annotations

import numpy as np
import pytest

from schemas.frames import WORLD_TO_APF
from schemas.mission import Docked
from services.apf.final_approach import FinalApproachSettings, plan_leg
from services.apf.integrate import apf_move_m
from services.apf.mission import MissionSettings
from services.apf.settings import GuidanceSettings
from tests.apf.scene import PointMassLab, box_distance
from tests.apf.test_closed_loop import LAYOUTS

PORTS = np.array([[0.25, 0.0, 0.0], [-0.25, 0.0, 0.0]])
NORMALS = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
SETTINGS = FinalApproachSettings()
FREE = [True, True]
HALF_FRAME_M = 0.09
"""The guarded Tello's half length."""


def flown(leg, yaw_rad: float = 0.0) -> np.ndarray:
    assert leg is not None and leg.go is not None
    return apf_move_m(yaw_rad, np.array(leg.go[:3], dtype=float))


def test_far_off_or_beside_the_face_the_field_flies() -> None:
    assert plan_leg(np.array([1.5, 0.0, 0.0]), 0.0, PORTS, NORMALS, FREE, SETTINGS) is None, "beyond range_m"
    # Within range of the +x port but 60 deg off its normal, out where the solar array stands: not in the cone.
    beside = PORTS[0] + 0.6 * np.array([np.cos(np.radians(60.0)), np.sin(np.radians(60.0)), 0.0])
    assert plan_leg(beside, 0.0, PORTS, NORMALS, FREE, SETTINGS) is None
    # Behind the face plane (under the body): never.
    assert plan_leg(np.array([0.2, 0.0, 0.5]), 0.0, PORTS, NORMALS, FREE, SETTINGS) is None


def test_first_to_the_approach_point_then_in_to_the_stand_off_then_it_holds() -> None:
    start = np.array([1.1, 0.3, -0.2])
    leg = plan_leg(start, 0.0, PORTS, NORMALS, FREE, SETTINGS)
    assert leg is not None and leg.port == 0
    np.testing.assert_allclose(leg.goal_m, [0.25 + SETTINGS.approach_m, 0.0, 0.0])
    np.testing.assert_allclose(start + flown(leg), leg.goal_m, atol=0.006)
    assert leg.go is not None and leg.go[3] == SETTINGS.speed_cmps
    at_approach = leg.goal_m
    leg = plan_leg(at_approach, 0.0, PORTS, NORMALS, FREE, SETTINGS)
    np.testing.assert_allclose(leg.goal_m, [0.25 + SETTINGS.standoff_m, 0.0, 0.0])
    np.testing.assert_allclose(at_approach + flown(leg), leg.goal_m, atol=0.006)
    assert leg.go is not None and leg.go[3] == SETTINGS.last_leg_speed_cmps < SETTINGS.speed_cmps
    held = plan_leg(leg.goal_m + np.array([0.03, 0.02, 0.0]), 0.0, PORTS, NORMALS, FREE, SETTINGS)
    assert held is not None and held.go is None, "within hold_m of the stand-off point it sends nothing"


def test_the_leg_is_flown_in_the_drone_s_own_axes_and_a_taken_port_is_skipped() -> None:
    start = np.array([-1.1, 0.2, 0.1])
    yaw = np.radians(70.0)
    leg = plan_leg(start, yaw, PORTS, NORMALS, FREE, SETTINGS)
    assert leg is not None and leg.port == 1
    np.testing.assert_allclose(start + flown(leg, yaw), leg.goal_m, atol=0.01)
    assert plan_leg(start, yaw, PORTS, NORMALS, [True, False], SETTINGS) is None, "its only port is taken"


def test_the_settings_keep_the_stand_off_outside_the_body_clearance_and_inside_the_approach_point() -> None:
    with pytest.raises(ValueError, match="standoff_m < approach_m"):
        FinalApproachSettings(standoff_m=0.6, approach_m=0.5)
    with pytest.raises(ValueError, match="body_clearance_m < standoff_m"):
        FinalApproachSettings(body_clearance_m=0.25, standoff_m=0.2)


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_under_the_newer_checker_every_chaser_docks_at_the_face_without_touching_it(name: str) -> None:
    lab = PointMassLab(LAYOUTS[name], settings=GuidanceSettings(mission=MissionSettings(preset="newer")))
    lab.run(max_s=120.0)
    assert lab.guidance.summary is not None
    assert {c.outcome for c in lab.guidance.summary.chasers} == {"docked"}
    docks = [e for e in lab.events if isinstance(e, Docked)]
    assert len(docks) == 3 and all(d.distance_m < 0.3 for d in docks), docks
    body = next(p for p in lab.geometry.parts() if p.part == "body")
    center, half = WORLD_TO_APF @ np.array(body.center_m), np.array(body.half_extents_m)
    for cid, path in lab.paths.items():
        airborne = [p for p in path if p[2] < 0.5]
        closest = min(box_distance(p, center, half) for p in airborne)
        assert closest > HALF_FRAME_M, f"{cid} came {closest:.2f} m from the body: its frame touched it"


def test_paper_guidance_flies_the_field_all_the_way() -> None:
    paper = GuidanceSettings(guidance="paper", final=FinalApproachSettings(enabled=True))
    assert not paper.final.enabled and paper.features()["final_approach"] is False


def test_it_holds_only_where_the_check_can_count_it() -> None:
    # At the stand-off point but 0.33 m from the face centre (the estimate a few cm off): beyond the newer
    # checker's 0.3 m it must not hold for ever, it backs out and comes in again.
    standoff = PORTS[0] + np.array([SETTINGS.standoff_m + 0.045, 0.0, 0.0])
    held = plan_leg(standoff, 0.0, PORTS, NORMALS, FREE, SETTINGS, hold_within_m=0.5)
    assert held is not None and held.go is None
    moved = plan_leg(standoff, 0.0, PORTS, NORMALS, FREE, SETTINGS, hold_within_m=0.3)
    assert moved is not None and moved.go is not None
    np.testing.assert_allclose(moved.goal_m, PORTS[0] + NORMALS[0] * SETTINGS.approach_m)


def test_a_leg_near_another_chaser_is_left_to_the_field() -> None:
    start = np.array([1.1, 0.0, 0.0])
    assert plan_leg(start, 0.0, PORTS, NORMALS, FREE, SETTINGS, np.array([[0.95, 0.1, 0.0]])) is None
    assert plan_leg(start, 0.0, PORTS, NORMALS, FREE, SETTINGS, np.array([[0.95, 1.0, 0.0]])) is not None


def test_the_guard_ignores_the_chaser_s_own_image_on_the_body_never_a_panel_near_it() -> None:
    from services.apf.guard import NONE, RETREAT, GuardSettings
    from services.apf.guard_step import plan_guard
    from services.apf.model import TargetModel

    chaser = np.array([[0.53, 0.0, 0.0]])  # 0.28 m off the +x face, docking
    normals = np.array([[1.0, 0.0, 0.0]])

    def model(panel: np.ndarray, body: np.ndarray) -> TargetModel:
        empty = np.zeros((0, 3))
        return TargetModel(empty, empty, PORTS, np.zeros(3), np.array([0.25, 0.2, 0.2]), ("cam0",), panel, body)

    def judged(panel: np.ndarray, body: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        no_move = np.zeros((1, 3))
        return plan_guard(model(panel, body), chaser, no_move, np.zeros(1), GuardSettings(), normals, (0.12, 0.15))

    phantom_body = np.array([[0.45, 0.05, 0.0]])  # a body detection's corner on the chaser itself
    verdict, _ = judged(np.zeros((0, 3)), phantom_body)
    assert verdict[0] == NONE
    panel_near = np.array([[0.5, 0.1, 0.0]])  # a panel tip swept 0.1 m from it
    verdict, instead = judged(panel_near, np.zeros((0, 3)))
    assert verdict[0] == RETREAT
    # It backs out along its port's normal.
    np.testing.assert_allclose(instead[0], [0.2, 0.0, 0.0])
