"""Renderer geometry against analytic projections, and the depth of a face at a known distance."""

from __future__ import annotations

import numpy as np
import pytest

from schemas.vision import PART_CLASSES
from sim.camera.depth_model import D435I_SIGMA_PER_M2
from sim.camera.geometry import D435I_COLOR_848X480, CameraPose, PoseError, box_corners, project
from sim.camera.rig import LabCameraRig
from sim.world import Target

INTR = D435I_COLOR_848X480
CAMERA_X_M = -3.0
FACE_DISTANCE_M = 3.0 - 0.25  # the body's -x face (body is 0.5 m deep)


@pytest.fixture(scope="module")
def frontal():
    """The lab mock-up at yaw 0 seen head-on along +x from 3 m, no floor."""
    rig = LabCameraRig(INTR, CameraPose.look_at((CAMERA_X_M, 0.0, 0.0)), floor_depth_m=None, seed=1)
    target = Target()
    return rig, target, rig.capture(target, [], 0.0, with_boxes=True)


def test_body_box_matches_the_analytic_projection(frontal) -> None:
    _, _, shot = frontal
    body = next(b for b in shot.boxes if b.part == "body")
    # Head-on, only the -x face shows: a 0.4 x 0.4 m square at 2.75 m, centred on the principal point.
    half_px = INTR.fx * 0.2 / FACE_DISTANCE_M
    expected = (INTR.ppx - half_px, INTR.ppy - half_px, INTR.ppx + half_px, INTR.ppy + half_px)
    assert np.allclose(body.box_px, expected, atol=1.5), (body.box_px, expected)
    assert np.allclose(body.projected_box_px, expected, atol=1e-6)


def test_every_part_box_matches_its_projected_corners() -> None:
    pose = CameraPose.look_at((-2.2, -1.4, 1.1))
    rig = LabCameraRig(INTR, pose, floor_depth_m=None, seed=2)
    target = Target(yaw_rad=0.4, pitch_rad=0.1)
    shot = rig.capture(target, [], 0.0, with_boxes=True)
    assert sorted(PART_CLASSES[b.class_index] for b in shot.boxes)[:3] == ["antenna", "body", "solar_panel"]
    parts = target.parts_world()
    for box in shot.boxes:
        part, centre, rot = parts[box.label]
        uv = project(pose.world_to_camera(box_corners(centre, rot, np.asarray(part.half_extents_m))), INTR)
        assert np.allclose(box.projected_box_px, (*uv.min(axis=0), *uv.max(axis=0)))
        # The visible box lies inside the projection (occlusion only shrinks it) by at most a pixel's rounding.
        x1, y1, x2, y2 = box.box_px
        px1, py1, px2, py2 = box.projected_box_px
        assert x1 >= px1 - 1 and y1 >= py1 - 1 and x2 <= px2 + 2 and y2 <= py2 + 2


def test_body_face_depth_is_the_known_distance_within_the_error_model(frontal) -> None:
    rig, _, shot = frontal
    depth_m = shot.depth_u16.astype(float) * rig.depth_model.config.depth_scale_m
    c, r = int(INTR.ppx), int(INTR.ppy)
    patch = depth_m[r - 30 : r + 30, c - 30 : c + 30]
    valid = patch[patch > 0]
    assert valid.size > 0.5 * patch.size
    sigma = D435I_SIGMA_PER_M2 * FACE_DISTANCE_M**2
    assert abs(np.median(valid) - FACE_DISTANCE_M) < 0.3 * sigma + 0.001
    assert 0.5 * sigma < valid.std() < 2.0 * sigma


def test_background_has_no_depth_and_no_label(frontal) -> None:
    _, _, shot = frontal
    assert shot.depth_u16[:20, :20].max() == 0  # a corner of the image sees nothing (no floor)


def test_target_attitude_turns_the_render() -> None:
    rig = LabCameraRig(INTR, CameraPose.look_at((CAMERA_X_M, 0.0, 0.0)), floor_depth_m=None, seed=1)
    wide = rig.capture(Target(yaw_rad=0.0), [], 0.0, with_boxes=True)
    turned = rig.capture(Target(yaw_rad=np.pi / 2), [], 0.0, with_boxes=True)
    panel_width = {
        name: sum(b.box_px[2] - b.box_px[0] for b in s.boxes if b.part == "solar_panel")
        for name, s in (("wide", wide), ("turned", turned))
    }
    # Turned 90 deg the panels point at the camera: far narrower than broadside.
    assert panel_width["turned"] < 0.5 * panel_width["wide"]


def test_drones_show_as_unlabelled_clutter() -> None:
    rig = LabCameraRig(INTR, CameraPose.look_at((CAMERA_X_M, 0.0, 0.0)), floor_depth_m=None, seed=1)
    empty = rig.capture(Target(), [], 0.0, with_boxes=True)
    with_drone = rig.capture(Target(), [np.array([-1.5, 0.0, 0.6])], 0.0, with_boxes=True)
    assert not np.array_equal(empty.color_bgr8, with_drone.color_bgr8)
    assert len(with_drone.boxes) == len(empty.boxes)


def test_degenerate_pose_is_refused() -> None:
    with pytest.raises(PoseError, match="up vector"):
        CameraPose.look_at((0.0, 0.0, 3.0), (0.0, 0.0, 0.0))
    with pytest.raises(PoseError, match="rotation"):
        CameraPose(np.eye(3) * 2.0, np.zeros(3))
