"""The corner inset is part of the vision -> APF contract: vision places P2..P5 at CORNER_INSET inside a
box's corners, and the APF rebuilds the part's full face from them with the same constant."""

from __future__ import annotations

import itertools

import numpy as np

from schemas.common import Header
from schemas.vision import CORNER_INSET, CameraIntrinsics, TargetObservation
from services.apf.guard import keepout_points
from services.apf.model import ModelSettings, build_target_model
from services.vision.boxes import Boxes
from services.vision.deproject import deproject
from services.vision.localise import DepthPolicy, Extrinsics, image_points, localise

K = CameraIntrinsics(width=640, height=480, fx=500.0, fy=500.0, ppx=320.0, ppy=240.0)
DEPTH_M = 2.0
PANEL_BOX = (220.0, 140.0, 420.0, 340.0)
BODY_BOX = (440.0, 140.0, 600.0, 340.0)
BODY, SOLAR_PANEL = 0, 1  # schemas.vision.PART_CLASSES


def _observed_panel() -> TargetObservation:
    """What vision publishes for a solar-panel box and a body box on a flat wall DEPTH_M away (camera
    frame = APF)."""
    boxes = Boxes(np.array([PANEL_BOX, BODY_BOX]), np.array([0.9, 0.9]), np.array([SOLAR_PANEL, BODY]))
    depth = np.full((K.height, K.width), round(DEPTH_M / 0.001), dtype=np.uint16)
    detections = localise(boxes, depth, 0.001, K, Extrinsics.identity(), DepthPolicy())
    header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, frame_id="apf", source="vision/0")
    return TargetObservation(header=header, camera_id="cam0", frame_seq=0, capture_stamp_ns=0, detections=detections)


def _true_face_corners() -> np.ndarray:
    """The box's own corners on the wall: where the panel's edges are."""
    x1, y1, x2, y2 = PANEL_BOX
    # Box coordinates put pixel edges on integers, deprojection pixel centres (localise's half-pixel shift).
    uv = np.array(list(itertools.product((x1, x2), (y1, y2)))) - 0.5
    return deproject(K, uv, np.full(4, DEPTH_M))


def test_vision_places_the_corners_by_the_contract_constant() -> None:
    detection = _observed_panel().detections[0]
    points = np.array([(p.x_m, p.y_m, p.z_m) for p in detection.points])
    expected = deproject(K, image_points(np.array([PANEL_BOX]), CORNER_INSET)[0] - 0.5, np.full(5, DEPTH_M))
    np.testing.assert_allclose(points, expected, atol=1e-9)


def test_the_apf_rebuilds_the_panel_face_vision_saw() -> None:
    observation = _observed_panel()
    corners = _true_face_corners()
    unmirrored = ModelSettings(mirror="never", fragile_repulsive=False)
    for keepout in (
        keepout_points([observation], ("solar_panel",)),
        build_target_model([observation], settings=unmirrored).keepout,  # the guard's keep-out, as measured
    ):
        # The rebuilt face spans the box's corners, not the inset ones vision measured.
        np.testing.assert_allclose(keepout.min(axis=0), corners.min(axis=0), atol=1e-9)
        np.testing.assert_allclose(keepout.max(axis=0), corners.max(axis=0), atol=1e-9)
