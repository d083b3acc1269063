"""Every package's `__init__` docstring in services/ and sim/ maps its modules: it names every one of them,
in backticks, so the map stays true when a module is added, moved or split (issue 34: `services/apf`'s map
once omitted 7 of its 22 modules). Read from the source with `ast`; nothing is imported."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MAPPED = sorted(
    str(p.parent.relative_to(ROOT)) for top in ("services", "sim") for p in (ROOT / top).rglob("__init__.py")
)
"""Every package of services/ and sim/: each docstring is a map of its modules."""


def children(package: Path) -> list[str]:
    """The package's own modules and subpackages, `__init__` and `__main__` aside."""
    modules = [p.stem for p in package.glob("*.py") if p.stem not in ("__init__", "__main__")]
    packages = [p.parent.name for p in package.glob("*/__init__.py")]
    return sorted(modules + packages)


def unnamed(package: Path) -> list[str]:
    docstring = ast.get_docstring(ast.parse((package / "__init__.py").read_text())) or ""
    return [name for name in children(package) if f"`{name}`" not in docstring]


def test_unnamed_finds_a_module_the_map_leaves_out(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "__init__.py").write_text("")
    (tmp_path / "__init__.py").write_text('"""`a` and `sub`."""\n')
    for name in ("a", "b", "__main__"):
        (tmp_path / f"{name}.py").write_text("")
    assert unnamed(tmp_path) == ["b"]


@pytest.mark.parametrize("package", MAPPED)
def test_the_package_docstring_names_every_module(package: str) -> None:
    assert unnamed(ROOT / package) == []
