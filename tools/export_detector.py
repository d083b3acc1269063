"""Export a trained checkpoint to ONNX and OpenVINO IR for services/vision.

    python -m tools.export_detector --checkpoint /tmp/marvin_ds/detector.pt --out services/vision/models
    python -m tools.export_detector --checkpoint tools/checkpoints/marvin_det_run5.pt --input-hw 256,448 \
        --name marvin_det_256x448 --out /tmp/fast

The network is fully convolutional: `--input-hw` exports the same weights for another input size (the
decode grid is baked in per size), a lighter model for a slower board at some cost in small-part AP
(the model card has the measured trade-off).

Writes marvin_det.onnx (opset 17, legacy TorchScript exporter) and marvin_det.xml/.bin (OpenVINO IR,
FP16-compressed weights). Input `images` 1x3xHxW RGB float 0..1, letterboxed; output `output0`
1xNx9 rows (cx, cy, w, h, obj, body, solar_panel, antenna, thruster), input pixels, sigmoid applied.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from pathlib import Path

import torch

from schemas.vision import PART_CLASSES
from tools.detect_utils import stride_hw
from tools.yolo_model import TinyYolo, load_checkpoint

MODEL_NAME = "marvin_det"


def load_model(checkpoint: Path) -> tuple[TinyYolo, dict]:
    model, meta = load_checkpoint(checkpoint, len(PART_CLASSES))
    model.eval()
    model.export_mode = True
    return model, meta


def export(
    checkpoint: Path, out_dir: Path, input_hw: tuple[int, int] | None = None, name: str = MODEL_NAME
) -> tuple[Path, Path]:
    """input_hw: the model input to export for (default: the size the checkpoint was trained at)."""
    import onnx
    import openvino as ov

    model, meta = load_model(checkpoint)
    if input_hw is not None:
        meta = {**meta, "trained_input_hw": meta["input_hw"], "input_hw": list(input_hw)}
    height, width = meta["input_hw"]
    out_dir.mkdir(parents=True, exist_ok=True)
    onnx_path = out_dir / f"{name}.onnx"
    dummy = torch.zeros(1, 3, height, width)
    torch.onnx.export(
        model,
        (dummy,),
        str(onnx_path),
        opset_version=17,
        dynamo=False,
        input_names=["images"],
        output_names=["output0"],
    )
    proto = onnx.load(str(onnx_path))
    names = {i: name for i, name in enumerate(PART_CLASSES)}
    # The same metadata keys YOLOv5's exporter writes, so generic loaders find the class names.
    for key, value in (("names", str(names)), ("stride", "32"), ("marvin_meta", json.dumps(meta))):
        entry = proto.metadata_props.add()
        entry.key, entry.value = key, value
    onnx.save(proto, str(onnx_path))
    with tempfile.TemporaryDirectory() as tmp:
        # OpenVINO's converter reads its input path as a comma-separated list of files, so an --out such as
        # /tmp/m_384,640 failed with "not existing file": it converts a copy from a path without a comma.
        source = Path(shutil.copy(onnx_path, tmp)) if "," in str(onnx_path) else onnx_path
        ov_model = ov.convert_model(str(source))
    ov_model.set_rt_info(json.dumps(names), ["model_info", "labels"])
    xml_path = out_dir / f"{name}.xml"
    ov.save_model(ov_model, str(xml_path))
    return onnx_path, xml_path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--checkpoint", type=Path, default=Path("/tmp/marvin_ds/detector.pt"))
    parser.add_argument("--out", type=Path, default=Path("services/vision/models"))
    parser.add_argument(
        "--input-hw", type=stride_hw, help="export for this input height,width (multiples of 32; default: as trained)"
    )
    parser.add_argument("--name", default=MODEL_NAME, help=f"file stem of the outputs (default {MODEL_NAME})")
    args = parser.parse_args(argv)
    for path in export(args.checkpoint, args.out, args.input_hw, args.name):
        print(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
