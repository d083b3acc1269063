"""`python -m schemas export [DIR]`: write every schema's JSON Schema (the committed copy is tested)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import msgspec

from schemas.registry import TOPICS

DEFAULT_DIR = Path(__file__).parent / "json"


def export_schemas() -> dict[str, str]:
    """file name -> JSON text, one file per registered schema."""
    files: dict[str, str] = {}
    for topic in TOPICS:
        schema = msgspec.json.schema(topic.schema)
        schema["x-marvin-key"] = "marvin/<lab>/" + "/".join(topic.pattern)
        files[f"{topic.schema.__name__}.json"] = json.dumps(schema, indent=2, sort_keys=True) + "\n"
    return files


def _export(args: argparse.Namespace) -> int:
    out = Path(args.dir)
    out.mkdir(parents=True, exist_ok=True)
    for name, text in export_schemas().items():
        (out / name).write_text(text)
    print(f"wrote {len(TOPICS)} schemas to {out}")
    return 0


def register(parser: argparse.ArgumentParser) -> None:
    commands = parser.add_subparsers(dest="action", metavar="ACTION")
    export = commands.add_parser("export", help="write JSON Schema files")
    export.add_argument("dir", nargs="?", default=str(DEFAULT_DIR))
    export.set_defaults(func=_export)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m schemas")
    register(parser)
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    if not hasattr(args, "func"):
        parser.print_help()
        return 2
    return int(args.func(args))


if __name__ == "__main__":
    raise SystemExit(main())
