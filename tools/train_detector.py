"""Train the shipped detector from a dataset written by tools/gen_dataset.py, on the CPU or a CUDA GPU.

    python -m tools.train_detector --data /tmp/marvin_ds --minutes 22 --out /tmp/marvin_ds/detector.pt
    python -m tools.train_detector --device cuda --batch 128 --data /tmp/ds --minutes 6 --out /tmp/ds/run.pt

YOLOv5's recipe, shortened: anchors from k-means on the training boxes, targets assigned to the cell and
its two nearest neighbours for every anchor within a 4x shape ratio, CIoU box loss, objectness with the
IoU as target, BCE class loss, AdamW with a time-based cosine schedule, and an EMA of the weights
(the EMA is what gets saved). Training stops at the time budget. Batches are prepared by worker
threads (numpy + OpenCV, uint8) and turned to float on the training device.
"""

from __future__ import annotations

import argparse
import math
import os
import time
from collections import deque
from concurrent.futures import Future, ThreadPoolExecutor
from copy import deepcopy
from pathlib import Path

import cv2
import numpy as np
import torch
from torch import nn

from schemas.vision import PART_CLASSES
from tools.augment import crop_around_part, hflip, zoom
from tools.detect_utils import stride_hw
from tools.yolo_model import (
    DEFAULT_WIDTHS,
    STRIDES,
    TinyYolo,
    initialise_biases,
    load_checkpoint,
    parse_widths,
    save_checkpoint,
)

BALANCE = (4.0, 1.0, 0.4)
"""Objectness loss weight per level (stride 8, 16, 32), as in YOLOv5."""
GAIN_BOX, GAIN_OBJ, GAIN_CLS = 0.05, 0.7, 0.3
ANCHOR_RATIO = 4.0
CHECKPOINT_EVERY_S = 60.0
SMALL_PARTS = (PART_CLASSES.index("antenna"), PART_CLASSES.index("thruster"))
"""What `--crop` batches centre on: the parts whose AP lags (see the model card)."""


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


def bbox_ciou(pred: torch.Tensor, target: torch.Tensor, eps: float = 1e-7) -> torch.Tensor:
    """Complete IoU of (n, 4) xywh boxes."""
    p1, p2 = pred[:, :2] - pred[:, 2:] / 2, pred[:, :2] + pred[:, 2:] / 2
    t1, t2 = target[:, :2] - target[:, 2:] / 2, target[:, :2] + target[:, 2:] / 2
    inter = (torch.min(p2, t2) - torch.max(p1, t1)).clamp(0).prod(dim=1)
    union = pred[:, 2:].prod(dim=1) + target[:, 2:].prod(dim=1) - inter + eps
    iou = inter / union
    enclose = torch.max(p2, t2) - torch.min(p1, t1)
    c2 = (enclose**2).sum(dim=1) + eps
    rho2 = ((pred[:, :2] - target[:, :2]) ** 2).sum(dim=1)
    v = (4 / math.pi**2) * (
        torch.atan(target[:, 2] / (target[:, 3] + eps)) - torch.atan(pred[:, 2] / (pred[:, 3] + eps))
    ) ** 2
    with torch.no_grad():
        alpha = v / (v - iou + (1 + eps))
    return iou - (rho2 / c2 + v * alpha)


class YoloLoss:
    """YOLOv5's loss. `class_weights` scales each target's box and class terms (small parts learn slowly);
    `obj_iou_ratio` is YOLOv5's gr: the objectness target is (1 - gr) + gr * IoU, so a small part whose
    box is still loose (low IoU) is not taught a low score."""

    def __init__(
        self,
        model: TinyYolo,
        class_weights: tuple[float, ...] | None = None,
        obj_iou_ratio: float = 1.0,
        gains: tuple[float, float, float] = (GAIN_BOX, GAIN_OBJ, GAIN_CLS),
    ) -> None:
        self.model = model
        self.gains = gains
        self.bce = nn.BCEWithLogitsLoss()
        self.bce_rows = nn.BCEWithLogitsLoss(reduction="none")
        self.class_weights = torch.tensor(class_weights or [1.0] * model.nc, dtype=torch.float32)
        self.obj_iou_ratio = obj_iou_ratio
        offsets = [[0, 0], [1, 0], [0, 1], [-1, 0], [0, -1]]
        self.offsets = torch.tensor(offsets, dtype=torch.float32) * 0.5

    def __call__(self, maps: list[torch.Tensor], targets: torch.Tensor) -> tuple[torch.Tensor, dict[str, float]]:
        """targets: (M, 6) rows (image, class, cx, cy, w, h) in input pixels."""
        device = maps[0].device
        if self.class_weights.device != device:
            self.class_weights, self.offsets = self.class_weights.to(device), self.offsets.to(device)
        loss_box = torch.zeros((), device=device)
        loss_obj = torch.zeros((), device=device)
        loss_cls = torch.zeros((), device=device)
        for level, raw in enumerate(maps):
            b, a, _, _, j_img, anchor_grid, tbox, tcls = self._assign(raw, targets, level)
            obj_target = torch.zeros(raw.shape[:4], device=device)
            if b.numel():
                ps = raw[b, a, j_img[:, 1], j_img[:, 0]]
                pxy = ps[:, :2].sigmoid() * 2 - 0.5
                pwh = (ps[:, 2:4].sigmoid() * 2) ** 2 * anchor_grid
                ciou = bbox_ciou(torch.cat([pxy, pwh], dim=1), tbox)
                weight = self.class_weights[tcls]
                weight = weight / weight.mean()  # reweights between classes, keeps the loss scale
                loss_box = loss_box + ((1.0 - ciou) * weight).mean()
                gr = self.obj_iou_ratio
                obj_target[b, a, j_img[:, 1], j_img[:, 0]] = ((1.0 - gr) + gr * ciou.detach().clamp(0)).to(
                    obj_target.dtype
                )
                onehot = torch.zeros_like(ps[:, 5:])
                onehot[torch.arange(len(tcls), device=device), tcls] = 1.0
                loss_cls = loss_cls + (self.bce_rows(ps[:, 5:], onehot).mean(dim=1) * weight).mean()
            loss_obj = loss_obj + BALANCE[level] * self.bce(raw[..., 4], obj_target)
        gain_box, gain_obj, gain_cls = self.gains
        total = gain_box * loss_box + gain_obj * loss_obj + gain_cls * loss_cls
        return total, {
            "box": float(loss_box.detach()),
            "obj": float(loss_obj.detach()),
            "cls": float(loss_cls.detach()),
        }

    def _assign(self, raw: torch.Tensor, targets: torch.Tensor, level: int) -> tuple:
        stride = STRIDES[level]
        _, na, gh, gw, _ = raw.shape
        anchors = self.model.anchors[level] / stride  # (na, 2) grid units
        t = targets.clone()
        t[:, 2:6] /= stride
        nt, device = len(t), raw.device
        if nt == 0:
            empty = torch.zeros(0, dtype=torch.long, device=device)
            return (
                empty,
                empty,
                gh,
                gw,
                torch.zeros((0, 2), dtype=torch.long, device=device),
                torch.zeros((0, 2), device=device),
                torch.zeros((0, 4), device=device),
                empty,
            )
        ai = torch.arange(na, device=device).view(na, 1).repeat(1, nt)
        tt = torch.cat([t.repeat(na, 1, 1), ai[..., None].float()], dim=2)  # (na, nt, 7)
        ratio = tt[..., 4:6] / anchors[:, None]
        keep = torch.max(ratio, 1 / ratio).max(dim=2).values < ANCHOR_RATIO
        tt = tt[keep]
        gxy = tt[:, 2:4]
        gxi = torch.tensor([gw, gh], dtype=torch.float32, device=device) - gxy
        j, k = ((gxy % 1 < 0.5) & (gxy > 1)).T
        left, m = ((gxi % 1 < 0.5) & (gxi > 1)).T
        sel = torch.stack([torch.ones_like(j), j, k, left, m])
        tt = tt.repeat(5, 1, 1)[sel]
        offs = (torch.zeros_like(gxy)[None] + self.offsets[:, None])[sel]
        gxy = tt[:, 2:4]
        gij = (gxy - offs).long()
        gij[:, 0].clamp_(0, gw - 1)
        gij[:, 1].clamp_(0, gh - 1)
        a = tt[:, 6].long()
        tbox = torch.cat([gxy - gij, tt[:, 4:6]], dim=1)
        return tt[:, 0].long(), a, gh, gw, gij, anchors[a], tbox, tt[:, 1].long()


class Ema:
    """Exponential moving average of the weights, ramped in over the first iterations (YOLOv5's ModelEMA)."""

    def __init__(self, model: nn.Module, decay: float = 0.999, tau: float = 500.0) -> None:
        self.model = deepcopy(model).eval()
        self.decay, self.tau, self.updates = decay, tau, 0
        for p in self.model.parameters():
            p.requires_grad_(False)

    def update(self, model: nn.Module) -> None:
        self.updates += 1
        d = self.decay * (1 - math.exp(-self.updates / self.tau))
        with torch.no_grad():
            src = model.state_dict()
            for name, value in self.model.state_dict().items():
                if value.dtype.is_floating_point:
                    value.mul_(d).add_(src[name].detach(), alpha=1 - d)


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

    def sample(
        self, rng: np.random.Generator, batch: int, crop_hw: tuple[int, int] | None = None
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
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
        targets = torch.from_numpy(np.concatenate(rows).astype(np.float32))
        return torch.from_numpy(imgs), torch.from_numpy(gains), targets


class BatchPrefetcher:
    """Training batches prepared ahead on `workers` threads (OpenCV and numpy release the GIL for the
    per-image work; threads need no shared memory, which a GPU machine's container may lack). Batch k
    is drawn with its own generator (seed, k), so the sequence depends on the seed alone, not on the
    number of workers; with crop_hw, odd k are crop batches. workers 0: each batch is made when asked."""

    def __init__(
        self,
        data: Batches,
        seed: int,
        batch: int,
        crop_hw: tuple[int, int] | None = None,
        crop_batch: int = 64,
        workers: int = 1,
        pin_memory: bool = False,
    ) -> None:
        self.data, self.seed, self.batch, self.crop_hw, self.crop_batch = data, seed, batch, crop_hw, crop_batch
        self.pin_memory = pin_memory
        if workers > 1:
            cv2.setNumThreads(1)  # the parallelism is across images: OpenCV's own pool would oversubscribe
        self.pool = ThreadPoolExecutor(workers, thread_name_prefix="batches") if workers else None
        self.pending: deque[Future] = deque()
        self.next_index = 0
        for _ in range(2 * workers):
            self._submit()

    def make(self, index: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        rng = np.random.default_rng([self.seed, index])
        if self.crop_hw is not None and index % 2:
            out = self.data.sample(rng, self.crop_batch, self.crop_hw)
        else:
            out = self.data.sample(rng, self.batch)
        return tuple(t.pin_memory() for t in out) if self.pin_memory else out

    def __next__(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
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


def network_input(images_bgr: torch.Tensor, gains: torch.Tensor, device: torch.device) -> torch.Tensor:
    """(B, H, W, 3) uint8 BGR and (B, 3) RGB gains -> (B, 3, H, W) RGB float in [0, 1] on device, in
    channels-last memory (the NHWC batch, permuted)."""
    rgb = images_bgr.to(device, non_blocking=True)[..., [2, 1, 0]].float()
    rgb = (rgb * (gains.to(device)[:, None, None, :] / 255.0)).clamp_(0.0, 1.0)
    return rgb.permute(0, 3, 1, 2)


def cpu_has_bf16_units() -> bool:
    """AMX or AVX-512 BF16. Without them bf16 autocast is emulated: 4.4x slower than f32 (AVX2 EPYC)."""
    probes = ("_is_amx_tile_supported", "_is_avx512_bf16_supported")
    return any(bool(getattr(torch.cpu, probe, lambda: False)()) for probe in probes)


def training_precision(requested: str, device: torch.device, has_bf16_units: bool) -> str:
    """auto: bf16 on a GPU, and on a CPU only where it has bf16 units."""
    if requested == "auto":
        return "bf16" if device.type == "cuda" or has_bf16_units else "f32"
    return requested


def training_device(requested: str) -> torch.device:
    """auto: the GPU where torch sees one, else the CPU."""
    if requested == "auto":
        requested = "cuda" if torch.cuda.is_available() else "cpu"
    if requested == "cuda" and not torch.cuda.is_available():
        raise ValueError(f"Expected a CUDA device for --device cuda, but torch {torch.__version__} sees none")
    return torch.device(requested)


def train(
    data_dir: Path,
    out: Path,
    minutes: float,
    batch: int,
    lr: float,
    seed: int,
    init: Path | None,
    class_weights: tuple[float, ...] | None = None,
    obj_iou_ratio: float = 1.0,
    precision: str = "bf16",
    zoom: tuple[float, float] = (0.6, 1.6),
    gains: tuple[float, float, float] = (GAIN_BOX, GAIN_OBJ, GAIN_CLS),
    crop_hw: tuple[int, int] | None = None,
    crop_batch: int = 64,
    device: torch.device | None = None,
    workers: int = 1,
    widths: tuple[int, int, int, int, int] = DEFAULT_WIDTHS,
    max_steps: int | None = None,
    compile_network: bool = False,
) -> None:
    """With crop_hw, every second step trains on crop_batch crops centred near small parts; the steps
    between stay whole frames, so the network (and its batch-norm statistics) still sees full scenes.
    `workers` threads prepare the batches (0: between steps); training stops at the
    time budget, or after max_steps. compile_network runs the network's forward and backward through
    torch.compile (one static graph per batch shape, so a whole-frame and a crop graph); its compile
    time counts against the budget."""
    device = device or torch.device("cpu")
    if device.type == "cpu":
        torch.set_num_threads(2)  # the 2-core machine is shared with the batch worker
    else:
        torch.backends.cudnn.benchmark = True  # two input shapes at most (whole frames, crops)
    torch.manual_seed(seed)
    data = Batches(data_dir, "train", zoom)
    labels = np.load(data_dir / "train_labels.npy")
    height, width = data.images.shape[1:3]
    if crop_hw is not None and (crop_hw[0] > height or crop_hw[1] > width):
        raise ValueError(f"Expected a crop within the {height}x{width} input, got {crop_hw[0]}x{crop_hw[1]}")
    if init is not None:  # continue from a checkpoint (its anchors, widths and EMA weights)
        model, meta = load_checkpoint(init, len(PART_CLASSES))
        anchors = meta["anchors"]
    else:
        anchors = kmeans_anchors(labels[:, 4:6] - labels[:, 2:4], seed=seed)
        model = TinyYolo(len(PART_CLASSES), anchors, widths)
        initialise_biases(model, height * width)
    model = model.to(device, memory_format=torch.channels_last)
    ema = Ema(model)
    # worth it on a CPU for a run of an hour or more: on the 2-core AVX2 EPYC, run 6's steps took 2.08 s
    # compiled against 2.52 s eager, after about 2 min of compiling the two graphs (MODEL_CARD.md)
    network = torch.compile(model, dynamic=False) if compile_network else model
    loss_fn = YoloLoss(model, class_weights, obj_iou_ratio, gains)
    decay, no_decay = [], []
    for name, p in model.named_parameters():
        (no_decay if p.ndim <= 1 or name.endswith(".bias") else decay).append(p)
    opt = torch.optim.AdamW([{"params": decay, "weight_decay": 5e-4}, {"params": no_decay, "weight_decay": 0.0}], lr=lr)
    print(
        f"anchors {anchors}; widths {model.widths}, {sum(p.numel() for p in model.parameters())} parameters; "
        f"input {height}x{width}; {device.type} {precision}"
        + (" compiled" if compile_network else "")
        + f"; batch {batch}; {workers} batch workers"
        + (f"; every 2nd step {crop_batch} crops of {crop_hw[0]}x{crop_hw[1]}" if crop_hw else ""),
        flush=True,
    )
    batches = BatchPrefetcher(data, seed, batch, crop_hw, crop_batch, workers, pin_memory=device.type == "cuda")
    budget_s, start, step, saved_at, images_seen = minutes * 60.0, time.perf_counter(), 0, 0.0, 0
    while (elapsed := time.perf_counter() - start) < budget_s and (max_steps is None or step < max_steps):
        frac = elapsed / budget_s
        scale = min(1.0, (step + 1) / 100) * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * frac)))
        for group in opt.param_groups:
            group["lr"] = lr * scale
        images_bgr, channel_gains, targets = next(batches)
        x, targets = network_input(images_bgr, channel_gains, device), targets.to(device, non_blocking=True)
        images_seen += len(x)
        model.train()
        # bf16 autocast runs the convolutions on a GPU's tensor cores or a CPU's AMX/AVX-512 bf16 units
        # (2.2x on a Xeon with AMX); the loss and the weights stay f32
        with torch.autocast(device.type, dtype=torch.bfloat16, enabled=precision == "bf16"):
            maps = network(x)
        loss, parts = loss_fn([m.float() for m in maps], targets)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        nn.utils.clip_grad_norm_(model.parameters(), 10.0)
        opt.step()
        ema.update(model)
        step += 1
        if step % 50 == 0:
            print(
                f"step {step} {elapsed:.0f}s {images_seen / max(elapsed, 1e-9):.0f} img/s "
                f"loss {float(loss.detach()):.4f} " + " ".join(f"{k} {v:.4f}" for k, v in parts.items()),
                flush=True,
            )
        if elapsed - saved_at >= CHECKPOINT_EVERY_S:
            _save(out, ema.model, anchors, (height, width), step, elapsed, batch)
            saved_at = elapsed
    batches.close()
    _save(out, ema.model, anchors, (height, width), step, time.perf_counter() - start, batch)
    print(f"done: {step} steps, {images_seen} images in {time.perf_counter() - start:.0f} s -> {out}")


def _save(
    out: Path, model: TinyYolo, anchors: list, input_hw: tuple[int, int], steps: int, seconds: float, batch: int
) -> None:
    meta = {"anchors": anchors, "input_hw": input_hw, "steps": steps, "train_seconds": seconds, "batch": batch}
    save_checkpoint(out, model, meta)


def comma_floats(text: str) -> tuple[float, ...]:
    """An argparse type: "1,1,3,2" -> (1.0, 1.0, 3.0, 2.0)."""
    return tuple(float(v) for v in text.split(","))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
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
        widths = parse_widths(args.widths)
    except ValueError as exc:
        parser.error(f"{exc} - at --widths")
    try:
        device = training_device(args.device)
    except ValueError as exc:
        parser.error(str(exc))
    workers = args.workers
    if workers is None:
        workers = 1 if device.type == "cpu" else max(1, min(12, (os.cpu_count() or 4) - 2))
    if len(args.gains) != 3:
        parser.error(f"Expected 3 gains (box,obj,cls), got {len(args.gains)} - at --gains")
    if args.class_weights is not None and len(args.class_weights) != len(PART_CLASSES):
        parser.error(f"Expected {len(PART_CLASSES)} class weights, got {len(args.class_weights)} - at --class-weights")
    train(
        args.data,
        args.out,
        args.minutes,
        args.batch,
        args.lr,
        args.seed,
        args.init,
        args.class_weights,
        args.obj_iou_ratio,
        training_precision(args.precision, device, cpu_has_bf16_units()),
        args.zoom,
        args.gains,
        args.crop,
        args.crop_batch,
        device,
        workers,
        widths,
        args.max_steps,
        args.compile,
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
