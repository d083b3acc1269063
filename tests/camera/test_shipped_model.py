"""The shipped detector loads in OpenVINO and finds the body and both panels on a fresh render."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from schemas.vision import PART_CLASSES
from sim.camera.geometry import D435I_COLOR_848X480, CameraPose
from sim.camera.rig import LabCameraRig
from sim.world import Target
from tools.detect_utils import box_iou, decode, letterbox, to_input_tensor

pytestmark = pytest.mark.integration

ov = pytest.importorskip("openvino", reason="openvino is not installed (pip install marvin-z[vision])")
MODELS = Path(__file__).resolve().parents[2] / "services" / "vision" / "models"


@pytest.fixture(
    scope="module",
    params=["marvin_det.xml", "marvin_det_256x448.xml", "marvin_det_256x448_int8.xml", "marvin_det_480x864.xml"],
)
def compiled(request: pytest.FixtureRequest):
    """The default detector, its lighter exports for slower CPUs and the 480x864 run: each must find the parts."""
    model = MODELS / request.param
    if not model.exists():
        pytest.skip(f"no shipped model at {model}")
    return ov.Core().compile_model(str(model), "CPU", {"INFERENCE_PRECISION_HINT": "f32", "INFERENCE_NUM_THREADS": 1})


def test_model_contract(compiled) -> None:
    batch, channels, height, width = compiled.input(0).shape
    assert (batch, channels) == (1, 3) and height % 32 == 0 and width % 32 == 0
    # one row per anchor (3) per cell of the stride 8, 16 and 32 grids
    rows = 3 * sum((height // stride) * (width // stride) for stride in (8, 16, 32))
    assert list(compiled.output(0).shape) == [1, rows, 5 + len(PART_CLASSES)]


@pytest.mark.parametrize(("eye", "yaw_deg"), [((-2.9, 0.6, 1.3), 17.0), ((-1.6, -0.4, 0.7), -31.0)])
def test_finds_body_and_both_panels_on_a_fresh_render(compiled, eye, yaw_deg) -> None:
    rig = LabCameraRig(D435I_COLOR_848X480, CameraPose.look_at(eye), seed=11)
    shot = rig.capture(Target(yaw_rad=np.radians(yaw_deg)), [np.array([-1.0, 0.9, 0.4])], 3.0, with_boxes=True)
    canvas, scale, (pad_x, pad_y) = letterbox(shot.color_bgr8, tuple(compiled.input(0).shape[2:]))
    request = compiled.create_infer_request()
    request.infer({0: to_input_tensor(canvas)})
    detections = decode(request.get_output_tensor(0).data, conf=0.3)
    for wanted, count in (("body", 1), ("solar_panel", 2)):
        truth = [b for b in shot.boxes if b.part == wanted]
        assert len(truth) == count
        gt = np.array([b.box_px for b in truth]) * scale + (pad_x, pad_y, pad_x, pad_y)
        found = detections[detections[:, 5] == PART_CLASSES.index(wanted), :4]
        assert len(found), f"no {wanted} detected: {detections}"
        best_iou = box_iou(gt, found).max(axis=1)
        assert np.all(best_iou > 0.5), f"{wanted}: IoU {best_iou}"
