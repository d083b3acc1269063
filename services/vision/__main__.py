"""`marvin-vision` / `python -m services.vision`."""

from __future__ import annotations

from services.common.service import run_service
from services.vision.config import VisionConfig
from services.vision.service import SERVICE_NAME, body


def main(argv: list[str] | None = None) -> int:
    return run_service(SERVICE_NAME, VisionConfig, body, argv)


if __name__ == "__main__":
    raise SystemExit(main())
