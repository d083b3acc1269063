"""`marvin-tracker-bridge` / `python -m services.tracker_bridge`."""

from __future__ import annotations

from services.common.service import run_service
from services.tracker_bridge.config import TrackerConfig
from services.tracker_bridge.service import NAME, body


def main(argv: list[str] | None = None) -> int:
    return run_service(NAME, TrackerConfig, body, argv)


if __name__ == "__main__":
    raise SystemExit(main())
