"""tools/ holds scripts run from the repository root (`python -m tools.X`), not an installed package:
make it importable here too when pytest is started as a bare `pytest`. `labelled_capture`: a capture of the
simulated lab on disk, labelled by `marvin label`'s core."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = str(Path(__file__).resolve().parents[2])
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

import pytest  # noqa: E402

from services.vision.capture import CaptureDir, record  # noqa: E402
from services.vision.labelled import label_capture  # noqa: E402
from services.vision.mockup import PAPER_MOCKUP, load_mockup  # noqa: E402
from tests.mockup.scenes import LabScene, ShotPoses, attitudes  # noqa: E402

INPUT_HW = (256, 448)
"""A model input the tests letterbox captures to: small, and not the capture's own 240 x 424."""


@pytest.fixture(scope="session")
def labelled_capture(tmp_path_factory: pytest.TempPathFactory) -> Path:
    scene = LabScene(camera=0, seed=5)
    shots = [scene.shot(target) for target in attitudes(8)]
    out = CaptureDir(tmp_path_factory.mktemp("capture"))
    record((s.frame for s in shots), ShotPoses(shots), out, scene.camera_to_apf, budget=len(shots))
    label_capture(out, load_mockup(PAPER_MOCKUP))
    return out.root
