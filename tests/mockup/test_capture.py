"""`marvin capture`'s core writes frames a lab can read, keeps to its budget and resumes; `marvin label`'s
labels the folder, flags what disagrees and draws a contact sheet."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from schemas.common import Header
from schemas.tracker import ChaserStates, RigidBodyState
from services.vision.capture import CaptureDir, CaptureError, FixedPlacement, LatestTargetPose, record
from services.vision.labelled import label_capture, read_yolo
from services.vision.mockup import PAPER_MOCKUP, load_mockup
from tests.mockup.scenes import LabScene, Shot, ShotPoses, attitudes
from tools.detect_utils import box_iou


@pytest.fixture(scope="module")
def scene_and_shots() -> tuple[LabScene, list[Shot]]:
    scene = LabScene(camera=1, seed=3)
    return scene, [scene.shot(target) for target in attitudes(6)]


def test_capture_writes_its_budget_and_resumes(tmp_path: Path, scene_and_shots: tuple[LabScene, list[Shot]]) -> None:
    scene, shots = scene_and_shots
    out = CaptureDir(tmp_path / "cap")
    poses = ShotPoses(shots)
    first = record((s.frame for s in shots), poses, out, scene.camera_to_apf, budget=3)
    assert (first.written, first.total) == (3, 3)
    assert out.indices() == [0, 1, 2]
    (out.frames_dir / "000003_color.png").write_bytes(b"interrupted")  # a write cut short: no JSON
    again = record((s.frame for s in shots[3:]), poses, out, scene.camera_to_apf, budget=5)
    assert (again.written, again.total) == (2, 5)
    assert out.indices() == [0, 1, 2, 3, 4]
    assert record((s.frame for s in shots), poses, out, scene.camera_to_apf, budget=5).written == 0
    frame = out.read_frame(4)
    np.testing.assert_array_equal(frame.depth, shots[4].frame.depth)
    np.testing.assert_array_equal(frame.color_bgr, shots[4].frame.color_bgr)
    np.testing.assert_allclose(frame.target_to_apf, shots[4].target_to_apf)
    assert cv2.imread(str(out.frames_dir / "000003_color.png")) is not None  # rewritten whole
    calibration = out.read_calibration()
    assert calibration.intrinsics == scene.intrinsics
    np.testing.assert_allclose(calibration.camera_to_apf, scene.camera_to_apf)
    with pytest.raises(CaptureError, match="calibration"):
        record((s.frame for s in shots), poses, out, np.eye(4), budget=6)


def test_frames_without_a_pose_are_skipped(tmp_path: Path, scene_and_shots: tuple[LabScene, list[Shot]]) -> None:
    scene, shots = scene_and_shots
    summary = record((s.frame for s in shots), ShotPoses(shots[::2]), CaptureDir(tmp_path), scene.camera_to_apf, 10)
    assert (summary.written, summary.without_pose) == (3, 3)


def _states(stamp_ns: int, x: float, *, valid: bool = True) -> ChaserStates:
    target = RigidBodyState(
        id="target",
        position_m=(x, 0.0, 0.0),
        velocity_mps=(0.0, 0.0, 0.0),
        orientation_xyzw=(0.0, 0.0, 0.0, 1.0),
        tracking_valid=valid,
        mocap_stamp_ns=stamp_ns,
    )
    header = Header(stamp_mono_ns=stamp_ns, stamp_wall_ns=stamp_ns, seq=0, source="tracker-bridge/test")
    return ChaserStates(header=header, target=target)


def test_the_mocap_pose_nearest_a_frame_is_its_pose(scene_and_shots: tuple[LabScene, list[Shot]]) -> None:
    frame = scene_and_shots[1][0].frame  # captured at 0 ns
    poses = LatestTargetPose(max_age_s=0.05)
    assert poses.pose_at(frame) is None
    poses.on_states(_states(80_000_000, 1.0))
    assert poses.pose_at(frame) is None  # 80 ms away: not this frame's
    poses.on_states(_states(20_000_000, 2.0))
    poses.on_states(_states(1_000_000, 3.0, valid=False))  # not tracked: never used
    pose = poses.pose_at(frame)
    assert pose is not None and pose[0, 3] == 2.0
    assert FixedPlacement(np.eye(4)).pose_at(frame) is not None


def test_label_writes_yolo_labels_flags_a_bad_frame_and_a_contact_sheet(
    tmp_path: Path, scene_and_shots: tuple[LabScene, list[Shot]]
) -> None:
    scene, shots = scene_and_shots
    out = CaptureDir(tmp_path / "cap")
    record((s.frame for s in shots), ShotPoses(shots), out, scene.camera_to_apf, budget=len(shots))
    bad = json.loads((out.frames_dir / "000002.json").read_text())
    bad["target_to_apf"][1][3] += 0.5  # the mocap's pose half a metre from where the target is
    (out.frames_dir / "000002.json").write_text(json.dumps(bad))
    summary = label_capture(out, load_mockup(PAPER_MOCKUP))
    assert (summary.frames, summary.flagged, summary.labelled) == (6, 1, 5)
    assert not (out.root / "labels" / "000002.txt").exists()
    manifest = json.loads((out.root / "labels.json").read_text())
    assert manifest["frames"][2]["flagged"].startswith("mocap and depth disagree")
    assert cv2.imread(str(out.root / "contact_sheet.png")) is not None
    w, h = scene.intrinsics.width, scene.intrinsics.height
    for index in (0, 3):
        rows = read_yolo(out.root / "labels" / f"{index:06d}.txt", w, h)
        body = next(t for t in shots[index].truth if t.part == "body")
        mine = rows[rows[:, 0] == 0, 1:]
        assert len(mine) == 1 and box_iou(np.array([body.box_px]), mine)[0, 0] >= 0.85
