"""The training tools' torch-free half (tools/train_data.py): batches and their labels, the anchors, and
the command line's checks. No torch here: these run on a machine without the `train` extra."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from schemas.vision import PART_CLASSES
from tests.camera.tiny_dataset import ANTENNA_WH, BODY_WH, H, W, write_tiny_dataset
from tools.train_data import (
    DEFAULT_WIDTHS,
    SMALL_PARTS,
    Batches,
    BatchPrefetcher,
    arguments,
    kmeans_anchors,
    training_precision,
)


@pytest.fixture
def tiny_dataset(tmp_path: Path) -> Path:
    return write_tiny_dataset(tmp_path)


def test_batches_alternate_frames_and_crops(tiny_dataset: Path) -> None:
    batches = BatchPrefetcher(Batches(tiny_dataset, "train"), 0, batch=4, crop_hw=(64, 96), crop_batch=6, workers=2)
    shapes = [next(batches)[0].shape for _ in range(6)]
    batches.close()
    whole, crop = (4, H, W, 3), (6, 64, 96, 3)
    assert shapes == [whole, crop, whole, crop, whole, crop]


def test_batches_depend_on_the_seed_not_on_the_worker_count(tiny_dataset: Path) -> None:
    data = Batches(tiny_dataset, "train")

    def first(seed: int, workers: int, n: int = 4) -> list:
        batches = BatchPrefetcher(data, seed, batch=4, crop_hw=(64, 96), crop_batch=4, workers=workers)
        out = [next(batches) for _ in range(n)]
        batches.close()
        return out

    inline, threaded, other_seed = first(0, 0), first(0, 3), first(1, 0)
    for a, b in zip(inline, threaded, strict=True):
        assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    assert not np.array_equal(inline[0][0], inline[2][0])  # batch k has its own draw
    assert not np.array_equal(inline[0][0], other_seed[0][0])


def test_a_batch_s_targets_are_centre_and_size_rows_of_its_own_images(tiny_dataset: Path) -> None:
    data = Batches(tiny_dataset, "train", zoom=(1.0, 1.0))  # no zoom: the boxes keep their sizes
    images, gains, targets = data.sample(np.random.default_rng(0), 4)
    assert images.dtype == np.uint8 and images.shape == (4, H, W, 3)
    assert gains.shape == (4, 3) and gains.dtype == np.float32 and ((gains >= 0.85) & (gains <= 1.15)).all()
    assert targets.dtype == np.float32 and targets.shape == (8, 6)  # (image, class, cx, cy, w, h)
    assert sorted(targets[:, 0].tolist()) == [0, 0, 1, 1, 2, 2, 3, 3]
    for image, cls, cx, cy, w, h in targets:
        assert (w, h) == pytest.approx(BODY_WH if cls == 0 else ANTENNA_WH, abs=0.01)
        colour = images[int(image), int(cy), int(cx)]  # the box centre is on its part's pixels, flipped or not
        assert tuple(colour) == ((30, 160, 220) if cls == 0 else (250, 250, 250))


def test_a_crop_batch_centres_on_the_small_parts(tiny_dataset: Path) -> None:
    _images, _gains, targets = Batches(tiny_dataset, "train").sample(np.random.default_rng(1), 4, (64, 96))
    for image in range(4):
        assert np.isin(targets[targets[:, 0] == image, 1], SMALL_PARTS).any()


def test_anchors_are_three_per_level_smallest_first_at_the_data_s_shapes() -> None:
    rng = np.random.default_rng(0)
    shapes = np.array([(6, 12), (30, 20), (120, 80)], float)
    wh = np.concatenate([s * rng.uniform(0.95, 1.05, (200, 2)) for s in shapes])
    anchors = kmeans_anchors(wh, seed=0)
    assert [len(level) for level in anchors] == [3, 3, 3]
    areas = [w * h for level in anchors for w, h in level]
    assert areas == sorted(areas)
    # Every anchor is one of the data's shapes, and every shape has an anchor.
    error = np.abs(np.array(areas)[:, None] / shapes.prod(axis=1)[None] - 1.0)
    assert (error.min(axis=1) < 0.1).all() and (error.min(axis=0) < 0.1).all(), anchors


def test_the_command_line_defaults_and_resolves_the_device() -> None:
    args = arguments([], cuda_available=False, cpu_count=16)
    assert args.widths == DEFAULT_WIDTHS and args.device_type == "cpu" and args.workers == 1
    gpu = arguments(["--crop", "256,320"], cuda_available=True, cpu_count=16)
    assert gpu.device_type == "cuda" and gpu.workers == 12 and gpu.crop == (256, 320)
    assert arguments(["--device", "cpu", "--workers", "0"], cuda_available=True).device_type == "cpu"
    assert arguments(["--device", "cuda"], cuda_available=True, cpu_count=4).workers == 2


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--widths", "16,32,48,96"], "Expected 5 widths, got 4 - at --widths"),
        (["--gains", "1,2"], "Expected 3 gains (box,obj,cls), got 2 - at --gains"),
        (["--class-weights", "1,2"], f"Expected {len(PART_CLASSES)} class weights, got 2 - at --class-weights"),
        (["--device", "cuda"], "Expected a CUDA device for --device cuda, but torch 2.x sees none"),
        (["--crop", "100,320"], "multiples of 32"),
    ],
)
def test_a_bad_argument_exits_2_saying_what_is_wrong(
    argv: list[str], words: str, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as exit_:
        arguments(argv, cuda_available=False, torch_version="2.x")
    assert exit_.value.code == 2 and words in capsys.readouterr().err


def test_auto_precision_is_bf16_only_where_it_runs_natively() -> None:
    assert training_precision("auto", "cuda", has_bf16_units=False) == "bf16"
    assert training_precision("auto", "cpu", has_bf16_units=True) == "bf16"
    assert training_precision("auto", "cpu", has_bf16_units=False) == "f32"
    assert training_precision("bf16", "cpu", has_bf16_units=False) == "bf16"
