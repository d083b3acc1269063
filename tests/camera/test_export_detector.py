"""tools/export_detector.py: a checkpoint exported to ONNX + IR loads in the vision service and computes
what the checkpoint does. Skipped where torch is not installed (the `train` extra)."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch", reason="torch is not installed (the `train` extra pins the CPU wheel)")
ov = pytest.importorskip("openvino")
onnx = pytest.importorskip("onnx")

from schemas.vision import PART_CLASSES  # noqa: E402
from services.vision.detector import load_model  # noqa: E402
from tools.export_detector import load_model as load_for_export  # noqa: E402
from tools.export_detector import main  # noqa: E402
from tools.yolo_model import TinyYolo, initialise_biases, save_checkpoint  # noqa: E402

pytestmark = pytest.mark.integration

ANCHORS = [[(7.0, 6.0), (12.6, 14.0), (25.2, 18.0)], [(29.3, 33.6), (61.3, 24.5), (49.7, 48.6)]]
ANCHORS.append([(83.2, 64.5), (122.5, 105.1), (202.9, 172.2)])
WIDTHS = (8, 16, 16, 32, 32)


@pytest.fixture
def checkpoint(tmp_path: Path) -> Path:
    torch.manual_seed(0)
    model = TinyYolo(len(PART_CLASSES), ANCHORS, WIDTHS)
    initialise_biases(model, 128 * 192)
    path = tmp_path / "tiny.pt"
    save_checkpoint(path, model, {"anchors": ANCHORS, "input_hw": (128, 192), "steps": 0})
    return path


def torch_rows(checkpoint: Path, x: np.ndarray) -> np.ndarray:
    model, _ = load_for_export(checkpoint)
    with torch.no_grad():
        return model(torch.from_numpy(x)).numpy()


@pytest.mark.parametrize("out_name", ["plain", "m_160,256"])
def test_an_export_loads_in_the_service_and_computes_what_the_checkpoint_does(
    checkpoint: Path, tmp_path: Path, out_name: str
) -> None:
    """The second name has a comma, which OpenVINO's converter takes for a list of files."""
    out = tmp_path / out_name
    assert main(["--checkpoint", str(checkpoint), "--out", str(out), "--input-hw", "160,256"]) == 0
    loaded = load_model(ov.Core(), out / "marvin_det.xml")
    assert loaded.input_wh == (256, 160)
    assert loaded.num_rows == 3 * (160 * 256 // 64 + 160 * 256 // 256 + 160 * 256 // 1024)
    x = np.random.default_rng(1).random((1, 3, 160, 256), dtype=np.float32)
    compiled = ov.Core().compile_model(str(out / "marvin_det.xml"), "CPU", {"INFERENCE_PRECISION_HINT": "f32"})
    # FP16-compressed weights in the IR: close to the checkpoint, not bit-equal
    np.testing.assert_allclose(compiled(x)[0], torch_rows(checkpoint, x), rtol=0.02, atol=0.02)
    meta = {p.key: p.value for p in onnx.load(str(out / "marvin_det.onnx")).metadata_props}
    assert ast.literal_eval(meta["names"]) == dict(enumerate(PART_CLASSES))  # a dict literal, as YOLOv5 writes
    marvin = json.loads(meta["marvin_meta"])
    assert marvin["input_hw"] == [160, 256] and marvin["trained_input_hw"] == [128, 192]


def test_averaged_checkpoints_hold_the_mean_weights_and_load(checkpoint: Path, tmp_path: Path) -> None:
    from tools.average_checkpoints import main as average_main
    from tools.yolo_model import load_checkpoint

    torch.manual_seed(1)
    other = TinyYolo(len(PART_CLASSES), ANCHORS, WIDTHS)
    save_checkpoint(tmp_path / "other.pt", other, {"anchors": ANCHORS, "input_hw": (128, 192), "steps": 0})
    out = tmp_path / "soup.pt"
    assert average_main([str(checkpoint), str(tmp_path / "other.pt"), "--out", str(out)]) == 0
    first, _ = load_checkpoint(checkpoint, len(PART_CLASSES))
    soup, meta = load_checkpoint(out, len(PART_CLASSES))
    a, b, mean = first.state_dict(), other.state_dict(), soup.state_dict()
    name = next(k for k, v in a.items() if v.is_floating_point() and not torch.equal(v, b[k]))
    torch.testing.assert_close(mean[name], (a[name] + b[name]) / 2)
    assert meta["averaged_from"] == [str(checkpoint), str(tmp_path / "other.pt")]


def test_checkpoints_of_different_networks_are_not_averaged(checkpoint: Path, tmp_path: Path) -> None:
    from tools.average_checkpoints import main as average_main

    wider = TinyYolo(len(PART_CLASSES), ANCHORS, (8, 16, 32, 32, 64))
    save_checkpoint(tmp_path / "wide.pt", wider, {"anchors": ANCHORS, "input_hw": (128, 192), "steps": 0})
    with pytest.raises(SystemExit) as exit_info:
        average_main([str(checkpoint), str(tmp_path / "wide.pt"), "--out", str(tmp_path / "x.pt")])
    assert exit_info.value.code == 2
    assert not (tmp_path / "x.pt").exists()
