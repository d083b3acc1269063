"""The target's motion estimate (services/apf/motion.py) on synthetic detections of the tumbling mock-up:
three cameras around it, the D435i's depth noise, box placement errors and lost points."""

from __future__ import annotations

import math

import numpy as np
import pytest

from schemas.frames import WORLD_TO_APF
from services.apf import rotation
from services.apf.fusion import FusionSettings, collect_points
from services.apf.motion import MockupModel, MotionSettings, MotionTracker, acquire, concat
from tests.apf.tumble import TumblingScene, cameras_around, track

RATE_BOUND_DPS = 0.8
"""What the estimate reaches at this noise (ISSUE goal 0.5 deg/s: met for one rate at 15 FPS, see
docs/decisions/0008-tumbling-target.md for every case)."""


@pytest.mark.parametrize("fps", [2.0, 15.0])
@pytest.mark.parametrize("rates", [(0.0, 5.0, 0.0), (5.0, 5.0, 0.0)], ids=["pitch", "yaw+pitch"])
def test_the_estimate_follows_a_tumbling_box_after_five_seconds(fps: float, rates: tuple[float, float, float]) -> None:
    result = track(TumblingScene(*rates), cameras_around(3), fps, seed=1, duration_s=10.0)
    assert all(result.valid[-8:]), "valid once the window is full"
    assert result.max_attitude_deg < 5.0
    assert result.rms_rate_dps < RATE_BOUND_DPS


def test_one_rate_at_15_fps_meets_the_issue_s_half_degree_per_second() -> None:
    result = track(TumblingScene(0.0, 0.0, 5.0), cameras_around(3), 15.0, seed=1, duration_s=10.0)
    assert result.rms_rate_dps < 0.5 and result.max_attitude_deg < 5.0


def test_the_half_turn_about_z_is_resolved_by_continuity_from_rest() -> None:
    # Yawed 30 deg and turning: the pose and its half turn about body z fit alike; the one nearer rest wins
    # at acquisition and continuity keeps it (no modulo in the comparison).
    result = track(TumblingScene(8.0, 0.0, 0.0, start_deg=(30.0, 0.0, 0.0)), cameras_around(3), 2.0, seed=4)
    assert result.max_attitude_deg < 5.0
    assert result.tracker.acquisitions == 1  # type: ignore[attr-defined]


def test_acquisition_finds_a_pitched_and_rolled_box_from_one_fused_frame() -> None:
    scene = TumblingScene(start_deg=(40.0, 35.0, -25.0))
    rng = np.random.default_rng(0)
    observations = [scene.observation(0.0, c, rng, camera_id=f"c{k}") for k, c in enumerate(cameras_around(3))]
    fused = collect_points(observations, [0.0] * 3, [True] * 3, {}, np.zeros(3))
    settings = MotionSettings()
    fit = acquire(
        fused, MockupModel.of((0.5, 0.4, 0.4), settings), np.zeros(3), WORLD_TO_APF, settings, FusionSettings()
    )
    assert math.degrees(rotation.angle_between(fit.attitude, scene.attitude(0.0))) < 5.0
    assert np.linalg.norm(fit.centroid - scene.centroid()) < 0.05


def test_the_prediction_carries_the_pose_forward_at_the_estimated_rates() -> None:
    scene = TumblingScene(4.0, 3.0, 0.0)
    result = track(scene, cameras_around(3), 15.0, seed=2, duration_s=8.0)
    est = result.tracker.estimate  # type: ignore[attr-defined]
    r_ahead, _ = est.predict(est.t_s + 1.5)
    assert math.degrees(rotation.angle_between(r_ahead, scene.attitude(est.t_s + 1.5))) < 5.0
    # Held still (no prediction) it would be 7.5 deg off by then.
    assert math.degrees(rotation.angle_between(est.attitude, scene.attitude(est.t_s + 1.5))) > 6.0


def test_without_frames_for_lost_s_the_estimate_is_dropped() -> None:
    result = track(TumblingScene(0.0, 5.0, 0.0), cameras_around(3), 2.0, seed=3, duration_s=6.0)
    tracker: MotionTracker = result.tracker  # type: ignore[assignment]
    assert tracker.valid_at(6.0) is not None
    for k in range(1, 12):
        tracker.update([], np.zeros(3), 6.0 + 0.25 * k)
    assert tracker.valid_at(9.0) is None and tracker.estimate is None


def test_one_rotation_vector_turns_as_a_batch_of_them_does() -> None:
    rng = np.random.default_rng(0)
    vectors = np.vstack([rng.normal(0.0, 1.0, (50, 3)), [[0.0, 0.0, 0.0], [1e-7, 0.0, 0.0], [3.1, 0.0, 0.1]]])
    batch = rotation.exp(vectors)
    for v, expected in zip(vectors, batch, strict=True):
        np.testing.assert_allclose(rotation.exp(v), expected, atol=1e-14)


def test_the_window_keeps_exactly_the_points_of_its_frames_as_they_join_and_leave() -> None:
    result = track(TumblingScene(0.0, 5.0, 0.0), cameras_around(3), 2.0, seed=5, duration_s=9.0)
    window = result.tracker.window  # type: ignore[attr-defined]
    assert min(f.t_s for f in window.frames) > 9.0 - 0.1 - window.settings.window_s - 1e-9, "old frames left"
    kept, rebuilt = window.points(), concat(list(window.frames))
    for name in ("points", "part", "ray", "range_m", "hole_scale", "time_s"):
        np.testing.assert_array_equal(getattr(kept, name), getattr(rebuilt, name))
