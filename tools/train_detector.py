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

import math
import os
import time
from collections.abc import Callable
from copy import deepcopy
from pathlib import Path

import numpy as np
import torch
from torch import nn

from schemas.vision import PART_CLASSES
from tools.train_data import (
    DEFAULT_WIDTHS,
    GAIN_BOX,
    GAIN_CLS,
    GAIN_OBJ,
    Batch,
    Batches,
    BatchPrefetcher,
    arguments,
    kmeans_anchors,
    training_precision,
)
from tools.yolo_model import STRIDES, TinyYolo, initialise_biases, load_checkpoint, save_checkpoint

BALANCE = (4.0, 1.0, 0.4)
"""Objectness loss weight per level (stride 8, 16, 32), as in YOLOv5."""
ANCHOR_RATIO = 4.0
CHECKPOINT_EVERY_S = 60.0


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


def tensors(pin_memory: bool) -> Callable[[Batch], tuple[torch.Tensor, ...]]:
    """A batch's arrays as tensors (sharing their memory), pinned for a copy to a GPU."""

    def convert(arrays: Batch) -> tuple[torch.Tensor, ...]:
        out = tuple(torch.from_numpy(a) for a in arrays)
        return tuple(t.pin_memory() for t in out) if pin_memory else out

    return convert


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
    batches = BatchPrefetcher(data, seed, batch, crop_hw, crop_batch, workers, convert=tensors(device.type == "cuda"))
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


def main(argv: list[str] | None = None) -> int:
    args = arguments(argv, __doc__, torch.cuda.is_available(), torch.__version__, os.cpu_count())
    device = torch.device(args.device_type)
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
        training_precision(args.precision, device.type, cpu_has_bf16_units()),
        args.zoom,
        args.gains,
        args.crop,
        args.crop_batch,
        device,
        args.workers,
        args.widths,
        args.max_steps,
        args.compile,
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
