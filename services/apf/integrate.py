"""Acceleration -> Tello `go` commands (SPEC section 3, "Cycle").

Over each chaser's dt: d = v dt + a dt^2 / 2 (APF frame, metres), turned into the drone's body axes by
its heading (`schemas.frames.body_from_apf`; (x, -y, -z) for a drone yawed along APF +x) and converted
to centimetres. The Tello's limits below hold in the body frame, where the drone flies `go`. An axis whose |d| is below
the deadband is 0. Paper mode (default): every other axis is the minimum move, +-20 cm in its sign, at
100 cm/s. Proportional mode: each axis keeps its size, clamped to
[20, 500] cm, and the speed follows |d| / dt within [10, 100] cm/s. A chaser whose three axes are 0
gets no command (it is "stuck"); so does one with a non-finite input. By construction every command
passes schemas.tello.go_refusal.
"""

from __future__ import annotations

from typing import Annotated, Literal

import msgspec
import numpy as np
from msgspec import Meta

from schemas.frames import apf_from_body, body_from_apf
from schemas.tello import GO_AXIS_LIMIT_CM, GO_MIN_MOVE_CM, GO_SPEED_MAX_CMPS, GO_SPEED_MIN_CMPS

CommandMode = Literal["paper", "proportional"]

_M_PER_CM = 0.01


def apf_move_m(yaw_apf_rad: float | np.ndarray, go_axes_cm: np.ndarray) -> np.ndarray:
    """The APF displacement (m) a drone with this heading flies for `go` axes (cm): (3,) or (N, 3)."""
    return apf_from_body(yaw_apf_rad, np.asarray(go_axes_cm, dtype=np.float64) * _M_PER_CM)


def go_axes_cm(yaw_apf_rad: float, displacement_apf_m: np.ndarray) -> tuple[int, int, int]:
    """The `go` axes (whole cm, body frame) that fly an APF displacement, for a move the caller has sized.

    Turned by the heading, a move of the Tello's minimum along one APF axis can fall below it on every
    body axis (25 cm along APF x at 45 deg is (17.7, 17.7) cm), and the drone would refuse it. Such a
    move is scaled up, its direction kept, until its largest body axis is the minimum: holding instead
    would leave a yawed chaser unable to make the guard's retreat or a short way out to land at all,
    and the overshoot is at most a factor sqrt(2) on a 20 cm move. One past the axis limit is scaled
    down the same way. The guard and the landing move build their candidates in the body frame, so
    for them neither scaling changes the move they checked.
    """
    cm = body_from_apf(yaw_apf_rad, np.asarray(displacement_apf_m, dtype=np.float64).reshape(3)) / _M_PER_CM
    axes = [round(float(v)) for v in cm]
    largest_cm = float(np.abs(cm).max())
    too_short = all(abs(v) < GO_MIN_MOVE_CM for v in axes)
    if largest_cm > 0.0 and (too_short or max(abs(v) for v in axes) > GO_AXIS_LIMIT_CM):
        cm *= (GO_MIN_MOVE_CM if too_short else GO_AXIS_LIMIT_CM) / largest_cm
        axes = [round(float(v)) for v in cm]
    return axes[0], axes[1], axes[2]


PAPER_SPEED_CMPS = GO_SPEED_MAX_CMPS
"""Speed of every `go` in paper mode: the Tello's fastest, as the paper flew."""
MAX_SPEED_CMPS = GO_SPEED_MAX_CMPS
"""Ceiling of a proportional `go`'s speed: the Tello's own limit, nothing a lab chooses."""

MIN_HEIGHT_CM = 30
"""No Go takes a drone lower than this above the floor: a Tello's downward vision positioning works from
0.3 m up (its data sheet), and a drone flown into the floor reads height 0 and is down. The field knows no
floor: below a target 1 m up it flies chasers down 20 cm a move until they sit on it."""


class CommandSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """How a planned displacement becomes a Tello `go`."""

    mode: CommandMode = "paper"
    """paper: every moving axis is the minimum move at full speed; proportional: the displacement itself,
    clamped to the Tello's limits, at the speed that covers it in one cycle."""
    deadband_m: Annotated[float, Meta(ge=0.0, le=1.0)] = 0.002
    """Per-axis displacement below which the axis is 0 (and a chaser with three such axes is stuck)."""

    def __post_init__(self) -> None:
        if not (np.isfinite(self.deadband_m) and self.deadband_m >= 0):
            raise ValueError(f"Expected deadband_m >= 0, got {self.deadband_m} - at CommandSettings.deadband_m")


def displacement(velocities: np.ndarray, accelerations: np.ndarray, dt_s: np.ndarray) -> np.ndarray:
    """d = v dt + a dt^2 / 2 per chaser, (N, 3) metres in the APF frame; dt_s is (N,)."""
    dt = np.asarray(dt_s, dtype=np.float64).reshape(-1, 1)
    return velocities * dt + 0.5 * accelerations * dt * dt


def go_commands(
    displacement_m: np.ndarray,
    dt_s: np.ndarray,
    settings: CommandSettings,
    yaw_rad: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(commands (N, 4) int: x_cm, y_cm, z_cm, speed_cmps in drone axes; has_command (N,) bool).

    displacement_m (N, 3) APF; yaw_rad (N,) each drone's heading (`schemas.frames.yaw_from_quaternion`), None for
    drones yawed along APF +x. A drone with a non-finite input gets no command."""
    d = np.asarray(displacement_m, dtype=np.float64).reshape(-1, 3)
    dt = np.asarray(dt_s, dtype=np.float64).reshape(-1)
    yaw = np.zeros(len(d)) if yaw_rad is None else np.asarray(yaw_rad, dtype=np.float64).reshape(-1)
    with np.errstate(invalid="ignore", over="ignore"):  # inf - inf in the fast check just means "look closer"
        clean = bool(np.isfinite(d.sum() + dt.sum() + yaw.sum())) and dt.min(initial=1.0) > 0
    if not clean:
        finite = np.isfinite(d).all(axis=1) & np.isfinite(dt) & (dt > 0) & np.isfinite(yaw)
        d = np.where(finite[:, None], d, 0.0)
        dt = np.where(finite, dt, 1.0)
        yaw = np.where(finite, yaw, 0.0)
    # The limits are the drone's: deadband, minimum and clamp act on the body axes it flies.
    with np.errstate(over="ignore"):  # a displacement near the float limit turns to inf: clamped below
        d = body_from_apf(yaw, d)
    # An axis below the deadband is 0; sign(0) = 0 keeps an exact zero at 0 even with no deadband.
    moving = np.abs(d) >= settings.deadband_m
    sign = np.sign(d)
    sign *= moving
    out = np.empty((len(d), 4), dtype=np.int64)
    if settings.mode == "paper":
        out[:, :3] = sign * GO_MIN_MOVE_CM
        out[:, 3] = PAPER_SPEED_CMPS
    else:
        size_cm = np.clip(np.minimum(np.abs(d), GO_AXIS_LIMIT_CM / 100.0) * 100.0, GO_MIN_MOVE_CM, GO_AXIS_LIMIT_CM)
        out[:, :3] = np.rint(sign * size_cm)
        # A denormal dt would overflow to inf; any dt this short asks for the top speed anyway.
        speed = np.linalg.norm(out[:, :3], axis=1) / np.maximum(dt, 1e-9)
        out[:, 3] = np.clip(np.rint(speed), GO_SPEED_MIN_CMPS, MAX_SPEED_CMPS)
    has_command = sign.any(axis=1)
    if not has_command.all():
        out[~has_command] = 0
    return out, has_command


def above_floor(commands: np.ndarray, has_command: np.ndarray, heights_cm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The Gos (N, 4) with every downward part that would end below MIN_HEIGHT_CM dropped, and which still
    move (a Go left with no axis of the minimum move is none: the chaser is stuck there). heights_cm (N,):
    each drone's own height above the floor (its state's `h`), NaN where unknown (left as it is). A Go's z
    is up whatever the heading."""
    out = np.array(commands, dtype=np.int64, copy=True).reshape(-1, 4)
    moving = np.asarray(has_command, dtype=bool).copy()
    heights = np.asarray(heights_cm, dtype=np.float64).reshape(-1)
    with np.errstate(invalid="ignore"):
        low = moving & (out[:, 2] < 0) & (heights + out[:, 2] < MIN_HEIGHT_CM)
    out[low, 2] = 0
    # What is left must still be a Go a Tello accepts: one axis at least the minimum move.
    moving &= (np.abs(out[:, :3]) >= GO_MIN_MOVE_CM).any(axis=1)
    out[~moving] = 0
    return out, moving


__all__ = [
    "MIN_HEIGHT_CM",
    "CommandMode",
    "CommandSettings",
    "above_floor",
    "apf_move_m",
    "displacement",
    "go_axes_cm",
    "go_commands",
]
