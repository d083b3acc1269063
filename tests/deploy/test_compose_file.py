"""compose.yaml cannot be run here (no Docker engine); prove it against the project instead."""

from __future__ import annotations

import tomllib

import pytest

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
    assert service.build_extra in extras
    if service.build_extra in ("apf", "tracker", "gateway"):
        heavy = [d for d in extras[service.build_extra] if d.split(">")[0].split("=")[0] in ("openvino", "torch")]
        assert not heavy and not any("opencv" in d for d in extras[service.build_extra])
