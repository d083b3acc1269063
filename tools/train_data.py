"""The torch-free half of the training tools: the dataset's batches, the anchors, and the command line
of tools/train_detector.py with its checks. Kept apart from the network and the loss (torch) so a
machine without the `train` extra still tests them.
"""

from __future__ import annotations

import argparse
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from schemas.vision import PART_CLASSES
from tools.augment import crop_around_part, hflip, zoom
from tools.detect_utils import stride_hw

GAIN_BOX, GAIN_OBJ, GAIN_CLS = 0.05, 0.7, 0.3
"""The loss's box, objectness and class gains (YOLOv5's)."""
SMALL_PARTS = (PART_CLASSES.index("antenna"), PART_CLASSES.index("thruster"))
"""What `--crop` batches centre on: the parts whose AP lags (see the model card)."""
DEFAULT_WIDTHS = (16, 32, 48, 96, 128)
"""Channels after the stem's two strides and at strides 8, 16 and 32: the shipped model (0.43 M parameters)."""

Batch = tuple[np.ndarray, np.ndarray, np.ndarray]
"""(B, H, W, 3) uint8 BGR images, (B, 3) float32 RGB channel gains, (M, 6) float32 targets
(image, class, cx, cy, w, h) in input pixels."""


def parse_widths(text: str) -> tuple[int, int, int, int, int]:
    """A --widths argument, "16,32,48,96,128" -> (16, 32, 48, 96, 128); ValueError unless five numbers."""
    widths = tuple(int(v) for v in text.split(","))
    if len(widths) != 5:
        raise ValueError(f"Expected 5 widths, got {len(widths)}")
    return widths  # type: ignore[return-value]


def kmeans_anchors(wh: np.ndarray, k: int = 9, seed: int = 0, iters: int = 60) -> list[list[tuple[float, float]]]:
    """k-means on box shapes with 1 - IoU as the distance; 3 anchors per level, smallest first."""
    rng = np.random.default_rng(seed)
    centres = wh[rng.choice(len(wh), k, replace=False)]
    for _ in range(iters):
        inter = np.minimum(wh[:, None, :], centres[None]).prod(axis=2)
        iou = inter / (wh.prod(axis=1)[:, None] + centres.prod(axis=1)[None] - inter)
        assign = iou.argmax(axis=1)
        centres = np.array(
            [np.median(wh[assign == j], axis=0) if np.any(assign == j) else centres[j] for j in range(k)]
        )
    centres = centres[np.argsort(centres.prod(axis=1))]
    return [[tuple(float(v) for v in c) for c in centres[i : i + 3]] for i in (0, 3, 6)]


class Batches:
    """Random batches from the memory-mapped dataset: scale/shift jitter, horizontal flips, colour-channel gain.

    The zoom (0.6-1.6x about a random centre, pad 114 like the letterbox) shows the network parts at
    sizes the fixed renders do not have; it is meant to carry it to the held-out set's larger geometry (no
    ablation was run: the model card gives only the figures with it).
    """

    def __init__(self, data_dir: Path, split: str, zoom: tuple[float, float] = (0.6, 1.6)) -> None:
        self.images = np.load(data_dir / f"{split}_images.npy", mmap_mode="r")
        labels = np.load(data_dir / f"{split}_labels.npy")
        order = np.argsort(labels[:, 0], kind="stable")
        labels = labels[order]
        bounds = np.searchsorted(labels[:, 0], np.arange(len(self.images) + 1))
        self.by_image = [labels[bounds[i] : bounds[i + 1], 1:] for i in range(len(self.images))]
        self.with_small_parts = np.flatnonzero([np.isin(lab[:, 0], SMALL_PARTS).any() for lab in self.by_image])
        self.zoom = zoom

    def sample(self, rng: np.random.Generator, batch: int, crop_hw: tuple[int, int] | None = None) -> Batch:
        """A batch of whole frames, or with crop_hw of native-scale crops centred near small parts (drawn
        from the images that have one): (B, H, W, 3) uint8 BGR, (B, 3) RGB channel gains, (M, 6) targets.

        The images stay uint8 until `network_input` (on the training device): a quarter of the bytes to
        move, and the float work is done where the network runs."""
        pool = self.with_small_parts if crop_hw is not None else np.arange(len(self.images))
        idx = np.sort(rng.choice(pool, batch, replace=False))
        raw = self.images[idx]
        height, width = crop_hw or raw.shape[1:3]
        imgs = np.empty((batch, height, width, 3), np.uint8)
        gains = rng.uniform(0.85, 1.15, (batch, 3)).astype(np.float32)
        rows = []
        for b, i in enumerate(idx):
            image, lab = raw[b], self.by_image[i].copy()
            if self.zoom[1] > self.zoom[0] and rng.random() < 0.6:
                image, lab = zoom(image, lab, rng, self.zoom)
            if crop_hw is not None:
                image, lab = crop_around_part(image, lab, rng, crop_hw, SMALL_PARTS)
            if rng.random() < 0.5:
                image, lab = hflip(image, lab)
            imgs[b] = image
            cxcy = (lab[:, 1:3] + lab[:, 3:5]) / 2
            wh = lab[:, 3:5] - lab[:, 1:3]
            rows.append(np.column_stack([np.full(len(lab), b), lab[:, 0], cxcy, wh]))
        return imgs, gains, np.concatenate(rows).astype(np.float32)


class BatchPrefetcher:
    """Training batches prepared ahead on `workers` threads (OpenCV and numpy release the GIL for the
    per-image work; threads need no shared memory, which a GPU machine's container may lack). Batch k
    is drawn with its own generator (seed, k), so the sequence depends on the seed alone, not on the
    number of workers; with crop_hw, odd k are crop batches. workers 0: each batch is made when asked.
    `convert` turns each batch into what the training loop takes (tensors, pinned for a GPU), on the
    worker that made it."""

    def __init__(
        self,
        data: Batches,
        seed: int,
        batch: int,
        crop_hw: tuple[int, int] | None = None,
        crop_batch: int = 64,
        workers: int = 1,
        convert: Callable[[Batch], Any] | None = None,
    ) -> None:
        self.data, self.seed, self.batch, self.crop_hw, self.crop_batch = data, seed, batch, crop_hw, crop_batch
        self.convert = convert
        if workers > 1:
            cv2.setNumThreads(1)  # the parallelism is across images: OpenCV's own pool would oversubscribe
        self.pool = ThreadPoolExecutor(workers, thread_name_prefix="batches") if workers else None
        self.pending: deque[Future] = deque()
        self.next_index = 0
        for _ in range(2 * workers):
            self._submit()

    def make(self, index: int) -> Any:
        rng = np.random.default_rng([self.seed, index])
        if self.crop_hw is not None and index % 2:
            out = self.data.sample(rng, self.crop_batch, self.crop_hw)
        else:
            out = self.data.sample(rng, self.batch)
        return self.convert(out) if self.convert is not None else out

    def __next__(self) -> Any:
        if self.pool is None:
            self.next_index += 1
            return self.make(self.next_index - 1)
        self._submit()
        return self.pending.popleft().result()

    def _submit(self) -> None:
        self.pending.append(self.pool.submit(self.make, self.next_index))
        self.next_index += 1

    def close(self) -> None:
        if self.pool is not None:
            self.pool.shutdown(cancel_futures=True)


def training_precision(requested: str, device_type: str, has_bf16_units: bool) -> str:
    """auto: bf16 on a GPU, and on a CPU only where it has bf16 units."""
    if requested == "auto":
        return "bf16" if device_type == "cuda" or has_bf16_units else "f32"
    return requested


def training_device_type(requested: str, cuda_available: bool, torch_version: str = "") -> str:
    """auto: the GPU where torch sees one, else the CPU; ValueError for cuda where it sees none."""
    if requested == "auto":
        requested = "cuda" if cuda_available else "cpu"
    if requested == "cuda" and not cuda_available:
        raise ValueError(f"Expected a CUDA device for --device cuda, but torch {torch_version} sees none")
    return requested


def default_workers(device_type: str, cpu_count: int | None) -> int:
    """Batch-preparing threads: 1 beside a CPU run; with a GPU all cores but 2, up to 12."""
    return 1 if device_type == "cpu" else max(1, min(12, (cpu_count or 4) - 2))


def comma_floats(text: str) -> tuple[float, ...]:
    """An argparse type: "1,1,3,2" -> (1.0, 1.0, 3.0, 2.0)."""
    return tuple(float(v) for v in text.split(","))


def arguments(
    argv: list[str] | None,
    description: str | None = None,
    cuda_available: bool = False,
    torch_version: str = "",
    cpu_count: int | None = None,
) -> argparse.Namespace:
    """tools/train_detector.py's command line, checked (argparse exits 2 with the reason), with `widths`
    parsed, `device_type` resolved ("cpu" or "cuda") and `workers` defaulted for it."""
    parser = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=Path("/tmp/marvin_ds"))
    parser.add_argument("--out", type=Path, default=Path("/tmp/marvin_ds/detector.pt"))
    parser.add_argument("--minutes", type=float, default=22.0)
    parser.add_argument("--batch", type=int, default=32)
    parser.add_argument("--lr", type=float, default=3e-3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--init", type=Path, help="start from this checkpoint instead of from scratch")
    parser.add_argument(
        "--class-weights",
        type=comma_floats,
        help="per-class weight of the box and class loss, in PART_CLASSES order, e.g. 1,1,3,3",
    )
    parser.add_argument(
        "--obj-iou-ratio", type=float, default=1.0, help="objectness target (1 - r) + r * IoU (YOLOv5 gr)"
    )
    parser.add_argument(
        "--precision",
        choices=("auto", "bf16", "f32"),
        default="auto",
        help="bf16: autocast the network to bf16 (weights and loss stay f32); auto: bf16 only where the CPU "
        "has bf16 units (AMX or AVX-512 BF16), else f32",
    )
    parser.add_argument(
        "--zoom",
        type=comma_floats,
        default=(0.6, 1.6),
        help="scale jitter range, e.g. 0.6,1.6; 1,1 turns it off",
    )
    parser.add_argument(
        "--gains",
        type=comma_floats,
        default=(GAIN_BOX, GAIN_OBJ, GAIN_CLS),
        help=f"loss gains box,obj,cls (default {GAIN_BOX},{GAIN_OBJ},{GAIN_CLS})",
    )
    parser.add_argument(
        "--crop",
        type=stride_hw,
        help="every 2nd step trains on native-scale crops of height,width (multiples of 32) centred near "
        "antennas and thrusters, e.g. 256,320",
    )
    parser.add_argument("--crop-batch", type=int, default=64, help="images in a --crop batch")
    parser.add_argument(
        "--device", choices=("auto", "cpu", "cuda"), default="auto", help="auto: cuda where torch sees one"
    )
    parser.add_argument(
        "--workers",
        type=int,
        help="batch-preparing threads (default: 1 on the CPU, all cores but 2 up to 12 with a GPU; 0: between steps)",
    )
    parser.add_argument(
        "--widths",
        default=",".join(map(str, DEFAULT_WIDTHS)),
        help="network widths for a run from scratch, e.g. 32,64,96,192,256 (default "
        + ",".join(map(str, DEFAULT_WIDTHS))
        + "; --init keeps the checkpoint's)",
    )
    parser.add_argument("--max-steps", type=int, help="also stop after this many steps")
    parser.add_argument(
        "--compile",
        action="store_true",
        help="run the network through torch.compile (1.2x faster steps on a 2-core CPU, after 2 min of compiling)",
    )
    args = parser.parse_args(argv)
    try:
        args.widths = parse_widths(args.widths)
    except ValueError as exc:
        parser.error(f"{exc} - at --widths")
    try:
        args.device_type = training_device_type(args.device, cuda_available, torch_version)
    except ValueError as exc:
        parser.error(str(exc))
    if args.workers is None:
        args.workers = default_workers(args.device_type, cpu_count)
    if len(args.gains) != 3:
        parser.error(f"Expected 3 gains (box,obj,cls), got {len(args.gains)} - at --gains")
    if args.class_weights is not None and len(args.class_weights) != len(PART_CLASSES):
        parser.error(f"Expected {len(PART_CLASSES)} class weights, got {len(args.class_weights)} - at --class-weights")
    return args
