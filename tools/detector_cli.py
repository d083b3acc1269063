"""`marvin detector eval --data DIR --model FILE`: mAP@0.5 per class, each with its 95 % bootstrap interval, on
a lab's labelled capture (`marvin capture` then `marvin label`) or on a rendered split (tools/gen_dataset.py).
The scoring is tools/eval_detector.py's: the model as the service runs it (OpenVINO CPU f32), VOC matching.
`marvin detector finetune DIR... --out DIR`: tools/finetune_detector.py, from the shipped checkpoint.
Needs a checkout of the repository (tools/ is not installed) and, to fine-tune, the `train` extra."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from services.vision.config import VisionConfig, resolve_model_path
from tools.eval_detector import capture_set, detect_all, openvino_runner, rendered_set, report


def register(parser: argparse.ArgumentParser) -> None:
    commands = parser.add_subparsers(dest="detector_command", metavar="COMMAND")
    score = commands.add_parser("eval", help="mAP@0.5 per class with 95 % intervals on a labelled set")
    score.add_argument(
        "--data",
        type=Path,
        nargs="+",
        required=True,
        metavar="DIR",
        help="labelled captures (scored as one set), or a rendered set",
    )
    score.add_argument("--model", type=Path, metavar="FILE", help="an OpenVINO .xml or .onnx (default: the shipped)")
    score.add_argument("--labels", default="labels", help="the capture's label folder (default labels)")
    score.add_argument("--split", default="heldout", help="of a rendered set: which split (default heldout)")
    score.add_argument("--bootstrap", type=int, default=1000, metavar="ROUNDS", help="image resamples (default 1000)")
    score.add_argument("--conf", type=float, default=0.001, help="score floor for the PR curve (YOLOv5 val's)")
    score.set_defaults(func=run_eval)
    tune = commands.add_parser(
        "finetune", help="fine-tune the shipped model on labelled captures mixed with renders; export the IR"
    )
    tune.add_argument("captures", type=Path, nargs="+", metavar="DIR", help="captures `marvin label` labelled")
    tune.add_argument("--out", type=Path, required=True, metavar="DIR", help="the checkpoint, IR and model card")
    tune.add_argument("--minutes", type=float, default=30.0, help="training time on this CPU (default 30)")
    tune.add_argument(
        "--renders-per-frame", type=float, default=1.0, help="training renders mixed in per lab frame (default 1)"
    )
    tune.add_argument("--heldout", type=Path, nargs="+", metavar="DIR", help="captures to score both models on")
    tune.add_argument("--max-steps", type=int, help="also stop after this many steps")
    tune.set_defaults(func=run_finetune)


def run_eval(args: argparse.Namespace) -> int:
    if args.bootstrap < 0:
        print("marvin detector eval: Expected --bootstrap >= 0", file=sys.stderr)
        return 2
    try:
        model = args.model or resolve_model_path(VisionConfig())
        infer, input_hw, description = openvino_runner(model)
        is_capture = (args.data[0] / "calibration.json").exists()
        if is_capture:
            sets = [capture_set(folder, input_hw, args.labels) for folder in args.data]
            images, truths = np.concatenate([s[0] for s in sets]), [t for s in sets for t in s[1]]
        elif len(args.data) == 1:
            images, truths = rendered_set(args.data[0], args.split)
        else:
            raise ValueError(f"Expected one rendered set, got {len(args.data)} folders")
    except (OSError, ValueError, RuntimeError) as exc:
        print(f"marvin detector eval: {exc}", file=sys.stderr)
        return 2
    if images.shape[1:3] != input_hw:
        print(f"marvin detector eval: Expected images of {input_hw}, got {images.shape[1:3]}", file=sys.stderr)
        return 2
    print(description, flush=True)
    t0 = time.perf_counter()
    detections, ms = detect_all(infer, images, args.conf)
    name = "capture" if is_capture else args.split
    print(f"{' '.join(map(str, args.data))}: {len(images)} images ({ms:.1f} ms/inference)")
    report(name, detections, truths, args.bootstrap)
    print(f"  scored in {time.perf_counter() - t0:.0f} s")
    return 0


def run_finetune(args: argparse.Namespace) -> int:
    if args.minutes <= 0 or args.renders_per_frame < 0:
        print("marvin detector finetune: Expected --minutes > 0 and --renders-per-frame >= 0", file=sys.stderr)
        return 2
    try:
        from tools.finetune_detector import finetune
    except ImportError as exc:
        print(f"marvin detector finetune: needs the `train` extra (torch): {exc}", file=sys.stderr)
        return 2
    try:
        xml = finetune(
            args.captures, args.out, args.minutes, args.renders_per_frame, args.heldout, max_steps=args.max_steps
        )
    except (OSError, ValueError) as exc:
        print(f"marvin detector finetune: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {xml} and {args.out / 'MODEL_CARD.md'}: give the vision service model_path={xml}")
    return 0
