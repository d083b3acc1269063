"""Settings as a tree: sections in TOML, env and flags derived from it, --help, explicit settings, names that
never collide, and a Zenoh config file that only explicit settings override."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import msgspec
import pytest
from msgspec import Meta

from services.apf.config import ApfConfig
from services.common.bus import zenoh_config
from services.common.config import (
    ConfigError,
    RuntimeConfig,
    ZenohSettings,
    build_parser,
    check_names,
    config_from_mapping,
    env_for,
    env_names,
    explicit_settings,
    load_config,
    replace_config,
)
from services.tello_gateway.config import GatewayConfig
from services.tracker_bridge.config import TrackerConfig

SERVICES: list[type[RuntimeConfig]] = [RuntimeConfig, ApfConfig, GatewayConfig, TrackerConfig]
try:
    from services.vision.config import VisionConfig

    SERVICES.append(VisionConfig)
except ImportError:  # the vision extra (OpenVINO) is not installed here
    pass


class Timing(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """How often things happen."""

    t_fail_s: Annotated[float, Meta(gt=0.0)] = 3.0
    """Silence for this long fails a chaser."""
    retries: int = 2


class DemoConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    name: str = "demo"
    """A top-level leaf."""
    timing: Timing = Timing()


def test_a_section_is_a_toml_table_an_env_variable_and_a_dotted_flag(tmp_path: Path) -> None:
    path = tmp_path / "demo.toml"
    path.write_text('name = "file"\n[timing]\nt_fail_s = 5\nretries = 7\n')
    config = load_config(DemoConfig, ["--config", str(path)], {})
    assert (config.name, config.timing.t_fail_s, config.timing.retries) == ("file", 5.0, 7)
    env = {"MARVIN_TIMING_T_FAIL_S": "6"}
    config = load_config(DemoConfig, ["--config", str(path)], env)
    assert (config.timing.t_fail_s, config.timing.retries) == (6.0, 7), "env over the file, the rest kept"
    config = load_config(DemoConfig, ["--config", str(path), "--timing.t-fail-s", "8"], env)
    assert (config.timing.t_fail_s, config.timing.retries) == (8.0, 7), "flag over env"
    # A partial section takes the rest from the section's own defaults.
    assert load_config(DemoConfig, ["--timing.retries", "1"], {}).timing == Timing(retries=1)
    assert "MARVIN_TIMING_T_FAIL_S" in env_names(DemoConfig) and "MARVIN_ZENOH_MODE" in env_names(DemoConfig)
    assert env_for(DemoConfig, {"timing": {"retries": 4}, "lab": "x"}) == {
        "MARVIN_TIMING_RETRIES": "4",
        "MARVIN_LAB": "x",
    }
    with pytest.raises(ConfigError, match=r"timing\.tries"):
        env_for(DemoConfig, {"timing": {"tries": 4}})


def test_a_bad_nested_value_names_its_path(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match=r"at `\$\.timing\.t_fail_s`"):
        load_config(DemoConfig, [], {"MARVIN_TIMING_T_FAIL_S": "-1"})
    path = tmp_path / "bad.toml"
    path.write_text("[timing]\nt_fail = 1\n")
    with pytest.raises(ConfigError, match=r"t_fail.*\$\.timing"):
        load_config(DemoConfig, ["--config", str(path)], {})
    with pytest.raises(ConfigError, match=r"\$\.mission\.t_fail_s"):
        load_config(ApfConfig, ["--mission.t-fail-s", "0"], {})
    with pytest.raises(ConfigError, match=r"\$\.link\.max_retries"):
        load_config(GatewayConfig, [], {"MARVIN_LINK_MAX_RETRIES": "11"})


def test_help_shows_each_settings_docstring_default_and_env_by_section() -> None:
    text = " ".join(build_parser(DemoConfig).format_help().split())
    assert "[timing]: How often things happen." in text
    assert (
        "--timing.t-fail-s FLOAT Silence for this long fails a chaser. (default 3.0; env MARVIN_TIMING_T_FAIL_S)"
        in text
    )
    assert '--name TEXT A top-level leaf. (default "demo"; env MARVIN_NAME)' in text
    assert "--zenoh.mode {peer,client,router}" in text
    apf = " ".join(build_parser(ApfConfig).format_help().split())
    assert (
        "--mission.t-fail-s FLOAT Lost tracking (mocap frames arrive, without the chaser) or its drone's link "
        "down for longer than this fails the chaser. (default 3.0; env MARVIN_MISSION_T_FAIL_S)"
    ) in apf


@pytest.mark.parametrize("cls", SERVICES, ids=lambda c: c.__name__)
def test_no_two_settings_of_a_service_share_an_env_name_and_every_one_has_a_docstring(
    cls: type[RuntimeConfig],
) -> None:
    leaves = check_names(cls)
    assert len({leaf.env for leaf in leaves}) == len(leaves)
    assert [leaf.name for leaf in leaves if not leaf.doc] == []


class AB(msgspec.Struct, frozen=True, kw_only=True):
    c: int = 0
    """Either way MARVIN_A_B_C."""


class A(msgspec.Struct, frozen=True, kw_only=True):
    b_c: int = 0
    """Either way MARVIN_A_B_C."""


class Clash(RuntimeConfig, kw_only=True):
    a: A = A()
    a_b: AB = AB()


def test_colliding_names_are_refused() -> None:
    with pytest.raises(ConfigError, match=r"`a\.b_c` and `a_b\.c` both map to MARVIN_A_B_C"):
        env_names(Clash)


def test_explicit_settings_are_those_a_source_gave(tmp_path: Path) -> None:
    path = tmp_path / "demo.toml"
    path.write_text("[timing]\nretries = 2\n")  # the default value, but said explicitly
    config = load_config(DemoConfig, ["--config", str(path), "--name", "x"], {"MARVIN_ZENOH_MODE": "peer"})
    assert explicit_settings(config) == {"timing.retries", "name", "zenoh.mode"}
    assert explicit_settings(DemoConfig()) == frozenset()
    assert explicit_settings(config_from_mapping(DemoConfig, {"timing": {"t_fail_s": 1}})) == {"timing.t_fail_s"}
    moved = replace_config(config, zenoh=msgspec.structs.replace(config.zenoh, listen=["tcp/0.0.0.0:7447"]))
    assert explicit_settings(moved) == {"timing.retries", "name", "zenoh.mode", "zenoh.listen"}


def _zenoh_file(tmp_path: Path) -> Path:
    path = tmp_path / "client.json5"
    path.write_text(
        '{ mode: "client", connect: { endpoints: ["tcp/192.0.2.1:7447"] },'
        " scouting: { multicast: { enabled: false } }, transport: { link: { tx: { lease: 7000 } } } }"
    )
    return path


def _get(conf: object, key: str) -> object:
    return json.loads(conf.get_json(key))  # type: ignore[attr-defined]


def test_a_zenoh_config_file_wins_over_the_defaults(tmp_path: Path) -> None:
    path = _zenoh_file(tmp_path)
    conf = zenoh_config(load_config(RuntimeConfig, [], {"MARVIN_ZENOH_CONFIG": str(path)}))
    assert _get(conf, "mode") == "client"
    assert _get(conf, "scouting/multicast/enabled") is False
    assert _get(conf, "connect/endpoints") == ["tcp/192.0.2.1:7447"]
    # Not the lease: how soon a lost router is noticed is `zenoh.lease_ms`, whatever a file says.
    assert _get(conf, "transport/link/tx/lease") == ZenohSettings().lease_ms == 2000


def test_only_settings_given_explicitly_or_changed_in_code_override_the_file(tmp_path: Path) -> None:
    path = str(_zenoh_file(tmp_path))
    env = {"MARVIN_ZENOH_CONFIG": path, "MARVIN_ZENOH_MODE": "peer", "MARVIN_ZENOH_LEASE_MS": "3000"}
    conf = zenoh_config(load_config(RuntimeConfig, ["--zenoh.multicast-scouting", "true"], env))
    assert _get(conf, "mode") == "peer", "the default value, but set explicitly"
    assert _get(conf, "transport/link/tx/lease") == 3000
    assert _get(conf, "scouting/multicast/enabled") is True
    assert _get(conf, "connect/endpoints") == ["tcp/192.0.2.1:7447"]
    in_code = RuntimeConfig(zenoh=ZenohSettings(config=path, connect=["tcp/192.0.2.9:7447"]))
    conf = zenoh_config(in_code)
    assert _get(conf, "connect/endpoints") == ["tcp/192.0.2.9:7447"] and _get(conf, "mode") == "client"


def test_without_a_file_the_settings_are_the_config() -> None:
    conf = zenoh_config(RuntimeConfig())
    assert _get(conf, "mode") == "peer"
    assert _get(conf, "scouting/multicast/enabled") is True
    assert _get(conf, "transport/link/tx/lease") == 2000


def test_a_section_field_named_without_its_section_is_reported_not_silently_dropped(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """An env file from before the sections (`MARVIN_T_FAIL_S`) falls back to the default: say so."""
    from services.apf.config import ApfConfig

    config = load_config(ApfConfig, [], {"MARVIN_T_FAIL_S": "12"}, prog="marvin-apf")
    assert config.mission.t_fail_s == 3.0
    assert (
        "MARVIN_T_FAIL_S is not a setting (ignored); did you mean MARVIN_MISSION_T_FAIL_S?" in capsys.readouterr().err
    )
    load_config(ApfConfig, [], {"MARVIN_MISSION_T_FAIL_S": "12", "MARVIN_LAB": "x"}, prog="marvin-apf")
    assert capsys.readouterr().err == ""


def test_a_toml_value_where_a_section_belongs_fails_even_with_an_override(tmp_path: Path) -> None:
    path = tmp_path / "apf.toml"
    path.write_text("mission = 3\n")
    from services.apf.config import ApfConfig

    with pytest.raises(ConfigError, match="setting `mission`: Expected a table"):
        load_config(ApfConfig, ["--config", str(path)], {"MARVIN_MISSION_T_FAIL_S": "4"})
