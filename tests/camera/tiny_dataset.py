"""A dataset as tools/gen_dataset.py writes it, small enough for a test: the training tools read it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from schemas.vision import PART_CLASSES

H, W = 128, 192
BODY_WH, ANTENNA_WH = (60.0, 40.0), (4.0, 8.0)


def write_tiny_dataset(folder: Path, frames: int = 12) -> Path:
    """`frames` grey frames, each with a body and an antenna above it (the class `--crop` centres on)."""
    rng = np.random.default_rng(3)
    images = np.full((frames, H, W, 3), 114, np.uint8)
    rows = []
    for i in range(frames):
        x, y = rng.uniform(10, W - 80), rng.uniform(10, H - 60)
        images[i, int(y) : int(y) + 40, int(x) : int(x) + 60] = (30, 160, 220)
        images[i, int(y) - 8 : int(y), int(x) + 20 : int(x) + 24] = (250, 250, 250)
        rows.append((i, 0, x, y, x + 60, y + 40))
        rows.append((i, PART_CLASSES.index("antenna"), x + 20, y - 8, x + 24, y))
    np.save(folder / "train_images.npy", images)
    np.save(folder / "train_labels.npy", np.array(rows, np.float32))
    return folder
