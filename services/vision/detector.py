"""YOLOv5-format detector on the OpenVINO CPU plugin, letterbox folded into the graph.

`load_model` reads an ONNX or IR file and refuses, with a message saying what it expected, any
model whose input is not 1 x 3 x H x W or whose output is not 1 x N x (5 + 4 classes).
`build_detector_model` folds the whole preprocessing into the graph with PrePostProcessor, so a
frame goes in as it comes from the camera (u8, NHWC, BGR) and the CPU plugin does the rest in
one pass: u8 -> f32, BGR -> RGB, linear resize to the letterboxed size, grey (114) padding,
scaling to 0..1 and NHWC -> NCHW. The padding step exists only on the float tensor, which is why
the conversion comes first. By default (`resize_in_graph=False`) the resize alone runs on the host
in u8 with OpenCV: in-graph it would follow the f32 conversion of the full 848x480 frame, four times
the bytes to resize, and slower.
`append_nms` folds the post-processing in too (`nms_in_graph`, the default): obj x class scores, the
best class per row, cx/cy/w/h -> corners and OpenVINO's MulticlassNms run in the plugin's own threads,
and the host reads back only the kept boxes instead of every head row.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import openvino as ov
import openvino.opset13 as ops
from openvino.preprocess import ColorFormat, PaddingMode, PrePostProcessor, ResizeAlgorithm

from services.vision.boxes import Boxes
from services.vision.postprocess import NUM_CLASSES, PAD_VALUE, ROW_WIDTH, Letterbox, decode, from_selected, nms_opencv
from services.vision.settings import OvSettings, Thresholds


class ModelError(ValueError):
    """A model file that cannot be used as a YOLOv5-format detector; the text says why."""


@dataclass(frozen=True)
class LoadedModel:
    model: ov.Model
    path: Path
    input_wh: tuple[int, int]
    num_rows: int


def _static_dims(shape: ov.PartialShape) -> list[int] | None:
    if shape.rank.is_dynamic:
        return None
    return [d.get_length() if d.is_static else -1 for d in shape]


def load_model(core: ov.Core, path: Path | str, input_size: int = 0) -> LoadedModel:
    """Read and check a YOLOv5-format model. `input_size` fixes a dynamic H x W (0: take it from the model)."""
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"Expected a model file (.onnx or .xml), got {str(path)!r}: no such file")
    try:
        model = core.read_model(str(path))
    except RuntimeError as exc:
        raise ModelError(f"Expected an ONNX or OpenVINO IR model, got {str(path)!r}: {exc}") from None
    if len(model.inputs) != 1:
        raise ModelError(f"Expected one input (images), got {len(model.inputs)} - at {path}")
    dims = _static_dims(model.inputs[0].get_partial_shape())
    if dims is None or len(dims) != 4 or dims[1] not in (3, -1):
        raise ModelError(f"Expected input 1 x 3 x H x W, got {model.inputs[0].get_partial_shape()} - at {path}")
    height, width = dims[2], dims[3]
    if input_size > 0 and (height == -1 or width == -1):
        height = width = input_size
    elif height == -1 or width == -1:
        raise ModelError(f"Expected a fixed input size, got {model.inputs[0].get_partial_shape()}: set input_size")
    try:
        model.reshape({model.inputs[0].get_any_name(): [1, 3, height, width]})
    except RuntimeError as exc:
        first_line = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ModelError(
            f"Expected a model that takes 1 x 3 x {height} x {width}, got {model.inputs[0].get_partial_shape()} "
            f"that OpenVINO cannot reshape to it ({first_line}) - at {path}"
        ) from None
    out = _static_dims(model.outputs[0].get_partial_shape())
    if out is None or len(out) != 3 or out[0] != 1 or out[2] != ROW_WIDTH or out[1] < 1:
        raise ModelError(
            f"Expected output 1 x N x {ROW_WIDTH} (cx, cy, w, h, obj + {NUM_CLASSES} class scores: "
            f"body, solar_panel, antenna, thruster), got {model.outputs[0].get_partial_shape()} - at {path}"
        )
    return LoadedModel(model, path, (width, height), out[1])


def build_detector_model(
    loaded: LoadedModel, frame_wh: tuple[int, int], resize_in_graph: bool = True
) -> tuple[ov.Model, Letterbox]:
    """A copy of the model that takes one u8 BGR frame and letterboxes it in-graph.

    resize_in_graph False: the input is the frame already resized to `letterbox.resized_wh`."""
    letterbox = Letterbox.fit(frame_wh, loaded.input_wh)
    model = loaded.model.clone()
    ppp = PrePostProcessor(model)
    tensor = ppp.input().tensor()
    tensor.set_element_type(ov.Type.u8).set_layout(ov.Layout("NHWC")).set_color_format(ColorFormat.BGR)
    input_wh = frame_wh if resize_in_graph else letterbox.resized_wh
    tensor.set_shape([1, input_wh[1], input_wh[0], 3])
    ppp.input().model().set_layout(ov.Layout("NCHW"))
    steps = ppp.input().preprocess()
    steps.convert_element_type(ov.Type.f32).convert_color(ColorFormat.RGB)
    if resize_in_graph:
        steps.resize(ResizeAlgorithm.RESIZE_LINEAR, letterbox.resized_wh[1], letterbox.resized_wh[0])
    if letterbox.pad_left or letterbox.pad_top or letterbox.pad_right or letterbox.pad_bottom:
        # Pads follow the tensor layout (N, H, W, C).
        steps.pad(
            [0, letterbox.pad_top, letterbox.pad_left, 0],
            [0, letterbox.pad_bottom, letterbox.pad_right, 0],
            float(PAD_VALUE),
            PaddingMode.CONSTANT,
        )
    steps.scale(255.0)
    ppp.output().tensor().set_element_type(ov.Type.f32)
    return ppp.build(), letterbox


def append_nms(model: ov.Model, thresholds: Thresholds) -> ov.Model:
    """The model with its (1, N, 5 + nc) head rows replaced by the kept boxes: output 0 (M, 6) rows
    (class, score, x1, y1, x2, y2) best first, output 1 the count M.

    The same decisions as `decode` + `nms_opencv`: score = objectness x class score, one class per row
    (its best: the other class scores are zeroed so MulticlassNms cannot list a row twice), the
    confidence cut, greedy NMS within each class and the best `max_detections` overall.
    `normalized=True` only means no +1 in the box widths, as in OpenCV; the boxes stay in pixels."""
    rows = model.get_results()[0].input_value(0)  # the head itself, not its Result node

    def columns(first: int, stop: int) -> ov.Node:
        return ops.strided_slice(rows, [0, 0, first], [0, 0, stop], [1, 1, 1], begin_mask=[1, 1, 0], end_mask=[1, 1, 0])

    centre, size, objectness, class_scores = columns(0, 2), columns(2, 4), columns(4, 5), columns(5, ROW_WIDTH)
    half = ops.multiply(size, ops.constant(np.float32(0.5)))
    corners = ops.concat([ops.subtract(centre, half), ops.add(centre, half)], axis=2)
    scores = ops.multiply(class_scores, objectness)
    # One class per row even where two tie (both saturated at 1.0): a one-hot of the first best, as argmax.
    best_class = ops.topk(scores, ops.constant(np.int64(1)), 2, "max", "index", "i64").output(1)
    one_hot = ops.one_hot(
        best_class,
        ops.constant(np.int64(NUM_CLASSES)),
        ops.constant(np.float32(1.0)),
        ops.constant(np.float32(0.0)),
        axis=2,
    )
    best_only = ops.multiply(scores, ops.squeeze(one_hot, [3]))
    nms = ops.multiclass_nms(
        corners,
        ops.transpose(best_only, [0, 2, 1]),
        sort_result_type="score",
        iou_threshold=thresholds.iou,
        score_threshold=thresholds.conf,
        keep_top_k=thresholds.max_detections,
        background_class=-1,
        normalized=True,
    )
    nms.output(0).get_tensor().set_names({"detections"})
    nms.output(2).get_tensor().set_names({"count"})
    return ov.Model([nms.output(0), nms.output(2)], model.get_parameters(), model.friendly_name)


class CompiledDetector:
    """One compiled graph per frame size (a second camera resolution compiles once more).

    `thresholds` are the confidence cut and NMS settings: folded into the graph with `nms_in_graph`,
    applied on the host otherwise; `boxes` reads either kind of result the same way."""

    def __init__(
        self, core: ov.Core, loaded: LoadedModel, settings: OvSettings, thresholds: Thresholds | None = None
    ) -> None:
        self.core = core
        self.loaded = loaded
        self.settings = settings
        self.thresholds = thresholds or Thresholds()
        self._compiled: dict[tuple[int, int], tuple[ov.CompiledModel, Letterbox]] = {}

    def compiled_for(self, frame_wh: tuple[int, int]) -> tuple[ov.CompiledModel, Letterbox]:
        entry = self._compiled.get(frame_wh)
        if entry is None:
            model, letterbox = build_detector_model(self.loaded, frame_wh, self.settings.resize_in_graph)
            if self.settings.nms_in_graph:
                model = append_nms(model, self.thresholds)
            entry = (self.core.compile_model(model, self.settings.device, self.settings.properties()), letterbox)
            self._compiled[frame_wh] = entry
        return entry

    def boxes(self, outputs: Sequence[np.ndarray]) -> Boxes:
        """One inference's output arrays, in output order -> kept boxes in model pixels, best first.
        What is kept is copied: the request may be reused as soon as this returns."""
        if self.settings.nms_in_graph:
            count = int(np.asarray(outputs[1]).reshape(-1)[0])
            return from_selected(np.asarray(outputs[0])[:count])
        rows = np.asarray(outputs[0])[0]
        t = self.thresholds
        return nms_opencv(decode(rows, t.conf), t.iou, t.max_detections)

    def detect(self, color_bgr: np.ndarray) -> tuple[Boxes, Letterbox]:
        """Synchronous single inference: the kept boxes (model pixels) and the letterbox used."""
        compiled, letterbox, tensor = self.prepare(color_bgr)
        return self.boxes(compiled(tensor).to_tuple()), letterbox

    def infer(self, color_bgr: np.ndarray) -> tuple[np.ndarray, Letterbox]:
        """Synchronous single inference of a host-NMS detector: the raw rows (N, 5 + nc) in model pixels."""
        if self.settings.nms_in_graph:
            raise ValueError("Expected a detector with nms_in_graph=False: this graph returns kept boxes, not rows")
        compiled, letterbox, tensor = self.prepare(color_bgr)
        return np.asarray(compiled(tensor)[0])[0], letterbox

    def prepare(self, color_bgr: np.ndarray) -> tuple[ov.CompiledModel, Letterbox, np.ndarray]:
        """The host half of preprocessing: the graph input (1, H, W, 3) u8 for this frame."""
        frame = check_color(color_bgr)
        compiled, letterbox = self.compiled_for((frame.shape[1], frame.shape[0]))
        if not self.settings.resize_in_graph and letterbox.resized_wh != letterbox.source_wh:
            frame = cv2.resize(frame, letterbox.resized_wh, interpolation=cv2.INTER_LINEAR)
        return compiled, letterbox, frame[None]

    def runtime_properties(self, frame_wh: tuple[int, int]) -> Mapping[str, str]:
        compiled, _ = self.compiled_for(frame_wh)
        names = ("INFERENCE_PRECISION_HINT", "NUM_STREAMS", "INFERENCE_NUM_THREADS", "OPTIMAL_NUMBER_OF_INFER_REQUESTS")
        values = {name: compiled.get_property(name) for name in names}
        # an element type prints as "<Type: 'float32'>"; its short name is what a setting takes
        return {k: v.get_type_name() if isinstance(v, ov.Type) else str(v) for k, v in values.items()}


def check_color(color_bgr: np.ndarray) -> np.ndarray:
    if color_bgr.dtype != np.uint8 or color_bgr.ndim != 3 or color_bgr.shape[2] != 3:
        raise ValueError(f"Expected a colour image H x W x 3 uint8 (BGR), got {color_bgr.shape} {color_bgr.dtype}")
    return np.ascontiguousarray(color_bgr)
