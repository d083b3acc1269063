"""Training-time augmentation of letterboxed images and their (class, x1, y1, x2, y2) labels (numpy + OpenCV).

Kept apart from tools/train_detector.py so it is tested without torch: a box must follow its pixels.
"""

from __future__ import annotations

import cv2
import numpy as np

from tools.detect_utils import PAD_VALUE

MIN_SIDE_PX = 2.0
MIN_AREA_KEPT = 0.35
"""A box cut by the frame edge stays a label while this share of its area remains (YOLOv5 keeps 10 %; a
part cut to a third is still recognisable, one cut to a sliver is not)."""


def zoom(
    image: np.ndarray, labels: np.ndarray, rng: np.random.Generator, scale_range: tuple[float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """Scale about a random centre (log-uniform in scale_range), shift by up to a quarter frame, pad grey."""
    height, width = image.shape[:2]
    s = float(np.exp(rng.uniform(np.log(scale_range[0]), np.log(scale_range[1]))))
    cx, cy = rng.uniform(0, width), rng.uniform(0, height)
    tx = cx * (1 - s) + rng.uniform(-0.25, 0.25) * width
    ty = cy * (1 - s) + rng.uniform(-0.25, 0.25) * height
    matrix = np.array([[s, 0, tx], [0, s, ty]], np.float32)
    out = cv2.warpAffine(image, matrix, (width, height), flags=cv2.INTER_LINEAR, borderValue=(PAD_VALUE,) * 3)
    return out, _cut_to_frame(labels, labels[:, 1:5] * s + np.array([tx, ty, tx, ty], np.float32), width, height)


def crop_around_part(
    image: np.ndarray,
    labels: np.ndarray,
    rng: np.random.Generator,
    crop_hw: tuple[int, int],
    focus_classes: tuple[int, ...],
    focus_share: float = 0.75,
) -> tuple[np.ndarray, np.ndarray]:
    """A crop_hw window at native scale, centred near a random part of focus_classes (in focus_share of
    calls, where the image has one), anywhere otherwise: more small-part targets per pixel trained."""
    height, width = image.shape[:2]
    crop_h, crop_w = crop_hw
    focus = labels[np.isin(labels[:, 0], focus_classes)]
    if len(focus) and rng.random() < focus_share:
        part = focus[rng.integers(len(focus))]
        cx = (part[1] + part[3]) / 2 + rng.uniform(-0.25, 0.25) * crop_w
        cy = (part[2] + part[4]) / 2 + rng.uniform(-0.25, 0.25) * crop_h
    else:
        cx, cy = rng.uniform(0, width), rng.uniform(0, height)
    left = int(np.clip(round(cx - crop_w / 2), 0, width - crop_w))
    top = int(np.clip(round(cy - crop_h / 2), 0, height - crop_h))
    out = image[top : top + crop_h, left : left + crop_w]
    boxes = labels[:, 1:5] - np.array([left, top, left, top], np.float32)
    return out, _cut_to_frame(labels, boxes, crop_w, crop_h)


def _cut_to_frame(labels: np.ndarray, boxes: np.ndarray, width: int, height: int) -> np.ndarray:
    """Clip moved boxes to the frame; keep those with MIN_SIDE_PX sides and MIN_AREA_KEPT of their area.

    `boxes` is clipped in place: both callers pass the fresh array their move computed."""
    area = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    boxes[:, [0, 2]] = boxes[:, [0, 2]].clip(0, width)
    boxes[:, [1, 3]] = boxes[:, [1, 3]].clip(0, height)
    w, h = boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1]
    keep = (w >= MIN_SIDE_PX) & (h >= MIN_SIDE_PX) & (w * h >= MIN_AREA_KEPT * area)
    return np.column_stack([labels[keep, :1], boxes[keep]]).astype(np.float32)


def hflip(image: np.ndarray, labels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    width = image.shape[1]
    out = labels.copy()
    out[:, [1, 3]] = width - labels[:, [3, 1]]
    return cv2.flip(image, 1), out  # a contiguous copy: storing a ::-1 view is 15x slower
