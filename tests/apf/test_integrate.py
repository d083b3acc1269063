"""Acceleration -> go: axes, rounding, limits, deadband, and the Tello's refusal rules (property test)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from schemas.tello import Go, go_refusal
from services.apf.guidance import compute_commands
from services.apf.integrate import CommandSettings, displacement, go_commands
from services.apf.model import build_target_model
from services.apf.settings import GuidanceSettings
from tests.apf.scene import mockup_observation

PAPER = CommandSettings()
PROPORTIONAL = CommandSettings(mode="proportional")


def go(d, dt=0.25, settings: CommandSettings = PAPER):
    commands, has = go_commands(np.array([d], dtype=float), np.array([dt]), settings)
    return tuple(int(v) for v in commands[0]) if has[0] else None


def test_displacement_is_v_dt_plus_half_a_dt_squared() -> None:
    d = displacement(np.array([[1.0, 0, 0]]), np.array([[0.0, 2.0, -4.0]]), np.array([0.5]))
    np.testing.assert_allclose(d, [[0.5, 0.25, -0.5]])


def test_paper_mode_minimum_moves_in_drone_axes() -> None:
    # APF (x, y, z) -> drone (x, -y, -z); every axis past the deadband is +-20 cm at 100 cm/s.
    assert go((0.01, -0.003, 0.0005)) == (20, 20, 0, 100)
    assert go((-0.3, 0.0, 0.004)) == (-20, 0, -20, 100)
    assert go((0.0015, 0.0, 0.0)) is None  # inside the 2 mm deadband: stuck
    assert go((0.0, 0.0, 0.0)) is None


def test_proportional_mode_clamps_to_the_tello_limits() -> None:
    assert go((0.30, 0.0, 0.0), settings=PROPORTIONAL) == (30, 0, 0, 100)
    assert go((0.005, 0.0, 0.0), settings=PROPORTIONAL) == (20, 0, 0, 80)
    assert go((9.0, -7.0, 0.0), settings=PROPORTIONAL) == (500, 500, 0, 100)
    assert go((0.3, 0.0, 0.0), dt=10.0, settings=PROPORTIONAL) == (30, 0, 0, 10)


def test_non_finite_input_gives_no_command() -> None:
    assert go((np.nan, 1.0, 1.0)) is None
    assert go((np.inf, 0.0, 0.0), settings=PROPORTIONAL) is None
    assert go((1.0, 1.0, 1.0), dt=np.nan) is None
    assert go((1.0, 1.0, 1.0), dt=0.0) is None


def test_settings_are_checked() -> None:
    with pytest.raises(ValueError, match="deadband_m"):
        CommandSettings(deadband_m=-1.0)


floats = st.floats(allow_nan=True, allow_infinity=True, width=64)


@settings(max_examples=300, deadline=None)
@given(
    velocity=arrays(np.float64, (4, 3), elements=floats),
    accel=arrays(np.float64, (4, 3), elements=floats),
    dt=arrays(np.float64, (4,), elements=st.floats(-1.0, 10.0) | st.just(np.nan)),
    mode=st.sampled_from(["paper", "proportional"]),
    deadband=st.floats(0.0, 0.5),
)
def test_every_generated_command_is_one_the_tello_accepts(velocity, accel, dt, mode, deadband) -> None:
    settings = CommandSettings(mode=mode, deadband_m=deadband)
    with np.errstate(all="ignore"):
        d = displacement(velocity, accel, dt)
    commands, has = go_commands(d, dt, settings)
    for row, ok in zip(commands, has, strict=True):
        x, y, z, speed = (int(v) for v in row)
        if ok:
            assert go_refusal(x, y, z, speed) is None
            Go(x_cm=x, y_cm=y, z_cm=z, speed_cmps=speed)
        else:
            assert (x, y, z, speed) == (0, 0, 0, 0)


@settings(max_examples=150, deadline=None)
@given(
    positions=arrays(np.float64, (5, 3), elements=st.floats(-1e6, 1e6) | st.sampled_from([np.nan, np.inf, 0.0])),
    velocities=arrays(np.float64, (5, 3), elements=st.floats(-50, 50) | st.just(np.nan)),
    mode=st.sampled_from(["paper", "proportional"]),
)
def test_field_plus_integration_never_makes_a_command_the_tello_refuses(positions, velocities, mode) -> None:
    settings = GuidanceSettings(command=CommandSettings(mode=mode))
    model = build_target_model([mockup_observation()])
    accel, commands, has = compute_commands(
        model, positions, velocities, np.ones(5, dtype=bool), np.full(5, 0.25), settings
    )
    assert np.isfinite(accel).all()
    for row in commands[has]:
        assert go_refusal(*(int(v) for v in row)) is None
