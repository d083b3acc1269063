"""The target's motion: its truth in the APF frame, and guidance's estimate (TargetMotion) judged against it.

Truth follows schemas.frames' `target` convention: the attitude is the rotation target body -> APF,
`WORLD_TO_APF @ R` for the world's body -> world rotation R (so `WORLD_TO_APF` at rest), and the angular
velocity is the world's turned into APF axes. The motion platform's angles are linear in time
(sim.world.Target), so `TargetTruth.at(t)` gives the exact truth at any instant, and each estimate is judged
at its own `capture_stamp_ns` (the cameras' clock, the lab's simulated time): the estimate is of the newest
frame that went into it, not of when it was published.

The attitude error is the angle of the rotation between truth and estimate, the smaller of the two the
body's half-turn symmetry about its z axis allows (schemas.frames: an estimator that cannot tell the two
docking faces apart picks one; both are docking faces). The rate error is the norm of the vector difference.
Both count only valid estimates captured SETTLE_S or more after the mission's start.

Pure: `MotionRecorder` is fed messages and times by the campaign (or a test) and keeps no clock of its own.
"""

from __future__ import annotations

import dataclasses
import math
import threading
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from schemas.frames import WORLD_TO_APF
from schemas.mission import TargetMotion
from sim.world import Target

SETTLE_S = 5.0
"""Seconds after the mission's start before estimates count: the estimator's first frames are its start-up."""
HALF_TURN_Z = np.diag([-1.0, -1.0, 1.0])
"""The body's symmetry (schemas.frames, `target`): a half turn about its z axis swaps the two docking faces."""
NO_ESTIMATE = "no estimate"


def rotation_from_xyzw(q: tuple[float, float, float, float] | np.ndarray) -> np.ndarray:
    """The rotation matrix of a quaternion (x, y, z, w), normalised first."""
    x, y, z, w = np.asarray(q, dtype=float) / float(np.linalg.norm(q))
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def rotation_angle(rotation: np.ndarray) -> float:
    """The angle (rad) of a rotation matrix, 0..pi."""
    return float(np.arccos(np.clip((np.trace(rotation) - 1.0) / 2.0, -1.0, 1.0)))


def attitude_error_rad(estimate: np.ndarray, truth: np.ndarray) -> float:
    """Angle between two attitudes (target -> APF), modulo the body's half-turn symmetry about z."""
    return min(rotation_angle((truth @ s).T @ estimate) for s in (np.eye(3), HALF_TURN_Z))


@dataclass(frozen=True)
class TruthSample:
    attitude: np.ndarray
    """Rotation target body -> APF (3, 3)."""
    angular_velocity_radps: np.ndarray
    """APF frame (3,)."""
    centroid_m: np.ndarray
    """APF frame (3,)."""


class TargetTruth:
    """The target's exact motion at any simulated time, from its state at `time_s` (a copy is kept)."""

    def __init__(self, target: Target, time_s: float = 0.0) -> None:
        self._target = dataclasses.replace(target)
        self._time_s = time_s

    def at(self, time_s: float) -> TruthSample:
        target = dataclasses.replace(self._target)
        target.step(time_s - self._time_s)  # the platform's angles are linear in time, either way
        return TruthSample(
            attitude=WORLD_TO_APF @ target.rotation,
            angular_velocity_radps=WORLD_TO_APF @ target.angular_velocity_world(),
            centroid_m=WORLD_TO_APF @ np.asarray(target.position_m, dtype=float),
        )


@dataclass(frozen=True)
class MotionError:
    """One valid estimate against the truth at its capture time."""

    time_s: float
    """Capture time, seconds after the mission's start."""
    attitude_deg: float
    rate_deg_s: float
    """Norm of the angular-velocity error, deg/s."""
    centroid_m: float
    estimate_dps: tuple[float, float, float]
    """The estimated angular velocity per APF axis, deg/s."""
    truth_dps: tuple[float, float, float]


def motion_error(message: TargetMotion, truth: TargetTruth, start_s: float) -> MotionError:
    capture_s = message.capture_stamp_ns * 1e-9
    true = truth.at(capture_s)
    estimate_w = np.asarray(message.angular_velocity_radps, dtype=float)
    return MotionError(
        time_s=capture_s - start_s,
        attitude_deg=math.degrees(attitude_error_rad(rotation_from_xyzw(message.attitude_xyzw), true.attitude)),
        rate_deg_s=math.degrees(float(np.linalg.norm(estimate_w - true.angular_velocity_radps))),
        centroid_m=float(np.linalg.norm(np.asarray(message.centroid_m, dtype=float) - true.centroid_m)),
        estimate_dps=tuple(float(v) for v in np.degrees(estimate_w)),  # type: ignore[arg-type]
        truth_dps=tuple(float(v) for v in np.degrees(true.angular_velocity_radps)),  # type: ignore[arg-type]
    )


def _rms(values: list[float]) -> float:
    return math.sqrt(sum(v * v for v in values) / len(values))


@dataclass
class MotionRecorder:
    """Every TargetMotion of one test (`on_motion`, a bus callback) and the figures of its valid ones."""

    truth: TargetTruth
    start_s: float | None = None
    """The mission's start, simulated seconds (set by the campaign when it sends `start`)."""
    messages: int = 0
    valid: int = 0
    errors: list[MotionError] = field(default_factory=list)
    """Each valid estimate's error, in arrival order (before the start too: the figure shows them)."""
    _pending: list[TargetMotion] = field(default_factory=list)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def on_motion(self, message: TargetMotion, _key: str = "") -> None:
        with self._lock:
            self.messages += 1
            if message.valid:
                self.valid += 1
                self._pending.append(message)

    def _judged(self) -> list[MotionError]:
        with self._lock:
            pending, self._pending = self._pending, []
        start = self.start_s or 0.0
        self.errors.extend(motion_error(m, self.truth, start) for m in pending)
        return self.errors

    def summary(self) -> dict:
        """summary.json's `target_motion` of the test: the counts, and the errors after SETTLE_S (deg, deg/s)."""
        errors = [e for e in self._judged() if e.time_s >= SETTLE_S]
        out: dict = {"messages": self.messages, "valid": self.valid, "counted": len(errors)}
        if not errors:
            out["estimate"] = NO_ESTIMATE
            return out
        out.update(
            rate_error_dps_rms=round(_rms([e.rate_deg_s for e in errors]), 3),
            attitude_error_deg_rms=round(_rms([e.attitude_deg for e in errors]), 3),
            attitude_error_deg_max=round(max(e.attitude_deg for e in errors), 3),
            centroid_error_m_rms=round(_rms([e.centroid_m for e in errors]), 4),
        )
        return out

    def plot(self, path: Path, end_s: float, title: str = "") -> None:
        """Attitude and rate error over time, and per APF axis the estimated rate against the truth's;
        `end_s` the test's last simulated second after the start (the truth is drawn up to it)."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        errors = self._judged()
        start = self.start_s or 0.0
        grid = np.linspace(0.0, max(end_s, 1.0), 400)
        truth = np.degrees([self.truth.at(start + t).angular_velocity_radps for t in grid])
        fig, axes = plt.subplots(5, 1, figsize=(8, 11), sharex=True)
        times = [e.time_s for e in errors]
        axes[0].plot(times, [e.attitude_deg for e in errors], ".", color="#b8412c", ms=3)
        axes[0].set_ylabel("attitude error\n(deg)")
        axes[1].plot(times, [e.rate_deg_s for e in errors], ".", color="#b8412c", ms=3)
        axes[1].set_ylabel("rate error\n(deg/s)")
        for k, name in enumerate("xyz"):
            ax = axes[2 + k]
            ax.plot(grid, truth[:, k], "-", color="#222222", lw=1.2, label="truth")
            ax.plot(times, [e.estimate_dps[k] for e in errors], ".", color="#3b6ea8", ms=3, label="estimate")
            ax.set_ylabel(f"w_{name} APF\n(deg/s)")
        axes[2].legend(loc="upper right", fontsize=8)
        for ax in axes:
            ax.axvline(SETTLE_S, color="#999999", lw=0.8, ls="--")
            ax.grid(alpha=0.3)
        axes[-1].set_xlabel("seconds since the mission's start (estimates at their capture time)")
        summary = self.summary()
        if "estimate" in summary:
            axes[0].text(0.5, 0.5, NO_ESTIMATE, transform=axes[0].transAxes, ha="center", va="center")
            headline = f"{NO_ESTIMATE} ({summary['messages']} TargetMotion, {summary['valid']} valid)"
        else:
            headline = (
                f"rate error {summary['rate_error_dps_rms']:.2f} deg/s RMS, attitude error "
                f"{summary['attitude_error_deg_rms']:.1f} deg RMS / {summary['attitude_error_deg_max']:.1f} max "
                f"after {SETTLE_S:g} s; {summary['valid']} of {summary['messages']} valid"
            )
        fig.suptitle(f"{title}\n{headline}" if title else headline, fontsize=10)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)


__all__ = [
    "NO_ESTIMATE",
    "SETTLE_S",
    "MotionError",
    "MotionRecorder",
    "TargetTruth",
    "attitude_error_rad",
    "motion_error",
    "rotation_from_xyzw",
]
