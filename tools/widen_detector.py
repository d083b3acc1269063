"""Widen a trained TinyYolo checkpoint without changing what it computes (Net2Net-style, zero-read).

    python -m tools.widen_detector --checkpoint tools/checkpoints/marvin_det_run5.pt \
        --widths 16,32,64,128,160 --out /tmp/ds640/run5_wide.pt

Every layer keeps its trained channels first; the channels added after them start with fresh weights,
and every weight that reads an added channel starts at zero. So the wider network gives the trained
one's outputs exactly (in training mode too: batch norm works per channel) and `train_detector --init`
continues from the trained model's accuracy with the added capacity instead of from scratch. The added
weights that read new channels get gradients at once (the channels are not zero); the channels' own
weights start learning as those grow.

Concatenations keep their parts in order, each part widened on its own, so the channel map is
per-segment: see `input_segments`.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import torch
from torch import nn

from schemas.vision import PART_CLASSES
from tools.train_data import parse_widths
from tools.yolo_model import TinyYolo, load_checkpoint, save_checkpoint


def input_segments(name: str, conv: nn.Conv2d, widths: tuple[int, ...]) -> list[int]:
    """Sizes of the concatenated parts a convolution of a TinyYolo of these widths reads, in order.

    `name` is the convolution's module path (e.g. `merge4.cv3.conv`). Only the convolutions after a
    torch.cat read more than one part; everything else reads one tensor of its whole in-channels."""
    _, _, c3, c4, c5 = widths
    if name.endswith(".cv3.conv"):  # C3: cat(bottlenecks(cv1), cv2), two equal halves
        return [conv.in_channels // 2] * 2
    if name == "down5.2.cv2.conv":  # SPPF: cat(x and its three poolings)
        return [conv.in_channels // 4] * 4
    if name in ("merge4.cv1.conv", "merge4.cv2.conv"):  # cat(up(lat5), p4)
        return [c5 // 2, c4]
    if name in ("merge3.cv1.conv", "merge3.cv2.conv"):  # cat(up(lat4), p3)
        return [c3, c3]
    return [conv.in_channels]


def _in_map(old_sizes: list[int], new_sizes: list[int]) -> torch.Tensor:
    """For each old input channel, its index in the widened input."""
    index, new_offset = [], 0
    for old, new in zip(old_sizes, new_sizes, strict=True):
        index.extend(range(new_offset, new_offset + old))
        new_offset += new
    return torch.tensor(index, dtype=torch.long)


@torch.no_grad()
def widen(trained: TinyYolo, widths: tuple[int, int, int, int, int], seed: int = 0) -> TinyYolo:
    """A TinyYolo of `widths` (each >= the trained one's) computing what `trained` computes."""
    if any(new < old for new, old in zip(widths, trained.widths, strict=True)):
        raise ValueError(f"Expected widths at least {trained.widths}, got {widths}")
    torch.manual_seed(seed)
    wide = TinyYolo(trained.nc, trained.anchors.tolist(), widths)
    old_modules = dict(trained.named_modules())
    for name, module in wide.named_modules():
        old = old_modules[name]
        if isinstance(module, nn.Conv2d):
            old_in, new_in = input_segments(name, old, trained.widths), input_segments(name, module, widths)
            if sum(old_in) != old.in_channels or sum(new_in) != module.in_channels:
                raise AssertionError(f"channel segments of {name} do not add up: {old_in}, {new_in}")
            columns = _in_map(old_in, new_in)
            # trained rows read the trained channels with their trained weights and the added ones with zeros;
            # added rows keep their fresh initialisation (nothing trained reads them yet)
            module.weight[: old.out_channels] = 0.0
            module.weight[: old.out_channels, columns] = old.weight
            if old.bias is not None:
                module.bias[: old.out_channels] = old.bias
        elif isinstance(module, nn.BatchNorm2d):
            n = old.num_features
            module.weight[:n], module.bias[:n] = old.weight, old.bias
            module.running_mean[:n], module.running_var[:n] = old.running_mean, old.running_var
            module.num_batches_tracked.copy_(old.num_batches_tracked)
    return wide


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", type=Path, required=True)
    parser.add_argument("--widths", required=True, help="five even widths, each at least the checkpoint's")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--seed", type=int, default=0, help="for the added channels' initial weights")
    args = parser.parse_args(argv)
    trained, meta = load_checkpoint(args.checkpoint, len(PART_CLASSES))
    try:
        wide = widen(trained, parse_widths(args.widths), args.seed)
    except ValueError as exc:
        parser.error(f"{exc} - at --widths")
    save_checkpoint(args.out, wide, {**meta, "widened_from": str(args.checkpoint)})
    count = sum(p.numel() for p in wide.parameters())
    was = sum(p.numel() for p in trained.parameters())
    print(f"{args.checkpoint} widths {trained.widths} ({was} parameters) -> {args.out} widths {wide.widths} ({count})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
