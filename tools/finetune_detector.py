"""Fine-tune the shipped detector on a lab's labelled captures mixed with renders, on the CPU, and export the IR.

    marvin detector finetune /data/mockup1 /data/mockup2 --out /data/model --minutes 30 --heldout /data/mockup3

From the shipped checkpoint (tools/yolo_model.SHIPPED_CHECKPOINT: its anchors, widths and input size), on a
training set of every labelled frame of the captures and as many training-split renders
(tools/gen_dataset.render_sample, `--renders-per-frame` each), so the network keeps what it learnt on the
renders while it learns the lab's mock-up, lamps and foil. tools/train_detector.py's own `train` runs it
(a lower peak rate than from scratch: the weights start good); tools/export_detector.py's `export` writes
marvin_det.onnx and marvin_det.xml into --out, the files `model_path` takes; MODEL_CARD.md beside them says
what went in and, with --heldout, the mAP@0.5 of the shipped and of the fine-tuned model on those captures.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from schemas.vision import PART_CLASSES
from tools.eval_detector import capture_set
from tools.gen_dataset import render_sample

FINETUNE_LR = 1e-3
"""A third of training from scratch's 3e-3: the run starts from good weights and must not wander off them."""


@dataclass(frozen=True)
class MixedSet:
    lab_frames: int
    renders: int
    boxes: int


def write_mixed_set(
    captures: list[Path], out_dir: Path, input_hw: tuple[int, int], renders_per_frame: float, labels: str = "labels"
) -> MixedSet:
    """out_dir/train_images.npy and train_labels.npy, as tools/gen_dataset.py writes them: the captures'
    labelled frames (letterboxed to `input_hw`) then `renders_per_frame` x as many training renders."""
    sets = [capture_set(folder, input_hw, labels) for folder in captures]
    lab_images = np.concatenate([s[0] for s in sets])
    truths = [t for s in sets for t in s[1]]
    count = round(renders_per_frame * len(lab_images))
    out_dir.mkdir(parents=True, exist_ok=True)
    images = np.lib.format.open_memmap(
        out_dir / "train_images.npy", "w+", np.uint8, (len(truths) + count, *input_hw, 3)
    )
    images[: len(lab_images)] = lab_images
    for k in range(count):
        image, rows = render_sample("train", k, input_hw)
        images[len(lab_images) + k] = image
        truths.append(rows)
    images.flush()
    rows = [np.column_stack([np.full(len(t), i, np.float32), t]) for i, t in enumerate(truths) if len(t)]
    table = np.concatenate(rows).astype(np.float32) if rows else np.zeros((0, 6), np.float32)
    np.save(out_dir / "train_labels.npy", table)
    return MixedSet(len(lab_images), count, len(table))


def model_card(
    captures: list[Path], mixed: MixedSet, minutes: float, seconds: float, scores: dict[str, dict[str, float]]
) -> str:
    """The fine-tuned model's card section: what it learnt from, for how long, and how it scores."""
    lines = [
        "## Fine-tuned on the lab's mock-up",
        "",
        f"From the shipped checkpoint, on {mixed.lab_frames} labelled lab frames ({', '.join(map(str, captures))})"
        f" and {mixed.renders} training renders, {mixed.boxes} boxes; {minutes:g} minutes asked, {seconds:.0f} s"
        " taken on this machine's CPU.",
    ]
    if scores:
        lines += ["", "| model | " + " | ".join(PART_CLASSES) + " | mAP@0.5 |", "|---" * (len(PART_CLASSES) + 2) + "|"]
        for name, aps in scores.items():
            cells = [f"{aps[c]:.3f}" if c in aps else "-" for c in PART_CLASSES]
            lines.append(f"| {name} | " + " | ".join(cells) + f" | {np.mean(list(aps.values())):.3f} |")
    return "\n".join(lines) + "\n"


def finetune(
    captures: list[Path],
    out: Path,
    minutes: float,
    renders_per_frame: float = 1.0,
    heldout: list[Path] | None = None,
    batch: int = 16,
    seed: int = 0,
    max_steps: int | None = None,
) -> Path:
    """Build the mixed set, train from the shipped checkpoint, export the IR; returns the IR's path."""
    import torch

    from tools.eval_detector import detect_all, openvino_runner, report
    from tools.export_detector import export
    from tools.train_data import training_precision
    from tools.train_detector import cpu_has_bf16_units, train
    from tools.yolo_model import SHIPPED_CHECKPOINT, load_checkpoint

    _model, meta = load_checkpoint(SHIPPED_CHECKPOINT, len(PART_CLASSES))
    input_hw = (int(meta["input_hw"][0]), int(meta["input_hw"][1]))
    data_dir = out / "train_set"
    mixed = write_mixed_set(captures, data_dir, input_hw, renders_per_frame)
    print(f"training set: {mixed.lab_frames} lab frames + {mixed.renders} renders, {mixed.boxes} boxes", flush=True)
    checkpoint = out / "finetuned.pt"
    started = time.perf_counter()
    precision = training_precision("auto", "cpu", cpu_has_bf16_units())
    train(
        data_dir, checkpoint, minutes, batch, FINETUNE_LR, seed, SHIPPED_CHECKPOINT, precision=precision,
        device=torch.device("cpu"), workers=1, max_steps=max_steps,
    )  # fmt: skip
    seconds = time.perf_counter() - started
    _onnx, xml = export(checkpoint, out)
    scores: dict[str, dict[str, float]] = {}
    if heldout:
        sets = [capture_set(folder, input_hw) for folder in heldout]
        images, truths = np.concatenate([s[0] for s in sets]), [t for s in sets for t in s[1]]
        from services.vision.config import shipped_model

        shipped = shipped_model()
        for name, path in (("shipped", shipped), ("fine-tuned", xml)):
            if path is None:
                continue
            infer, _hw, _description = openvino_runner(path)
            print(f"held-out captures, {name}:")
            scores[name] = report(name, detect_all(infer, images, 0.001)[0], truths, rounds=1000)
    (out / "MODEL_CARD.md").write_text(model_card(captures, mixed, minutes, seconds, scores))
    return xml
