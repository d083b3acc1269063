"""Helpers every test directory may use."""

from __future__ import annotations

import importlib
from types import ModuleType

import pytest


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
