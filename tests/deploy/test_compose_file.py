"""compose.yaml cannot be run here (no Docker engine); prove it against the project instead."""

from __future__ import annotations

import tomllib

import pytest

from tests.conftest import pyrealsense2_or_skip
from tests.deploy.compose import ROOT, ComposeService, console_scripts, load_compose, variables_read

SERVICES = {s.name: s for s in load_compose()}
PROJECT = [s for s in SERVICES.values() if s.image is None]


def test_router_and_the_four_services_are_there() -> None:
    assert SERVICES["router"].image and SERVICES["router"].image.startswith("eclipse/zenoh")
    commands = {s.command[0] for s in PROJECT if not s.profiles}
    assert {"marvin-vision", "marvin-apf", "marvin-tracker-bridge", "marvin-tello-gateway"} <= commands


@pytest.mark.parametrize("service", PROJECT, ids=[s.name for s in PROJECT])
def test_command_is_a_real_entry_point(service: ComposeService) -> None:
    scripts = console_scripts()
    assert service.command, f"{service.name} has no command"
    assert service.command[0] in scripts, f"{service.command[0]} is not a console script of this project"


@pytest.mark.parametrize("service", PROJECT, ids=[s.name for s in PROJECT])
def test_every_variable_set_is_one_the_service_reads(service: ComposeService) -> None:
    if "realsense" in (service.build_extra or "").split(","):
        pyrealsense2_or_skip()  # reading the package's settings imports its RealSense source
    entry = console_scripts()[service.command[0]]
    read = variables_read(entry)
    unread = {name for name in service.environment if name.startswith("MARVIN_")} - read
    assert not unread, f"{service.name} sets {sorted(unread)}, which {service.command[0]} never reads"


@pytest.mark.parametrize("service", [s for s in PROJECT if not s.profiles], ids=lambda s: s.name)
def test_services_use_the_router_without_scouting(service: ComposeService) -> None:
    env = service.environment
    assert env.get("MARVIN_ZENOH_MODE") == "client"
    assert env.get("MARVIN_ZENOH_MULTICAST_SCOUTING") == "false"
    assert env.get("MARVIN_ZENOH_CONNECT", "").startswith("tcp/")


@pytest.mark.parametrize("service", [s for s in PROJECT if s.build_extra], ids=lambda s: s.name)
def test_images_install_only_their_extra(service: ComposeService) -> None:
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    assert service.build_extra is not None
    wanted = service.build_extra.split(",")
    assert set(wanted) <= set(extras)
    if set(wanted) & {"apf", "tracker", "gateway"}:
        packages = [d for extra in wanted for d in extras[extra]]
        heavy = [d for d in packages if d.split(">")[0].split("=")[0] in ("openvino", "torch")]
        assert not heavy and not any("opencv" in d for d in packages)


def test_the_vision_image_can_open_the_camera_its_default_source_names() -> None:
    vision = next(s for s in PROJECT if s.name == "vision")
    assert vision.environment["MARVIN_SOURCE"] == "realsense"
    assert vision.build_extra is not None and "realsense" in vision.build_extra.split(",")


def test_the_image_makes_every_volume_path_and_gives_it_to_its_user_before_switching_to_it() -> None:
    lines = (ROOT / "Dockerfile").read_text().splitlines()
    user_at = next(i for i, line in enumerate(lines) if line.startswith("USER "))
    user = lines[user_at].split()[1]
    made = " ".join(line for line in lines[:user_at] if "mkdir -p" in line and f"chown -R {user}:{user}" in line)
    for service in PROJECT:
        for path in service.volume_paths:
            assert path in made.split(), f"{service.name}: {path} would be a root-owned volume"
