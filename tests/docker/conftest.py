"""The container suite's engine, base image and images, made once per session (tests/docker/engine.py);
every test here skips with the reason when no engine can be had. Image sizes and the flown run's figures
are printed at the end of the session."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from tests.docker import engine as docker

FIGURES: dict[str, str] = {}
"""What the suite measured (image sizes, the run's lag), printed in the terminal summary."""


@pytest.fixture(scope="session")
def docker_engine(tmp_path_factory: pytest.TempPathFactory) -> Iterator[docker.Engine]:
    try:
        started = docker.start_engine(tmp_path_factory.mktemp("dockerd"))
    except docker.DockerUnavailableError as exc:
        pytest.skip(f"no Docker engine: {exc}")
    yield started
    started.stop()


@pytest.fixture(scope="session")
def compose(docker_engine: docker.Engine) -> str:
    try:
        return docker.compose_or_unavailable()
    except docker.DockerUnavailableError as exc:
        pytest.skip(str(exc))


@pytest.fixture(scope="session")
def images(docker_engine: docker.Engine) -> dict[str, str]:
    """Every bake target's image, built from the Dockerfile on the local Debian base, offline."""
    try:
        base = docker.make_base_image()
        docker.make_wheelhouse(docker.base_python(base))
    except docker.DockerUnavailableError as exc:
        pytest.skip(str(exc))
    built = docker.build_images(base)
    for target, name in built.items():
        FIGURES[f"image {target}"] = f"{docker.image_size_mb(name):.0f} MB"
    return built


def pytest_terminal_summary(terminalreporter: pytest.TerminalReporter) -> None:
    if FIGURES:
        terminalreporter.section("container suite figures")
        for name, value in FIGURES.items():
            terminalreporter.write_line(f"{name}: {value}")
