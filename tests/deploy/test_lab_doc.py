"""docs/lab.md shows only commands that exist: every `marvin ...` line it gives (in a shell block or inline)
parses with the real command's own parser, and every repository path it names is there."""

from __future__ import annotations

import argparse
import contextlib
import importlib
import io
import re
import shlex
from pathlib import Path

import pytest

from services.cli import REGISTER_FUNCTIONS, SUBCOMMANDS

ROOT = Path(__file__).resolve().parents[2]
LAB = ROOT / "docs" / "lab.md"
PLACEHOLDERS = {"service": "vision", "router": "10.0.0.10"}
"""What the doc's `<name>` placeholders in a command stand for, for parsing."""
REPOSITORY_DIRS = ("deploy", "services", "sim", "tests", "docs", "bench", "tools", "schemas")
MADE_BY_THE_LAB = {"deploy/boards.env"}
"""Paths the doc tells the lab to make (a copy of deploy/boards.env.example)."""


def shell_lines(text: str) -> list[str]:
    """Every line of a ```sh block, and every inline `marvin ...` span, that runs `marvin`."""
    lines = []
    for block in re.findall(r"```sh\n(.*?)```", text, flags=re.S):
        lines += [line.strip() for line in block.splitlines() if line.strip().startswith("marvin ")]
    lines += re.findall(r"`(marvin [^`]+)`", text)
    return lines


def tokens_of(line: str) -> list[str]:
    def placeholder(match: re.Match[str]) -> str:
        assert match[1] in PLACEHOLDERS, f"{line!r}: placeholder <{match[1]}> has no stand-in here"
        return PLACEHOLDERS[match[1]]

    words = shlex.split(re.sub(r"<(\w+)>", placeholder, line), comments=True)
    return [w for w in words[1:] if w not in ("...", "\u2026")]  # an elision stands for flags shown elsewhere


def parse(tokens: list[str]) -> argparse.Namespace | None:
    """As `marvin` parses them (services.cli.main), without running the command. A mention without flags
    (`marvin record`) needs only to name a command: it is asked for its `--help`."""
    if not any(t.startswith("-") for t in tokens):
        try:
            parse([*tokens, "--help"])
        except SystemExit as exc:
            assert exc.code == 0, f"`marvin {' '.join(tokens)} --help` exits {exc.code}"
            return None
    name = tokens[0]
    assert name in SUBCOMMANDS, f"marvin has no subcommand {name!r}"
    module = importlib.import_module(SUBCOMMANDS[name][0])
    sub = argparse.ArgumentParser(prog=f"marvin {name}")
    getattr(module, REGISTER_FUNCTIONS.get(name, "register"))(sub)
    errors = io.StringIO()
    try:
        with contextlib.redirect_stderr(errors), contextlib.redirect_stdout(io.StringIO()):
            parsed, extra = sub.parse_known_args(tokens[1:])
    except SystemExit as exc:
        if exc.code == 0 and "--help" in tokens:
            raise
        raise AssertionError(errors.getvalue().strip()) from None
    assert not extra or getattr(parsed, "runtime_flags", False), f"unrecognized arguments {extra}"
    assert getattr(parsed, "func", None) is not None, "names no action"
    return parsed


LINES = shell_lines(LAB.read_text())


def test_the_doc_shows_the_commands_a_first_flight_needs() -> None:
    shown = {" ".join(tokens_of(line)[:2]) for line in LINES}
    for needed in ("mission start", "mission estop", "mission release", "vision calibrate", "health vision"):
        assert needed in shown, f"docs/lab.md shows no `marvin {needed}`"


@pytest.mark.parametrize("line", LINES)
def test_every_marvin_command_in_the_doc_parses(line: str) -> None:
    parse(tokens_of(line))


def test_a_command_that_does_not_exist_is_caught() -> None:
    with pytest.raises(AssertionError):
        parse(tokens_of("marvin vision calibrate pairs.csv --no-such-flag 1"))
    with pytest.raises(AssertionError):
        parse(tokens_of("marvin mission fly"))


def test_every_repository_path_the_doc_names_exists() -> None:
    named = re.findall(rf"`((?:{'|'.join(REPOSITORY_DIRS)})/[^`\s]*)`", LAB.read_text())
    named += re.findall(rf"\s((?:{'|'.join(REPOSITORY_DIRS)})/[\w./-]+\.\w+)", LAB.read_text())
    missing = []
    for path in {p.rstrip(".,:;)") for p in named} - MADE_BY_THE_LAB:
        pattern = re.sub(r"<\w+>", "*", path).split(":")[0]
        if not list(ROOT.glob(pattern)):
            missing.append(path)
    assert missing == []
