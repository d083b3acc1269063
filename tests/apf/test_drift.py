"""The drift monitor: an IMU that drifts is told apart from a drone that flies as told."""

from __future__ import annotations

import msgspec
import numpy as np

from schemas.frames import WORLD_TO_APF
from services.apf.drift import DriftMonitor, DriftSettings, surface_below_m
from services.apf.settings import GuidanceSettings
from sim.drone import TelloDrone, lab_drone_params
from sim.sample_messages import status as drone_status
from sim.tello.sdk import drone_state
from tests.apf.scene import PointMassLab

SETTINGS = DriftSettings(limit_m=0.5, window_s=8.0)


def fly(monitor: DriftMonitor, drift_per_move_m: np.ndarray, moves: int = 30) -> str:
    true = np.zeros(3)
    now = 0.0
    reason = monitor.observe(true, now, idle=True)
    for command_id in range(moves):
        move = np.array([0.2, 0.0, 0.0]) if command_id % 2 == 0 else np.array([-0.2, 0.0, 0.0])
        monitor.sent(command_id, move)
        true = true + move + drift_per_move_m
        now += 0.5
        assert monitor.observe(true + 0.5, now, idle=False) == "", "mid-move fixes must not count"
        monitor.confirmed(command_id, ok=True, now_s=now)
        reason = monitor.observe(true, now + 0.1, idle=True)
        if reason:
            return reason
    return reason


def test_a_drone_that_flies_as_told_with_centimetre_errors_is_healthy() -> None:
    rng = np.random.default_rng(0)
    monitor = DriftMonitor(SETTINGS)
    true, now = np.zeros(3), 0.0
    monitor.observe(true, now, idle=True)
    for command_id in range(200):
        move = rng.choice([-0.2, 0.0, 0.2], 3)
        monitor.sent(command_id, move)
        true = true + move + rng.normal(0, 0.02, 3)  # a Tello's ordinary error per move
        now += 0.5
        monitor.confirmed(command_id, ok=True, now_s=now)
        assert monitor.observe(true, now + 0.05, idle=True) == ""
    assert len(monitor.residuals) > 1  # the fixes were counted, not skipped


def test_steady_drift_fails_within_the_window() -> None:
    reason = fly(DriftMonitor(SETTINGS), np.array([0.0, 0.06, 0.0]))
    assert reason.startswith("IMU drift: ") and "within 8 s" in reason


def test_a_lost_move_restarts_dead_reckoning_instead_of_blaming_the_imu() -> None:
    monitor = DriftMonitor(SETTINGS)
    monitor.observe(np.zeros(3), 0.0, idle=True)
    monitor.sent(1, np.array([0.2, 0.0, 0.0]))
    monitor.confirmed(1, ok=False, now_s=0.5)
    assert monitor.reckoned is None
    assert monitor.observe(np.array([3.0, 0.0, 0.0]), 1.0, idle=True) == ""
    assert monitor.observe(np.array([3.0, 0.0, 0.0]), 2.0, idle=True) == ""


def test_a_fix_from_before_the_last_confirmed_move_does_not_count() -> None:
    """A lagging mocap feed: the drone flew its move as told, but the newest fix still shows where the
    move began. Paired with the move, that fix looks like the whole move gone astray."""
    monitor = DriftMonitor(SETTINGS)
    monitor.observe(np.zeros(3), 0.0, idle=True)
    start = np.zeros(3)
    for command_id, move in enumerate([np.array([0.0, 0.4, 0.4]), np.array([0.0, -0.4, -0.4])]):
        monitor.sent(command_id, move)
        monitor.confirmed(command_id, ok=True, now_s=1.0 + command_id)
        stale = monitor.observe(start, 1.2 + command_id, idle=True, received_s=0.9 + command_id)
        assert stale == "", "a fix received before the confirmation must wait for a newer one"
        start = start + move
        assert monitor.observe(start, 1.3 + command_id, idle=True, received_s=1.25 + command_id) == ""
    # the same stale fix counted as fresh is exactly the false failure
    monitor.sent(9, np.array([0.0, 0.4, 0.4]))
    monitor.confirmed(9, ok=True, now_s=3.0)
    assert monitor.observe(start, 3.2, idle=True, received_s=3.1).startswith("IMU drift")


def test_ideal_drones_never_trip_it_in_the_closed_loop() -> None:
    lab = PointMassLab({"d1": (1.9, 0.7, -0.6), "d2": (-1.7, 0.5, -0.4)}, settings=GuidanceSettings(drift=SETTINGS))
    lab.run(max_s=120.0)
    assert lab.guidance.summary is not None
    assert {c.outcome for c in lab.guidance.summary.chasers} == {"docked"}


def _flown(moves_cm: list[tuple[int, int, int]], imu_drift_mps: float, floor_known: bool) -> str:
    """The lab's flight model (sim.drone, a lab Tello yawed along world +x) flies `moves_cm` one after the
    other; the monitor reckons them and sees the drone's true position (mocap) and its state's ToF."""
    params = lab_drone_params(np.random.default_rng(5), initial_yaw_deg=0.0, yaw_drift_dps=0.0)
    drone = TelloDrone("d1", (0.0, 0.0, -1.0), np.random.default_rng(5), floor_z_m=-1.0, params=params)
    drone.faults.imu_drift_mps = imu_drift_mps
    monitor, now, dt = DriftMonitor(SETTINGS), 0.0, 0.01

    def settle(seconds: float) -> None:
        nonlocal now
        end = now + seconds
        while drone.busy or now < end:
            drone.step(dt)
            now += dt
        drone.take_replies()

    drone.takeoff()
    settle(1.0)
    reason = ""
    for command_id, move in enumerate(moves_cm):
        monitor.sent(command_id, WORLD_TO_APF @ np.array(move, dtype=float) / 100.0)
        drone.go(*move, 50)
        settle(0.5)
        monitor.confirmed(command_id, ok=True, now_s=now)
        now += 0.05
        position = WORLD_TO_APF @ drone.position_m
        status = msgspec.structs.replace(drone_status("d1"), tof_cm=drone_state(drone).tof, state_packets=1)
        floor = surface_below_m(position, status) if floor_known else None
        reason = monitor.observe(position, now, idle=True, floor_z_m=floor) or reason
    return reason


DOWN_INTO_THE_FLOOR = [(20 if k % 2 else -20, 0, -30) for k in range(12)]
"""0.8 m up, then 3.6 m down in 30 cm steps: the floor stops the drone after the third."""


def test_a_drone_the_floor_stopped_is_not_drifting() -> None:
    assert _flown(DOWN_INTO_THE_FLOOR, 0.0, floor_known=True) == ""
    # Reckoned through the floor, the same healthy flight reads as an IMU failure.
    assert _flown(DOWN_INTO_THE_FLOOR, 0.0, floor_known=False).startswith("IMU drift")


def test_imu_drift_still_fails_a_drone_with_its_floor_known() -> None:
    level = [(20 if k % 2 else -20, 20 if k % 4 < 2 else -20, 0) for k in range(40)]
    assert _flown(level, 0.0, floor_known=True) == ""
    assert _flown(level, 0.05, floor_known=True).startswith("IMU drift"), "the paper's test 7 drift (imu:d3)"
    assert _flown(DOWN_INTO_THE_FLOOR + level, 0.05, floor_known=True).startswith("IMU drift"), "and on the floor"


def test_the_floor_holds_the_reckoning_only_where_it_would_pass_below_it() -> None:
    monitor = DriftMonitor(SETTINGS)
    monitor.observe(np.array([0.0, 0.0, 0.5]), 0.0, idle=True)
    monitor.sent(1, np.array([0.2, 0.0, 0.3]))
    monitor.confirmed(1, ok=True, now_s=1.0)
    assert monitor.observe(np.array([0.2, 0.0, 0.6]), 1.1, idle=True, floor_z_m=0.7) == ""
    np.testing.assert_allclose(monitor.reckoned, [0.2, 0.0, 0.7]), "down to the floor, not 0.1 m through it"
    monitor.sent(2, np.array([0.0, 0.0, -0.3]))
    monitor.confirmed(2, ok=True, now_s=2.0)
    monitor.observe(np.array([0.2, 0.0, 0.4]), 2.1, idle=True, floor_z_m=0.7)
    np.testing.assert_allclose(monitor.reckoned, [0.2, 0.0, 0.4]), "above the floor it reckons as before"
