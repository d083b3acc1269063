"""The layers import downwards only: schemas <- services <- sim; nothing shipped or benchmarked imports tests.
Inside sim, the campaign sits on top: nothing else in sim imports it. No modules import each other in a circle.

Read from the source with `ast`, so an import inside a function (or under TYPE_CHECKING) counts as much as
one at the top.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("schemas", "services", "sim")
"""The importable packages whose modules must not import each other in a circle."""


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


def module_name(root: Path, path: Path) -> str:
    parts = path.relative_to(root).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def project_modules(root: Path, packages: tuple[str, ...] = PACKAGES) -> dict[str, Path]:
    return {module_name(root, path): path for package in packages for path in sorted((root / package).rglob("*.py"))}


def imported_modules(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """The project modules a file imports. `from X import a` imports the module X.a where there is one,
    and X otherwise (a name defined in X's own file)."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names if alias.name in modules)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
                base = ".".join(package[: len(package) - node.level + 1] + ([base] if base else []))
            submodules = {f"{base}.{alias.name}" for alias in node.names} & modules.keys()
            found |= submodules
            if base in modules and len(submodules) < len(node.names):
                found.add(base)
    return found - {name}


def import_graph(root: Path, packages: tuple[str, ...] = PACKAGES) -> dict[str, set[str]]:
    modules = project_modules(root, packages)
    return {name: imported_modules(name, path, modules) for name, path in modules.items()}


def reachable(graph: dict[str, set[str]], start: str) -> set[str]:
    """Every module `start` imports, directly or through others."""
    seen: set[str] = set()
    todo = list(graph[start])
    while todo:
        module = todo.pop()
        if module not in seen:
            seen.add(module)
            todo.extend(graph.get(module, ()))
    return seen


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Each group of modules that import one another, directly or through each other (more than one module)."""
    reach = {module: reachable(graph, module) for module in graph}
    groups = {frozenset({m} | {n for n in reach[m] if m in reach[n]}) for m in graph if m in reach[m]}
    return sorted(sorted(group) for group in groups)


def test_circles_are_found_through_imports_inside_functions_and_from_package_imports(tmp_path: Path) -> None:
    package = tmp_path / "pkg"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("from pkg.a import A\n")
    (package / "a.py").write_text("A = 1\n\ndef f():\n    from pkg.sub import b\n")
    (package / "sub" / "__init__.py").write_text("")
    (package / "sub" / "b.py").write_text("from pkg import c\n")
    (package / "c.py").write_text("from typing import TYPE_CHECKING\n\nif TYPE_CHECKING:\n    from pkg.a import A\n")
    (package / "d.py").write_text("from pkg import a\n")
    graph = import_graph(tmp_path, ("pkg",))
    assert graph["pkg.sub.b"] == {"pkg.c"} and graph["pkg.d"] == {"pkg.a"}
    assert circles(graph) == [["pkg.a", "pkg.c", "pkg.sub.b"]]
    (package / "c.py").write_text("C = 1\n")
    assert circles(import_graph(tmp_path, ("pkg",))) == []


def test_no_modules_import_each_other_in_a_circle() -> None:
    assert circles(import_graph(ROOT)) == []


def test_nothing_in_sim_outside_the_campaign_imports_the_campaign() -> None:
    graph = import_graph(ROOT, ("sim",))
    outside = {name: imports for name, imports in graph.items() if not name.startswith("sim.campaign")}
    assert {
        name: sorted(m for m in imports if m.startswith("sim.campaign"))
        for name, imports in outside.items()
        if any(m.startswith("sim.campaign") for m in imports)
    } == {}
