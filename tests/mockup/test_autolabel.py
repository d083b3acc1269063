"""Auto-labels of frames the simulated lab's camera took, against the renderer's exact boxes: the calibration
a few cm and a degree off, the lab's depth noise and holes."""

from __future__ import annotations

import numpy as np
import pytest

from services.vision.autolabel import FrameLabels, capture_correction, label_frame, target_to_camera
from services.vision.mockup import PAPER_MOCKUP, load_mockup
from sim.world import Target
from tests.mockup.scenes import LabScene, Shot, attitudes
from tools.detect_utils import box_iou

MOCKUP = load_mockup(PAPER_MOCKUP)
MIN_VISIBLE_PX = 12


def labelled(scene: LabScene, shots: list[Shot]) -> list[FrameLabels]:
    """As `marvin label` does: each frame on its own, then all with the capture's correction."""

    def one(shot: Shot, correction: tuple[float, float] | None) -> FrameLabels:
        placed = target_to_camera(scene.camera_to_apf, shot.target_to_apf)
        return label_frame(MOCKUP, scene.intrinsics, placed, shot.frame.depth * 0.001, correction_px=correction)

    correction = capture_correction([one(s, None) for s in shots])
    return [one(s, correction) for s in shots]


def ious_by_class(shots: list[Shot], results: list[FrameLabels]) -> dict[str, list[float]]:
    found: dict[str, list[float]] = {}
    for shot, result in zip(shots, results, strict=True):
        mine = {label.part_index: label for label in result.labels}
        for truth in shot.truth:
            if truth.visible_px < MIN_VISIBLE_PX:
                continue
            # The renderer numbers the parts in sim.world's order, which the shipped file keeps.
            label = mine.get(truth.label)
            iou = 0.0 if label is None else float(box_iou(np.array([truth.box_px]), np.array([label.box_px]))[0, 0])
            found.setdefault(truth.part, []).append(iou)
    return found


@pytest.fixture(scope="module")
def scene_and_shots() -> tuple[LabScene, list[Shot]]:
    scene = LabScene(camera=1, seed=4)
    return scene, [scene.shot(target) for target in attitudes(10)]


def test_visible_parts_get_the_renderers_boxes(scene_and_shots: tuple[LabScene, list[Shot]]) -> None:
    scene, shots = scene_and_shots
    results = labelled(scene, shots)
    assert not any(r.flagged for r in results)
    ious = ious_by_class(shots, results)
    for part in ("body", "solar_panel"):
        assert min(ious[part]) >= 0.8, (part, ious[part])
    every = np.concatenate([np.asarray(v) for v in ious.values()])
    assert len(every) >= 40
    assert np.mean(every >= 0.8) >= 0.85, {k: np.round(v, 2) for k, v in ious.items()}


def test_the_correction_undoes_the_calibrations_error(scene_and_shots: tuple[LabScene, list[Shot]]) -> None:
    scene, shots = scene_and_shots
    true_scene_pose = scene.true_pose.camera_to_apf_matrix()
    ideal = [
        label_frame(MOCKUP, scene.intrinsics, target_to_camera(true_scene_pose, s.target_to_apf), s.frame.depth * 0.001)
        for s in shots[:4]
    ]
    # With the true pose there is nothing to undo, within the slide's pixel of noise; with the calibrated
    # one the slide is the few pixels its degree of error moves the image.
    assert all(max(abs(v) for v in r.shift_px) <= 1.0 for r in ideal)
    correction = capture_correction(labelled(scene, shots))
    assert correction is not None and max(abs(v) for v in correction) >= 2.0


def test_a_part_hidden_behind_a_drone_is_not_labelled() -> None:
    scene = LabScene(camera=0, seed=1)
    target = Target()
    antenna_world = np.array([0.0, 0.0, 0.275])
    drone = scene.true_pose.position_m + 0.25 * (antenna_world - scene.true_pose.position_m)  # 0.8 m from the camera
    antenna = next(k for k, part in enumerate(MOCKUP.parts) if part.part == "antenna")

    def labels_of(shot: Shot) -> FrameLabels:
        placed = target_to_camera(scene.camera_to_apf, shot.target_to_apf)
        return label_frame(MOCKUP, scene.intrinsics, placed, shot.frame.depth * 0.001)

    assert antenna in {label.part_index for label in labels_of(scene.shot(target)).labels}
    hidden = scene.shot(target, [drone])
    truth = {t.label: t for t in hidden.truth}
    assert antenna not in truth or truth[antenna].visible_px < MIN_VISIBLE_PX  # the drone hides it
    result = labels_of(hidden)
    assert not result.flagged
    assert antenna not in {label.part_index for label in result.labels}
    assert {MOCKUP.parts[label.part_index].part for label in result.labels} >= {"body", "solar_panel"}


def test_a_frame_whose_mocap_pose_disagrees_with_the_depth_is_flagged() -> None:
    scene = LabScene(camera=1, seed=2)
    shot = scene.shot(Target(yaw_rad=0.4))
    wrong = shot.target_to_apf.copy()
    wrong[:3, 3] += (0.0, 0.5, 0.0)  # the mocap's target 0.5 m off where the camera sees it
    placed = target_to_camera(scene.camera_to_apf, wrong)
    result = label_frame(MOCKUP, scene.intrinsics, placed, shot.frame.depth * 0.001)
    assert result.flagged and not result.labels
    right = label_frame(
        MOCKUP, scene.intrinsics, target_to_camera(scene.camera_to_apf, shot.target_to_apf), shot.frame.depth * 0.001
    )
    assert not right.flagged and right.labels
