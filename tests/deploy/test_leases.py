"""Every configuration a lab runs gives its Zenoh sessions the 2 s lease, its keep-alives and the 1 s open
timeout (docs/decisions/0016-router-failover.md): each role's secure-profile file and the plain settings, as
a service reads them from its board's environment, and both routers' own configs (the eclipse/zenoh
image's flags and router.json5, which `zenohd` reads without services.common.bus)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import zenoh

from services.common.bus import LEASE_KEEP_ALIVES, OPEN_TIMEOUT_MS, zenoh_config
from services.common.config import RuntimeConfig, ZenohSettings, load_config
from services.desk.operator import SECURE_CONFIG
from tests.deploy.compose import BOARD_DIR, DEV_STACK, ROOT, compose_binary, load_compose, read_env_file

DEPLOY = ROOT / "deploy" / "zenoh"
ROUTER_FILES = ("router.json5", "sim-router.json5", "plain-router.json5")
CLIENT_FILES = sorted(p for p in DEPLOY.glob("*.json5") if p.name not in ROUTER_FILES)
LEASE_MS = ZenohSettings().lease_ms
EXPECTED = {
    "transport/link/tx/lease": LEASE_MS,
    "transport/link/tx/keep_alive": LEASE_KEEP_ALIVES,
    "transport/unicast/open_timeout": OPEN_TIMEOUT_MS,
}


def _effective(conf: zenoh.Config) -> dict[str, object]:
    return {key: json.loads(conf.get_json(key)) for key in EXPECTED}


def test_the_default_lease_is_2_s() -> None:
    assert LEASE_MS == 2000


@pytest.mark.parametrize("role_file", CLIENT_FILES, ids=lambda p: p.stem)
def test_each_roles_secure_file_gives_its_session_the_lease(role_file: Path) -> None:
    env = {
        **read_env_file(ROOT / "deploy" / "lab.env"),
        "MARVIN_ZENOH_CONFIG": str(role_file),
        "MARVIN_ZENOH_CONNECT": "tls/10.0.0.10:7447,tls/10.0.0.11:7447",
    }
    conf = zenoh_config(load_config(RuntimeConfig, [], env))
    assert _effective(conf) == EXPECTED
    assert json.loads(conf.get_json("connect/endpoints")) == ["tls/10.0.0.10:7447", "tls/10.0.0.11:7447"]
    assert json.loads(conf.get_json("transport/link/tls/connect_certificate")).endswith(f"{role_file.stem}.pem")


def test_the_plain_profile_and_an_explicit_lease() -> None:
    plain = read_env_file(ROOT / "deploy" / "lab.env")
    assert _effective(zenoh_config(load_config(RuntimeConfig, [], plain))) == EXPECTED
    longer = zenoh_config(load_config(RuntimeConfig, ["--zenoh.lease-ms", "5000"], plain))
    assert _effective(longer)["transport/link/tx/lease"] == 5000


def test_a_file_that_sets_a_lease_of_its_own_still_gets_the_settings_lease(tmp_path: Path) -> None:
    path = tmp_path / "ten.json5"
    path.write_text('{ mode: "client", transport: { link: { tx: { lease: 10000, keep_alive: 2 } } } }')
    conf = zenoh_config(load_config(RuntimeConfig, [], {"MARVIN_ZENOH_CONFIG": str(path)}))
    assert _effective(conf) == EXPECTED


@pytest.mark.parametrize("name", ROUTER_FILES)
def test_every_router_file_sets_the_lease_zenohd_reads(name: str) -> None:
    assert SECURE_CONFIG == DEPLOY / "router.json5"
    assert _effective(zenoh.Config.from_file(str(DEPLOY / name))) == EXPECTED


@pytest.mark.skipif(compose_binary() is None, reason="Docker Compose is not installed")
def test_the_plain_routers_of_every_stack_run_with_the_lease() -> None:
    """The eclipse/zenoh image reads no MARVIN_* settings: the lease is on its command line."""
    flags = [f"{key}:{value}" for key, value in EXPECTED.items()]
    stacks = [
        (DEV_STACK, {}),
        (BOARD_DIR / "router.yaml", {}),
        (BOARD_DIR / "second-router.yaml", {"FIRST_ROUTER_ENDPOINT": "tcp/10.0.0.10:7447"}),
    ]
    for path, variables in stacks:
        routers = [s for s in load_compose(path, variables) if s.image and s.image.startswith("eclipse/zenoh")]
        assert routers, path
        for router in routers:
            if "-c" in router.command:
                named = Path(router.command[router.command.index("-c") + 1])
                assert named.parent == Path("/etc/marvin/zenoh") and named.name in ROUTER_FILES, router.command
                assert _effective(zenoh.Config.from_file(str(DEPLOY / named.name))) == EXPECTED
                continue
            given = [router.command[i + 1] for i, flag in enumerate(router.command) if flag == "--cfg"]
            assert set(flags) <= set(given), f"{path.name} {router.name}: {router.command}"
