"""`marvin settings`: it runs on a board with only the core and the APF extra, and the README's counts are
what it prints."""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from services.cli import main
from services.desk.settings import CONFIGS

ROOT = Path(__file__).resolve().parents[2]
NOT_IN_THE_APF_BOARDS_INSTALL = (
    "cv2",
    "openvino",
    "pyrealsense2",
    "onnx",
    "mcap",
    "foxglove",
    "rich",
    "dask",
    "cryptography",
    "rosbags",
)
"""Top-level packages that only other extras install (pyproject.toml): a board with `.[apf]` lacks them."""
README_NAMES = {"shared": "shared", "APF": "apf", "vision": "vision", "tracker bridge": "tracker_bridge"}
README_NAMES |= {"gateway": "tello_gateway"}
"""The README's names for `marvin settings`' rows."""


def _without_other_extras(script: str) -> subprocess.CompletedProcess[str]:
    """Run `script` in a fresh interpreter whose imports of the other extras' packages fail, as they would on
    a board that never installed them."""
    blocker = textwrap.dedent(
        f"""
        import importlib.abc, sys

        class OtherExtras(importlib.abc.MetaPathFinder):
            def find_spec(self, name, path=None, target=None):
                if name.partition(".")[0] in {NOT_IN_THE_APF_BOARDS_INSTALL!r}:
                    raise ModuleNotFoundError(f"No module named {{name!r}} (not installed here)", name=name)
                return None

        sys.meta_path.insert(0, OtherExtras())
        """
    )
    return subprocess.run(
        [sys.executable, "-c", blocker + textwrap.dedent(script)],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
        env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"},
    )


@pytest.mark.integration
def test_marvin_settings_lists_every_service_without_opencv_openvino_or_pyrealsense2() -> None:
    run = _without_other_extras(
        f"""
        import importlib
        for blocked in ("cv2", "services.vision.detector", "services.vision.postprocess"):
            try:
                importlib.import_module(blocked)
            except ModuleNotFoundError:
                print("blocked", blocked)
        from services.cli import main
        for args in ([], *([service] for service in {sorted(CONFIGS)!r})):
            print("rc", main(["settings", *args]), flush=True)
        """
    )
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    # The blocker works: the modules that need OpenCV cannot be imported in this interpreter.
    assert [line for line in lines if line.startswith("blocked")] == [
        "blocked cv2",
        "blocked services.vision.detector",
        "blocked services.vision.postprocess",
    ]
    assert [line for line in lines if line.startswith("rc")] == ["rc 0"] * (1 + len(CONFIGS))
    listed = [int(m.group(1)) for line in lines if (m := re.fullmatch(r"(\d+) settings", line))]
    assert len(listed) == len(CONFIGS) and min(listed) > 0


def test_the_readme_settings_counts_are_those_marvin_settings_prints(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["settings"]) == 0
    printed = {name: int(count) for name, count in (line.split() for line in capsys.readouterr().out.splitlines())}
    readme = " ".join((ROOT / "README.md").read_text().split())
    quoted = re.search(r"`marvin settings` counts every service's settings \(([^)]*)\)", readme)
    assert quoted, "the README's line quoting `marvin settings`' counts is gone"
    named = re.findall(r"([A-Za-z][A-Za-z ]*?) (\d+)", quoted.group(1))
    counts = {README_NAMES[name]: int(count) for name, count in named}
    assert counts == printed
