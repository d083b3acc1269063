"""Suite-wide rules. `make check`, the fast loop, runs the tests not marked `integration` (pyproject's
markers say what that is): a module in tests/system or tests/deploy is integration by default, as is a
test marked slow or netns; elsewhere a module that starts services, opens sockets or loads a model marks
itself with `pytestmark = pytest.mark.integration`. A new test anywhere else is in the fast loop.

Hypothesis runs without its per-example deadline: a wall-clock limit a loaded machine fails by itself.
The fast loop draws fewer examples (`--hypothesis-profile=check`); the suite draws Hypothesis' default."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import settings

settings.register_profile("suite", deadline=None)
settings.register_profile("check", deadline=None, max_examples=20)
settings.load_profile("suite")

TESTS = Path(__file__).resolve().parent
INTEGRATION_DIRS = ("system", "deploy")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        parts = Path(item.path).resolve().relative_to(TESTS).parts
        if parts[0] in INTEGRATION_DIRS or item.get_closest_marker("slow") or item.get_closest_marker("netns"):
            item.add_marker(pytest.mark.integration)
