"""The compose files cannot be run here (no Docker engine): Docker Compose itself resolves each one
(`docker-compose config`), and what it makes is held against the project."""

from __future__ import annotations

import json
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import zenoh

from services.cli import SUBCOMMANDS
from services.tello_gateway.config import GatewayConfig
from sim.camera.geometry import recommended_pose
from tests.conftest import pyrealsense2_or_skip
from tests.deploy.compose import (
    BASE,
    BOARD_DIR,
    BOARD_FILES,
    DEV_STACK,
    NO_COMPOSE,
    ROOT,
    ComposeError,
    ComposeService,
    compose_binary,
    console_scripts,
    read_env_file,
    resolve,
    services_of,
    variables_read,
)
from tests.deploy.test_wheels import bake_images

if compose_binary() is None:
    pytest.skip(NO_COMPOSE, allow_module_level=True)

# Test values for the board files' variables; none is the simulator's.
BOARD_VARIABLES = {
    "ROUTER_ENDPOINT": "tls/10.9.8.7:7447,tls/10.9.8.8:7447",
    "FIRST_ROUTER_ENDPOINT": "tls/10.9.8.7:7447",
    "CAMERA_EXTRINSICS": "[[1,0,0,0.5],[0,1,0,0],[0,0,1,0.25],[0,0,0,1]]",
    "MOTIVE_ADDRESS": "10.9.8.2",
    "TELLO_DRONES": "d1=10.9.8.11,d2=10.9.8.12",
    "GATEWAY_INSTANCE": "gw-a",
}
REQUIRED = {
    "router": set(),
    "second-router": {"FIRST_ROUTER_ENDPOINT"},
    "vision": {"ROUTER_ENDPOINT", "CAMERA_EXTRINSICS"},
    "tracker": {"ROUTER_ENDPOINT", "MOTIVE_ADDRESS"},
    "apf": {"ROUTER_ENDPOINT"},
    "gateway": {"ROUTER_ENDPOINT", "TELLO_DRONES", "GATEWAY_INSTANCE"},
}
"""Per board file: the variables it must refuse to run without."""
IMAGE_NAMES = bake_images()
"""docker-bake.hcl's targets -> their EXTRA: each compose service runs the image `marvin-z-<service>` that
the bake target of the same name builds, with the same extras."""
EXAMPLE = ROOT / "deploy" / "boards.env.example"
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]


@dataclass(frozen=True)
class Stack:
    name: str
    path: Path
    profiles: tuple[str, ...] = ()
    variables: dict[str, str] = field(default_factory=dict)

    @property
    def board(self) -> bool:
        return self.path.parent == BOARD_DIR

    def services(self) -> list[ComposeService]:
        return services_of(resolve(self.path, profiles=self.profiles, variables=self.variables))


STACKS = [
    Stack("dev", DEV_STACK),
    Stack("dev-sim", DEV_STACK, ("sim",)),
    *[Stack(path.stem, path, variables=BOARD_VARIABLES) for path in BOARD_FILES],
]
BOARDS = [s for s in STACKS if s.board]


def _resolved(stack: Stack) -> list[ComposeService]:
    try:
        return stack.services()
    except ComposeError:
        return []  # test_every_file_and_profile_resolves says why


def _project(stack: Stack) -> list[ComposeService]:
    return [s for s in _resolved(stack) if not (s.image or "").startswith("eclipse/zenoh")]


PROJECT = [(stack, service) for stack in STACKS for service in _project(stack)]
PROJECT_IDS = [f"{stack.name}:{service.name}" for stack, service in PROJECT]
ALL = [(stack, service) for stack in STACKS for service in _resolved(stack)]
ALL_IDS = [f"{stack.name}:{service.name}" for stack, service in ALL]


def _dev(name: str, profiles: tuple[str, ...] = ("sim",)) -> ComposeService:
    return next(s for s in Stack("dev", DEV_STACK, profiles).services() if s.name == name)


def _board(stem: str, **variables: str) -> ComposeService:
    (service,) = _project(Stack(stem, BOARD_DIR / f"{stem}.yaml", variables=variables))
    return service


@pytest.mark.parametrize("stack", STACKS, ids=[s.name for s in STACKS])
def test_every_file_and_profile_resolves(stack: Stack) -> None:
    services = stack.services()  # raises ComposeError with Compose's own message
    assert services, f"{stack.path.name} {stack.profiles} has no service"


def test_every_board_file_is_a_known_board_with_one_service() -> None:
    assert {p.stem for p in BOARD_FILES} == set(REQUIRED)
    for stack in BOARDS:
        names = [s.name for s in stack.services()]
        assert len(names) == 1, f"{stack.path.name} runs {names}: one board, one service"


def test_router_and_the_four_services_are_there() -> None:
    four = {"marvin-vision", "marvin-apf", "marvin-tracker-bridge", "marvin-tello-gateway"}
    dev = {s.name: s for s in Stack("dev", DEV_STACK).services()}
    assert dev["router"].image and dev["router"].image.startswith("eclipse/zenoh")
    assert four <= {s.command[0] for s in dev.values() if s.command}
    assert sorted(s.command[0] for stack in BOARDS for s in _project(stack)) == sorted(four)
    routers = [s.name for stack in BOARDS for s in stack.services() if s not in _project(stack)]
    assert sorted(routers) == ["router", "second-router"]


ROUTER_BOARDS = ("router", "second-router")


@pytest.mark.parametrize("stack", [s for s in BOARDS if s.path.stem not in ROUTER_BOARDS], ids=lambda s: s.name)
def test_a_board_starts_no_router_of_its_own(stack: Stack) -> None:
    (service,) = stack.services()
    assert not service.depends_on, f"{service.name} depends on {service.depends_on}, which is another board"
    assert service.environment["MARVIN_ZENOH_CONNECT"] == BOARD_VARIABLES["ROUTER_ENDPOINT"]


@pytest.mark.parametrize(
    ("stem", "variable"),
    [(stem, v) for stem, required in REQUIRED.items() for v in sorted(required)],
    ids=lambda x: x,
)
def test_a_board_file_without_a_required_variable_fails(stem: str, variable: str) -> None:
    variables = {k: v for k, v in BOARD_VARIABLES.items() if k != variable}
    with pytest.raises(ComposeError, match=f"required variable {variable} is missing a value"):
        resolve(BOARD_DIR / f"{stem}.yaml", variables=variables)


def test_board_variables_reach_the_settings_they_name() -> None:
    assert (
        _board("vision", **BOARD_VARIABLES).environment["MARVIN_EXTRINSICS_MATRIX"]
        == (BOARD_VARIABLES["CAMERA_EXTRINSICS"])
    )
    assert (
        _board("tracker", **BOARD_VARIABLES).environment["MARVIN_SERVER_ADDRESS"] == BOARD_VARIABLES["MOTIVE_ADDRESS"]
    )
    assert _board("gateway", **BOARD_VARIABLES).environment["MARVIN_DRONES"] == BOARD_VARIABLES["TELLO_DRONES"]
    for stack in BOARDS:
        for service in stack.services():
            loopback = {k: v for k, v in service.environment.items() if "127.0.0." in v}
            assert not loopback, f"{stack.name}: {loopback} is the simulator's, not the lab's"
            assert service.environment.get("MARVIN_CLOCK", "wall") == "wall"


def test_the_dev_stack_runs_on_the_simulators_values() -> None:
    gateway, tracker, vision, lab = (_dev(n) for n in ("tello-gateway", "tracker-bridge", "vision", "sim-lab"))
    args = dict(zip(lab.command, lab.command[1:], strict=False))
    first_drone = gateway.environment["MARVIN_DRONES"].split(",")[0].split("=")[1]
    assert first_drone == args["--drone-base"]
    assert tracker.environment["MARVIN_SERVER_ADDRESS"] == args["--natnet-address"]
    assert vision.environment["MARVIN_SOURCE"] == "synthetic"
    matrix = np.array(json.loads(vision.environment["MARVIN_EXTRINSICS_MATRIX"]))
    np.testing.assert_allclose(matrix, recommended_pose().camera_to_apf_matrix(), atol=1e-5)
    for service in (gateway, tracker, vision, _dev("apf")):
        assert service.environment["MARVIN_CLOCK"] == "bus", f"{service.name} is not on the simulated clock"


@pytest.mark.parametrize(("stack", "service"), PROJECT, ids=PROJECT_IDS)
def test_command_is_a_real_entry_point(stack: Stack, service: ComposeService) -> None:
    scripts = console_scripts()
    assert service.command, f"{service.name} has no command"
    assert service.command[0] in scripts, f"{service.command[0]} is not a console script of this project"


@pytest.mark.parametrize(("stack", "service"), PROJECT, ids=PROJECT_IDS)
def test_every_variable_set_is_one_the_service_reads(stack: Stack, service: ComposeService) -> None:
    if service.name == "vision" or "realsense" in (service.build_extra or "").split(","):
        pyrealsense2_or_skip()  # reading the package's settings imports its RealSense source
    entry = console_scripts()[service.command[0]]
    read = variables_read(entry)
    unread = {name for name in service.environment if name.startswith("MARVIN_")} - read
    assert not unread, f"{service.name} sets {sorted(unread)}, which {service.command[0]} never reads"


@pytest.mark.parametrize(("stack", "service"), PROJECT, ids=PROJECT_IDS)
def test_services_use_the_router_without_scouting(stack: Stack, service: ComposeService) -> None:
    env = service.environment
    assert env.get("MARVIN_ZENOH_MODE") == "client"
    assert env.get("MARVIN_ZENOH_MULTICAST_SCOUTING") == "false"
    # The development stack dials its router in plain TCP on one host; a lab's boards over TLS.
    assert env.get("MARVIN_ZENOH_CONNECT", "").startswith("tls/" if stack.board else "tcp/")


@pytest.mark.parametrize("service", [s for s in _project(STACKS[1]) if s.build_extra], ids=lambda s: s.name)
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
    board = _board("vision", **BOARD_VARIABLES)
    assert board.environment["MARVIN_SOURCE"] == "realsense"
    built = _dev("vision")  # the dev stack builds the image the board runs
    assert built.image == board.image
    assert built.build_extra is not None and "realsense" in built.build_extra.split(",")


def test_images_are_named_and_tagged_with_the_project_version() -> None:
    for stack in BOARDS:
        for service in _project(stack):
            assert service.image == f"ghcr.io/orion-lab/marvin-z-{service.name}:{VERSION}"
            assert service.name in IMAGE_NAMES, f"no bake target builds {service.name}'s image"
            assert not service.build_extra, f"{stack.name} builds {service.name}: a board pulls its image"
    tagged = _board("apf", **BOARD_VARIABLES, MARVIN_VERSION="7.8.9")
    assert tagged.image == "ghcr.io/orion-lab/marvin-z-apf:7.8.9"
    for service in _project(STACKS[1]):
        if service.name in IMAGE_NAMES:
            assert service.image == f"ghcr.io/orion-lab/marvin-z-{service.name}:{VERSION}"
            assert service.build_extra == IMAGE_NAMES[service.name], f"{service.name}: dev build's extras differ"


@pytest.mark.parametrize(
    ("stack", "service"),
    [(st, s) for st, s in PROJECT if s.command[0] != "marvin"],
    ids=[i for i, (_st, s) in zip(PROJECT_IDS, PROJECT, strict=True) if s.command[0] != "marvin"],
)
def test_every_service_asks_itself_for_its_health(stack: Stack, service: ComposeService) -> None:
    test = service.healthcheck
    assert test[:3] == ["CMD", "marvin", "health"], f"{service.name}: healthcheck {test}"
    assert "health" in SUBCOMMANDS
    # The liveliness key names the service as its entry point does: marvin-tracker-bridge -> tracker_bridge.
    assert test[3].replace("-", "_") == service.command[0].removeprefix("marvin-").replace("-", "_")
    # `marvin health` takes its instance from MARVIN_INSTANCE, the service's own, unless told one.
    assert "--instance" in test or service.environment.get("MARVIN_INSTANCE")


@pytest.mark.parametrize(("stack", "service"), ALL, ids=ALL_IDS)
def test_every_service_limits_its_logs(stack: Stack, service: ComposeService) -> None:
    assert service.logging.get("driver") == "json-file", f"{service.name}: {service.logging}"
    options = service.logging.get("options") or {}
    assert options.get("max-size") and options.get("max-file"), f"{service.name}: logs grow without bound"


@pytest.mark.parametrize("stack", STACKS, ids=[s.name for s in STACKS])
def test_only_the_router_publishes_a_port_and_only_zenohs(stack: Stack) -> None:
    published = {s.name: s.published_ports for s in stack.services() if s.published_ports}
    routers = ({name: ["7447"]} for name in ROUTER_BOARDS)
    assert published in ({}, *routers), f"{stack.name} publishes {published}"


def test_the_example_lists_every_variable_the_board_files_read() -> None:
    example = read_env_file(EXAMPLE)
    text = "\n".join(p.read_text() for p in [*BOARD_FILES, BASE])
    used = set(re.findall(r"\$\{([A-Za-z_][A-Za-z0-9_]*)", text))
    assert used - set(example) == set(), "variables the boards read that boards.env.example does not list"
    assert set(example) - used == set(), "variables in boards.env.example that no board file reads"
    for name in set().union(*REQUIRED.values()):
        assert example[name] == "", f"boards.env.example gives {name} a value: a copy would run with it unedited"
    lines = EXAMPLE.read_text().splitlines()
    for name in example:
        at = next(i for i, line in enumerate(lines) if line.startswith(f"{name}="))
        assert at > 0 and lines[at - 1].startswith("#"), f"{name} has no comment above it"


@pytest.mark.parametrize("stem", sorted(s for s, required in REQUIRED.items() if required))
def test_the_example_unedited_is_refused_where_a_value_is_required(stem: str) -> None:
    with pytest.raises(ComposeError, match=r"required variable \w+ is missing a value"):
        resolve(BOARD_DIR / f"{stem}.yaml", env_file=EXAMPLE)


def test_the_image_makes_every_volume_path_and_gives_it_to_its_user_before_switching_to_it() -> None:
    lines = (ROOT / "Dockerfile").read_text().splitlines()
    user_at = next(i for i, line in enumerate(lines) if line.startswith("USER "))
    user = lines[user_at].split()[1]
    made = " ".join(line for line in lines[:user_at] if "mkdir -p" in line and f"chown -R {user}:{user}" in line)
    for _stack, service in PROJECT:
        for path in service.volume_paths:
            assert path in made.split(), f"{service.name}: {path} would be a root-owned volume"


BOARD_ROLES = {"vision": "vision", "tracker": "tracker", "apf": "apf", "gateway": "gateway"}
"""Board file -> the role whose certificate and Zenoh client file it uses."""


def test_every_lab_board_is_on_the_secure_profile_by_default() -> None:
    """The router board serves deploy/zenoh/router.json5 (mutual TLS, access control) with the certificates
    mounted where that file names them; every other board passes its role's client file through
    `zenoh.config` with no reason to ignore it. The development stack stays plain."""
    (router,) = Stack("router", BOARD_DIR / "router.yaml").services()
    assert router.command == ["-c", "/etc/marvin/zenoh/router.json5"]
    shipped = (ROOT / "deploy" / "zenoh" / "router.json5").read_text()
    assert "/etc/marvin/certs/router.pem" in shipped and "enable_mtls" in shipped
    for stem, role in BOARD_ROLES.items():
        board = _board(stem, **BOARD_VARIABLES)
        assert board.environment["MARVIN_ZENOH_CONFIG"] == f"/etc/marvin/zenoh/{role}.json5"
        assert board.environment["MARVIN_ZENOH_INSECURE_REASON"] == ""
        assert (ROOT / "deploy" / "zenoh" / f"{role}.json5").is_file()
    for service in _project(STACKS[1]):
        assert not service.environment.get("MARVIN_ZENOH_CONFIG"), f"dev {service.name} is not plain"


def test_opting_out_of_the_secure_profile_takes_a_reason_that_every_board_gets() -> None:
    reason = "closed lab network, no guests"
    (router,) = Stack("router", BOARD_DIR / "router.yaml", variables={"INSECURE_BUS_REASON": reason}).services()
    assert router.command == ["-c", "/etc/marvin/zenoh/plain-router.json5"]
    plain = zenoh.Config.from_file(str(ROOT / "deploy" / "zenoh" / "plain-router.json5"))
    assert json.loads(plain.get_json("listen/endpoints")) == ["tcp/0.0.0.0:7447"]
    for stem in BOARD_ROLES:
        plain_lab = {**BOARD_VARIABLES, "ROUTER_ENDPOINT": "tcp/10.9.8.7:7447", "INSECURE_BUS_REASON": reason}
        board = _board(stem, **plain_lab)
        assert board.environment["MARVIN_ZENOH_INSECURE_REASON"] == reason


def test_the_gateway_watches_the_guidance_instance_the_apf_board_runs() -> None:
    """The gateway answers to one guidance token (`guidance_service`/`guidance_instance`): the APF board's."""
    apf, gateway = _board("apf", **BOARD_VARIABLES), _board("gateway", **BOARD_VARIABLES)
    defaults = GatewayConfig()
    service = gateway.environment.get("MARVIN_GUIDANCE_SERVICE", defaults.guidance_service)
    instance = gateway.environment.get("MARVIN_GUIDANCE_INSTANCE", defaults.guidance_instance)
    assert (service, instance) == (apf.command[0].removeprefix("marvin-"), apf.environment["MARVIN_INSTANCE"])
