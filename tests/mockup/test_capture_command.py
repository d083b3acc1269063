"""`marvin capture` against the simulated camera over the bus, resumed, then `marvin label` on what it wrote:
the vision service's own synthetic source, the placement of an unmarked mock-up, the calibrated pose given
as the vision setting."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from sim.camera.geometry import recommended_pose

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
AT_THE_ORIGIN = [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]]
"""The target's frame -> APF with the mock-up unturned at the origin (APF is the world's x, -y, -z)."""


def marvin(*args: str, timeout: float = 60) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    command = [sys.executable, "-m", "services.cli", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout, env=env, cwd=ROOT)


def test_capture_from_the_simulated_camera_resumes_and_labels(tmp_path: Path) -> None:
    lab = f"capture{os.getpid()}"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    camera = subprocess.Popen(
        [sys.executable, "-m", "services.cli", "sim", "camera", "--lab", lab, "--rate-hz", "5", "--duration", "50"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=env,
        cwd=ROOT,
    )
    try:
        matrix = json.dumps(recommended_pose().camera_to_apf_matrix().tolist())
        common = ["--placement", json.dumps(AT_THE_ORIGIN), "--lab", lab, "--extrinsics.matrix", matrix]
        first = marvin("capture", "--out", str(tmp_path), "--frames", "2", *common)
        assert first.returncode == 0, first.stderr
        assert "2 frames in" in first.stdout and "(2 this run)" in first.stdout
        again = marvin("capture", "--out", str(tmp_path), "--frames", "4", *common)
        assert again.returncode == 0, again.stderr
        assert "2 frames there already" in again.stdout and "(2 this run)" in again.stdout
    finally:
        camera.terminate()
        camera.wait(timeout=10)
    assert sorted(p.name for p in (tmp_path / "frames").glob("*.json")) == [f"{k:06d}.json" for k in range(4)]
    labelled = marvin("label", str(tmp_path))
    assert labelled.returncode == 0, labelled.stderr
    assert labelled.stdout.startswith("4 of 4 frames labelled")
    assert (tmp_path / "labels" / "000003.txt").read_text().count("\n") >= 4  # body, two panels, antenna
