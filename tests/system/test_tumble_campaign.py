"""A short three-camera tumble test against the services: one vision board per camera, each camera's frames
reaching its own board, the target's truth and the estimate's figure in the test's folder."""

from __future__ import annotations

from pathlib import Path

import pytest

from sim.campaign.labsetup import LabWorld
from sim.campaign.runner import run_test
from sim.campaign.scenarios import scenario_for
from sim.campaign.service_plan import CampaignOptions

pytestmark = pytest.mark.slow


def test_three_cameras_feed_three_vision_boards_in_a_tumble_test(tmp_path: Path) -> None:
    options = CampaignOptions(
        out_dir=tmp_path,
        rate=4.0,
        timeout_sim_s=15.0,
        record=False,
        drone_base="127.0.95.1",
        natnet_address="127.0.96.1",
        lab_world=LabWorld(cameras=3),
    )
    result = run_test(scenario_for(1, faults="none", suite="tumble"), options)
    assert result.error in ("", "no mission summary within 15 s of simulated time"), result.error
    assert result.pitch_dps == 1.0 and result.yaw_dps == 1.0
    assert result.cameras is not None and set(result.cameras) == {"cam0", "cam1", "cam2"}
    for camera in result.cameras.values():
        assert camera["frames_per_s"] > 1.0 and camera["observations_per_s"] > 0.5
    test_dir = tmp_path / "test-01"
    assert all((test_dir / f"{name}.log").exists() for name in ("vision", "vision-cam1", "vision-cam2"))
    assert (test_dir / "target_motion.png").stat().st_size > 10_000
    assert result.target_motion is not None and "messages" in result.target_motion
