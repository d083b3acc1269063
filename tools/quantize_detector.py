"""Post-training INT8 quantisation of an exported detector with NNCF, for CPUs without bf16 or AMX.

    python -m tools.quantize_detector --model services/vision/models/marvin_det_256x448.xml \
        --out services/vision/models/marvin_det_256x448_int8.xml

Calibration images are training-split renders (tools/gen_dataset.render_sample, split "train"), made
at the model's own input size: the held-out seeds are never seen. The decode at the end of the graph
(sigmoid, grid and anchor arithmetic) and the other element-wise ops stay in float, so box coordinates
keep their precision; the convolutions run in INT8. On a 2-core AVX2 CPU this made the 256x448 export
1.3x faster at a held-out mAP 0.006 lower (MODEL_CARD.md, "Input size on a slower CPU").
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from tools.detect_utils import to_input_tensor
from tools.gen_dataset import render_sample

FLOAT_OP_TYPES = ["Multiply", "Subtract", "Sigmoid", "Power", "Add"]
"""Kept in float: the decode's arithmetic, and with it the residual adds (measured: held-out mAP 0.816
against 0.814 with every op quantised, at 384x640)."""


def calibration_images(input_hw: tuple[int, int], count: int) -> list[np.ndarray]:
    return [render_sample("train", index, input_hw)[0] for index in range(count)]


def quantize(model_path: Path, out: Path, count: int) -> Path:
    import nncf
    import openvino as ov

    model = ov.Core().read_model(str(model_path))
    _, _, height, width = (int(d) for d in model.input(0).shape)
    t0 = time.perf_counter()
    images = calibration_images((height, width), count)
    print(f"{count} training renders at {height}x{width} in {time.perf_counter() - t0:.0f} s")
    quantized = nncf.quantize(
        model,
        nncf.Dataset(images, to_input_tensor),
        preset=nncf.QuantizationPreset.MIXED,
        subset_size=count,
        ignored_scope=nncf.IgnoredScope(types=FLOAT_OP_TYPES, validate=False),
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    ov.save_model(quantized, str(out))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, required=True, help="an exported f32 detector (.xml or .onnx)")
    parser.add_argument("--out", type=Path, required=True, help="the INT8 IR to write (.xml, with its .bin)")
    parser.add_argument("--count", type=int, default=320, help="calibration renders (training split)")
    args = parser.parse_args(argv)
    if args.count < 1:
        parser.error(f"Expected --count >= 1, got {args.count}")
    if args.out.suffix != ".xml":
        parser.error(f"Expected an .xml path for the IR, got {str(args.out)!r} - at --out")
    path = quantize(args.model, args.out, args.count)
    print(f"wrote {path} ({(path.stat().st_size + path.with_suffix('.bin').stat().st_size) / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
