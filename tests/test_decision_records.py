"""docs/decisions: every record has a status line, and the index lists each record with that status."""

from __future__ import annotations

import re
from pathlib import Path

DECISIONS = Path(__file__).resolve().parents[1] / "docs" / "decisions"
STATUS = re.compile(r"Status: (accepted(?:; amended by \d{4})?|superseded by \d{4})\b")
"""A record's third line: in force, in force as a later record amended it, or replaced by a later one."""
INDEX_ROW = re.compile(r"\| \[(\d{4})\]\((\d{4}-[a-z0-9-]+\.md)\) \| [^|]+ \| ([^|]+?) \|")


def records() -> list[Path]:
    return sorted(path for path in DECISIONS.glob("[0-9][0-9][0-9][0-9]-*.md"))


def status_of(record: Path) -> str:
    lines = record.read_text().splitlines()
    found = STATUS.match(lines[2]) if len(lines) > 2 else None
    assert found, f"{record.name}: expected its third line to be `Status: ...`, got {lines[2:3]}"
    return found.group(1)


def test_every_record_states_its_status_on_its_third_line() -> None:
    assert len(records()) >= 13
    for record in records():
        status_of(record)


def test_the_index_lists_every_record_once_with_its_status() -> None:
    rows = INDEX_ROW.findall((DECISIONS / "README.md").read_text())
    listed = {file: (number, status) for number, file, status in rows}
    assert len(listed) == len(rows), "a record is listed twice"
    assert listed == {record.name: (record.name[:4], status_of(record)) for record in records()}
