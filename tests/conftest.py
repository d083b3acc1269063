"""Suite-wide rules. `make check`, the fast loop, runs the tests not marked `integration` (pyproject's
markers say what that is): a module in tests/system, tests/deploy or tests/docker is integration by default, as is a
test marked slow or netns; elsewhere a module that starts services, opens sockets or loads a model marks
itself with `pytestmark = pytest.mark.integration`. A new test anywhere else is in the fast loop. The
container suite (marked `docker`) runs only when selected: `make test-docker`.

Hypothesis runs without its per-example deadline: a wall-clock limit a loaded machine fails by itself.
The fast loop draws fewer examples (`--hypothesis-profile=check`); the suite draws Hypothesis' default.

`pyrealsense2_or_skip()` is the one way a test needs the RealSense library."""

from __future__ import annotations

import importlib
from pathlib import Path
from types import ModuleType

import pytest
from hypothesis import settings

settings.register_profile("suite", deadline=None)
settings.register_profile("check", deadline=None, max_examples=20)
settings.load_profile("suite")

TESTS = Path(__file__).resolve().parent
INTEGRATION_DIRS = ("system", "deploy", "docker")
NOT_ASKED_FOR_DOCKER = pytest.mark.skip(
    reason="the container suite runs only when asked for: make test-docker (-m docker)"
)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    # The container suite builds images and flies a campaign in containers: `make test` leaves it out.
    docker_asked = "docker" in (config.option.markexpr or "")
    for item in items:
        parts = Path(item.path).resolve().relative_to(TESTS).parts
        if parts[0] in INTEGRATION_DIRS or item.get_closest_marker("slow") or item.get_closest_marker("netns"):
            item.add_marker(pytest.mark.integration)
        if item.get_closest_marker("docker") and not docker_asked:
            item.add_marker(NOT_ASKED_FOR_DOCKER)


def pyrealsense2_or_skip() -> ModuleType:
    """pyrealsense2, or a skip where only the system's libusb-1.0 is missing (a fresh machine: `.ci/run`
    installs it, so CI runs these tests). Any other failure to import it, a missing wheel included, is an
    error: the `realsense` extra is part of `make test`'s install."""
    try:
        return importlib.import_module("pyrealsense2")
    except ImportError as exc:
        if "libusb" not in str(exc):
            raise
        pytest.skip(f"pyrealsense2 needs libusb-1.0 (apt-get install libusb-1.0-0): {exc}", allow_module_level=True)
