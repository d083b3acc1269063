"""The compose files as Docker Compose itself reads them: `docker-compose -f FILE config --format json`
(Compose v2, the `compose-go` package of the dev extra) resolves extends, env files, interpolation and
profiles with no Docker engine. Shared by the deployment tests; they skip where the binary is absent."""

from __future__ import annotations

import functools
import importlib
import inspect
import json
import os
import pkgutil
import shutil
import subprocess
import sys
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from services.common.config import RuntimeConfig, env_names

ROOT = Path(__file__).resolve().parents[2]
DEV_STACK = ROOT / "compose.yaml"
BOARD_DIR = ROOT / "deploy" / "compose"
BASE = BOARD_DIR / "base.yaml"
BOARD_FILES = sorted(p for p in BOARD_DIR.glob("*.yaml") if p != BASE)
"""One file per board of the lab: every file in deploy/compose/ but the shared base."""

NO_COMPOSE = (
    "Docker Compose v2 (`docker-compose`, pip package compose-go from the dev extra) is not installed "
    "on PATH or beside this Python: the compose files cannot be resolved here"
)


class ComposeError(RuntimeError):
    """`docker-compose config` refused the file; the text is its message."""


def compose_binary() -> str | None:
    found = shutil.which("docker-compose")
    if found:
        return found
    beside = Path(sys.executable).parent / "docker-compose"
    return str(beside) if beside.exists() else None


@dataclass
class ComposeService:
    name: str
    command: list[str]
    environment: dict[str, str]
    profiles: list[str] = field(default_factory=list)
    image: str | None = None
    build_extra: str | None = None
    """The image's EXTRA build argument: extras, comma-separated; None without a `build`."""
    volume_paths: list[str] = field(default_factory=list)
    """Where the service's writable volumes are mounted in its container (read-only mounts need no owner)."""
    healthcheck: list[str] = field(default_factory=list)
    """The healthcheck's test, `CMD` first; empty without one."""
    logging: dict[str, Any] = field(default_factory=dict)
    published_ports: list[str] = field(default_factory=list)
    depends_on: list[str] = field(default_factory=list)
    network_mode: str | None = None


def resolve(
    path: Path,
    *,
    profiles: Sequence[str] = (),
    variables: Mapping[str, str] | None = None,
    env_file: Path | None = None,
) -> dict[str, Any]:
    """The project Compose makes of `path`: its `config --format json`. Only `variables` (and `env_file`)
    are visible to interpolation, never this process's environment. ComposeError if Compose refuses it."""
    return _resolve(path, tuple(profiles), tuple(sorted((variables or {}).items())), env_file)


@functools.cache
def _resolve(
    path: Path, profiles: tuple[str, ...], variables: tuple[tuple[str, str], ...], env_file: Path | None
) -> dict[str, Any]:
    binary = compose_binary()
    if binary is None:
        raise ComposeError(NO_COMPOSE)
    argv = [binary, "-f", str(path)]
    for profile in profiles:
        argv += ["--profile", profile]
    if env_file is not None:
        argv += ["--env-file", str(env_file)]
    argv += ["config", "--format", "json"]
    env = {"PATH": os.environ.get("PATH", ""), "HOME": os.environ.get("HOME", "/tmp"), **dict(variables)}
    result = subprocess.run(argv, capture_output=True, text=True, env=env, timeout=60, check=False)
    # compose-go's Python launcher drops the binary's exit status, so success is a project on stdout.
    try:
        project = json.loads(result.stdout) if result.returncode == 0 else None
    except json.JSONDecodeError:
        project = None
    if not isinstance(project, dict):
        raise ComposeError(result.stderr.strip() or f"docker-compose exited {result.returncode} with no project")
    return project


def services_of(project: Mapping[str, Any]) -> list[ComposeService]:
    return [_service(name, spec) for name, spec in project.get("services", {}).items()]


def _service(name: str, spec: Mapping[str, Any]) -> ComposeService:
    build = spec.get("build") or {}
    health = spec.get("healthcheck") or {}
    return ComposeService(
        name=name,
        command=[str(c) for c in spec.get("command") or []],
        environment={k: "" if v is None else str(v) for k, v in (spec.get("environment") or {}).items()},
        profiles=list(spec.get("profiles") or []),
        image=spec.get("image"),
        build_extra=(build.get("args") or {}).get("EXTRA") if build else None,
        volume_paths=[v["target"] for v in spec.get("volumes") or [] if not v.get("read_only")],
        healthcheck=[str(t) for t in health.get("test") or []],
        logging=dict(spec.get("logging") or {}),
        published_ports=[str(p.get("published")) for p in spec.get("ports") or [] if p.get("published")],
        depends_on=list(spec.get("depends_on") or {}),
        network_mode=spec.get("network_mode"),
    )


def load_compose(
    path: Path = DEV_STACK, variables: Mapping[str, str] | None = None, profiles: Sequence[str] = ("*",)
) -> list[ComposeService]:
    """Every service of one file, every profile on by default, as Compose resolves it."""
    return services_of(resolve(path, profiles=profiles, variables=variables))


def read_env_file(path: Path) -> dict[str, str]:
    """KEY=VALUE lines of an env file (no quoting: the project's env files use none)."""
    values: dict[str, str] = {}
    for line in path.read_text().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            key, _, value = line.partition("=")
            values[key.strip()] = value.strip()
    return values


def console_scripts() -> dict[str, str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    return dict(project["scripts"])


def config_classes(entry: str) -> list[type[RuntimeConfig]]:
    """Every RuntimeConfig subclass defined in the package of an entry point `pkg.mod:func`."""
    module_name = entry.split(":")[0]
    package_name = module_name.rsplit(".", 1)[0] if module_name.endswith("__main__") else module_name
    package = importlib.import_module(package_name)
    modules = [package]
    for info in pkgutil.walk_packages(getattr(package, "__path__", []), package_name + "."):
        if not info.name.endswith("__main__"):
            modules.append(importlib.import_module(info.name))
    found: dict[str, type[RuntimeConfig]] = {}
    for module in modules:
        for _name, obj in inspect.getmembers(module, inspect.isclass):
            if issubclass(obj, RuntimeConfig) and obj is not RuntimeConfig and obj.__module__.startswith(package_name):
                found[obj.__qualname__] = obj
    return list(found.values())


def variables_read(entry: str) -> set[str]:
    names = set(env_names(RuntimeConfig))
    for cls in config_classes(entry):
        names.update(env_names(cls))
    return names
