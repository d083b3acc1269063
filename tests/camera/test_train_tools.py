"""The training tools' torch half: batches as the network sees them, a short run, and the committed
checkpoint of the shipped run against the shipped IR. The torch-free half (batches, anchors, the command
line) is tests/camera/test_train_data.py, which runs everywhere."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch", reason="torch is not installed (the `train` extra pins the CPU wheel)")

from schemas.vision import PART_CLASSES  # noqa: E402
from sim.camera.geometry import D435I_COLOR_848X480, CameraPose  # noqa: E402
from sim.camera.rig import LabCameraRig  # noqa: E402
from sim.world import Target  # noqa: E402
from tests.camera.tiny_dataset import H, W, write_tiny_dataset  # noqa: E402
from tools.detect_utils import letterbox, to_input_tensor  # noqa: E402
from tools.train_detector import main, network_input, tensors  # noqa: E402
from tools.yolo_model import DEFAULT_WIDTHS, SHIPPED_CHECKPOINT, TinyYolo, load_checkpoint  # noqa: E402

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]


def test_network_input_is_rgb_scaled_clipped_and_channels_last() -> None:
    bgr = torch.tensor([[[[10, 20, 250]]], [[[0, 128, 255]]]], dtype=torch.uint8)  # (2, 1, 1, 3)
    gains = torch.tensor([[1.0, 1.0, 1.0], [1.1, 0.9, 1.0]])
    x = network_input(bgr, gains, torch.device("cpu"))
    assert x.shape == (2, 3, 1, 1)
    assert x.is_contiguous(memory_format=torch.channels_last)
    np.testing.assert_allclose(x[0, :, 0, 0].numpy(), [250 / 255, 20 / 255, 10 / 255], rtol=1e-6)
    # red 255 x 1.1 clips to 1; green 128 x 0.9; blue 0
    np.testing.assert_allclose(x[1, :, 0, 0].numpy(), [1.0, 128 * 0.9 / 255, 0.0], rtol=1e-6)


def test_batches_reach_the_network_as_tensors_sharing_their_memory() -> None:
    arrays = (np.zeros((2, 4, 6, 3), np.uint8), np.ones((2, 3), np.float32), np.zeros((1, 6), np.float32))
    images, gains, targets = tensors(pin_memory=False)(arrays)
    assert images.dtype == torch.uint8 and gains.dtype == targets.dtype == torch.float32
    images[0, 0, 0, 0] = 7
    assert arrays[0][0, 0, 0, 0] == 7


def test_short_run_from_scratch_saves_a_loadable_checkpoint_with_its_widths(tmp_path: Path) -> None:
    tiny_dataset = write_tiny_dataset(tmp_path)
    out = tiny_dataset / "run.pt"
    widths = (8, 16, 16, 32, 32)
    argv = ["--data", str(tiny_dataset), "--out", str(out), "--device", "cpu", "--workers", "0"]
    argv += ["--batch", "4", "--max-steps", "3", "--widths", ",".join(map(str, widths))]
    argv += ["--crop", "64,96", "--crop-batch", "4"]
    assert main(argv) == 0
    model, meta = load_checkpoint(out, len(PART_CLASSES))
    assert model.widths == widths and meta["widths"] == list(widths)
    assert meta["steps"] == 3 and tuple(meta["input_hw"]) == (H, W)
    model.eval()
    model.export_mode = True
    with torch.no_grad():
        rows = model(torch.zeros(1, 3, H, W))
    assert rows.shape == (1, 3 * (H * W // 64 + H * W // 256 + H * W // 1024), 5 + len(PART_CLASSES))
    assert torch.isfinite(rows).all()


def test_widths_must_be_five_even_numbers() -> None:
    anchors = [[(1.0, 1.0)] * 3] * 3
    with pytest.raises(ValueError, match="5 even positive widths"):
        TinyYolo(4, anchors, (16, 32, 48, 96))
    with pytest.raises(ValueError, match="5 even positive widths"):
        TinyYolo(4, anchors, (16, 32, 47, 96, 128))


def test_shipped_ir_is_the_committed_shipped_checkpoint() -> None:
    """The model card's claim, checked: the IR the service loads computes what the shipped run's EMA weights do
    (to the IR's FP16 weight compression)."""
    ov = pytest.importorskip("openvino")
    model, meta = load_checkpoint(SHIPPED_CHECKPOINT, len(PART_CLASSES))
    assert tuple(meta.get("widths", DEFAULT_WIDTHS)) == DEFAULT_WIDTHS
    model.eval()
    model.export_mode = True
    rig = LabCameraRig(D435I_COLOR_848X480, CameraPose.look_at((-2.9, 0.6, 1.3)), seed=11)
    shot = rig.capture(Target(yaw_rad=0.3), [], 3.0)
    x = to_input_tensor(letterbox(shot.color_bgr8, tuple(meta["input_hw"]))[0])
    with torch.no_grad():
        expected = model(torch.from_numpy(x)).numpy()
    compiled = ov.Core().compile_model(
        str(ROOT / "services/vision/models/marvin_det.xml"), "CPU", {"INFERENCE_PRECISION_HINT": "f32"}
    )
    got = compiled(x)[0]
    assert got.shape == expected.shape
    scores = expected[..., 4]
    np.testing.assert_allclose(got[..., 4], scores, atol=0.02)
    confident = scores > 0.3
    assert confident.any()
    np.testing.assert_allclose(got[confident][:, :4], expected[confident][:, :4], rtol=0.02, atol=0.5)


def test_a_checkpoint_scores_on_a_device_other_than_the_cpu() -> None:
    # eval_detector --checkpoint runs the network where torch finds a GPU; its decode grid must follow
    # the input there ("meta" stands in for CUDA on a machine without one).
    from tools.yolo_model import SHIPPED_CHECKPOINT, load_checkpoint

    model, _meta = load_checkpoint(SHIPPED_CHECKPOINT, len(PART_CLASSES))
    model.export_mode = True
    with torch.no_grad():
        rows = model.eval().to("meta")(torch.zeros(1, 3, 64, 96, device="meta"))
    assert rows.device.type == "meta" and tuple(rows.shape) == (1, 3 * (8 * 12 + 4 * 6 + 2 * 3), 9)
