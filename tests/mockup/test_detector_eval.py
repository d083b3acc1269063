"""`marvin detector eval`'s set and scoring: a labelled capture read back letterboxed, its labels scored
against themselves at 1.0 and worse once moved; the command on the shipped model (integration)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tests.mockup.conftest import INPUT_HW
from tools.eval_detector import capture_set, report


def as_detections(truths: list[np.ndarray]) -> list[np.ndarray]:
    """Truth rows (class, x1, y1, x2, y2) as detections (x1, y1, x2, y2, score 1, class)."""
    return [np.column_stack([t[:, 1:5], np.ones(len(t)), t[:, 0]]).astype(np.float32) for t in truths]


def test_the_capture_is_read_back_letterboxed(labelled_capture: Path) -> None:
    images, truths = capture_set(labelled_capture, INPUT_HW)
    assert images.shape == (8, *INPUT_HW, 3)
    every = np.concatenate(truths)
    assert {0, 1} <= set(every[:, 0].astype(int))
    # 424 x 240 fits 448 x 256 at 1.057, centred: every box lies on the picture, none on the pad.
    assert every[:, 1].min() >= 0 and every[:, 3].max() <= 448
    assert every[:, 2].min() >= (256 - 240 * 448 / 424) / 2 - 1e-3


def test_labels_scored_against_themselves_are_perfect_and_moved_ones_are_not(
    labelled_capture: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _images, truths = capture_set(labelled_capture, INPUT_HW)
    aps = report("capture", as_detections(truths), truths, rounds=50)
    assert all(ap == pytest.approx(1.0) for ap in aps.values())
    assert "mAP@0.5 1.000" in capsys.readouterr().out
    moved = as_detections(truths)
    for k, det in enumerate(moved):
        if k % 2:
            width = det[:, 2] - det[:, 0]
            det[:, [0, 2]] += width[:, None] * 0.7  # IoU 0.18 with where it was
    worse = report("capture", moved, truths, rounds=50)
    assert np.mean(list(worse.values())) < 0.75
    assert "95 % " in capsys.readouterr().out  # each class's interval


def test_a_capture_with_no_labels_is_refused(tmp_path: Path, labelled_capture: Path) -> None:
    with pytest.raises(ValueError, match="marvin label"):
        capture_set(labelled_capture, INPUT_HW, labels="none-here")


@pytest.mark.integration
def test_the_command_scores_the_shipped_model(labelled_capture: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from services.cli import main

    assert main(["detector", "eval", "--data", str(labelled_capture), "--bootstrap", "20"]) == 0
    out = capsys.readouterr().out
    assert "capture   body         AP@0.5" in out
    assert "mAP@0.5" in out
