"""`marvin vision detect`: the shipped model on image files, as a person checking a model would run it."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from services.cli import main
from services.vision.config import MODELS_DIR
from sim.camera.geometry import D435I_COLOR_848X480, CameraPose
from sim.camera.rig import LabCameraRig
from sim.world import Target

pytestmark = [
    pytest.mark.integration,
    pytest.mark.skipif(not (MODELS_DIR / "marvin_det.xml").exists(), reason="no shipped model"),
]


@pytest.fixture(scope="module")
def render(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, np.ndarray]:
    folder = tmp_path_factory.mktemp("detect")
    rig = LabCameraRig(D435I_COLOR_848X480, CameraPose.look_at((-2.2, 0.4, 0.9)), seed=3)
    shot = rig.capture(Target(yaw_rad=0.3), [], 1.0)
    cv2.imwrite(str(folder / "color.png"), shot.color_bgr8)
    cv2.imwrite(str(folder / "depth.png"), shot.depth_u16)
    return folder / "color.png", folder / "depth.png", shot.depth_u16


def test_json_lists_the_parts_with_their_points(render, capsys) -> None:
    color, depth_path, depth = render
    fx = str(D435I_COLOR_848X480.fx)
    assert main(["vision", "detect", str(color), "--depth", str(depth_path), "--fx", fx, "--json"]) == 0
    (line,) = capsys.readouterr().out.splitlines()
    report = json.loads(line)
    assert report["image"] == str(color)
    parts = [d["part"] for d in report["detections"]]
    assert "body" in parts and parts.count("solar_panel") == 2
    body = report["detections"][parts.index("body")]
    x1, y1, x2, y2 = body["box_px"]
    p1 = body["points"][0]  # array-like TargetPoint: x, y, z, valid
    assert p1[3] is True
    centre = depth[int((y1 + y2) / 2) - 2 : int((y1 + y2) / 2) + 3, int((x1 + x2) / 2) - 2 : int((x1 + x2) / 2) + 3]
    assert p1[2] == pytest.approx(np.median(centre[centre > 0]) * 0.001, abs=0.02)
    assert 1.5 < p1[2] < 3.0


def test_without_depth_it_prints_boxes_only(render, capsys) -> None:
    color, _, _ = render
    assert main(["vision", "detect", str(color)]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"{color}: ") and "body" in out and "P1" not in out


def test_a_missing_image_or_a_mismatched_depth_is_a_clear_error(render, tmp_path: Path, capsys) -> None:
    color, _, _ = render
    assert main(["vision", "detect", str(tmp_path / "none.png")]) == 2
    assert "Expected a readable image" in capsys.readouterr().err
    small = tmp_path / "small.png"
    cv2.imwrite(str(small), np.zeros((10, 10), np.uint16))
    assert main(["vision", "detect", str(color), "--depth", str(small)]) == 2
    assert "Expected 16-bit depth of (480, 848)" in capsys.readouterr().err


@pytest.mark.parametrize(
    "flags", [["--fx", "-600"], ["--fx", "0"], ["--conf", "-1"], ["--iou", "1.5"], ["--depth-scale", "0"]]
)
def test_an_out_of_range_number_is_refused_not_run(render, flags: list[str], capsys) -> None:
    color, _, _ = render
    with pytest.raises(SystemExit) as exit_:
        main(["vision", "detect", str(color), *flags])
    assert exit_.value.code == 2 and "Expected a number in" in capsys.readouterr().err


def test_a_model_with_a_dynamic_input_runs_at_input_size(render, tmp_path: Path, capsys) -> None:
    from tests.vision.grid_model import build_grid_model

    model = build_grid_model(size_hw=(160, 160), cell=16)
    for dim in model.graph.input[0].type.tensor_type.shape.dim[2:]:
        dim.dim_param = "size"  # H and W dynamic, as a YOLOv5 export with --dynamic
    model.graph.output[0].type.tensor_type.shape.dim[1].dim_param = "rows"
    path = tmp_path / "dynamic.onnx"
    path.write_bytes(model.SerializeToString())
    color, _, _ = render
    assert main(["vision", "detect", str(color), "--model", str(path)]) == 2
    assert "set input_size" in capsys.readouterr().err
    assert main(["vision", "detect", str(color), "--model", str(path), "--input-size", "160"]) == 0
    assert "detection(s)" in capsys.readouterr().out
