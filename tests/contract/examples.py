"""The golden byte files: the msgpack encoding of each of schemas.examples.EXAMPLES.

`python -m tests.contract.examples --write` regenerates tests/contract/golden/ after an intended
wire change (and the major/minor bump that goes with it).
"""

from __future__ import annotations

import sys
from pathlib import Path

from schemas import Message
from schemas.examples import EXAMPLES

GOLDEN_DIR = Path(__file__).parent / "golden"


def golden_path(schema: type[Message]) -> Path:
    return GOLDEN_DIR / f"{schema.__name__}.msgpack"


def write_golden() -> None:
    from schemas import encode

    GOLDEN_DIR.mkdir(exist_ok=True)
    for schema, example in EXAMPLES.items():
        golden_path(schema).write_bytes(encode(example))


if __name__ == "__main__":
    if "--write" in sys.argv:
        write_golden()
        print(f"wrote {len(EXAMPLES)} golden files to {GOLDEN_DIR}")
