"""`marvin campaign --suite tumble --cameras N`: the suite's definitions, the cameras' placement and
calibration, the services a multi-camera test starts, and the Monte Carlo with three cameras."""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import numpy as np
import pytest

from services.cli import main
from sim.camera.geometry import recommended_pose, ring_poses
from sim.campaign import montecarlo, scenarios
from sim.campaign.cli import register
from sim.campaign.labsetup import LabWorld
from sim.campaign.montecarlo import run_closed_loop
from sim.campaign.options import selected_scenarios
from sim.campaign.scenarios import LAYOUTS, TUMBLE, scenario_for
from sim.campaign.service_plan import CampaignOptions, expected_tokens, service_env, service_plan
from sim.perception.model import PerceptionModel


def _args(*flags: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    register(parser)
    return parser.parse_args(list(flags))


def test_the_tumble_suite_asks_what_the_issue_asks() -> None:
    assert len(TUMBLE) >= 6 and [s.test for s in TUMBLE] == list(range(1, len(TUMBLE) + 1))
    kinds = {(s.yaw_dps > 0, s.pitch_dps > 0, s.roll_dps > 0) for s in TUMBLE}
    assert {(True, True, False), (True, False, True), (False, True, False)} <= kinds  # yaw+pitch, yaw+roll, pitch
    assert all(s.tumbling and max(s.yaw_dps, s.pitch_dps, s.roll_dps) <= 5.0 for s in TUMBLE)
    assert max(max(s.pitch_dps, s.roll_dps) for s in TUMBLE) == 5.0
    assert {s.layout for s in TUMBLE} <= set(LAYOUTS)
    # The paper's three faults are placed in the suite and come with --faults paper, as Table 2's do.
    paper = {f.label() for s in TUMBLE for f in scenario_for(s.test, suite="tumble").faults}
    assert paper == {"imu:d3", "depth", "ghost:d3"}
    assert all(scenario_for(s.test, faults="none", suite="tumble").faults == () for s in TUMBLE)


def test_the_docstring_table_is_the_suite() -> None:
    source = Path(scenarios.__file__).read_text()
    rows = re.findall(r"^\| (\d+)\s+\| ([^|]+?)\s+\| (\S+)\s+\| (\S+)\s+\| (\S+)\s+\| (\S+)\s+\|", source, re.M)
    assert len(rows) == len(TUMBLE)
    for (test, layout, yaw, pitch, roll, faults), s in zip(rows, TUMBLE, strict=True):
        assert (int(test), layout, float(yaw), float(pitch), float(roll)) == (
            s.test,
            s.layout,
            s.yaw_dps,
            s.pitch_dps,
            s.roll_dps,
        )
        assert faults == (",".join(f.label() for f in s.paper_faults) or "-")


def test_suite_flags_select_the_tumble_tests_and_table2_stays_the_default() -> None:
    assert [s.layout for s in selected_scenarios(_args("--tests", "1,2"))] == ["Scattered", "R-bar and V-bar"]
    assert not any(s.tumbling for s in selected_scenarios(_args()))
    chosen = selected_scenarios(_args("--suite", "tumble", "--tests", "1,2", "--faults", "none"))
    assert [(s.yaw_dps, s.pitch_dps, s.roll_dps) for s in chosen] == [(1.0, 1.0, 0.0), (1.0, 0.0, 1.0)]
    assert len(selected_scenarios(_args("--suite", "tumble"))) == len(TUMBLE)
    drawn = selected_scenarios(_args("--suite", "tumble", "--monte-carlo", "4", "--seed", "2"))
    plain = selected_scenarios(_args("--monte-carlo", "4", "--seed", "2"))
    assert all(d.tumbling for d in drawn)
    # The tumble draws come from a stream of their own: the yaw-only Monte Carlo's draws are untouched.
    assert [(d.yaw_dps, d.starts, d.seed) for d in drawn] == [(p.yaw_dps, p.starts, p.seed) for p in plain]


@pytest.mark.parametrize(
    ("flags", "needle"),
    [
        (["--suite", "tumble", "--tests", "9"], "tumble suite test in 1..8"),
        (["--cameras", "0"], "cameras"),
        (["--cameras", "5"], "cameras"),
        (["--gateway-address", "notanip"], "--gateway-address"),
    ],
)
def test_a_bad_suite_or_camera_flag_is_one_line_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], flags: list[str], needle: str
) -> None:
    out = tmp_path / "out"
    assert main(["campaign", *flags, "--quiet", "--out", str(out)]) == 2
    assert needle in capsys.readouterr().out and not out.exists()


def test_three_cameras_stand_around_the_target_at_three_heights_looking_at_it() -> None:
    poses = ring_poses(3)
    np.testing.assert_allclose(poses[0].position_m, recommended_pose().position_m)
    bearings = sorted(np.degrees(np.arctan2(p.position_m[1], p.position_m[0])) % 360 for p in poses)
    np.testing.assert_allclose(np.diff(bearings), [120.0, 120.0], atol=1e-9)
    assert len({round(float(p.position_m[2]), 2) for p in poses}) == 3
    for pose in poses:
        distance = float(np.linalg.norm(pose.position_m))
        assert 2.5 <= distance <= 3.5
        np.testing.assert_allclose(pose.rotation[:, 2], -pose.position_m / distance, atol=1e-12)


def test_each_camera_has_its_own_calibration_and_cam0_keeps_the_one_camera_labs() -> None:
    one, three = LabWorld(calibration_seed=4), LabWorld(calibration_seed=4, cameras=3)
    told, true = three.camera_poses_for_vision(), three.camera_poses()
    np.testing.assert_allclose(told[0].camera_to_apf_matrix(), one.camera_pose_for_vision().camera_to_apf_matrix())
    for seen, pose in zip(told, true, strict=True):
        offset = np.linalg.norm(seen.position_m - pose.position_m)
        turn = np.degrees(np.arccos(np.clip((np.trace(seen.rotation.T @ pose.rotation) - 1) / 2, -1, 1)))
        assert offset == pytest.approx(0.03) and turn == pytest.approx(1.0)
    shifts = [tuple(np.round(s.position_m - p.position_m, 6)) for s, p in zip(told, true, strict=True)]
    assert len(set(shifts)) == 3
    ideal = LabWorld(kind="ideal", cameras=3)
    for seen, pose in zip(ideal.camera_poses_for_vision(), ideal.camera_poses(), strict=True):
        np.testing.assert_allclose(seen.position_m, pose.position_m)


def test_a_three_camera_test_starts_one_vision_board_per_camera(tmp_path: Path) -> None:
    options = CampaignOptions(out_dir=tmp_path, lab_world=LabWorld(calibration_seed=1, cameras=3))
    plan = service_plan("labx", tmp_path, options)
    visions = [p for p in plan if (p.module_of or p.name) == "vision"]
    assert [p.name for p in visions] == ["vision", "vision-cam1", "vision-cam2"]
    assert len({p.log_path for p in plan}) == len(plan) == 6
    assert [p.env["MARVIN_INSTANCE"] for p in visions] == [
        "cam0",
        "cam1",
        "cam2",
    ]  # as the compose boards name a vision instance
    assert [p.env["MARVIN_CAMERA_ID"] for p in visions] == ["cam0", "cam1", "cam2"]
    matrices = [np.array(json.loads(p.env["MARVIN_EXTRINSICS_MATRIX"])) for p in visions]
    for matrix, pose in zip(matrices, options.lab_world.camera_poses_for_vision(), strict=True):
        np.testing.assert_allclose(matrix, pose.camera_to_apf_matrix(), atol=1e-6)
    assert ("vision", "cam2") in expected_tokens(options) and len(expected_tokens(options)) == 6
    # One camera: the same cam0 board as before, nothing else.
    single = CampaignOptions(out_dir=tmp_path, lab_world=LabWorld(calibration_seed=1))
    assert [p.name for p in service_plan("labx", tmp_path, single)] == [
        "tello_gateway",
        "tracker_bridge",
        "vision",
        "apf",
    ]
    assert service_env("vision", "labx", tmp_path, single) == visions[0].env
    moved = CampaignOptions(out_dir=tmp_path, gateway_address="127.0.95.1")
    assert service_env("tello_gateway", "labx", tmp_path, moved)["MARVIN_LISTEN_HOST"] == "127.0.95.1"


def test_the_monte_carlo_observes_from_every_camera_and_repeats_itself(monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[tuple[str, tuple[float, float, float]]] = []
    real = montecarlo.observe

    def watched(*args, **kwargs):
        observation = real(*args, **kwargs)
        seen.append((observation.camera_id, observation.camera_position_m))
        return observation

    monkeypatch.setattr(montecarlo, "observe", watched)
    lab = LabWorld(cameras=3)
    scenario = scenario_for(1, faults="none", suite="tumble")
    perception = PerceptionModel()
    first = run_closed_loop(scenario, perception=perception, lab_world=lab, max_s=60.0)
    again = run_closed_loop(scenario, perception=perception, lab_world=lab, max_s=60.0)
    assert first.to_json() == again.to_json()
    assert {cid for cid, _ in seen} == {"cam0", "cam1", "cam2"}
    told = {f"cam{k}": p.camera_to_apf_matrix()[:3, 3] for k, p in enumerate(lab.camera_poses_for_vision())}
    for cid, where in seen:
        np.testing.assert_allclose(where, told[cid])
    assert [d.guidance_outcome for d in first.drones].count("docked") >= 2
    # Each of guidance's docks is judged by the truth, and the outcome is the truth's.
    said = [d for d in first.drones if d.guidance_outcome == "docked"]
    assert all(d.truth is not None and (d.outcome == "docked") == d.truth.docked for d in said)
