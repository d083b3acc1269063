"""tools/widen_detector.py: a wider TinyYolo that computes what the trained one does, and can learn more."""

from __future__ import annotations

from pathlib import Path

import pytest

torch = pytest.importorskip("torch", reason="torch is not installed (the `train` extra pins the CPU wheel)")

from schemas.vision import PART_CLASSES  # noqa: E402
from tools.widen_detector import main, widen  # noqa: E402
from tools.yolo_model import TinyYolo, load_checkpoint  # noqa: E402

pytestmark = pytest.mark.integration

ANCHORS = [[(6.0, 5.0), (12.0, 10.0), (20.0, 16.0)], [(24, 30), (40, 24), (48, 48)], [(80, 60), (120, 100), (200, 160)]]
NARROW = (8, 16, 16, 32, 32)
WIDE = (10, 20, 24, 40, 48)  # every width grows, so every concatenation's channel map is exercised


def trained_like(seed: int = 0) -> TinyYolo:
    """Random weights and batch-norm statistics far from their defaults, so a channel read from the wrong
    place changes the output."""
    torch.manual_seed(seed)
    model = TinyYolo(len(PART_CLASSES), ANCHORS, NARROW)
    with torch.no_grad():
        for module in model.modules():
            if isinstance(module, torch.nn.BatchNorm2d):
                module.weight.uniform_(0.5, 1.5)
                module.bias.uniform_(-0.5, 0.5)
                module.running_mean.uniform_(-0.3, 0.3)
                module.running_var.uniform_(0.5, 2.0)
    return model


@pytest.mark.parametrize("mode", ["train", "eval", "export"])
def test_the_widened_network_computes_what_the_trained_one_does(mode: str) -> None:
    trained = trained_like()
    wide = widen(trained, WIDE, seed=1)
    assert wide.widths == WIDE
    assert sum(p.numel() for p in wide.parameters()) > sum(p.numel() for p in trained.parameters())
    for model in (trained, wide):
        model.train(mode == "train")
        model.export_mode = mode == "export"
    x = torch.rand(2, 3, 64, 96, generator=torch.Generator().manual_seed(2))
    with torch.no_grad():
        expected, got = trained(x), wide(x)
    if mode != "export":
        expected, got = torch.cat([m.flatten() for m in expected]), torch.cat([m.flatten() for m in got])
    assert got.shape == expected.shape
    torch.testing.assert_close(got, expected, atol=2e-4, rtol=1e-4)


def test_the_added_channels_get_gradients_at_once() -> None:
    """Zero weights read the added channels, which are not zero: the first step already trains those weights."""
    wide = widen(trained_like(), WIDE, seed=1)
    wide.train()
    loss = sum(m.square().mean() for m in wide(torch.rand(2, 3, 64, 96)))
    loss.backward()
    head = wide.heads[0].weight  # reads the stride-8 neck: 16 trained channels, then 8 added
    assert head.grad is not None
    assert head.grad[:, 16:].abs().sum() > 0
    assert head.detach()[:, 16:].abs().sum() == 0


def test_narrower_widths_are_refused() -> None:
    with pytest.raises(ValueError, match="at least"):
        widen(trained_like(), (8, 16, 12, 32, 32))


def test_the_tool_writes_a_checkpoint_train_detector_can_continue_from(tmp_path: Path) -> None:
    narrow_path, wide_path = tmp_path / "narrow.pt", tmp_path / "wide.pt"
    meta = {"anchors": ANCHORS, "input_hw": [64, 96], "widths": list(NARROW), "steps": 1}
    torch.save({"state_dict": trained_like().state_dict(), "meta": meta}, narrow_path)
    assert main(["--checkpoint", str(narrow_path), "--widths", ",".join(map(str, WIDE)), "--out", str(wide_path)]) == 0
    model, wide_meta = load_checkpoint(wide_path, len(PART_CLASSES))
    assert model.widths == WIDE and wide_meta["widths"] == list(WIDE)
    assert wide_meta["input_hw"] == [64, 96] and wide_meta["widened_from"] == str(narrow_path)
