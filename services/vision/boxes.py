"""Detections of one frame as arrays: what the detector hands on and the localiser reads, without OpenCV."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Boxes:
    """Detections of one frame, best first: xyxy (N, 4) pixels, scores (N,), classes (N,) int."""

    xyxy: np.ndarray
    scores: np.ndarray
    classes: np.ndarray

    def __len__(self) -> int:
        return int(self.scores.shape[0])

    @classmethod
    def empty(cls) -> Boxes:
        return cls(np.zeros((0, 4)), np.zeros(0), np.zeros(0, dtype=np.int64))
