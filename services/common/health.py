"""Counters and gauges a service reports in its ServiceHealth message."""

from __future__ import annotations

import math
import threading
from typing import Literal

HealthState = Literal["starting", "running", "degraded", "stopping"]


class Health:
    """Thread-safe: Zenoh callbacks, workers and the main loop all report here."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._counters: dict[str, int] = {}
        self._gauges: dict[str, float] = {}
        self.state: HealthState = "starting"
        self.detail = ""

    def incr(self, name: str, n: int = 1) -> None:
        with self._lock:
            self._counters[name] = self._counters.get(name, 0) + n

    def gauge(self, name: str, value: float) -> None:
        if math.isfinite(value):
            with self._lock:
                self._gauges[name] = float(value)

    def set_state(self, state: HealthState, detail: str = "") -> None:
        with self._lock:
            self.state = state
            self.detail = detail

    def count(self, name: str) -> int:
        with self._lock:
            return self._counters.get(name, 0)

    def snapshot(self) -> tuple[HealthState, str, dict[str, int], dict[str, float]]:
        with self._lock:
            return self.state, self.detail, dict(self._counters), dict(self._gauges)
