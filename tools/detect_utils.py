"""Letterbox, YOLOv5 decode + class-aware NMS, and mAP@0.5: shared by dataset generation, training and evaluation.

The letterbox geometry, pad value, decode and NMS are the vision service's own (services.vision.postprocess,
which needs no OpenVINO), so the tools score the model exactly as the service runs it; only the arrays
the tools pass around differ.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass

import cv2
import numpy as np

from services.vision.postprocess import PAD_VALUE, Letterbox, nms_opencv
from services.vision.postprocess import decode as decode_rows

INPUT_HW = (384, 640)
"""The shipped model's input (height, width), the datasets' default: 848x480 frames letterbox to 640x362
(run 1 of the model card trained at 256x448, where an antenna mast was 2-3 px wide)."""


def stride_hw(text: str) -> tuple[int, int]:
    """An argparse type: "384,640" -> (384, 640), a height,width the network's stride 32 divides."""
    try:
        hw = tuple(int(v) for v in text.split(","))
    except ValueError:
        hw = ()
    if len(hw) != 2 or any(v <= 0 or v % 32 for v in hw):
        raise argparse.ArgumentTypeError(f"Expected height,width in multiples of 32, got {text!r}")
    return hw[0], hw[1]


def letterbox(
    image: np.ndarray, input_hw: tuple[int, int] = INPUT_HW, pad_value: int = PAD_VALUE
) -> tuple[np.ndarray, float, tuple[int, int]]:
    """YOLOv5 letterbox: keep aspect, resize, centre on a pad_value canvas; returns (img, scale, (pad_x, pad_y))."""
    h, w = image.shape[:2]
    plan = Letterbox.fit((w, h), (input_hw[1], input_hw[0]))
    scale = plan.ratio
    resized = cv2.resize(image, plan.resized_wh, interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR)
    (new_w, new_h), pad_x, pad_y = plan.resized_wh, plan.pad_left, plan.pad_top
    canvas = np.full((input_hw[0], input_hw[1], 3), pad_value, np.uint8)
    canvas[pad_y : pad_y + new_h, pad_x : pad_x + new_w] = resized
    return canvas, scale, (pad_x, pad_y)


def to_input_tensor(letterboxed_bgr: np.ndarray) -> np.ndarray:
    """HxWx3 BGR uint8 -> 1x3xHxW RGB float32 in [0, 1] (the model's input contract)."""
    rgb = letterboxed_bgr[..., ::-1].astype(np.float32) / 255.0
    return np.ascontiguousarray(rgb.transpose(2, 0, 1)[None])


def decode(output: np.ndarray, conf: float = 0.25, iou: float = 0.45, max_det: int = 300) -> np.ndarray:
    """(N, 5 + nc) rows -> (K, 6) detections (x1, y1, x2, y2, score, class) after class-aware NMS."""
    rows = output.reshape(-1, output.shape[-1])
    boxes = nms_opencv(decode_rows(rows, conf), iou, max_det)
    return np.column_stack([boxes.xyxy, boxes.scores, boxes.classes]).astype(np.float32)


def box_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, 4) x (M, 4) xyxy -> (N, M) IoU."""
    tl = np.maximum(a[:, None, :2], b[None, :, :2])
    br = np.minimum(a[:, None, 2:], b[None, :, 2:])
    inter = np.clip(br - tl, 0, None).prod(axis=2)
    area_a = (a[:, 2:] - a[:, :2]).prod(axis=1)
    area_b = (b[:, 2:] - b[:, :2]).prod(axis=1)
    return inter / (area_a[:, None] + area_b[None, :] - inter + 1e-9)


@dataclass(frozen=True)
class ClassMatches:
    """One class's detections over a set of images, each matched once to the class's truths at an IoU: all that
    AP needs, so a resampling of the images (`average_precision_of`'s weights) costs no matching."""

    scores: np.ndarray
    """(R,) every detection's score, best first (ties keep image order, then the image's own order)."""
    hits: np.ndarray
    """(R,) bool: the detection matched a truth no better-scored detection of its image had taken."""
    image: np.ndarray
    """(R,) the index of the image each detection is from."""
    truths_per_image: np.ndarray
    """(I,) the class's truth count in each image."""


def match_class(
    detections: list[np.ndarray], truths: list[np.ndarray], class_index: int, iou: float = 0.5
) -> ClassMatches:
    """VOC matching (the devkit's voc_eval): per image, detections best first each go to the truth they overlap
    most, a hit if at `iou` or more and that truth is not taken yet; a duplicate of a taken truth is a miss even
    where it also overlaps a free one. detections[i]: (K, 6) xyxy, score, class; truths[i]: (G, 5) class, xyxy."""
    scores: list[np.ndarray] = []
    hits: list[np.ndarray] = []
    counts = np.zeros(len(truths), np.int64)
    for i, (det, gt) in enumerate(zip(detections, truths, strict=True)):
        gt_c = gt[gt[:, 0] == class_index, 1:5]
        det_c = det[det[:, 5] == class_index]
        det_c = det_c[np.argsort(-det_c[:, 4], kind="stable")]
        counts[i] = len(gt_c)
        matched = np.zeros(len(gt_c), bool)
        hit = np.zeros(len(det_c), bool)
        if len(gt_c) and len(det_c):
            ious = box_iou(det_c[:, :4], gt_c)
            for k in range(len(det_c)):
                j = int(np.argmax(ious[k]))
                if ious[k, j] >= iou and not matched[j]:
                    matched[j] = hit[k] = True
        scores.append(det_c[:, 4].astype(np.float64))
        hits.append(hit)
    image = np.concatenate([np.full(len(h), i, np.int64) for i, h in enumerate(hits)] or [np.zeros(0, np.int64)])
    all_scores = np.concatenate(scores or [np.zeros(0)])
    order = np.argsort(-all_scores, kind="stable")
    all_hits = np.concatenate(hits or [np.zeros(0, bool)])
    return ClassMatches(all_scores[order], all_hits[order], image[order], counts)


def average_precision_of(matches: ClassMatches, image_weights: np.ndarray | None = None) -> float:
    """VOC all-point AP from matched detections; `image_weights` (I,) counts each image that many times (a
    bootstrap resample: how often the image was drawn). NaN where the weighted images hold no truth."""
    weights = np.ones(len(matches.truths_per_image)) if image_weights is None else np.asarray(image_weights, float)
    total = float(weights @ matches.truths_per_image)
    if total == 0:
        return float("nan")
    per_detection = weights[matches.image]
    tp = np.cumsum(per_detection * matches.hits)
    fp = np.cumsum(per_detection * ~matches.hits)
    recall = tp / total
    # 0 before the first detection of a drawn image; the running maximum from the right below overrides it
    precision = tp / np.maximum(tp + fp, 1e-12)
    mrec = np.concatenate([[0.0], recall, [1.0]])
    mpre = np.concatenate([[1.0], precision, [0.0]])
    mpre = np.maximum.accumulate(mpre[::-1])[::-1]
    steps = np.nonzero(mrec[1:] != mrec[:-1])[0]
    return float(np.sum((mrec[steps + 1] - mrec[steps]) * mpre[steps + 1]))


def average_precision(
    detections: list[np.ndarray], truths: list[np.ndarray], class_index: int, iou: float = 0.5
) -> float:
    """VOC-style all-point AP of one class. detections[i]: (K, 6); truths[i]: (G, 5) (class, x1, y1, x2, y2)."""
    return average_precision_of(match_class(detections, truths, class_index, iou))


def bootstrap_aps(matches: list[ClassMatches], rounds: int, seed: int = 0) -> np.ndarray:
    """(rounds, classes) AP of each of `matches`' classes on resamples of the images (drawn with replacement, as
    many as there are): how much each figure owes to which images the set happened to hold. The resamples
    depend only on `seed` and the image count, so two models' rounds on the same images pair up."""
    count = len(matches[0].truths_per_image)
    rng = np.random.default_rng(seed)
    out = np.empty((rounds, len(matches)))
    for r in range(rounds):
        weights = np.bincount(rng.integers(0, count, count), minlength=count).astype(np.float64)
        out[r] = [average_precision_of(m, weights) for m in matches]
    return out


def bootstrap_means(matches: list[ClassMatches], rounds: int, seed: int = 0) -> np.ndarray:
    """(rounds,) mAP over `matches`' classes on `bootstrap_aps`' resamples: two models' rounds on the same
    images pair up, so their difference, round by round, is the paired spread of the difference."""
    return np.nanmean(bootstrap_aps(matches, rounds, seed), axis=1)
