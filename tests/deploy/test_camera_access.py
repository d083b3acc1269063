"""The vision board reaches the RealSense camera without `privileged`, and keeps reaching it after the
camera re-enumerates: Docker Compose itself resolves the board file (no engine here), and the udev rule,
the image's service user and docs/lab.md are held against it and against each other."""

from __future__ import annotations

import re
from typing import Any

import pytest

from tests.deploy.compose import BOARD_DIR, BOARD_FILES, DEV_STACK, NO_COMPOSE, ROOT, compose_binary, resolve
from tests.deploy.test_compose_file import BOARD_VARIABLES

if compose_binary() is None:
    pytest.skip(NO_COMPOSE, allow_module_level=True)

UDEV_RULES = ROOT / "deploy" / "udev" / "99-marvin-realsense.rules"
D435I_USB_ID = ("8086", "0b3a")
USB_CHAR_MAJOR = 189
"""Linux's major number of USB device nodes (/dev/bus/usb/BUS/DEV), the ones libusb opens."""


def vision_board(**variables: str) -> dict[str, Any]:
    return resolve(BOARD_DIR / "vision.yaml", variables={**BOARD_VARIABLES, **variables})["services"]["vision"]


def rule_lines() -> list[str]:
    return [line for line in UDEV_RULES.read_text().splitlines() if line.strip() and not line.startswith("#")]


def test_the_vision_board_is_not_privileged_and_lists_no_device_nodes() -> None:
    board = vision_board()
    assert not board.get("privileged")
    assert not board.get("devices"), "devices: copies the nodes present at start, not the one after a reset"
    assert not board.get("cap_add")


def test_the_host_usb_directory_is_bind_mounted_and_its_nodes_allowed() -> None:
    board = vision_board()
    usb = [v for v in board.get("volumes", []) if v["target"] == "/dev/bus/usb"]
    assert [(v["type"], v["source"]) for v in usb] == [("bind", "/dev/bus/usb")]
    assert f"c {USB_CHAR_MAJOR}:* rmw" in board["device_cgroup_rules"]


def test_the_service_user_joins_the_group_the_host_gives_the_camera() -> None:
    assert vision_board()["group_add"] == ["46"]
    assert vision_board(CAMERA_GID="1007")["group_add"] == ["1007"]
    (rule,) = rule_lines()
    group = re.search(r'GROUP="(\w+)"', rule)
    assert group is not None
    useradd = next(line for line in (ROOT / "Dockerfile").read_text().splitlines() if "useradd" in line)
    assert f"--groups {group[1]}" in useradd and "--uid 1000" in useradd


def test_the_udev_rule_gives_the_d435i_to_its_group_alone() -> None:
    (rule,) = rule_lines()
    vendor, product = D435I_USB_ID
    assert f'ATTR{{idVendor}}=="{vendor}"' in rule and f'ATTR{{idProduct}}=="{product}"' in rule
    assert 'SUBSYSTEM=="usb"' in rule and 'ENV{DEVTYPE}=="usb_device"' in rule
    mode = re.search(r'MODE="(0?[0-7]{3})"', rule)
    assert mode is not None and mode[1][-1] == "0", "others may not open the camera"


def test_docs_lab_shows_the_rule_the_repository_ships() -> None:
    (rule,) = rule_lines()
    lab = (ROOT / "docs" / "lab.md").read_text()
    assert rule in lab and "deploy/udev/99-marvin-realsense.rules" in lab


@pytest.mark.parametrize("path", [DEV_STACK, *BOARD_FILES], ids=lambda p: p.stem)
def test_no_container_is_privileged(path: Any) -> None:
    project = resolve(path, profiles=("*",), variables=BOARD_VARIABLES)
    for name, service in project["services"].items():
        assert not service.get("privileged"), f"{path.name}: {name} is privileged"
