"""Open, use and close many async pipelines in one process, each with its own compiled model (run as
`python -m tests.vision.pipeline_churn N`; tests/vision/test_pipeline_lifetime.py runs it in a child
process, since the failure it looks for ends or hangs the whole process).

Before AsyncPipeline.close retired its queues, 300-400 rounds of this either aborted ("terminate called
after throwing std::system_error: Resource deadlock avoided") or hung in the compiled model's destructor,
on a 2-core machine."""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np
import openvino as ov

from schemas.vision import CameraIntrinsics
from services.vision.detector import CompiledDetector, load_model
from services.vision.frames import Frame
from services.vision.localise import DepthPolicy, Extrinsics
from services.vision.pipeline import AsyncPipeline, FrameResult, Pipeline
from services.vision.settings import OvSettings
from tests.vision.grid_model import write_grid_model

K = CameraIntrinsics(width=848, height=480, fx=615.0, fy=615.0, ppx=424.0, ppy=240.0)


def churn(rounds: int, model: Path) -> None:
    colour, depth = np.zeros((480, 848, 3), np.uint8), np.full((480, 848), 2000, np.uint16)
    for _ in range(rounds):
        core = ov.Core()
        settings = OvSettings(hint="throughput", streams=2, threads=2)
        pipeline = Pipeline(
            CompiledDetector(core, load_model(core, model), settings), DepthPolicy(), Extrinsics.identity()
        )
        results: list[FrameResult] = []
        overlapped = AsyncPipeline(pipeline, results.append, jobs=0)
        for seq in range(3):
            overlapped.submit(Frame("cam0", seq, 0, colour, depth, 0.001, K))
            overlapped.wait_for_slot()
        overlapped.close()
        if len(results) != 3:
            raise SystemExit(f"Expected 3 results after close, got {len(results)}")
        del overlapped, pipeline, core  # the compiled model goes here, right after its last callbacks


def main() -> None:
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    with tempfile.TemporaryDirectory() as folder:
        model = write_grid_model(Path(folder) / "grid.onnx", size_hw=(160, 160), cell=16)
        churn(rounds, model)
    print(f"ok: {rounds} pipelines opened and closed")


if __name__ == "__main__":
    main()
