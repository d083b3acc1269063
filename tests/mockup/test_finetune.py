"""`marvin detector finetune`'s training set (the lab's labelled frames, then renders, in gen_dataset's format)
and, with torch, one step from the shipped checkpoint to an exported IR and its model card (integration)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tests.mockup.conftest import INPUT_HW
from tools.eval_detector import capture_set
from tools.finetune_detector import write_mixed_set


def test_the_mixed_set_holds_the_lab_frames_then_the_renders(
    tmp_path: Path,
    labelled_capture: Path,
) -> None:
    mixed = write_mixed_set([labelled_capture], tmp_path, INPUT_HW, renders_per_frame=0.5)
    assert (mixed.lab_frames, mixed.renders) == (8, 4)
    images = np.load(tmp_path / "train_images.npy")
    labels = np.load(tmp_path / "train_labels.npy")
    assert images.shape == (12, *INPUT_HW, 3) and labels.shape == (mixed.boxes, 6)
    lab_images, truths = capture_set(labelled_capture, INPUT_HW)
    np.testing.assert_array_equal(images[:8], lab_images)
    for i, truth in enumerate(truths):
        np.testing.assert_allclose(labels[labels[:, 0] == i, 1:], truth)
    assert set(labels[:, 0].astype(int)) >= set(range(8, 12))  # every render brought boxes


@pytest.mark.integration
def test_one_step_from_the_shipped_checkpoint_exports_an_ir_and_a_card(
    tmp_path: Path,
    labelled_capture: Path,
) -> None:
    pytest.importorskip("torch")
    from services.cli import main

    out = tmp_path / "model"
    assert main(["detector", "finetune", str(labelled_capture), "--out", str(out), "--max-steps", "1"]) == 0
    assert (out / "marvin_det.xml").is_file() and (out / "marvin_det.onnx").is_file()
    assert "8 labelled lab frames" in (out / "MODEL_CARD.md").read_text()
