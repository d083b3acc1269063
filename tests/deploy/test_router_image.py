"""The router either stack runs: the official Zenoh image, or with MARVIN_ROUTER=marvin the project's own
image running `marvin router`, which takes zenohd's `-c FILE` on the same files, at the same Zenoh version."""

from __future__ import annotations

import os
import re
import threading
import uuid
from pathlib import Path

import pytest
import zenoh

from tests.deploy.compose import BOARD_DIR, DEV_STACK, NO_COMPOSE, ROOT, compose_binary, resolve
from tests.deploy.test_health_check import _free_port, _spawn, _stop, _wait_listening
from tests.deploy.test_wheels import CONSTRAINTS, bake_images

STACK_ROUTERS = {
    DEV_STACK: {},
    BOARD_DIR / "router.yaml": {},
    BOARD_DIR / "router.yaml#plain": {"INSECURE_BUS_REASON": "t"},
}
"""Each file that runs a router, with the variables it is read with."""


def _router(path: Path, variables: dict[str, str]) -> dict:
    return resolve(Path(str(path).split("#")[0]), variables=variables)["services"]["router"]


@pytest.mark.skipif(compose_binary() is None, reason=NO_COMPOSE)
@pytest.mark.parametrize("stack", list(STACK_ROUTERS), ids=lambda p: p.name)
def test_the_projects_router_runs_the_official_routers_command_on_the_same_files(stack: Path) -> None:
    official = _router(stack, STACK_ROUTERS[stack])
    own = _router(stack, {**STACK_ROUTERS[stack], "MARVIN_ROUTER": "marvin"})
    assert official["image"].startswith("eclipse/zenoh:") and not official.get("entrypoint")
    assert own["image"].startswith("ghcr.io/orion-lab/marvin-z-router:")
    assert own["entrypoint"] == ["marvin", "router"]
    assert own["command"] == official["command"] and own["command"][0] == "-c"
    assert own["volumes"] == official["volumes"] and own["ports"] == official["ports"]
    assert "router" in bake_images(), "no bake target builds the project's router image"


def test_the_projects_router_has_the_official_images_zenoh_version() -> None:
    tags = set(re.findall(r"image: eclipse/zenoh:(\S+)", (BOARD_DIR / "base.yaml").read_text()))
    pinned = re.search(r"^eclipse-zenoh==(\S+)$", CONSTRAINTS.read_text(), re.MULTILINE)
    assert pinned and tags == {pinned.group(1)}


@pytest.mark.slow
def test_marvin_router_serves_a_config_file_as_written(tmp_path: Path) -> None:
    """plain-router.json5, its port moved to a free one: a client of that port reaches another one."""
    port = _free_port()
    config = tmp_path / "router.json5"
    shipped = (ROOT / "deploy" / "zenoh" / "plain-router.json5").read_text()
    config.write_text(shipped.replace("tcp/0.0.0.0:7447", f"tcp/127.0.0.1:{port}"))
    env = {name: value for name, value in os.environ.items() if not name.startswith("MARVIN_")}
    router = _spawn(["-m", "services.cli", "router", "-c", str(config)], env, tmp_path / "router.log")
    try:
        _wait_listening(port, router)
        client = zenoh.Config()
        client.insert_json5("mode", '"client"')
        client.insert_json5("connect/endpoints", f'["tcp/127.0.0.1:{port}"]')
        client.insert_json5("scouting/multicast/enabled", "false")
        key = f"test/router/{uuid.uuid4().hex}"
        arrived = threading.Event()
        with zenoh.open(client) as publisher, zenoh.open(client) as subscriber:
            subscriber.declare_subscriber(key, lambda sample: arrived.set())
            for _ in range(50):
                publisher.put(key, b"through the router")
                if arrived.wait(0.2):
                    break
        assert arrived.is_set(), "nothing came through the router"
    finally:
        _stop(router)
