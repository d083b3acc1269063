"""tools/sim_capture.py: a capture of the simulated lab with the renderer's boxes beside it, and the score of
its auto-labels against them (the figures docs/lab.md and the model card report)."""

from __future__ import annotations

from pathlib import Path

import pytest

from services.vision.capture import CaptureDir
from services.vision.labelled import label_capture
from services.vision.mockup import PAPER_MOCKUP, load_mockup
from tools.sim_capture import main


@pytest.mark.parametrize(("mockup", "file"), [("paper", "paper.toml"), ("second", "second.toml")])
def test_a_simulated_capture_labels_within_the_renderers_boxes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], mockup: str, file: str
) -> None:
    assert main(["--out", str(tmp_path), "--camera", "2", "--frames", "4", "--seed", "7", "--mockup", mockup]) == 0
    assert CaptureDir(tmp_path).done() == 4 and len(list((tmp_path / "truth").glob("*.txt"))) == 4
    assert label_capture(CaptureDir(tmp_path), load_mockup(PAPER_MOCKUP.with_name(file))).flagged == 0
    capsys.readouterr()
    assert main(["--score", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    body = next(line for line in out.splitlines() if line.strip().startswith("body"))
    assert "IoU >= 0.8 for 100.0%" in body
    assert out.strip().splitlines()[-1].endswith("0 of 4 flagged")
