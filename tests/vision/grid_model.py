"""A hand-weighted YOLOv5-format ONNX detector for tests: colour blobs on a grid, no training.

Every `cell` x `cell` patch of the letterboxed input is one candidate row (cx, cy, w, h, obj,
body, solar_panel, antenna, thruster) in input pixels, like a YOLOv5 head after its sigmoid.
Pure red patches score `body`, pure blue `solar_panel`, pure green `antenna`, white `thruster`;
objectness is high wherever the brightest channel exceeds 0.6 (so black background and the grey
letterbox padding, 114/255, produce nothing). Inference is real: OpenVINO runs the graph on
the image, so loading, preprocessing, decoding and NMS are all exercised.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

SHARPNESS = 20.0
"""Logit gain: a saturated colour gives a score near 1, a neutral one near 0."""


def _grid_boxes(size_hw: tuple[int, int], cell: int) -> np.ndarray:
    rows, cols = size_hw[0] // cell, size_hw[1] // cell
    cy, cx = np.meshgrid((np.arange(rows) + 0.5) * cell, (np.arange(cols) + 0.5) * cell, indexing="ij")
    wh = np.full(rows * cols, float(cell))
    return np.stack([cx.ravel(), cy.ravel(), wh, wh], axis=1)[None].astype(np.float32)


def build_grid_model(
    size_hw: tuple[int, int] = (160, 160),
    cell: int = 16,
    num_classes: int = 4,
    transpose_output: bool = False,
) -> onnx.ModelProto:
    """`num_classes` != 4 or `transpose_output` make the wrongly shaped models the loader must refuse."""
    h, w = size_hw
    n = (h // cell) * (w // cell)
    colour = np.array([[1, -1, -1], [-1, -1, 1], [-1, 1, -1], [1, 1, 1]], dtype=np.float32)
    bias = np.array([-0.3, -0.3, -0.3, -2.7], dtype=np.float32)
    weights = np.resize(colour, (num_classes, 3)) * SHARPNESS
    inits = [
        numpy_helper.from_array(weights.reshape(num_classes, 3, 1, 1), "cls_w"),
        numpy_helper.from_array(np.resize(bias, num_classes) * SHARPNESS, "cls_b"),
        numpy_helper.from_array(np.array(0.6, dtype=np.float32), "obj_threshold"),
        numpy_helper.from_array(np.array(SHARPNESS, dtype=np.float32), "gain"),
        numpy_helper.from_array(np.array([1, 1 + num_classes, n], dtype=np.int64), "rows_shape"),
        numpy_helper.from_array(_grid_boxes(size_hw, cell), "boxes"),
    ]
    nodes = [
        helper.make_node("AveragePool", ["images"], ["cells"], kernel_shape=[cell, cell], strides=[cell, cell]),
        helper.make_node("Conv", ["cells", "cls_w", "cls_b"], ["cls_logit"]),
        helper.make_node("ReduceMax", ["cells"], ["brightest"], axes=[1], keepdims=1),
        helper.make_node("Sub", ["brightest", "obj_threshold"], ["obj_centred"]),
        helper.make_node("Mul", ["obj_centred", "gain"], ["obj_logit"]),
        helper.make_node("Concat", ["obj_logit", "cls_logit"], ["logits"], axis=1),
        helper.make_node("Sigmoid", ["logits"], ["scores"]),
        helper.make_node("Reshape", ["scores", "rows_shape"], ["scores_cn"]),
        helper.make_node("Transpose", ["scores_cn"], ["scores_nc"], perm=[0, 2, 1]),
        helper.make_node("Concat", ["boxes", "scores_nc"], ["rows" if transpose_output else "output0"], axis=2),
    ]
    out_shape = [1, n, 5 + num_classes]
    if transpose_output:
        nodes.append(helper.make_node("Transpose", ["rows"], ["output0"], perm=[0, 2, 1]))
        out_shape = [1, 5 + num_classes, n]
    graph = helper.make_graph(
        nodes,
        "grid_detector",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, h, w])],
        [helper.make_tensor_value_info("output0", TensorProto.FLOAT, out_shape)],
        inits,
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    return model


def write_grid_model(path: Path, **kwargs: object) -> Path:
    onnx.save(build_grid_model(**kwargs), str(path))  # type: ignore[arg-type]
    return path
