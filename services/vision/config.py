"""VisionConfig: every setting of the vision service, a few leaves and one section per concern (`[detector]`,
`[thresholds]`, `[depth]`, `[extrinsics]`, `[realsense]`; env `MARVIN_DEPTH_WINDOW_PX`, flag `--depth.window-px`)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from msgspec import Meta

from services.common.config import ChunkId, ConfigError, RuntimeConfig
from services.vision.localise import CameraPose, DepthPolicy, Extrinsics
from services.vision.settings import OvSettings, Thresholds
from services.vision.sources.settings import RealSenseSettings

MODELS_DIR = Path(__file__).resolve().parent / "models"
"""Where the project's shipped detector lives (IR preferred over ONNX when both are there)."""


class VisionConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    """marvin-vision: RGB-D frames -> YOLOv5 detections -> 5 labelled 3-D points per part, APF frame."""

    source: Literal["synthetic", "realsense", "playback"] = "synthetic"
    """synthetic: the simulated lab's camera topic; realsense: a live D435i; playback: a recording."""
    camera_id: ChunkId = "cam0"
    """Reads marvin/<lab>/sim/camera/<id>/frame (synthetic); publishes marvin/<lab>/vision/<id>/observation."""
    model_path: str = ""
    """YOLOv5-format .onnx or OpenVINO .xml; empty: the shipped model in services/vision/models/."""
    input_size: Annotated[int, Meta(ge=0, le=4096)] = 0
    """Only for a model with a dynamic input: its square size. 0: read from the model."""
    jobs: Annotated[int, Meta(ge=0, le=16)] = 0
    """Inferences running at once. 0: governed, one per stream of the compiled model, and one more while
    the inferences that ran alone take under ROOM_SHARE of the camera's frame period
    (`services.vision.governor`). A fixed count above the streams lets a frame start beside a late
    inference instead of waiting for it, but once two inferences sharing the cores outlast a frame period
    they never part and every frame pays twice the inference."""
    stall_s: Annotated[float, Meta(gt=0.0)] = 2.0
    """No frame for this long: reported as a stalled camera (health degraded)."""
    thresholds: Thresholds = Thresholds()
    detector: OvSettings = OvSettings()
    depth: DepthPolicy = DepthPolicy()
    extrinsics: CameraPose = CameraPose()
    realsense: RealSenseSettings = RealSenseSettings()


SHIPPED_MODELS = ("marvin_det.xml", "marvin_det.onnx")
"""The default detector, IR before ONNX. `marvin_det_256x448.xml` and `marvin_det_256x448_int8.xml` beside
it are the same weights for slower CPUs (MODEL_CARD.md, "Input size on a slower CPU");
`marvin_det_480x864.xml` is trained at the D435i's own 848x480, more accurate and slower.
Each is chosen only through `model_path`."""


def shipped_model() -> Path | None:
    return next((MODELS_DIR / name for name in SHIPPED_MODELS if (MODELS_DIR / name).is_file()), None)


def resolve_model_path(config: VisionConfig) -> Path:
    if config.model_path:
        return Path(config.model_path)
    shipped = shipped_model()
    if shipped is not None:
        return shipped
    raise ConfigError(f"setting `model_path`: Expected a model file, got none given and none shipped in {MODELS_DIR}")


def extrinsics_of(config: VisionConfig) -> Extrinsics:
    try:
        return config.extrinsics.extrinsics()
    except ValueError as exc:
        name = "extrinsics.matrix" if config.extrinsics.matrix else "extrinsics.quaternion_xyzw"
        raise ConfigError(f"setting `{name}`: {exc}") from None
