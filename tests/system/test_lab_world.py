"""The campaign's world options and its comparison with the paper, without the services."""

from __future__ import annotations

import numpy as np
import pytest

from sim.campaign.labsetup import LabWorld, build_world, parse_target_at
from sim.campaign.report import comparison, format_table
from sim.campaign.results import DroneResult, TestResult
from sim.campaign.scenarios import TABLE_2, scenario_for
from sim.natnet.frames import TARGET_NAME, snapshot
from sim.world import MockupGeometry


def test_a_target_placed_elsewhere_moves_its_parts_its_mocap_body_and_the_layout_with_it() -> None:
    scenario = scenario_for(8, faults="none")  # R-bar: the drones start above the target
    at = (0.4, -0.3, 0.0)
    home, moved = build_world(scenario), build_world(scenario, LabWorld(kind="ideal", target_at_m=at))
    for (_, c0, _), (_, c1, _) in zip(home.target.parts_world(), moved.target.parts_world(), strict=True):
        np.testing.assert_allclose(c1 - c0, at)
    np.testing.assert_allclose(moved.target.foil_point_world() - home.target.foil_point_world(), at)
    target_body = next(b for b in snapshot(moved, include_target=True) if b.name == TARGET_NAME)
    np.testing.assert_allclose(target_body.position_world, at)
    for drone_id, drone in moved.drones.items():
        np.testing.assert_allclose(drone.position_m - home.drones[drone_id].position_m, at)


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"kind": "perfect"}, "world"),
        ({"camera_fps": 0.1}, "frame rate"),
        ({"target_at_m": (3.0, 0.0, 0.0)}, "lab centre"),
        ({"vision_board": "gpu"}, "vision board"),
    ],
)
def test_a_wrong_world_is_refused_with_what_is_wrong(kwargs: dict, words: str) -> None:
    with pytest.raises(ValueError, match=words):
        LabWorld(**kwargs)


def test_target_at_parses_three_metres_or_says_the_form() -> None:
    assert parse_target_at("0.4,-0.3,0") == (0.4, -0.3, 0.0)
    for bad in ("0.4,-0.3", "a,b,c", "1,2,nan,4", "inf,0,0"):
        with pytest.raises(ValueError, match="X,Y,Z"):
            parse_target_at(bad)


def test_the_table_compares_per_chaser_and_per_test_with_the_papers_own_counts() -> None:
    results = []
    for s in TABLE_2:
        outcomes = ["docked", "docked", "failed" if s.test == 3 else "docked"]
        drones = [DroneResult(d, o) for d, o in zip(("d1", "d2", "d3"), outcomes, strict=True)]
        results.append(TestResult(s.test, s.layout, s.yaw_dps, [], drones, [], 1.0, 1.0, list(s.paper_outcome)))
    c = comparison(results)
    assert c["per_chaser"] == {"docked": 38, "inspection_orbit": 0, "failed": 1}
    # Table 2 of the paper: 32 docked, 3 in inspection orbit, 4 failed; 9 of 13 tests without a failure (70 %).
    assert c["paper_per_chaser"] == {"docked": 32, "inspection_orbit": 3, "failed": 4}
    assert (c["tests_without_failure"], c["paper_tests_without_failure"]) == (12, 9)
    assert "per test: 12 of 13 without a failed chaser; paper: 9 of 13" in format_table(results)


def test_the_lab_mock_up_is_built_a_few_cm_off_the_drawing_guidance_is_given() -> None:
    from services.apf.centroid import NOMINAL_BODY_SIZE_M

    scenario = scenario_for(1, faults="none")
    ideal, lab = build_world(scenario), build_world(scenario, LabWorld(calibration_seed=4))
    assert ideal.target.geometry.body_size_m == NOMINAL_BODY_SIZE_M
    off = np.abs(np.array(lab.target.geometry.body_size_m) - np.array(NOMINAL_BODY_SIZE_M))
    assert (off <= 0.03).all() and off.max() > 0.005
    # One mock-up for the whole campaign: the same seed builds the same box for every test.
    again = build_world(scenario_for(7, faults="none"), LabWorld(calibration_seed=4))
    assert again.target.geometry == lab.target.geometry


def test_every_part_of_the_lab_mock_up_is_built_off_the_drawing_within_its_share() -> None:
    drawing, built = MockupGeometry(), LabWorld(calibration_seed=4).mockup()
    for name in ("body_size_m", "panel_size_m", "antenna_size_m", "thruster_size_m"):
        nominal, real = np.array(getattr(drawing, name)), np.array(getattr(built, name))
        off = np.abs(real - nominal)
        assert (off <= np.minimum(0.03, 0.25 * nominal) + 1e-12).all() and (off > 1e-4).all(), name
    assert built.panel_gap_m != drawing.panel_gap_m and abs(built.panel_gap_m - drawing.panel_gap_m) <= 0.0125
    # The body keeps its draw (the first from the seed's stream), whatever is built after it.
    assert LabWorld(calibration_seed=4).mockup().body_size_m == built.body_size_m


def test_the_lab_target_starts_a_little_off_where_the_operator_meant_and_the_ideal_exactly() -> None:
    scenario = scenario_for(2, faults="none")
    ideal = build_world(scenario, LabWorld(kind="ideal")).target
    assert ideal.position_m == (0.0, 0.0, 0.0) and np.allclose(ideal.rotation, np.eye(3))
    lab = build_world(scenario, LabWorld(calibration_seed=4)).target
    offset = np.array(lab.position_m)
    assert 0.0 < np.abs(offset).max() <= 0.03
    angles = np.degrees([lab.yaw_rad, lab.pitch_rad, lab.roll_rad])
    assert 0.0 < np.abs(angles).max() <= 3.0
    tilt = np.degrees(np.arccos(np.clip((np.trace(lab.rotation) - 1.0) / 2.0, -1.0, 1.0)))
    assert 0.2 < tilt < 5.2  # no longer aligned with guidance's frame
    # One platform for the whole campaign; another campaign seed stands it elsewhere.
    again = build_world(scenario_for(9, faults="none"), LabWorld(calibration_seed=4)).target
    assert (again.position_m, again.yaw_rad, again.pitch_rad) == (lab.position_m, lab.yaw_rad, lab.pitch_rad)
    other = build_world(scenario, LabWorld(calibration_seed=5)).target
    assert other.position_m != lab.position_m
    # The layouts are still laid out around where the operator meant the target, not where it stands.
    assert (
        build_world(scenario, LabWorld(calibration_seed=4)).drones["d1"].start_position_m[:2]
        == (build_world(scenario, LabWorld(kind="ideal")).drones["d1"].start_position_m[:2])
    )


def test_the_paper_s_pi_vision_board_delays_every_frame_and_the_flag_names_it() -> None:
    import argparse

    from sim.campaign.cli import add_world_arguments, lab_world_from
    from sim.campaign.labsetup import PI_NCS2_EXTRA_LATENCY_S

    parser = argparse.ArgumentParser()
    add_world_arguments(parser)
    parser.add_argument("--seed", type=int, default=0)
    assert lab_world_from(parser.parse_args([])).frame_delay_s == 0.0
    paper = lab_world_from(parser.parse_args(["--camera-fps", "2", "--vision-board", "pi"]))
    assert (paper.camera_fps, paper.vision_board, paper.frame_delay_s) == (2.0, "pi", PI_NCS2_EXTRA_LATENCY_S)
    assert 0.1 <= PI_NCS2_EXTRA_LATENCY_S <= 0.5
    assert "Raspberry Pi" in parser.format_help()
