"""YOLOv5 head rows -> scored, class-aware-suppressed boxes in the colour image's pixels.

Pure numpy and OpenCV, no inference: the detector hands its raw output here.
Row layout (YOLOv5 export, sigmoid applied): cx, cy, w, h, objectness, one score per class,
in the letterboxed model input's pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from schemas.vision import PART_CLASSES
from services.vision.boxes import Boxes

PAD_VALUE = 114
"""YOLOv5's letterbox grey, in 0..255 units: the service's graph and the training tools pad with it."""
NUM_CLASSES = len(PART_CLASSES)
ROW_WIDTH = 5 + NUM_CLASSES


def _aspect_keeping_ratio(source_wh: tuple[int, int], model_wh: tuple[int, int]) -> float:
    return min(model_wh[0] / source_wh[0], model_wh[1] / source_wh[1])


@dataclass(frozen=True)
class Letterbox:
    """Source image -> model input: resize by (scale_x, scale_y), then pad (pad_left, pad_top).

    The two scales differ only by the rounding of the resized size; undoing with the exact
    scale the graph used keeps boxes sub-pixel accurate.
    """

    source_wh: tuple[int, int]
    model_wh: tuple[int, int]
    resized_wh: tuple[int, int]
    pad_left: int
    pad_top: int

    @classmethod
    def fit(cls, source_wh: tuple[int, int], model_wh: tuple[int, int]) -> Letterbox:
        """YOLOv5's letterbox: keep the aspect ratio, centre, pad the rest."""
        (sw, sh), (mw, mh) = source_wh, model_wh
        if min(sw, sh, mw, mh) < 1:
            raise ValueError(f"Expected positive image sizes, got source {source_wh}, model {model_wh}")
        ratio = _aspect_keeping_ratio(source_wh, model_wh)
        rw, rh = min(mw, max(1, round(sw * ratio))), min(mh, max(1, round(sh * ratio)))
        return cls(source_wh, model_wh, (rw, rh), (mw - rw) // 2, (mh - rh) // 2)

    @property
    def ratio(self) -> float:
        """The one scale the aspect-keeping resize aims at (scale_xy is what the rounding made of it)."""
        return _aspect_keeping_ratio(self.source_wh, self.model_wh)

    @property
    def pad_right(self) -> int:
        return self.model_wh[0] - self.resized_wh[0] - self.pad_left

    @property
    def pad_bottom(self) -> int:
        return self.model_wh[1] - self.resized_wh[1] - self.pad_top

    @property
    def scale_xy(self) -> tuple[float, float]:
        return self.resized_wh[0] / self.source_wh[0], self.resized_wh[1] / self.source_wh[1]

    def to_source(self, boxes_xyxy: np.ndarray) -> np.ndarray:
        """Boxes (N, 4) in model pixels -> source pixels, clipped to the image."""
        sx, sy = self.scale_xy
        out = (np.asarray(boxes_xyxy, dtype=np.float64) - self._pad_xyxy) / (sx, sy, sx, sy)
        # minimum/maximum, not np.clip: the same result without clip's wrapper (a few us per frame)
        return np.minimum(np.maximum(out, 0.0, out=out), self._source_xyxy, out=out)

    @property
    def _pad_xyxy(self) -> tuple[int, int, int, int]:
        return (self.pad_left, self.pad_top, self.pad_left, self.pad_top)

    @property
    def _source_xyxy(self) -> tuple[int, int, int, int]:
        return (self.source_wh[0], self.source_wh[1], self.source_wh[0], self.source_wh[1])


def from_selected(selected: np.ndarray) -> Boxes:
    """In-graph NMS output rows (class, score, x1, y1, x2, y2), best first -> Boxes (model pixels)."""
    selected = np.asarray(selected, dtype=np.float64).reshape(-1, 6)
    return Boxes(selected[:, 2:6], selected[:, 1], selected[:, 0].astype(np.int64))


def decode(rows: np.ndarray, conf_threshold: float) -> Boxes:
    """Rows (N, 5 + nc) -> candidates whose obj x best-class score passes, boxes as xyxy (model pixels)."""
    obj = rows[:, 4]
    keep = obj >= conf_threshold  # obj bounds obj*cls, so this cheap cut loses nothing
    rows = rows[keep]
    if rows.shape[0] == 0:
        return Boxes.empty()
    class_scores = rows[:, 5:] * rows[:, 4:5]
    classes = np.argmax(class_scores, axis=1)
    scores = class_scores[np.arange(rows.shape[0]), classes]
    keep = scores >= conf_threshold
    rows, scores, classes = rows[keep], scores[keep], classes[keep]
    half_w, half_h = rows[:, 2] / 2.0, rows[:, 3] / 2.0
    xyxy = np.stack([rows[:, 0] - half_w, rows[:, 1] - half_h, rows[:, 0] + half_w, rows[:, 1] + half_h], axis=1)
    return Boxes(xyxy.astype(np.float64), scores.astype(np.float64), classes.astype(np.int64))


def nms_opencv(boxes: Boxes, iou_threshold: float, max_detections: int) -> Boxes:
    """Class-aware NMS through cv2.dnn.NMSBoxesBatched (boxes as x, y, w, h)."""
    if len(boxes) == 0:
        return boxes
    xywh = boxes.xyxy.copy()
    xywh[:, 2:] -= xywh[:, :2]
    # score_threshold 0: the confidence cut is already done in `decode`.
    keep = cv2.dnn.NMSBoxesBatched(xywh, boxes.scores, boxes.classes.astype(np.int32), 0.0, iou_threshold)
    keep = np.asarray(keep, dtype=np.int64).reshape(-1)
    keep = keep[np.argsort(-boxes.scores[keep], kind="stable")][:max_detections]
    return Boxes(boxes.xyxy[keep], boxes.scores[keep], boxes.classes[keep])


def _iou_one_to_many(box: np.ndarray, others: np.ndarray) -> np.ndarray:
    ix1 = np.maximum(box[0], others[:, 0])
    iy1 = np.maximum(box[1], others[:, 1])
    ix2 = np.minimum(box[2], others[:, 2])
    iy2 = np.minimum(box[3], others[:, 3])
    inter = np.clip(ix2 - ix1, 0, None) * np.clip(iy2 - iy1, 0, None)
    area = (box[2] - box[0]) * (box[3] - box[1])
    areas = (others[:, 2] - others[:, 0]) * (others[:, 3] - others[:, 1])
    return inter / np.maximum(area + areas - inter, 1e-12)


def nms_reference(boxes: Boxes, iou_threshold: float, max_detections: int) -> Boxes:
    """Greedy per-class NMS in plain numpy: the reference the OpenCV path is tested and timed against."""
    order = np.argsort(-boxes.scores, kind="stable")
    kept: list[int] = []
    suppressed = np.zeros(len(boxes), dtype=bool)
    for rank, i in enumerate(order):
        if suppressed[i]:
            continue
        kept.append(int(i))
        if len(kept) == max_detections:
            break
        rest = order[rank + 1 :]
        rest = rest[(boxes.classes[rest] == boxes.classes[i]) & ~suppressed[rest]]
        if rest.size:
            suppressed[rest[_iou_one_to_many(boxes.xyxy[i], boxes.xyxy[rest]) > iou_threshold]] = True
    idx = np.asarray(kept, dtype=np.int64)
    return Boxes(boxes.xyxy[idx], boxes.scores[idx], boxes.classes[idx])


def postprocess(
    rows: np.ndarray, letterbox: Letterbox, conf_threshold: float, iou_threshold: float, max_detections: int
) -> Boxes:
    """Decode -> class-aware NMS -> source-image pixels."""
    kept = nms_opencv(decode(rows, conf_threshold), iou_threshold, max_detections)
    return Boxes(letterbox.to_source(kept.xyxy), kept.scores, kept.classes)
