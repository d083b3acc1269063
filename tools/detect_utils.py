"""Letterbox, YOLOv5 decode + class-aware NMS, and mAP@0.5: shared by dataset generation, training and evaluation.

The letterbox geometry, pad value, decode and NMS are the vision service's own (services.vision.postprocess,
which needs no OpenVINO), so the tools score the model exactly as the service runs it; only the arrays
the tools pass around differ.
"""

from __future__ import annotations

import argparse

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


def average_precision(
    detections: list[np.ndarray], truths: list[np.ndarray], class_index: int, iou: float = 0.5
) -> float:
    """VOC-style all-point AP of one class. detections[i]: (K, 6); truths[i]: (G, 5) (class, x1, y1, x2, y2)."""
    scored: list[tuple[float, bool]] = []
    total = 0
    for det, gt in zip(detections, truths, strict=True):
        gt_c = gt[gt[:, 0] == class_index, 1:5]
        det_c = det[det[:, 5] == class_index]
        det_c = det_c[np.argsort(-det_c[:, 4])]
        total += len(gt_c)
        matched = np.zeros(len(gt_c), bool)
        ious = box_iou(det_c[:, :4], gt_c) if len(gt_c) and len(det_c) else np.zeros((len(det_c), 0))
        for k in range(len(det_c)):
            hit = False
            if ious.shape[1]:
                j = int(np.argmax(np.where(matched, -1.0, ious[k])))
                if ious[k, j] >= iou and not matched[j]:
                    matched[j] = hit = True
            scored.append((float(det_c[k, 4]), hit))
    if total == 0:
        return float("nan")
    scored.sort(key=lambda s: -s[0])
    hits = np.array([s[1] for s in scored], bool)
    tp = np.cumsum(hits)
    fp = np.cumsum(~hits)
    recall = tp / total
    precision = tp / np.maximum(tp + fp, 1)
    mrec = np.concatenate([[0.0], recall, [1.0]])
    mpre = np.concatenate([[1.0], precision, [0.0]])
    mpre = np.maximum.accumulate(mpre[::-1])[::-1]
    steps = np.nonzero(mrec[1:] != mrec[:-1])[0]
    return float(np.sum((mrec[steps + 1] - mrec[steps]) * mpre[steps + 1]))
