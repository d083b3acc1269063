"""The layers import downwards only: schemas <- services <- sim; nothing shipped or benchmarked imports tests.

Read from the source with `ast`, so an import inside a function counts as much as one at the top.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def imported_packages(path: Path) -> set[str]:
    """The top-level package of every absolute import in a file (`from . import x` is its own package)."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module.split(".")[0])
    return found


def offenders(layer: str, forbidden: set[str]) -> list[str]:
    return sorted(
        f"{path.relative_to(ROOT)} imports {', '.join(sorted(hits))}"
        for path in (ROOT / layer).rglob("*.py")
        if (hits := imported_packages(path) & forbidden)
    )


def test_imported_packages_sees_imports_inside_functions(tmp_path: Path) -> None:
    source = tmp_path / "m.py"
    source.write_text("import os\nfrom . import x\n\ndef f():\n    from sim.world import World\n    import tests.a\n")
    assert imported_packages(source) == {"os", "sim", "tests"}


@pytest.mark.parametrize(
    ("layer", "forbidden"),
    [
        ("schemas", {"services", "sim", "tests", "tools", "bench"}),
        ("services", {"sim", "tests", "tools", "bench"}),
        ("sim", {"tests", "tools", "bench"}),
        ("tools", {"tests", "bench"}),
    ],
)
def test_a_layer_imports_nothing_above_it(layer: str, forbidden: set[str]) -> None:
    assert offenders(layer, forbidden) == []


BENCHMARKS = sorted((ROOT / "bench").glob("*.py"))


@pytest.mark.parametrize("path", BENCHMARKS, ids=[path.name for path in BENCHMARKS])
def test_a_benchmark_imports_no_test_helper(path: Path) -> None:
    assert "tests" not in imported_packages(path)
