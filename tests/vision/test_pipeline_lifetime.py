"""AsyncPipeline.close: every result is in, and OpenVINO's queues outlive their callback tasks."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from services.vision import pipeline as pipeline_module
from services.vision.detector import CompiledDetector
from services.vision.localise import DepthPolicy, Extrinsics
from services.vision.pipeline import RETIRE_S, AsyncPipeline, Pipeline
from tests.vision.test_detector import _frame

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]


def test_closed_queues_are_kept_for_a_while_then_freed_by_a_later_close(
    detector: CompiledDetector, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(pipeline_module, "_retired", [])
    first = AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), lambda _r: None, jobs=1)
    first.submit(_frame(0))
    first.close()
    (kept,) = pipeline_module._retired
    assert len(kept[1]) == 1  # the queue survives its pipeline's close
    time.sleep(0.2)  # (its callback task has long ended; only the bookkeeping is under test below)
    monkeypatch.setattr(pipeline_module, "_retired", [(time.monotonic() - RETIRE_S - 0.1, kept[1])])
    second = AsyncPipeline(Pipeline(detector, DepthPolicy(), Extrinsics.identity()), lambda _r: None, jobs=1)
    second.close()  # no frame: nothing new to keep, and the old entry has served its time
    assert pipeline_module._retired == []


@pytest.mark.slow
def test_many_pipelines_open_and_close_without_aborting_or_hanging() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "tests.vision.pipeline_churn", "400"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=240,
    )
    assert result.returncode == 0, f"rc {result.returncode}: {result.stderr[-2000:]}"
    assert "ok: 400 pipelines" in result.stdout
