"""The target's true motion and guidance's estimate judged against it (sim.campaign.motion), fed synthetic
TargetMotion messages: no estimator runs here."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from schemas.common import Header
from schemas.frames import WORLD_TO_APF, quaternion_xyzw
from schemas.mission import TargetMotion
from sim.campaign import results
from sim.campaign.motion import (
    HALF_TURN_Z,
    NO_ESTIMATE,
    MotionRecorder,
    TargetTruth,
    attitude_error_rad,
    rotation_from_xyzw,
)
from sim.campaign.report import MOTION_HEADERS, format_table
from sim.world import Target, rotation_zyx


def _axis_angle(axis: tuple[float, float, float], deg: float) -> np.ndarray:
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    t = math.radians(deg)
    return np.eye(3) + math.sin(t) * k + (1 - math.cos(t)) * (k @ k)


def _motion(
    capture_s: float, attitude: np.ndarray, rate_radps: np.ndarray, centroid: np.ndarray, valid: bool = True
) -> TargetMotion:
    stamp = round(capture_s * 1e9)
    return TargetMotion(
        header=Header(stamp_mono_ns=stamp, stamp_wall_ns=stamp, seq=0, frame_id="apf", source="apf/0"),
        valid=valid,
        capture_stamp_ns=stamp,
        centroid_m=tuple(float(v) for v in centroid),
        velocity_mps=(0.0, 0.0, 0.0),
        attitude_xyzw=quaternion_xyzw(attitude),
        angular_velocity_radps=tuple(float(v) for v in rate_radps),
    )


def test_a_gimbal_platforms_angular_velocity_is_the_derivative_of_its_attitude() -> None:
    # R(t + dt) R(t)^T = exp([w]x dt): the angular velocity the truth reports must be that of the rotation
    # the renders and mocap use, whichever gimbals turn.
    target = Target(yaw_rad=0.4, pitch_rad=-0.3, roll_rad=1.1, yaw_rate_dps=3.0, pitch_rate_dps=-2.0, roll_rate_dps=5.0)
    before = target.rotation
    omega = target.angular_velocity_world()
    dt = 1e-5
    target.step(dt)
    skew = (target.rotation @ before.T - np.eye(3)) / dt
    np.testing.assert_allclose([skew[2, 1], skew[0, 2], skew[1, 0]], omega, atol=1e-6)
    # Hand-computed: yawed 90 deg, the pitch gimbal turns about the world's -x.
    yawed = Target(yaw_rad=math.pi / 2, pitch_rate_dps=2.0)
    np.testing.assert_allclose(yawed.angular_velocity_world(), [-math.radians(2.0), 0.0, 0.0], atol=1e-12)


def test_truth_is_the_target_frames_convention_in_apf() -> None:
    truth = TargetTruth(Target(position_m=(0.2, 0.1, 0.0), yaw_rate_dps=5.0), time_s=1.0)
    at_rest = truth.at(1.0)
    np.testing.assert_allclose(at_rest.attitude, WORLD_TO_APF)  # schemas.frames: WORLD_TO_APF at rest
    np.testing.assert_allclose(at_rest.centroid_m, [0.2, -0.1, 0.0])
    np.testing.assert_allclose(np.degrees(at_rest.angular_velocity_radps), [0.0, 0.0, -5.0])  # APF z is down
    np.testing.assert_allclose(truth.at(19.0).attitude, WORLD_TO_APF @ rotation_zyx(math.radians(90.0), 0.0, 0.0))


def test_attitude_error_is_modulo_the_bodys_half_turn_about_z() -> None:
    truth = WORLD_TO_APF @ rotation_zyx(0.3, 0.2, 0.1)
    assert attitude_error_rad(truth @ HALF_TURN_Z, truth) == pytest.approx(0.0, abs=1e-7)
    # A half turn about x is no symmetry (the antenna would be under the body).
    assert math.degrees(attitude_error_rad(truth @ np.diag([1.0, -1.0, -1.0]), truth)) == pytest.approx(180.0)
    np.testing.assert_allclose(rotation_from_xyzw(quaternion_xyzw(truth)), truth, atol=1e-12)


def _hand_computed_recorder() -> MotionRecorder:
    """Yaw at 5 deg/s from t = 0; the mission starts at t = 1 s; four estimates and one invalid message."""
    target = Target(position_m=(0.2, 0.1, 0.0), yaw_rate_dps=5.0)
    truth = TargetTruth(target, 0.0)
    recorder = MotionRecorder(truth, start_s=1.0)
    true_w = WORLD_TO_APF @ np.radians([0.0, 0.0, 5.0])
    centroid = np.array([0.2, -0.1, 0.0])

    def attitude_at(t: float) -> np.ndarray:
        return WORLD_TO_APF @ rotation_zyx(math.radians(5.0 * t), 0.0, 0.0)

    # 4.5 s after the start: inside the settling time, not counted however wrong.
    recorder.on_motion(_motion(5.5, _axis_angle((0, 1, 0), 40.0) @ attitude_at(5.5), true_w * 3, centroid))
    # 5 s after the start: 3 deg about APF x, 0.3 deg/s off on x, centroid 4 cm off.
    recorder.on_motion(
        _motion(
            6.0,
            _axis_angle((1, 0, 0), 3.0) @ attitude_at(6.0),
            true_w + np.radians([0.3, 0, 0]),
            centroid + np.array([0.0, 0.04, 0.0]),
        )
    )
    # 7 s after: the other docking face (a half turn about the body's z), 4 deg about it; 0.4 deg/s off on y.
    recorder.on_motion(
        _motion(
            8.0,
            attitude_at(8.0) @ HALF_TURN_Z @ _axis_angle((0, 0, 1), 4.0),
            true_w + np.radians([0, 0.4, 0]),
            centroid,
        )
    )
    recorder.on_motion(_motion(9.0, np.eye(3), np.zeros(3), np.zeros(3), valid=False))
    return recorder


def test_the_errors_after_5_s_match_a_hand_computed_case() -> None:
    summary = _hand_computed_recorder().summary()
    assert summary["messages"] == 4 and summary["valid"] == 3 and summary["counted"] == 2
    assert summary["rate_error_dps_rms"] == pytest.approx(math.sqrt((0.3**2 + 0.4**2) / 2), abs=1e-3)
    assert summary["attitude_error_deg_rms"] == pytest.approx(math.sqrt((3.0**2 + 4.0**2) / 2), abs=1e-3)
    assert summary["attitude_error_deg_max"] == pytest.approx(4.0, abs=1e-3)
    assert summary["centroid_error_m_rms"] == pytest.approx(0.04 / math.sqrt(2), abs=1e-4)


def test_without_a_valid_estimate_the_test_says_no_estimate(tmp_path: Path) -> None:
    recorder = MotionRecorder(TargetTruth(Target(pitch_rate_dps=2.0)), start_s=0.0)
    recorder.on_motion(_motion(7.0, np.eye(3), np.zeros(3), np.zeros(3), valid=False))
    assert recorder.summary() == {"messages": 1, "valid": 0, "counted": 0, "estimate": NO_ESTIMATE}
    recorder.plot(tmp_path / "target_motion.png", end_s=30.0, title="test")
    assert (tmp_path / "target_motion.png").stat().st_size > 10_000


def test_the_figure_is_written_with_estimates(tmp_path: Path) -> None:
    recorder = _hand_computed_recorder()
    recorder.plot(tmp_path / "target_motion.png", end_s=20.0, title="hand-computed")
    assert (tmp_path / "target_motion.png").stat().st_size > 20_000


def _result(test: int, *, pitch: float, motion: dict | None) -> results.TestResult:
    return results.TestResult(
        test=test,
        layout="Scattered",
        yaw_dps=1.0,
        faults=[],
        drones=[results.DroneResult(d, "docked") for d in ("d1", "d2", "d3")],
        contacts=[],
        sim_duration_s=30.0,
        wall_s=30.0,
        paper_outcome=["D", "D", "D"],
        pitch_dps=pitch,
        target_motion=motion,
    )


def test_the_table_gains_the_estimates_columns_when_the_target_tumbles_or_an_estimate_came() -> None:
    estimated = _hand_computed_recorder().summary()
    table = format_table([_result(1, pitch=1.0, motion=estimated)])
    assert all(h in table for h in MOTION_HEADERS) and "Yaw/pitch/roll" in table
    assert "0.35" in table and "3.5 / 4.0" in table and "3/4" in table
    silent = {"messages": 0, "valid": 0, "counted": 0, "estimate": NO_ESTIMATE}
    assert NO_ESTIMATE in format_table([_result(1, pitch=1.0, motion=silent)])
    # Yaw only, nothing received: the paper's Table 2 as before.
    plain = format_table([_result(6, pitch=0.0, motion=silent)])
    assert MOTION_HEADERS[0] not in plain and "Yaw deg/s" in plain
    assert MOTION_HEADERS[0] in format_table([_result(6, pitch=0.0, motion=estimated)])
