"""Render a detector dataset of random satellite mock-ups into a folder (never into the repository).

    python -m tools.gen_dataset --split train --count 6000 --out /tmp/marvin_ds
    python -m tools.gen_dataset --split heldout --count 600 --out /tmp/marvin_ds

Writes <split>_images.npy (N, H, W, 3) uint8 BGR letterboxed to the model input, and <split>_labels.npy
(M, 6) float32 rows (image, class, x1, y1, x2, y2) in input pixels. Image i of a split is drawn from
numpy's Generator seeded with (SPLIT_SEED[split], i): splits never share a seed.
"""

from __future__ import annotations

import argparse
import contextlib
import multiprocessing
import time
from pathlib import Path

import cv2
import numpy as np

from sim.camera.materials import lab_floor
from sim.camera.render import Renderer, SceneBox, floor_box
from tools.detect_utils import INPUT_HW, letterbox, stride_hw
from tools.scene_random import (
    HELDOUT_RANGES,
    TRAIN_RANGES,
    distractors,
    random_background,
    random_intrinsics,
    random_light,
    random_mockup,
    random_view,
)

SPLIT_SEED = {"train": 1_000, "heldout": 2_000}
SPLIT_RANGES = {"train": TRAIN_RANGES, "heldout": HELDOUT_RANGES}
MIN_VISIBLE_PX = 12
"""A part with fewer visible pixels (full resolution) is not labelled: nobody could draw its box."""


def render_sample(split: str, index: int, input_hw: tuple[int, int] = INPUT_HW) -> tuple[np.ndarray, np.ndarray]:
    """One letterboxed image and its (G, 5) labels (class, x1, y1, x2, y2) in input pixels."""
    rng = np.random.default_rng([SPLIT_SEED[split], index])
    ranges = SPLIT_RANGES[split]
    parts = random_mockup(rng, ranges)
    intrinsics = random_intrinsics(rng)
    pose, attitude = random_view(rng, ranges, intrinsics)
    boxes = [SceneBox(attitude @ c, attitude @ r, h, m, label, cls) for cls, label, c, r, h, m in parts]
    radius = max(float(np.linalg.norm(c) + np.linalg.norm(h)) for _, _, c, _, h, _ in parts)
    boxes += distractors(rng, radius)
    statics = [floor_box(rng.uniform(0.7, 1.8), lab_floor(rng))] if rng.random() < 0.4 else []
    background = random_background(rng, intrinsics.width, intrinsics.height)
    light = random_light(rng)
    renderer = Renderer(intrinsics, pose, statics, background, light)
    result = renderer.render(boxes, light)
    canvas, scale, (pad_x, pad_y) = letterbox(result.color_bgr8, input_hw, int(rng.choice([114, 114, 0, 127])))
    canvas = _camera_effects(rng, canvas)
    labels = [
        (gt.class_index, *(np.asarray(gt.box_px) * scale + (pad_x, pad_y, pad_x, pad_y)))
        for gt in result.boxes
        if gt.visible_px >= MIN_VISIBLE_PX
    ]
    out = np.array(labels, np.float32).reshape(-1, 5)
    keep = ((out[:, 3] - out[:, 1]) >= 2) & ((out[:, 4] - out[:, 2]) >= 2)
    return canvas, out[keep]


def _camera_effects(rng: np.random.Generator, image: np.ndarray) -> np.ndarray:
    """Exposure, gamma, optics blur and sensor noise."""
    img = image.astype(np.float32) * rng.uniform(0.7, 1.3)
    img = 255.0 * (np.clip(img, 0, 255) / 255.0) ** rng.uniform(0.8, 1.25)
    sigma = rng.uniform(0.0, 0.9)
    if sigma > 0.4:
        img = cv2.GaussianBlur(img, (0, 0), sigma)
    img += rng.normal(0, rng.uniform(0, 6), img.shape).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)


def _render_indexed(job: tuple[str, int, tuple[int, int]]) -> tuple[np.ndarray, np.ndarray]:
    return render_sample(*job)


def generate(
    split: str, count: int, out_dir: Path, start: int = 0, workers: int = 1, input_hw: tuple[int, int] = INPUT_HW
) -> None:
    """Image i depends only on (split, start + i), so any number of workers writes the same files."""
    out_dir.mkdir(parents=True, exist_ok=True)
    images = np.lib.format.open_memmap(out_dir / f"{split}_images.npy", "w+", np.uint8, (count, *input_hw, 3))
    rows = []
    t0 = time.perf_counter()
    jobs = [(split, start + i, input_hw) for i in range(count)]
    with multiprocessing.get_context("spawn").Pool(workers) if workers > 1 else contextlib.nullcontext() as pool:
        samples = pool.imap(_render_indexed, jobs, chunksize=16) if pool else map(_render_indexed, jobs)
        for i, (image, labels) in enumerate(samples):
            images[i] = image
            rows.extend([i, *lab] for lab in labels)
            if (i + 1) % 500 == 0:
                print(f"{split}: {i + 1}/{count} images, {time.perf_counter() - t0:.0f} s", flush=True)
    images.flush()
    np.save(out_dir / f"{split}_labels.npy", np.array(rows, np.float32).reshape(-1, 6))
    print(f"{split}: {count} images, {len(rows)} boxes in {time.perf_counter() - t0:.0f} s -> {out_dir}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--split", choices=sorted(SPLIT_SEED), required=True)
    parser.add_argument("--count", type=int, required=True)
    parser.add_argument("--out", type=Path, default=Path("/tmp/marvin_ds"))
    parser.add_argument("--workers", type=int, default=1, help="rendering processes (the output does not change)")
    parser.add_argument(
        "--input-hw",
        type=stride_hw,
        default=INPUT_HW,
        help=f"letterbox to this model input height,width (default {INPUT_HW[0]},{INPUT_HW[1]}; multiples of 32)",
    )
    args = parser.parse_args(argv)
    generate(args.split, args.count, args.out, workers=args.workers, input_hw=args.input_hw)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
