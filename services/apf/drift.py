"""Drift monitor: tells an IMU failure (the paper's tests 3 and 7) from ordinary Tello inaccuracy.

A Tello flies each `go` by its own IMU; mocap sees where it really went. The monitor dead-reckons
each chaser from its first tracked position plus every move the drone confirmed (`ok`), and watches
the residual (tracked - dead-reckoned). A healthy drone's residual wanders by centimetres per move;
an IMU that drifts makes it grow steadily. More than `limit_m` of growth within `window_s` fails
the chaser, before the drift carries it into a panel or a neighbour.

A fix counts only if it arrived after the last confirmed move: an older one shows the drone where the
move began, and its residual is the whole move (a mocap feed that lags on a loaded machine would fail
healthy chasers that way).

A move stops at whatever lies under the drone: told to fly down through the floor (or onto the target's
top), a Tello stays on it. The reckoning is held above the surface the drone's time-of-flight sensor
ranges below it (its tracked height plus the range, APF z pointing down), so a drone the floor stopped is
not a drone whose IMU drifts; its horizontal reckoning, where an IMU's drift shows, is untouched.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.tello import DroneStatus


class DriftSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The drift check: a chaser whose tracked position leaves its confirmed moves fails (an IMU failure)."""

    enabled: bool = True
    """Off under `guidance = "paper"` whatever it says."""
    limit_m: Annotated[float, Meta(gt=0.0, le=100.0)] = 0.7
    """Growth of the residual (tracked - dead-reckoned position) within window_s that fails the chaser.
    Above what a healthy Tello does: its data sheet gives a hover accuracy of +-0.3 m horizontally, so two
    fixes of a drone holding still may lie 0.6 m apart, and each move adds a few per cent of scale error."""
    window_s: Annotated[float, Meta(gt=0.0, le=3600.0)] = 8.0
    """The time over which the residual's growth is measured."""

    def __post_init__(self) -> None:
        for name in ("limit_m", "window_s"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"Expected {name} > 0, got {value} - at DriftSettings.{name}")


@dataclass
class DriftMonitor:
    settings: DriftSettings
    reckoned: np.ndarray | None = None
    moves: dict[int, np.ndarray] = field(default_factory=dict)
    """Sent, not yet confirmed moves: command id -> APF displacement (m)."""
    residuals: deque[tuple[float, np.ndarray]] = field(default_factory=deque)
    confirmed_s: float = float("-inf")
    """When the last move was confirmed: fixes received until then predate it."""

    def sent(self, command_id: int, displacement_m: np.ndarray) -> None:
        self.moves[command_id] = np.asarray(displacement_m, dtype=float)

    def confirmed(self, command_id: int, ok: bool, now_s: float) -> None:
        move = self.moves.pop(command_id, None)
        if move is None or self.reckoned is None:
            return
        if ok:
            self.reckoned = self.reckoned + move
            self.confirmed_s = now_s
        else:
            # Where a refused or lost move left the drone is unknown: start again from the next fix.
            self.reckoned = None
            self.residuals.clear()

    def observe(
        self,
        position_m: np.ndarray,
        now_s: float,
        idle: bool,
        received_s: float | None = None,
        floor_z_m: float | None = None,
    ) -> str:
        """Feed a good fix (received at `received_s`, default now); returns a failure reason, or "" while
        the drone flies as told. `floor_z_m`: the APF z of the surface under the drone (module), if known.

        Only fixes taken while the drone is idle count: mid-move the residual is the unfinished move.
        """
        if not self.settings.enabled or not idle or not np.isfinite(position_m).all():
            return ""
        if (now_s if received_s is None else received_s) <= self.confirmed_s:
            return ""  # from before the last confirmed move
        if self.reckoned is None:
            self.reckoned = np.array(position_m, dtype=float)
            return ""
        if floor_z_m is not None and np.isfinite(floor_z_m) and self.reckoned[2] > floor_z_m:
            self.reckoned = np.array([self.reckoned[0], self.reckoned[1], floor_z_m])
        residual = np.asarray(position_m, dtype=float) - self.reckoned
        self.residuals.append((now_s, residual))
        while self.residuals and now_s - self.residuals[0][0] > self.settings.window_s:
            self.residuals.popleft()
        growth = max(float(np.linalg.norm(residual - r)) for _t, r in self.residuals)
        if growth > self.settings.limit_m:
            return f"IMU drift: {growth:.2f} m off its commanded moves within {self.settings.window_s:.0f} s"
        return ""


def surface_below_m(position_m: np.ndarray, status: DroneStatus | None) -> float | None:
    """The APF z of what the drone's time-of-flight sensor ranges under it (APF z points down), from its
    tracked position and its newest state; None before the drone has sent one."""
    if status is None or status.state_packets == 0 or status.tof_cm <= 0:
        return None
    return float(position_m[2]) + status.tof_cm / 100.0


__all__ = ["DriftMonitor", "DriftSettings", "surface_below_m"]
