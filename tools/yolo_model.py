"""A small YOLOv5-style detector (CSP backbone, SPPF, top-down FPN, 3 anchor-based heads at stride 8/16/32).

The exported graph ends like YOLOv5's: one tensor 1 x N x (5 + nc) whose rows are
(cx, cy, w, h, obj, cls_0..cls_nc-1) in input pixels with the sigmoid already applied, so any YOLOv5
loader (services/vision) reads it unchanged. In training mode the heads return raw per-level maps.
"""

from __future__ import annotations

from pathlib import Path

import torch
from torch import nn

from tools.train_data import DEFAULT_WIDTHS

STRIDES = (8, 16, 32)
# The checkpoint the shipped IR was exported from; the model card names the run.
SHIPPED_CHECKPOINT = Path(__file__).parent / "checkpoints" / "marvin_det_run5.pt"


class ConvBnAct(nn.Module):
    def __init__(self, c_in: int, c_out: int, k: int = 1, s: int = 1) -> None:
        super().__init__()
        self.conv = nn.Conv2d(c_in, c_out, k, s, k // 2, bias=False)
        self.bn = nn.BatchNorm2d(c_out, eps=1e-3, momentum=0.03)
        self.act = nn.SiLU()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.act(self.bn(self.conv(x)))


class Bottleneck(nn.Module):
    def __init__(self, c: int, shortcut: bool = True) -> None:
        super().__init__()
        self.cv1 = ConvBnAct(c, c, 1)
        self.cv2 = ConvBnAct(c, c, 3)
        self.add = shortcut

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.cv2(self.cv1(x))
        return x + y if self.add else y


class C3(nn.Module):
    """YOLOv5's CSP block: half the channels through n bottlenecks, half straight, then merged."""

    def __init__(self, c_in: int, c_out: int, n: int = 1, shortcut: bool = True) -> None:
        super().__init__()
        hidden = c_out // 2
        self.cv1 = ConvBnAct(c_in, hidden)
        self.cv2 = ConvBnAct(c_in, hidden)
        self.m = nn.Sequential(*(Bottleneck(hidden, shortcut) for _ in range(n)))
        self.cv3 = ConvBnAct(2 * hidden, c_out)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.cv3(torch.cat([self.m(self.cv1(x)), self.cv2(x)], dim=1))


class SPPF(nn.Module):
    def __init__(self, c_in: int, c_out: int) -> None:
        super().__init__()
        hidden = c_in // 2
        self.cv1 = ConvBnAct(c_in, hidden)
        self.cv2 = ConvBnAct(hidden * 4, c_out)
        self.pool = nn.MaxPool2d(5, 1, 2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = self.cv1(x)
        y1 = self.pool(x)
        y2 = self.pool(y1)
        return self.cv2(torch.cat([x, y1, y2, self.pool(y2)], dim=1))


class TinyYolo(nn.Module):
    """`widths` sets the backbone (see DEFAULT_WIDTHS); the neck follows from it: stride-16 and stride-32
    heads read widths[4] // 2 and widths[4] channels, the stride-8 head widths[2]."""

    def __init__(
        self,
        num_classes: int,
        anchors_px: list[list[tuple[float, float]]],
        widths: tuple[int, int, int, int, int] = DEFAULT_WIDTHS,
    ) -> None:
        super().__init__()
        if len(widths) != 5 or any(w <= 0 or w % 2 for w in widths):
            raise ValueError(f"Expected 5 even positive widths, got {widths}")
        c1, c2, c3, c4, c5 = widths
        self.nc = num_classes
        self.no = num_classes + 5
        self.widths = tuple(widths)
        self.register_buffer("anchors", torch.tensor(anchors_px, dtype=torch.float32))  # (3 levels, 3, 2)
        self.stem = nn.Sequential(ConvBnAct(3, c1, 3, 2), ConvBnAct(c1, c2, 3, 2), C3(c2, c2, 1))
        self.down3 = nn.Sequential(ConvBnAct(c2, c3, 3, 2), C3(c3, c3, 2))
        self.down4 = nn.Sequential(ConvBnAct(c3, c4, 3, 2), C3(c4, c4, 2))
        self.down5 = nn.Sequential(ConvBnAct(c4, c5, 3, 2), C3(c5, c5, 1), SPPF(c5, c5))
        self.lat5 = ConvBnAct(c5, c5 // 2)
        self.up = nn.Upsample(scale_factor=2, mode="nearest")
        self.merge4 = C3(c5 // 2 + c4, c5 // 2, 1, shortcut=False)
        self.lat4 = ConvBnAct(c5 // 2, c3)
        self.merge3 = C3(2 * c3, c3, 1, shortcut=False)
        self.heads = nn.ModuleList(nn.Conv2d(c, 3 * self.no, 1) for c in (c3, c5 // 2, c5))
        self.export_mode = False

    def forward(self, x: torch.Tensor) -> torch.Tensor | list[torch.Tensor]:
        p3 = self.down3(self.stem(x))
        p4 = self.down4(p3)
        p5 = self.down5(p4)
        top5 = self.lat5(p5)
        n4 = self.merge4(torch.cat([self.up(top5), p4], dim=1))
        n3 = self.merge3(torch.cat([self.up(self.lat4(n4)), p3], dim=1))
        maps = []
        for head, feat in zip(self.heads, (n3, n4, p5), strict=True):
            y = head(feat)
            b, _, h, w = y.shape
            maps.append(y.view(b, 3, self.no, h, w).permute(0, 1, 3, 4, 2).contiguous())
        if not self.export_mode:
            return maps
        return torch.cat([self._decode(m, i) for i, m in enumerate(maps)], dim=1)

    def _decode(self, raw: torch.Tensor, level: int) -> torch.Tensor:
        """YOLOv5 decode: xy = (2 s - 0.5 + grid) * stride, wh = (2 s)^2 * anchor, scores sigmoid."""
        b, na, h, w, no = raw.shape
        s = raw.sigmoid()
        # On the input's device: scoring a checkpoint on a GPU (eval_detector --checkpoint) failed here.
        steps_y = torch.arange(h, dtype=s.dtype, device=s.device)
        steps_x = torch.arange(w, dtype=s.dtype, device=s.device)
        gy, gx = torch.meshgrid(steps_y, steps_x, indexing="ij")
        grid = torch.stack((gx, gy), dim=-1).view(1, 1, h, w, 2)
        xy = (s[..., 0:2] * 2.0 - 0.5 + grid) * STRIDES[level]
        wh = (s[..., 2:4] * 2.0) ** 2 * self.anchors[level].view(1, na, 1, 1, 2)
        return torch.cat([xy, wh, s[..., 4:]], dim=-1).view(b, na * h * w, no)


def initialise_biases(model: TinyYolo, image_area_px: float) -> None:
    """YOLOv5's prior: about 8 objects per 640^2 image for objectness, balanced classes."""
    import math

    for head, stride in zip(model.heads, STRIDES, strict=True):
        bias = head.bias.view(3, -1).detach()
        bias[:, 4] += math.log(8 / (image_area_px / stride**2))
        bias[:, 5:] += math.log(0.6 / (model.nc - 0.99))
        head.bias = nn.Parameter(bias.view(-1), requires_grad=True)


def save_checkpoint(path: str | Path, model: TinyYolo, meta: dict) -> None:
    """The checkpoint `load_checkpoint` reads: the weights on the CPU and `meta` with the model's widths."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    weights = {name: value.detach().cpu() for name, value in model.state_dict().items()}
    torch.save({"state_dict": weights, "meta": {**meta, "widths": list(model.widths)}}, path)


def load_checkpoint(path: str | Path, num_classes: int) -> tuple[TinyYolo, dict]:
    """A checkpoint written by tools/train_detector.py, on the CPU: the EMA weights and their meta
    (anchors, input size, widths; a checkpoint from before widths were a setting has the default ones)."""
    state = torch.load(path, map_location="cpu", weights_only=False)
    meta = state["meta"]
    model = TinyYolo(num_classes, meta["anchors"], tuple(meta.get("widths", DEFAULT_WIDTHS)))
    model.load_state_dict(state["state_dict"])
    return model, meta
