"""mAP@0.5 per class of the shipped model with OpenVINO (f32), on the held-out set and on campaign renders.

    python -m tools.eval_detector --model services/vision/models/marvin_det.xml --data /tmp/marvin_ds
    python -m tools.eval_detector --checkpoint /tmp/ds/run.pt --data /tmp/ds   # torch, no export
    python -m tools.eval_detector --model /tmp/new/marvin_det.xml --baseline services/vision/models/marvin_det.xml

Each mAP comes with its 95 % interval over bootstrap resamples of the images (`--bootstrap`): how much of the
figure is which 600 scenes the set holds. `--baseline` scores a second model on the same images and prints the
difference with a paired interval, the one to read before calling a new model better or level.

`marvin detector eval --data DIR` scores the same way on a rendered split or on a lab's labelled capture.

Held-out: tools/gen_dataset.py --split heldout (own seeds, other geometry ranges). Campaign: the lab's
mock-up (sim.world defaults) through sim.camera's LabCameraRig at 1-4 m around the recommended pose with
the target at 24 yaw angles: renders the training set never contained.
"""

from __future__ import annotations

import argparse
import itertools
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from schemas.vision import PART_CLASSES
from services.vision.capture import CaptureDir
from services.vision.labelled import read_yolo
from sim.camera.geometry import D435I_COLOR_848X480, RECOMMENDED_CAMERA_POSITION_M, CameraPose
from sim.camera.rig import LabCameraRig
from sim.world import Target
from tools.detect_utils import (
    ClassMatches,
    average_precision_of,
    bootstrap_aps,
    bootstrap_means,
    box_iou,
    decode,
    letterbox,
    match_class,
    stride_hw,
    to_input_tensor,
)
from tools.gen_dataset import MIN_VISIBLE_PX

Infer = Callable[[np.ndarray], np.ndarray]
"""One 1x3xHxW input tensor -> the model's 1xNx(5 + nc) output rows."""


def openvino_runner(model_path: Path) -> tuple[Infer, tuple[int, int], str]:
    """The exported model as the service runs it: OpenVINO CPU, f32, 2 threads."""
    import openvino as ov

    core = ov.Core()
    compiled = core.compile_model(
        str(model_path), "CPU", {"INFERENCE_PRECISION_HINT": "f32", "INFERENCE_NUM_THREADS": 2}
    )
    request = compiled.create_infer_request()

    def infer(tensor: np.ndarray) -> np.ndarray:
        request.infer({0: tensor})
        return request.get_output_tensor(0).data

    input_hw = (int(compiled.input(0).shape[2]), int(compiled.input(0).shape[3]))
    return infer, input_hw, f"model {model_path}, input {compiled.input(0).get_partial_shape()}, OpenVINO CPU f32"


def torch_runner(checkpoint: Path, input_hw: tuple[int, int] | None) -> tuple[Infer, tuple[int, int], str]:
    """A training checkpoint straight from torch (f32, on the GPU where there is one): a run scored on
    the machine that trained it, with no export and no OpenVINO."""
    import torch

    from tools.yolo_model import load_checkpoint

    device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    model, meta = load_checkpoint(checkpoint, len(PART_CLASSES))
    model.to(device).eval()
    model.export_mode = True

    def infer(tensor: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            return model(torch.from_numpy(tensor).to(device)).float().cpu().numpy()

    hw = input_hw or (int(meta["input_hw"][0]), int(meta["input_hw"][1]))
    return infer, hw, f"checkpoint {checkpoint} ({meta.get('steps')} steps), input {hw}, torch {device.type} f32"


def detect_all(infer: Infer, images: np.ndarray, conf: float) -> tuple[list[np.ndarray], float]:
    out, total = [], 0.0
    for image in images:
        tensor = to_input_tensor(image)
        t0 = time.perf_counter()
        output = infer(tensor)
        total += time.perf_counter() - t0
        out.append(decode(output, conf=conf))
    return out, 1000.0 * total / max(len(images), 1)


def rendered_set(data_dir: Path, split: str = "heldout", count: int = 0) -> tuple[np.ndarray, list[np.ndarray]]:
    """A gen_dataset split: its images (the first `count`; 0: all) and each image's truth rows."""
    images = np.load(data_dir / f"{split}_images.npy", mmap_mode="r")
    if count > 0:
        images = images[:count]
    labels = np.load(data_dir / f"{split}_labels.npy")
    labels = labels[labels[:, 0] < len(images)]
    return images, [labels[labels[:, 0] == i, 1:] for i in range(len(images))]


def capture_set(
    capture_dir: Path, input_hw: tuple[int, int], labels: str = "labels"
) -> tuple[np.ndarray, list[np.ndarray]]:
    """A folder `marvin capture` wrote and `marvin label` labelled: every frame with a label file in
    `capture_dir/labels` (flagged frames have none), letterboxed, and its truth rows in input pixels."""
    capture = CaptureDir(capture_dir)
    intrinsics = capture.read_calibration().intrinsics
    images, truths = [], []
    for index in capture.indices():
        path = capture.root / labels / f"{index:06d}.txt"
        if not path.exists():
            continue
        canvas, scale, (px, py) = letterbox(capture.read_frame(index).color_bgr, input_hw)
        rows = read_yolo(path, intrinsics.width, intrinsics.height)
        rows[:, 1:] = rows[:, 1:] * scale + (px, py, px, py)
        images.append(canvas)
        truths.append(rows)
    if not images:
        raise ValueError(f"Expected labelled frames in {capture_dir / labels}, got none: run `marvin label` first")
    return np.stack(images), truths


def campaign_set(input_hw: tuple[int, int]) -> tuple[np.ndarray, list[np.ndarray]]:
    """The lab mock-up at the campaign camera's direction, 1-4 m away, 24 yaw angles each."""
    images, truths = [], []
    direction = np.asarray(RECOMMENDED_CAMERA_POSITION_M) / np.linalg.norm(RECOMMENDED_CAMERA_POSITION_M)
    for distance in (1.0, 2.0, 3.2, 4.0):
        rig = LabCameraRig(D435I_COLOR_848X480, CameraPose.look_at(direction * distance), seed=7)
        for k in range(24):
            target = Target(yaw_rad=2 * np.pi * k / 24)
            capture = rig.capture(target, [], time_s=k * 1.7, with_boxes=True)
            canvas, scale, (px, py) = letterbox(capture.color_bgr8, input_hw)
            rows = [
                (b.class_index, *(np.asarray(b.box_px) * scale + (px, py, px, py)))
                for b in capture.boxes
                if b.visible_px >= MIN_VISIBLE_PX
            ]
            images.append(canvas)
            truths.append(np.array(rows, np.float32).reshape(-1, 5))
    return np.stack(images), truths


def report(
    name: str,
    detections: list[np.ndarray],
    truths: list[np.ndarray],
    rounds: int = 0,
    baseline: list[np.ndarray] | None = None,
) -> dict[str, float]:
    """AP per class and mAP; with `rounds`, mAP's 95 % interval over resamples of the images (bootstrap), and
    with `baseline` (another model's detections on the same images) the paired interval of the difference."""
    aps = {}
    matches: list[ClassMatches] = []
    paired: list[ClassMatches] = []
    counts = {}
    for c, cls in enumerate(PART_CLASSES):
        counts[cls] = int(sum((t[:, 0] == c).sum() for t in truths))
        if counts[cls]:
            matches.append(match_class(detections, truths, c))
            aps[cls] = average_precision_of(matches[-1])
            if baseline is not None:
                paired.append(match_class(baseline, truths, c))
    per_class = bootstrap_aps(matches, rounds) if rounds and matches else None
    for cls, n in counts.items():
        line = f"  {name:9s} {cls:12s} AP@0.5 {aps.get(cls, float('nan')):.3f}  ({n} boxes)"
        if per_class is not None and cls in aps:
            low, high = np.nanpercentile(per_class[:, list(aps).index(cls)], [2.5, 97.5])
            line += f"  95 % {low:.3f}-{high:.3f}"
        print(line)
    mean = float(np.mean(list(aps.values())))
    spread = ""
    resampled = np.nanmean(per_class, axis=1) if per_class is not None else None
    if resampled is not None:
        low, high = np.percentile(resampled, [2.5, 97.5])
        spread = f" (95 % over {rounds} image resamples: {low:.3f}-{high:.3f})"
    print(f"  {name:9s} mAP@0.5 {mean:.3f} over {len(aps)} classes, {len(truths)} images{spread}")
    if baseline is not None and matches:
        base = float(np.mean([average_precision_of(m) for m in paired]))
        line = f"  {name:9s} against the baseline's mAP@0.5 {base:.3f}: {mean - base:+.3f}"
        if resampled is not None:  # the same seed draws the same resamples for the baseline
            low, high = np.percentile(resampled - bootstrap_means(paired, rounds), [2.5, 97.5])
            line += f" (95 %, paired on the same resamples: {low:+.3f} to {high:+.3f})"
        print(line)
    return aps


FOUND_SCORE = 0.05
"""A truth counts as found by a detection of its class scoring at least this (the breakdowns' floor)."""


def truth_best_ious(detections: list[np.ndarray], truths: list[np.ndarray]) -> list[np.ndarray]:
    """Per class (PART_CLASSES order), each truth box of the class, image by image in row order: its best
    IoU with a detection of the class scoring FOUND_SCORE or more (0 where there is none)."""
    per_class: list[np.ndarray] = []
    for c in range(len(PART_CLASSES)):
        best: list[float] = []
        for det, gt in zip(detections, truths, strict=True):
            gt_c = gt[gt[:, 0] == c, 1:5]
            seen = det[(det[:, 5] == c) & (det[:, 4] >= FOUND_SCORE), :4]
            if len(gt_c):
                best += list(box_iou(gt_c, seen).max(axis=1) if len(seen) else np.zeros(len(gt_c)))
        per_class.append(np.asarray(best, np.float64))
    return per_class


def error_breakdown(
    detections: list[np.ndarray], truths: list[np.ndarray], best_ious: Sequence[np.ndarray], score: float = 0.4
) -> None:
    """Where the AP goes: truth found at IoU 0.5 and 0.3 (`best_ious` from truth_best_ious), and what each
    false positive scoring >= `score` lies on (a loose box on a true part, a box over two parts, background)."""
    for c, cls in enumerate(PART_CLASSES):
        kinds = {"loose (IoU 0.1-0.5)": 0, "over 2+ parts": 0, "other class": 0, "background": 0}
        for det, gt in zip(detections, truths, strict=True):
            det_c, gt_c, gt_other = det[det[:, 5] == c], gt[gt[:, 0] == c, 1:5], gt[gt[:, 0] != c, 1:5]
            confident = det_c[det_c[:, 4] >= score]
            iou = box_iou(confident[:, :4], gt_c) if len(gt_c) else np.zeros((len(confident), 0))
            matched: set[int] = set()
            for k in np.argsort(-confident[:, 4]):
                j = int(iou[k].argmax()) if iou.shape[1] else -1
                if j >= 0 and iou[k, j] >= 0.5 and j not in matched:
                    matched.add(j)
                elif iou.shape[1] and (iou[k] > 0.1).sum() >= 2:
                    kinds["over 2+ parts"] += 1
                elif j >= 0 and iou[k, j] > 0.1:
                    kinds["loose (IoU 0.1-0.5)"] += 1
                elif len(gt_other) and box_iou(confident[k : k + 1, :4], gt_other).max() > 0.3:
                    kinds["other class"] += 1
                else:
                    kinds["background"] += 1
        found = best_ious[c]
        if len(found):
            print(
                f"  {cls:12s} found at IoU 0.5: {np.mean(found >= 0.5):.0%}, at 0.3: {np.mean(found >= 0.3):.0%}; "
                f"false positives >= {score}: " + ", ".join(f"{k} {v}" for k, v in kinds.items())
            )


CONTRAST_BINS = (0, 5, 10, 20, 40, 256)
"""Grey levels between a part and its surroundings: below ~10 a part is hard to see by eye."""


def local_contrast(image_bgr: np.ndarray, box: np.ndarray) -> float:
    """|median grey inside the box (its middle 60 %) - median grey of a ring around it| (30 % of the
    larger side, at least 3 px): how far a part stands out from what surrounds it."""
    grey = image_bgr.astype(np.float32).mean(axis=2)
    h, w = grey.shape
    x1, y1, x2, y2 = (float(v) for v in box)
    bw, bh = x2 - x1, y2 - y1
    ix1, iy1 = round(x1 + 0.2 * bw), round(y1 + 0.2 * bh)
    ix2, iy2 = max(round(x2 - 0.2 * bw), ix1 + 1), max(round(y2 - 0.2 * bh), iy1 + 1)
    margin = max(3.0, 0.3 * max(bw, bh))
    ox1, oy1 = max(0, int(x1 - margin)), max(0, int(y1 - margin))
    ox2, oy2 = min(w, int(np.ceil(x2 + margin))), min(h, int(np.ceil(y2 + margin)))
    ring = np.ones((oy2 - oy1, ox2 - ox1), bool)
    ring[max(0, int(y1) - oy1) : int(np.ceil(y2)) - oy1, max(0, int(x1) - ox1) : int(np.ceil(x2)) - ox1] = False
    inner, outer = grey[iy1:iy2, ix1:ix2], grey[oy1:oy2, ox1:ox2][ring]
    if inner.size == 0 or outer.size == 0:
        return float("nan")
    return abs(float(np.median(inner)) - float(np.median(outer)))


SHORT_SIDE_BINS = (0, 6, 10, 16, 32, 64, 100_000)
"""Short side of a truth box in input pixels: under ~10 px a box 1 px off on each side is near IoU 0.5."""


def short_side(_image_bgr: np.ndarray, box: np.ndarray) -> float:
    return float(min(box[2] - box[0], box[3] - box[1]))


Measure = Callable[[np.ndarray, np.ndarray], float]
"""(letterboxed image, truth box xyxy) -> a value to band the truths by."""


def found_by_band(
    images: np.ndarray,
    truths: list[np.ndarray],
    best_ious: Sequence[np.ndarray],
    bandings: Sequence[tuple[str, Measure, tuple[float, ...]]],
) -> None:
    """For each (title, measure, bins) and class: the share of truths found (IoU 0.5 in `best_ious`, from
    truth_best_ious) in each band of `measure(image, box)`, and how many of the missed ones lie in the two
    lowest bands."""
    found = [best >= 0.5 for best in best_ious]
    for title, measure, bins in bandings:
        for c, cls in enumerate(PART_CLASSES):
            if not len(found[c]):
                continue
            value = np.array(
                [
                    measure(image, box)
                    for image, gt in zip(images, truths, strict=True)
                    for box in gt[gt[:, 0] == c, 1:5]
                ]
            )
            bands = []
            for lo, hi in itertools.pairwise(bins):
                band = (value >= lo) & (value < hi)
                if band.any():
                    bands.append(
                        f"{lo}-{hi if hi < bins[-1] else ''}: {band.sum()} ({found[c][band].mean():.0%} found)"
                    )
            low_missed = int(np.sum(~found[c] & (value < bins[2])))
            print(
                f"  {cls:12s} by {title} " + ", ".join(bands) + f"; missed {np.sum(~found[c])}, "
                f"{low_missed} of them below {bins[2]}"
            )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, default=Path("services/vision/models/marvin_det.xml"))
    parser.add_argument(
        "--checkpoint", type=Path, help="score a training checkpoint with torch instead of --model with OpenVINO"
    )
    parser.add_argument(
        "--input-hw", type=stride_hw, help="with --checkpoint: run at this height,width (default: as trained)"
    )
    parser.add_argument("--data", type=Path, default=Path("/tmp/marvin_ds"))
    parser.add_argument(
        "--conf", type=float, default=0.001, help="score floor for the PR curve (YOLOv5 val uses 0.001)"
    )
    parser.add_argument(
        "--split",
        choices=("heldout", "train"),
        default="heldout",
        help="the rendered set to score; train: how well the model fits scenes it learned from",
    )
    parser.add_argument("--count", type=int, default=0, help="score only the split's first COUNT images (0: all)")
    parser.add_argument("--skip-heldout", action="store_true", help="score no rendered split, only the campaign")
    parser.add_argument("--skip-campaign", action="store_true")
    parser.add_argument("--breakdown", action="store_true", help="also print where the held-out AP is lost")
    parser.add_argument(
        "--bootstrap",
        type=int,
        default=1000,
        metavar="ROUNDS",
        help="resamples of the images for mAP's 95 %% interval (0: none); 600 held-out images give about +-0.017",
    )
    parser.add_argument(
        "--baseline",
        type=Path,
        help="another model (IR or ONNX, same input size) scored on the same images: the difference in mAP, with "
        "its paired interval (tighter than the two intervals, which share most of their spread)",
    )
    args = parser.parse_args(argv)
    if args.bootstrap < 0:
        parser.error(f"Expected --bootstrap >= 0 (0: no interval), got {args.bootstrap}")
    if args.checkpoint is not None:
        infer, input_hw, description = torch_runner(args.checkpoint, args.input_hw)
    else:
        infer, input_hw, description = openvino_runner(args.model)
    print(description, flush=True)
    baseline_infer = None
    if args.baseline is not None:
        baseline_infer, baseline_hw, baseline_description = openvino_runner(args.baseline)
        if baseline_hw != input_hw:
            parser.error(f"Expected a baseline of the model's input {input_hw}, got {baseline_hw} ({args.baseline})")
        print(f"baseline: {baseline_description}", flush=True)
    if not args.skip_heldout:
        images, truths = rendered_set(args.data, args.split, args.count)
        if images.shape[1:3] != input_hw:
            parser.error(
                f"Expected {args.split} images of the model's input {input_hw}, got {images.shape[1:3]} in {args.data} "
                "(render them with gen_dataset --input-hw)"
            )
        dets, ms = detect_all(infer, images, args.conf)
        base = detect_all(baseline_infer, images, args.conf)[0] if baseline_infer else None
        name = "held-out" if args.split == "heldout" else args.split
        print(f"{name} ({ms:.1f} ms/inference):")
        report(name, dets, truths, args.bootstrap, base)
        if args.breakdown:
            best_ious = truth_best_ious(dets, truths)  # matched once for every breakdown
            error_breakdown(dets, truths, best_ious)
            found_by_band(
                images,
                truths,
                best_ious,
                [
                    ("contrast (grey levels)", local_contrast, CONTRAST_BINS),
                    ("short side (px)", short_side, SHORT_SIDE_BINS),
                ],
            )
    if args.skip_campaign:
        return 0
    images, truths = campaign_set(input_hw)
    dets, ms = detect_all(infer, images, args.conf)
    base = detect_all(baseline_infer, images, args.conf)[0] if baseline_infer else None
    print(f"campaign ({ms:.1f} ms/inference):")
    report("campaign", dets, truths, args.bootstrap, base)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
