"""Acceleration -> Tello `go` commands (SPEC section 3, "Cycle").

Over each chaser's dt: d = v dt + a dt^2 / 2 (APF frame, metres), converted to centimetres in drone axes
(x, -y, -z). An axis whose |d| is below the deadband is 0. Paper mode (default): every other axis is the
minimum move, +-20 cm in its sign, at 100 cm/s. Proportional mode: each axis keeps its size, clamped to
[20, 500] cm, and the speed follows |d| / dt within [10, 100] cm/s. A chaser whose three axes are 0
gets no command (it is "stuck"); so does one with a non-finite input. By construction every command
passes schemas.tello.go_refusal.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from schemas.tello import GO_AXIS_LIMIT_CM, GO_MIN_MOVE_CM, GO_SPEED_MAX_CMPS, GO_SPEED_MIN_CMPS

CommandMode = Literal["paper", "proportional"]

APF_TO_DRONE = np.array([1.0, -1.0, -1.0])
"""Drone axes (x forward, y left, z up) of an APF vector, for a drone yawed along APF +x."""


@dataclass(frozen=True)
class CommandSettings:
    mode: CommandMode = "paper"
    deadband_m: float = 0.002
    """Per-axis displacement below which the axis is 0 (and a chaser with three such axes is stuck)."""
    paper_speed_cmps: int = GO_SPEED_MAX_CMPS
    max_speed_cmps: int = GO_SPEED_MAX_CMPS

    def __post_init__(self) -> None:
        if not (np.isfinite(self.deadband_m) and self.deadband_m >= 0):
            raise ValueError(f"Expected deadband_m >= 0, got {self.deadband_m} - at CommandSettings.deadband_m")
        for name in ("paper_speed_cmps", "max_speed_cmps"):
            value = getattr(self, name)
            if not GO_SPEED_MIN_CMPS <= value <= GO_SPEED_MAX_CMPS:
                raise ValueError(
                    f"Expected {name} in [{GO_SPEED_MIN_CMPS}, {GO_SPEED_MAX_CMPS}], got {value} - at CommandSettings"
                )


def displacement(velocities: np.ndarray, accelerations: np.ndarray, dt_s: np.ndarray) -> np.ndarray:
    """d = v dt + a dt^2 / 2 per chaser, (N, 3) metres in the APF frame; dt_s is (N,)."""
    dt = np.asarray(dt_s, dtype=np.float64).reshape(-1, 1)
    return velocities * dt + 0.5 * accelerations * dt * dt


def go_commands(
    displacement_m: np.ndarray, dt_s: np.ndarray, settings: CommandSettings
) -> tuple[np.ndarray, np.ndarray]:
    """(commands (N, 4) int: x_cm, y_cm, z_cm, speed_cmps in drone axes; has_command (N,) bool)."""
    d = np.asarray(displacement_m, dtype=np.float64).reshape(-1, 3)
    dt = np.asarray(dt_s, dtype=np.float64).reshape(-1)
    with np.errstate(invalid="ignore", over="ignore"):  # inf - inf in the fast check just means "look closer"
        clean = bool(np.isfinite(d.sum() + dt.sum())) and dt.min(initial=1.0) > 0
    if not clean:
        finite = np.isfinite(d).all(axis=1) & np.isfinite(dt) & (dt > 0)
        d = np.where(finite[:, None], d, 0.0)
        dt = np.where(finite, dt, 1.0)
    # An axis below the deadband is 0; sign(0) = 0 keeps an exact zero at 0 even with no deadband.
    moving = np.abs(d) >= settings.deadband_m
    sign = np.sign(d * APF_TO_DRONE)
    sign *= moving
    out = np.empty((len(d), 4), dtype=np.int64)
    if settings.mode == "paper":
        out[:, :3] = sign * GO_MIN_MOVE_CM
        out[:, 3] = settings.paper_speed_cmps
    else:
        size_cm = np.clip(np.minimum(np.abs(d), GO_AXIS_LIMIT_CM / 100.0) * 100.0, GO_MIN_MOVE_CM, GO_AXIS_LIMIT_CM)
        out[:, :3] = np.rint(sign * size_cm)
        # A denormal dt would overflow to inf; any dt this short asks for the top speed anyway.
        speed = np.linalg.norm(out[:, :3], axis=1) / np.maximum(dt, 1e-9)
        out[:, 3] = np.clip(np.rint(speed), GO_SPEED_MIN_CMPS, settings.max_speed_cmps)
    has_command = sign.any(axis=1)
    if not has_command.all():
        out[~has_command] = 0
    return out, has_command


__all__ = ["APF_TO_DRONE", "CommandMode", "CommandSettings", "displacement", "go_commands"]
