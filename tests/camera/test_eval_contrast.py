"""The evaluation's local-contrast measure, on drawn boxes, and how it reads a rendered split."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tools.eval_detector import (
    SHORT_SIDE_BINS,
    found_by_band,
    local_contrast,
    rendered_set,
    short_side,
    truth_best_ious,
)

pytestmark = pytest.mark.integration


@pytest.mark.parametrize(("part", "around", "expected"), [(100, 100, 0.0), (60, 100, 40.0), (200, 20, 180.0)])
def test_contrast_is_the_grey_gap_between_a_part_and_its_ring(part: int, around: int, expected: float) -> None:
    image = np.full((120, 160, 3), around, np.uint8)
    image[40:70, 50:90] = part
    assert local_contrast(image, np.array([50, 40, 90, 70], np.float32)) == pytest.approx(expected)


def test_a_thin_part_is_measured_on_itself_not_on_its_edges() -> None:
    image = np.full((120, 160, 3), 10, np.uint8)
    image[20:100, 78:82] = 90  # a 4 px mast
    assert local_contrast(image, np.array([78, 20, 82, 100], np.float32)) == pytest.approx(80.0)


def test_a_box_at_the_image_edge_still_has_a_ring() -> None:
    image = np.full((120, 160, 3), 30, np.uint8)
    image[0:20, 0:20] = 130
    assert local_contrast(image, np.array([0, 0, 20, 20], np.float32)) == pytest.approx(100.0)


def test_a_split_is_read_per_image_and_cut_to_its_first_images(tmp_path: Path) -> None:
    np.save(tmp_path / "train_images.npy", np.zeros((4, 8, 8, 3), np.uint8))
    rows = [(0, 1, 0, 0, 2, 2), (2, 0, 1, 1, 3, 3), (2, 3, 4, 4, 6, 6), (3, 2, 0, 0, 1, 1)]
    np.save(tmp_path / "train_labels.npy", np.array(rows, np.float32))
    images, truths = rendered_set(tmp_path, "train")
    assert len(images) == 4 and [len(t) for t in truths] == [1, 0, 2, 1]
    images, truths = rendered_set(tmp_path, "train", count=3)
    assert len(images) == 3 and [len(t) for t in truths] == [1, 0, 2]
    np.testing.assert_array_equal(truths[2][:, 0], [0, 3])  # class then box, the image index dropped


def test_found_by_band_counts_each_truth_in_its_band(capsys: pytest.CaptureFixture[str]) -> None:
    images = np.zeros((1, 100, 100, 3), np.uint8)
    truths = [np.array([[0, 10, 10, 14, 40], [0, 50, 50, 90, 90], [0, 20, 60, 25, 70]], np.float32)]
    # the 40 px body is found; the 4 px one gets a box shifted 2 px (IoU 1/3), the 5 px one nothing
    detections = [np.array([[50, 50, 90, 90, 0.9, 0], [12, 10, 16, 40, 0.8, 0]], np.float32)]
    best_ious = truth_best_ious(detections, truths)
    found_by_band(images, truths, best_ious, [("short side (px)", short_side, SHORT_SIDE_BINS)])
    line = capsys.readouterr().out.splitlines()[0]
    assert "0-6: 2 (0% found)" in line and "32-64: 1 (100% found)" in line
    assert line.endswith("missed 2, 2 of them below 10")
