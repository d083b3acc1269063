"""ApfConfig: defaults, env names, bad settings, and what a MissionControl may override."""

from __future__ import annotations

import msgspec
import numpy as np
import pytest

from schemas.common import Header
from schemas.mission import MissionControl
from schemas.registry import decode_checked, encode
from services.apf.__main__ import main
from services.apf.config import ApfConfig, guidance_settings
from services.apf.guidance import compute_commands
from services.apf.mission import MissionSettings
from services.apf.model import build_target_model
from services.common.config import ConfigError, env_names, load_config
from tests.apf.scene import mockup_observation


def test_defaults_are_the_paper_and_env_overrides_them() -> None:
    config = load_config(ApfConfig, [], env={"MARVIN_MISSION_PRESET": "newer", "MARVIN_CHASER_IDS": "a,b"})
    mission = config.mission
    assert (mission.cycle_s, mission.mode, config.command.mode, mission.t_stale_s) == (0.25, "lab", "paper", 1.0)
    assert mission.preset == "newer" and config.chaser_ids == ["a", "b"]
    settings = guidance_settings(config)
    assert (settings.mission.r_dock_m, settings.mission.n_dock) == (0.3, 10)
    assert settings.gains.mu_c == -2.5 and settings.gains.r_cc == 1.0 and settings.model.inflation == 1.75
    assert settings.gains is config.gains and settings.guard is config.guard, "the sections as they are"
    names = set(env_names(ApfConfig))
    assert {"MARVIN_MISSION_CYCLE_S", "MARVIN_AUTO_START", "MARVIN_PLOT_DIR", "MARVIN_GAINS_R_CC"} <= names


def test_bad_settings_name_the_field() -> None:
    with pytest.raises(ConfigError, match=r"\$\.mission\.cycle_s"):
        load_config(ApfConfig, ["--mission.cycle-s", "0"])
    with pytest.raises(ConfigError, match=r"\$\.mission\.mode"):
        load_config(ApfConfig, ["--mission.mode", "space"])
    assert main(["--mission.preset", "bogus"]) == 2


def test_mission_control_extra_overrides_only_known_numbers() -> None:
    settings = guidance_settings(ApfConfig(), "paper", {"mission_timeout_s": 60.0, "stuck_cycles": 4.0})
    assert settings.mission.mission_timeout_s == 60.0 and settings.mission.stuck_cycles == 4
    with pytest.raises(ConfigError, match="wind_mps"):
        guidance_settings(ApfConfig(), None, {"wind_mps": 3.0})
    with pytest.raises(ConfigError, match="mission_timeout_s"):
        guidance_settings(ApfConfig(), None, {"mission_timeout_s": -1.0})


def test_the_hill_term_joins_the_field_when_w_is_set() -> None:
    model = build_target_model([mockup_observation()])
    positions, velocities = np.array([[1.5, 0.0, -0.5]]), np.array([[0.0, 0.0, 0.3]])
    active, dt = np.array([True]), np.array([0.25])
    lab = compute_commands(model, positions, velocities, active, dt, guidance_settings(ApfConfig()))[0]
    in_orbit = msgspec.structs.replace(guidance_settings(ApfConfig()), w=0.5)
    orbit = compute_commands(model, positions, velocities, active, dt, in_orbit)[0]
    np.testing.assert_allclose(orbit - lab, [[2 * 0.5 * 0.3, 0.0, 3 * 0.25 * -0.5]])


def test_a_mission_start_that_names_no_preset_docks_by_the_configured_one() -> None:
    header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, source="operator/0")
    received = decode_checked(encode(MissionControl(header=header, mission_id="m1", command="start")), MissionControl)
    assert received.preset is msgspec.UNSET and b"preset" not in encode(received)  # a 1.0 consumer reads "paper"
    newer = ApfConfig(mission=MissionSettings(preset="newer"))
    settings = guidance_settings(newer, received.preset, dict(received.extra))
    assert (settings.mission.r_dock_m, settings.mission.n_dock) == (0.3, 10)
    named = guidance_settings(newer, "paper", {})
    assert (named.mission.r_dock_m, named.mission.n_dock) == (0.5, 2)
