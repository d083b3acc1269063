"""The evaluation's local-contrast measure, on drawn boxes."""

from __future__ import annotations

import numpy as np
import pytest

from tools.eval_detector import local_contrast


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
