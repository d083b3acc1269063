"""Training augmentation: every kept label still bounds its own pixels; cut-away parts are dropped."""

from __future__ import annotations

import numpy as np
import pytest

from tools.augment import MIN_AREA_KEPT, crop_around_part, hflip, zoom

H, W = 256, 448
COLOURS = np.array([(10, 250, 20), (240, 30, 30), (30, 30, 240)])  # no one a blend of others or grey


def _scene(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Grey canvas with 3 solid rectangles in distinct colours; labels are the boxes of their visible pixels."""
    image = np.full((H, W, 3), 114, np.uint8)
    rows = []
    for k in range(3):
        x1, y1 = rng.uniform(0, W - 40), rng.uniform(0, H - 40)
        x2, y2 = x1 + rng.uniform(8, 120), y1 + rng.uniform(8, 90)
        x1, y1, x2, y2 = (round(v) for v in (x1, y1, min(x2, W), min(y2, H)))
        image[y1:y2, x1:x2] = COLOURS[k]
    for k in range(3):
        if (box := _pixel_box(image, COLOURS[k])) is not None:  # a later rectangle may hide an earlier one
            rows.append((k, *box))
    return image, np.array(rows, np.float32)


def _pixel_box(image: np.ndarray, colour: np.ndarray) -> tuple[float, float, float, float] | None:
    ys, xs = np.nonzero(np.all(np.abs(image.astype(int) - colour) <= 2, axis=2))
    if xs.size == 0:
        return None
    return xs.min(), ys.min(), xs.max() + 1, ys.max() + 1


@pytest.mark.parametrize("seed", range(40))
def test_zoomed_labels_follow_the_pixels(seed: int) -> None:
    rng = np.random.default_rng(seed)
    image, labels = _scene(rng)
    out, kept = zoom(image, labels, rng, (0.6, 1.6))
    assert out.shape == image.shape
    for cls, *box in kept:
        found = _pixel_box(out, COLOURS[int(cls)])
        assert found is not None, f"label {cls} kept but its pixels are gone"
        # a later rectangle may cover part of an earlier one, so the pixels can only be inside the label
        assert found[0] >= box[0] - 1.5 and found[1] >= box[1] - 1.5
        assert found[2] <= box[2] + 1.5 and found[3] <= box[3] + 1.5


def test_a_part_zoomed_mostly_out_of_frame_is_dropped() -> None:
    labels = np.array([[1, 400, 100, 448, 140]], np.float32)  # at the right edge
    image = np.full((H, W, 3), 114, np.uint8)
    dropped = kept = 0
    for seed in range(200):
        _, got = zoom(image, labels, np.random.default_rng(seed), (1.5, 1.6))
        kept += len(got)
        dropped += len(got) == 0
        for _, x1, y1, x2, y2 in got:
            assert 0 <= x1 < x2 <= W and 0 <= y1 < y2 <= H
    assert dropped > 0 and kept > 0


def test_min_area_rule() -> None:
    """Shift only (scale 1): a box pushed two thirds out of the frame is gone, one a third out stays."""
    assert 0 < MIN_AREA_KEPT < 1
    labels = np.array([[0, 100, 100, 160, 160]], np.float32)
    image = np.zeros((H, W, 3), np.uint8)
    rng = np.random.default_rng(0)
    for _ in range(300):
        _, got = zoom(image, labels, rng, (1.0, 1.0 + 1e-9))
        if len(got):
            x1, y1, x2, y2 = got[0, 1:]
            assert (x2 - x1) * (y2 - y1) >= MIN_AREA_KEPT * 3600 - 1e-3


@pytest.mark.parametrize("seed", range(40))
def test_cropped_labels_follow_the_pixels(seed: int) -> None:
    rng = np.random.default_rng(seed)
    image, labels = _scene(rng)
    out, kept = crop_around_part(image, labels, rng, (128, 160), focus_classes=(2,))
    assert out.shape == (128, 160, 3)
    for cls, *box in kept:
        found = _pixel_box(out, COLOURS[int(cls)])
        assert found is not None, f"label {cls} kept but its pixels are gone"
        assert found[0] >= box[0] - 0.5 and found[1] >= box[1] - 0.5
        assert found[2] <= box[2] + 0.5 and found[3] <= box[3] + 0.5
    for cls in range(3):  # a part whose pixels fill a fair share of the crop has its label
        pixels = np.all(out == COLOURS[cls], axis=2).sum()
        whole = labels[labels[:, 0] == cls]
        if len(whole) and pixels >= (whole[0, 3] - whole[0, 1]) * (whole[0, 4] - whole[0, 2]) * 0.9:
            assert cls in kept[:, 0]


def test_crop_centres_on_the_focus_part() -> None:
    """A small part far from the centre of a wide frame is in almost every crop that focuses on it, and
    in few random crops."""
    image = np.full((H, W, 3), 114, np.uint8)
    labels = np.array([[0, 0, 0, 440, 250], [3, 420, 10, 436, 26]], np.float32)
    rng = np.random.default_rng(1)
    focused = sum(
        3 in crop_around_part(image, labels, rng, (96, 128), (3,), focus_share=1.0)[1][:, 0] for _ in range(200)
    )
    anywhere = sum(
        3 in crop_around_part(image, labels, rng, (96, 128), (3,), focus_share=0.0)[1][:, 0] for _ in range(200)
    )
    assert focused >= 190
    assert anywhere < 80


def test_hflip_mirrors_boxes() -> None:
    rng = np.random.default_rng(3)
    image, labels = _scene(rng)
    out, flipped = hflip(image, labels)
    for cls, *box in flipped:
        found = _pixel_box(np.ascontiguousarray(out), COLOURS[int(cls)])
        assert found is not None
        assert found[0] >= box[0] - 0.5 and found[2] <= box[2] + 0.5
    assert np.allclose(hflip(*hflip(image, labels))[1], labels)
