from __future__ import annotations

from pathlib import Path

import openvino as ov
import pytest

from services.vision.detector import CompiledDetector, load_model
from services.vision.settings import OvSettings
from tests.vision.grid_model import write_grid_model


@pytest.fixture(scope="session")
def grid_model_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_grid_model(tmp_path_factory.mktemp("models") / "grid.onnx", size_hw=(320, 320), cell=16)


@pytest.fixture(scope="session")
def detector(grid_model_path: Path) -> CompiledDetector:
    core = ov.Core()
    return CompiledDetector(core, load_model(core, grid_model_path), OvSettings(precision="f32", threads=1))


@pytest.fixture(scope="session")
def host_nms_detector(grid_model_path: Path) -> CompiledDetector:
    """The same model with decode + NMS on the host: its `infer` returns the raw head rows."""
    core = ov.Core()
    settings = OvSettings(precision="f32", threads=1, nms_in_graph=False)
    return CompiledDetector(core, load_model(core, grid_model_path), settings)
