"""The shipped detector and the 5-point localisation on fresh renders of the lab mock-up, 1.2-4 m away:
the body and both panels are found and placed in the APF frame within the stated error."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from schemas.frames import WORLD_TO_APF
from schemas.vision import Detection
from services.vision.detector import CompiledDetector, load_model
from services.vision.frames import Frame
from services.vision.localise import DepthPolicy, Extrinsics
from services.vision.pipeline import Pipeline
from services.vision.settings import OvSettings, Thresholds
from sim.camera.geometry import D435I_COLOR_848X480, CameraPose
from sim.camera.rig import LabCameraRig
from sim.world import MockupGeometry, Target

pytestmark = pytest.mark.integration

ov = pytest.importorskip("openvino", reason="openvino is not installed (pip install marvin-z[vision])")
MODEL = Path(__file__).resolve().parents[2] / "services" / "vision" / "models" / "marvin_det.xml"
ERROR_M = 0.1
"""Stated error: each part's P1 lies within this of the part's true surface (its box, APF frame)."""


def part_boxes_apf() -> dict[str, list[tuple[np.ndarray, np.ndarray]]]:
    """(centre, half extents) of the body and each panel in the APF frame (axes flip, extents do not)."""
    boxes: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {"body": [], "solar_panel": []}
    for part in MockupGeometry().parts():
        if part.part in boxes:
            boxes[part.part].append((WORLD_TO_APF @ np.array(part.center_m), np.array(part.half_extents_m)))
    return boxes


def off_box_m(point: np.ndarray, box: tuple[np.ndarray, np.ndarray]) -> float:
    centre, half = box
    return float(np.linalg.norm(np.maximum(np.abs(point - centre) - half, 0.0)))


def p1(detection: Detection) -> np.ndarray:
    return np.array([detection.points[0].x_m, detection.points[0].y_m, detection.points[0].z_m])


@pytest.fixture(scope="module")
def pipeline_for():
    if not MODEL.exists():
        pytest.skip(f"no shipped model at {MODEL}")
    core = ov.Core()
    settings = OvSettings(precision="f32", threads=1)
    detector = CompiledDetector(core, load_model(core, MODEL), settings, Thresholds(conf=0.3))

    def make(pose: CameraPose) -> Pipeline:
        extrinsics = Extrinsics.from_matrix(pose.camera_to_apf_matrix())
        return Pipeline(detector, DepthPolicy(), extrinsics)

    return make


@pytest.mark.parametrize("distance_m", [1.2, 2.0, 3.0, 4.0])
def test_body_and_panels_are_localised_within_the_stated_error(pipeline_for, distance_m: float) -> None:
    eye = np.array([-distance_m, 0.15, 0.35 * distance_m])
    pose = CameraPose.look_at(tuple(eye), (0.0, 0.0, 0.0))
    rig = LabCameraRig(D435I_COLOR_848X480, pose, seed=int(distance_m * 10))
    shot = rig.capture(Target(), [], 2.0)
    frame = Frame("cam0", 0, 0, shot.color_bgr8, shot.depth_u16, 0.001, D435I_COLOR_848X480)
    result = pipeline_for(pose).process(frame)
    truth = part_boxes_apf()
    bodies = [d for d in result.detections if d.part == "body" and d.points[0].valid]
    assert bodies, f"no body at {distance_m} m: {[d.part for d in result.detections]}"
    body = max(bodies, key=lambda d: d.confidence)
    assert off_box_m(p1(body), truth["body"][0]) < ERROR_M, f"body P1 {p1(body)} at {distance_m} m"
    if distance_m < 2.0:
        return  # at 1.2 m the 1.7 m span of the panels leaves the D435i's field of view
    panels = [d for d in result.detections if d.part == "solar_panel" and d.points[0].valid]
    for box in truth["solar_panel"]:
        errors = [off_box_m(p1(d), box) for d in panels]
        assert errors and min(errors) < ERROR_M, f"panel at {box[0]} missed at {distance_m} m: {errors}"
