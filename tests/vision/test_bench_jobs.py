"""bench/vision_jobs.py runs end to end on a few frames and prints each policy's run and its summary."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]


def test_the_jobs_bench_prints_every_policy_for_every_rate() -> None:
    if not (ROOT / "services" / "vision" / "models" / "marvin_det.xml").exists():
        pytest.skip("no shipped model")
    done = subprocess.run(
        [sys.executable, str(ROOT / "bench" / "vision_jobs.py"), "--rounds", "1", "--frames", "12", "--rates", "60,30"],
        capture_output=True,
        text=True,
        timeout=180,
        cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    runs = [line for line in done.stdout.splitlines() if line.startswith("round 0")]
    assert len(runs) == 2
    for line in runs:
        assert re.search(r"1 running: p50 +[\d.]+ p99 +[\d.]+ beside +\d+ % trips 0 alone/period", line)
        assert "2 running:" in line and "governed:" in line
    summaries = [line for line in done.stdout.splitlines() if "mean p99 frame-to-publish over 1 rounds" in line]
    assert len(summaries) == 2 and all("governed" in line for line in summaries)
