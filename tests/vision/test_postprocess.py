"""Decode, class-aware NMS (OpenCV against a numpy reference) and the letterbox mapping."""

from __future__ import annotations

import numpy as np
import pytest

from services.vision.boxes import Boxes
from services.vision.postprocess import Letterbox, decode, nms_opencv, nms_reference, postprocess


def random_boxes(rng: np.random.Generator, n: int, classes: int = 4) -> Boxes:
    centres = rng.uniform(0, 320, (n, 2))
    sizes = rng.uniform(8, 80, (n, 2))
    xyxy = np.concatenate([centres - sizes / 2, centres + sizes / 2], axis=1)
    # Distinct scores: ties would make the kept set depend on the sort's tie-breaking.
    scores = rng.permutation(np.linspace(0.3, 0.99, n))
    return Boxes(xyxy, scores, rng.integers(0, classes, n))


def kept_set(boxes: Boxes) -> set[tuple[float, ...]]:
    return {
        tuple(np.round(np.append(b, [s, c]), 6))
        for b, s, c in zip(boxes.xyxy, boxes.scores, boxes.classes, strict=False)
    }


@pytest.mark.parametrize("seed", range(20))
def test_opencv_nms_matches_reference(seed: int) -> None:
    rng = np.random.default_rng(seed)
    boxes = random_boxes(rng, int(rng.integers(1, 200)))
    iou = float(rng.uniform(0.3, 0.7))
    ours, reference = nms_opencv(boxes, iou, 300), nms_reference(boxes, iou, 300)
    assert kept_set(ours) == kept_set(reference)
    assert np.all(np.diff(ours.scores) <= 0)


def test_nms_is_class_aware() -> None:
    same = np.array([[10.0, 10.0, 50.0, 50.0], [11.0, 11.0, 51.0, 51.0]])
    boxes = Boxes(same, np.array([0.9, 0.8]), np.array([0, 1]))
    assert len(nms_opencv(boxes, 0.45, 300)) == 2
    boxes = Boxes(same, np.array([0.9, 0.8]), np.array([1, 1]))
    kept = nms_opencv(boxes, 0.45, 300)
    assert len(kept) == 1 and kept.scores[0] == 0.9


def test_max_detections_keeps_the_best() -> None:
    boxes = random_boxes(np.random.default_rng(1), 50)
    far_apart = Boxes(np.array([[i * 100.0, 0, i * 100.0 + 10, 10] for i in range(50)]), boxes.scores, boxes.classes)
    kept = nms_opencv(far_apart, 0.45, 5)
    assert np.allclose(kept.scores, np.sort(boxes.scores)[::-1][:5])


def test_decode_scores_are_obj_times_class() -> None:
    rows = np.array(
        [
            [100, 50, 20, 10, 0.9, 0.1, 0.8, 0.0, 0.0],  # solar_panel, 0.72
            [10, 10, 4, 4, 0.2, 1.0, 0.0, 0.0, 0.0],  # objectness too low
            [30, 30, 10, 10, 0.9, 0.2, 0.2, 0.2, 0.2],  # best class 0.18 < 0.25
        ]
    )
    boxes = decode(rows, 0.25)
    assert len(boxes) == 1
    assert boxes.classes[0] == 1 and boxes.scores[0] == pytest.approx(0.72)
    assert np.allclose(boxes.xyxy[0], [90, 45, 110, 55])


def test_decode_of_nothing_is_empty() -> None:
    assert len(decode(np.zeros((0, 9)), 0.25)) == 0
    assert len(nms_opencv(Boxes.empty(), 0.45, 10)) == 0


def test_letterbox_geometry_and_inverse() -> None:
    lb = Letterbox.fit((848, 480), (320, 320))
    assert lb.resized_wh == (320, 181) and lb.pad_left == 0 and lb.pad_top == 69 and lb.pad_bottom == 70
    assert lb.ratio == 320 / 848 and Letterbox.fit((480, 848), (320, 320)).ratio == 320 / 848
    source = np.array([[100.0, 50.0, 700.0, 400.0]])
    sx, sy = lb.scale_xy
    model = np.array([[100 * sx, 50 * sy + 69, 700 * sx, 400 * sy + 69]])
    assert np.allclose(lb.to_source(model), source)


def test_letterbox_clips_to_image() -> None:
    lb = Letterbox.fit((640, 480), (320, 320))
    assert np.allclose(lb.to_source(np.array([[-10.0, 0.0, 400.0, 400.0]])), [[0, 0, 640, 480]])


def test_postprocess_returns_source_pixels() -> None:
    lb = Letterbox.fit((848, 480), (320, 320))
    rows = np.array([[160.0, 160.0, 32.0, 32.0, 0.95, 0.95, 0.0, 0.0, 0.0]])
    boxes = postprocess(rows, lb, 0.25, 0.45, 10)
    cx, cy = boxes.xyxy[0, [0, 2]].mean(), boxes.xyxy[0, [1, 3]].mean()
    assert cx == pytest.approx(424.0) and cy == pytest.approx((160 - 69) / lb.scale_xy[1])
