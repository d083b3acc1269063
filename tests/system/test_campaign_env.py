"""The environment the campaign gives each service process: built from settings through `env_for`, so it
loads as that service's config with the campaign's values, and an unknown setting is refused."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from services.common.config import ConfigError, env_for, load_config
from services.desk.settings import config_class
from services.tello_gateway.config import GatewayConfig
from sim.campaign.labsetup import PAPER_TRACKER_TRACK, LabWorld
from sim.campaign.scenarios import DRONE_IDS
from sim.campaign.service_plan import CampaignOptions, service_env, service_plan


def _configs(options: CampaignOptions, test_dir: Path) -> dict[str, object]:
    """Process name -> the config its service loads from the campaign's environment alone."""
    return {
        process.name: load_config(config_class(process.module_of or process.name), [], process.env)
        for process in service_plan("labx", test_dir, options)
    }


def test_every_process_loads_the_campaigns_settings_as_its_services_config(tmp_path: Path) -> None:
    options = CampaignOptions(
        out_dir=tmp_path,
        guidance="paper",
        preset="newer",
        drone_base="127.0.0.12",
        gateway_address="127.0.0.9",
        lab_world=LabWorld(cameras=3, calibration_seed=2),
    )
    configs = _configs(options, tmp_path / "test-01")
    assert list(configs) == ["tello_gateway", "tracker_bridge", "vision", "vision-cam1", "vision-cam2", "apf"]
    assert {(c.lab, c.clock, c.log.level) for c in configs.values()} == {("labx", "bus", "INFO")}
    gateway = configs["tello_gateway"]
    assert gateway.drone_addresses() == {
        "d1": ("127.0.0.12", 8889),
        "d2": ("127.0.0.13", 8889),
        "d3": ("127.0.0.14", 8889),
    }
    assert (gateway.instance, gateway.listen_host) == ("0", "127.0.0.9")
    tracker = configs["tracker_bridge"]
    assert (tracker.server_address, tracker.local_address, tracker.multicast) == ("127.0.0.1", "127.0.0.1", False)
    assert tracker.track.confirm_frames == PAPER_TRACKER_TRACK.confirm_frames
    poses = options.lab_world.camera_poses_for_vision()
    for index, name in enumerate(("vision", "vision-cam1", "vision-cam2")):
        vision = configs[name]
        assert (vision.instance, vision.camera_id, vision.source) == (f"cam{index}", f"cam{index}", "synthetic")
        np.testing.assert_allclose(vision.extrinsics.matrix, poses[index].camera_to_apf_matrix(), atol=1e-6)
    apf = configs["apf"]
    assert (apf.guidance, apf.mission.preset, apf.plot_dir) == ("paper", "newer", str(tmp_path / "test-01"))
    assert apf.chaser_ids == list(DRONE_IDS)


def test_extra_settings_apply_per_service_then_per_process_and_an_unknown_one_is_refused(tmp_path: Path) -> None:
    extra = {"apf": {"guard": {"clearance_m": 0.4}}, "vision": {"stall_s": 3.0}, "vision-cam1": {"stall_s": 4.0}}
    options = CampaignOptions(out_dir=tmp_path, lab_world=LabWorld(cameras=2), service_settings=extra)
    configs = _configs(options, tmp_path)
    assert configs["apf"].guard.clearance_m == 0.4
    assert (configs["vision"].stall_s, configs["vision-cam1"].stall_s) == (3.0, 4.0)
    wrong = CampaignOptions(out_dir=tmp_path, service_settings={"apf": {"guard": {"clearance": 0.4}}})
    with pytest.raises(ConfigError, match=r"`guard\.clearance`"):
        service_env("apf", "labx", tmp_path, wrong)


def test_a_table_valued_setting_becomes_one_json_variable() -> None:
    env = env_for(GatewayConfig, {"drones": {"d1": "10.0.0.11", "d2": "10.0.0.12:8890"}})
    assert env == {"MARVIN_DRONES": '{"d1": "10.0.0.11", "d2": "10.0.0.12:8890"}'}
    assert load_config(GatewayConfig, [], env).drone_addresses() == {
        "d1": ("10.0.0.11", 8889),
        "d2": ("10.0.0.12", 8890),
    }
