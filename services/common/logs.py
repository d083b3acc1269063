"""Structured logging: one line per event, text or JSON, with a rate limiter for hot error paths."""

from __future__ import annotations

import json
import logging
import sys
import threading
import time


class _JsonFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        entry = {
            "ts": round(record.created, 6),
            "level": record.levelname,
            "logger": record.name,
            "msg": record.getMessage(),
        }
        fields = getattr(record, "fields", None)
        if isinstance(fields, dict):
            entry.update(fields)
        if record.exc_info:
            entry["exc"] = self.formatException(record.exc_info)
        return json.dumps(entry, default=str)


class _TextFormatter(logging.Formatter):
    def __init__(self) -> None:
        super().__init__("%(asctime)s %(levelname)-7s %(name)s: %(message)s")

    def format(self, record: logging.LogRecord) -> str:
        line = super().format(record)
        fields = getattr(record, "fields", None)
        if isinstance(fields, dict) and fields:
            line += " " + " ".join(f"{k}={v}" for k, v in fields.items())
        return line


def setup_logging(level: str = "INFO", fmt: str = "text") -> None:
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_JsonFormatter() if fmt == "json" else _TextFormatter())
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level)


class RateLimitedLog:
    """At most one line per key per `period_s` (real time: it protects the log, not the logic)."""

    def __init__(self, logger: logging.Logger, period_s: float = 5.0) -> None:
        self._logger = logger
        self._period_s = period_s
        self._last: dict[str, float] = {}
        self._suppressed: dict[str, int] = {}
        self._lock = threading.Lock()

    def warning(self, limit_key: str, message: str, **fields: object) -> None:
        now = time.monotonic()
        with self._lock:
            last = self._last.get(limit_key)
            if last is not None and now - last < self._period_s:
                self._suppressed[limit_key] = self._suppressed.get(limit_key, 0) + 1
                return
            self._last[limit_key] = now
            suppressed = self._suppressed.pop(limit_key, 0)
        if suppressed:
            fields = {**fields, "suppressed": suppressed}
        self._logger.warning(message, extra={"fields": fields})
