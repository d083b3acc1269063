"""Target model: node classes, mirror, adjacent nodes, inflation, ports, invalid points, several cameras."""

from __future__ import annotations

import msgspec
import numpy as np
import pytest

from schemas.vision import Detection, TargetObservation, TargetPoint
from services.apf.model import ModelSettings, TargetModelError, build_target_model, mirror_about_vertical
from tests.apf.scene import header, mockup_observation


def detection(part: str, points: list[tuple[float, float, float]], valid: list[bool] | None = None) -> Detection:
    valid = valid or [True] * 5
    return Detection(
        part=part,
        confidence=0.8,
        box_px=(0.0, 0.0, 1.0, 1.0),
        points=[TargetPoint(x, y, z, ok) for (x, y, z), ok in zip(points, valid, strict=True)],
    )


def observation(detections: list[Detection], camera_id: str = "cam0") -> TargetObservation:
    return TargetObservation(
        header=header(), camera_id=camera_id, frame_seq=1, capture_stamp_ns=0, detections=detections
    )


# A body seen face-on from +x: face at x = 0.25, corners inset to +-0.14 (y, z).
BODY = [(0.25, 0.0, 0.0), (0.25, 0.14, -0.14), (0.25, -0.14, -0.14), (0.25, -0.14, 0.14), (0.25, 0.14, 0.14)]
PANEL = [(0.15, 0.55, 0.0), (0.15, 0.76, -0.007), (0.15, 0.34, -0.007), (0.15, 0.34, 0.007), (0.15, 0.76, 0.007)]


def as_set(points: np.ndarray) -> set[tuple[float, ...]]:
    return {tuple(np.round(p, 6)) for p in points}


def test_hand_made_observation_gives_the_nodes_by_hand() -> None:
    model = build_target_model([observation([detection("body", BODY), detection("solar_panel", PANEL)])])
    s = 1.75
    seen = np.array(BODY)
    mirrored = seen * (-1, -1, 1)
    adjacent = np.array([[0.0, 0.14, 0.0], [0.0, -0.14, 0.0]])
    ports = np.array([[0.25, 0.0, 0.0], [-0.25, 0.0, 0.0]])
    assert as_set(model.attractive) == as_set(s * np.vstack((seen, mirrored, adjacent, ports)))
    assert len(model.attractive) == 5 + 5 + 2 + 2
    assert as_set(model.repulsive) == as_set(s * np.vstack((PANEL, np.array(PANEL) * (-1, -1, 1))))
    np.testing.assert_allclose(model.ports, s * ports)
    np.testing.assert_allclose(model.body_half_extents_m, [0.25, 0.14, 0.14])
    assert model.cameras == ("cam0",)


def test_mockup_ports_sit_on_the_x_axis_from_the_measured_body_depth() -> None:
    model = build_target_model([mockup_observation()])
    np.testing.assert_allclose(model.ports, [[0.4375, 0, 0], [-0.4375, 0, 0]])
    # The docking check measures at the face centres, where the dock is; the paper's at the inflated nodes.
    np.testing.assert_allclose(model.dock_ports, [[0.25, 0, 0], [-0.25, 0, 0]])
    paper_check = build_target_model([mockup_observation()], settings=ModelSettings(check_at_face=False))
    np.testing.assert_allclose(paper_check.dock_ports, paper_check.ports)
    assert len(model.repulsive) == 2 * 4 * 5  # two panels, antenna, thruster; seen + mirrored
    # Inflation: every node is 1.75 times as far from the centroid as the raw point.
    raw = build_target_model([mockup_observation()], settings=ModelSettings(inflation=1.0))
    np.testing.assert_allclose(np.linalg.norm(model.repulsive, axis=1), 1.75 * np.linalg.norm(raw.repulsive, axis=1))


def test_mirror_is_a_half_turn_about_the_vertical_axis_through_the_centroid() -> None:
    center = np.array([1.0, -2.0, 0.5])
    points = np.array([[1.5, -2.0, 0.0], [1.0, -1.0, 0.7]])
    np.testing.assert_allclose(mirror_about_vertical(points, center), [[0.5, -2.0, 0.0], [1.0, -3.0, 0.7]])
    moved = build_target_model([observation([detection("body", [(x + 1, y - 2, z) for x, y, z in BODY])])], center)
    np.testing.assert_allclose(moved.ports, [[1.4375, -2.0, 0.5], [0.5625, -2.0, 0.5]], atol=1e-12)


def test_seen_side_face_puts_the_adjacent_nodes_on_x() -> None:
    side = [(y, x, z) for x, y, z in BODY]  # the +y face
    model = build_target_model([observation([detection("body", side)])], settings=ModelSettings(inflation=1.0))
    assert {(0.14, 0.0, 0.0), (-0.14, 0.0, 0.0)} <= as_set(model.attractive)


def test_invalid_and_non_finite_points_are_ignored() -> None:
    bad = msgspec.structs.replace(detection("body", BODY, [True, True, False, False, True]))
    model = build_target_model([observation([bad])], settings=ModelSettings(inflation=1.0, adjacent_nodes=False))
    assert len(model.attractive) == 3 + 3 + 2
    assert (-0.25, 0.14, -0.14) not in as_set(model.attractive)  # mirror of an invalid point


def test_a_point_beyond_any_lab_is_ignored_so_the_published_model_stays_on_the_bus() -> None:
    # 9e14 m passes the bus's +-1e15 check; inflated by 1.75 it would not, and every GuidanceRecord
    # carrying the model would be dropped by its subscribers.
    far = detection("body", [*BODY[:4], (9e14, 0.0, 0.0)])
    model = build_target_model([observation([far])])
    assert np.abs(model.attractive).max() < 10.0 and len(model.attractive) > 0


def test_no_body_class_is_a_clear_error() -> None:
    with pytest.raises(TargetModelError, match="valid body point"):
        build_target_model([observation([detection("solar_panel", PANEL)])])
    with pytest.raises(TargetModelError, match="valid body point"):
        build_target_model([observation([detection("body", BODY, [False] * 5)])])
    with pytest.raises(TargetModelError, match="finite target centroid"):
        build_target_model([observation([detection("body", BODY)])], (np.nan, 0, 0))


def test_several_cameras_are_merged_and_not_mirrored() -> None:
    back = [(-x, -y, z) for x, y, z in BODY]
    model = build_target_model(
        [observation([detection("body", BODY)], "front"), observation([detection("body", back)], "back")],
        settings=ModelSettings(inflation=1.0),
    )
    assert model.cameras == ("back", "front")
    assert len(model.attractive) == 5 + 5 + 2  # both views and the ports; no mirror, no adjacent nodes
    always = build_target_model(
        [observation([detection("body", BODY)], "a"), observation([], "b")], settings=ModelSettings(mirror="always")
    )
    assert len(always.attractive) == 14


def test_fragile_parts_and_arm_root_ports_are_settings() -> None:
    with_fragile = build_target_model([mockup_observation()])
    without = build_target_model([mockup_observation()], settings=ModelSettings(fragile_repulsive=False))
    assert len(without.repulsive) == 2 * 2 * 5 < len(with_fragile.repulsive)
    arms = build_target_model([mockup_observation()], settings=ModelSettings(arm_root_ports=True))
    assert len(arms.ports) == 4
    np.testing.assert_allclose(arms.ports[2:], [[0, 1.75 * 0.14, 0], [0, -1.75 * 0.14, 0]], atol=1e-12)
    with pytest.raises(ValueError, match="inflation"):
        ModelSettings(inflation=0.0)


def test_points_on_a_chaser_are_that_chaser_not_the_target() -> None:
    # The camera sees the drones too: a dark drone beside the body comes back labelled "thruster".
    chaser = np.array([-0.05, 0.42, 0.14])
    on_chaser = [tuple(chaser + offset) for offset in np.array([[0, 0, 0], [0.03, 0, 0], [0, 0.03, 0], [0.4, 0, 0]])]
    phantom = detection("thruster", [*on_chaser, (0.0, 0.0, 1.0)])
    real = detection("thruster", [(0.25, 0.0, 0.3)] * 5)
    seen = observation([detection("body", BODY), detection("solar_panel", PANEL), phantom, real])

    model = build_target_model([seen], chasers_m=[chaser[None]])
    assert model.chaser_points == (3,), "P1 and the two corners on the drone, not the one 0.4 m off it"
    # Nothing left on the drone (the nearest keep-out is the panel, 0.24 m off), nor its inflated node.
    assert np.linalg.norm(model.keepout - chaser, axis=1).min() > 0.2
    assert np.linalg.norm(model.repulsive - 1.75 * chaser, axis=1).min() > 0.2
    # Everything else is as without chasers: the real thruster, the panel and the body.
    plain = build_target_model([seen])
    assert plain.chaser_points == (0,) and np.linalg.norm(plain.keepout - chaser, axis=1).min() < 0.01
    assert as_set(plain.attractive) == as_set(model.attractive)
    far = build_target_model([seen], chasers_m=[np.array([[3.0, 3.0, 0.0]])])
    assert as_set(far.keepout) == as_set(plain.keepout)


def test_body_points_on_a_chaser_are_kept_and_the_exclusion_can_be_off() -> None:
    # A chaser the mocap pins to the body face (a foil ghost) must not delete the body.
    on_face = np.array([BODY[0]])
    model = build_target_model([observation([detection("body", BODY)])], chasers_m=[on_face])
    assert model.chaser_points == (0,) and len(model.body_keepout) > 0
    thruster = observation([detection("body", BODY), detection("thruster", [(0.25, 0.0, 0.3)] * 5)])
    off = ModelSettings(chaser_exclusion_m=0.0)
    assert build_target_model([thruster], settings=off, chasers_m=[np.array([[0.25, 0.0, 0.3]])]).chaser_points == (0,)
    with pytest.raises(ValueError, match="chaser_exclusion_m"):
        ModelSettings(chaser_exclusion_m=-0.1)
    with pytest.raises(ValueError, match="2 observations"):
        build_target_model([thruster, thruster], chasers_m=[on_face])


def test_the_guard_s_body_keep_out_covers_the_estimated_box_where_a_real_detector_s_corners_miss_the_face() -> None:
    """A camera 3 m off at -x and 1.2 m up, as the lab's: the detector's box corners read the top face, a
    point beyond the body and nothing (the lab Monte Carlo's frame, seed 0 run 5). The face rebuilt from
    them leaves the lower half of the body bare; the estimated box (centroid +- half extents) does not, so
    a move ending 0.16 m beside the body's lower edge is turned aside instead of flown into it."""
    from services.apf.guard import NONE, GuardSettings, guard_commands

    seen = [(-0.16, 0.0, -0.03), (-0.13, -0.19, -0.22), (-0.1, 0.2, -0.2), (-0.49, 0.18, 0.01), (0.0, 0.0, 0.0)]
    frame = observation([detection("body", seen, [True, True, True, True, False])])
    model = build_target_model([frame], (0.0, 0.0, 0.0), body_half_extents_m=(0.25, 0.2, 0.2))
    start, move = np.array([[-0.415, 0.559, -0.003]]), np.array([[0.202, -0.198, 0.2]])
    end = start[0] + move[0]
    assert np.linalg.norm(np.maximum(np.abs(end) - (0.25, 0.2, 0.2), 0.0)) < 0.17  # the true box, 0.16 m off
    guard = GuardSettings()
    clearance = np.full(len(model.body_keepout), guard.body_clearance_m)
    assert np.linalg.norm(model.body_keepout - end, axis=1).min() < guard.body_clearance_m
    verdict, instead = guard_commands(start, move, model.body_keepout, guard, clearance)
    assert verdict[0] != NONE
    if instead[0].any():
        assert np.linalg.norm(model.body_keepout - (start[0] + instead[0]), axis=1).min() >= guard.body_clearance_m
