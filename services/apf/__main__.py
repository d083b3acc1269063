"""`marvin-apf` / `python -m services.apf`."""

from __future__ import annotations

from services.apf.config import ApfConfig
from services.apf.service import NAME, body
from services.common.service import run_service


def main(argv: list[str] | None = None) -> int:
    return run_service(NAME, ApfConfig, body, argv)


if __name__ == "__main__":
    raise SystemExit(main())
