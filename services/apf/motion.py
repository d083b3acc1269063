"""The target's motion from the time series of fused detections: attitude, angular velocity and centroid,
and their prediction to when a command takes effect. Pure: times are passed in, nothing is read from a clock.

Two stages, each a least-squares fit:

1. Per fused frame, `fit_pose`: the pose (R, target body -> APF per `schemas.frames`; centroid c) that puts
   every point on the surface of the part it was detected as (the mock-up's boxes in the body frame,
   `MockupModel`), by Gauss-Newton on the points' signed distances to those boxes, each weighted by its
   expected error along the surface normal (`fusion.normal_sigma`), Huber beyond 1.5 sigma and gated
   beyond `point_gate_m`. A 5-point detection reads whatever surface its pixels hit (a tilted body's
   corners land on its top face or miss it): a point-to-surface residual takes such a point as it is,
   where a point-to-point pairing (P2..P5 to a face's corners) would be wrong whenever the box is turned.
   The panels' centres, 1.05 m apart, fix the span direction (body y); the antenna and the thruster fix
   the sign of z. The fit starts from the filter's prediction, so continuity picks between the box's
   poses that fit alike (a half turn about body z swaps the two docking faces and nothing else); when
   the antenna or thruster is seen, the two poses flipped about body x or y are tried too and taken if
   they fit clearly better. Without a prediction (the first frames, or after the fit has failed
   `reacquire_frames` times in a row) it starts from a coarse grid over every attitude, ties going to the
   pose nearest the target at rest.
2. Over the frames of the last `window_s`, `MotionFilter`: a sliding-window fit of a steady precession,
   R(t) = exp([w_s] tau) R_r exp([w_b] tau), tau = t - t_r: a constant rotation in the APF frame composed
   with a constant one in the body frame. That is the torque-free motion of an axially symmetric body and
   exactly what a turntable carrying a pitch or a roll axis does (yaw with pitch, yaw with roll; one rate
   alone is w_b = 0); a constant angular velocity would lag a precessing axis by half the window times
   its turn rate (0.65 deg/s at 5 + 5 deg/s over 3 s), above the 0.5 deg/s the issue asks. A window
   fit rather than a recursive (multiplicative EKF) one: it re-linearises on every frame, so a bad first
   guess is forgotten with the window instead of biasing the state, and a frame that fits badly (a wrong
   local minimum of stage 1) is down-weighted by a Huber weight on its attitude residual. Each frame
   counts by the information of its new points only (a camera's frame fused again on the next cycle
   adds nothing), and the sigmas come from the fit's covariance scaled by its chi-square, so a model
   that fits worse than its weights say reports that. The split of the motion into w_s and w_b is not
   unique for a single rate (any share of a fixed-axis rotation may sit in either): a weak prior on w_b
   picks one without changing the angular velocity w_s + R w_b. The centroid is a constant-velocity
   least-squares line over the same window.

The estimate is valid once the window holds `min_frames` frames over `min_span_s` and its sigmas are
below `max_attitude_sigma_deg` and `max_rate_sigma_dps`; `MotionTracker` keeps it between cycles and
maps the cameras' clock onto the service's.
"""

from __future__ import annotations

import functools
import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.frames import WORLD_TO_APF
from schemas.vision import TargetObservation
from services.apf import rotation
from services.apf.fusion import FusedPoints, FusionSettings, collect_points, normal_sigma, outlier_detections

Size = Annotated[float, Meta(gt=0.0, le=100.0)]
REST_ATTITUDE = WORLD_TO_APF
"""The target at rest (no yaw, pitch or roll): its body axes are the world's, so target -> APF is this."""
_HALF_TURN_X = np.diag([1.0, -1.0, -1.0])
_HALF_TURN_Y = np.diag([-1.0, 1.0, -1.0])


class MotionSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The target's motion estimate (attitude, rates, centroid) and the mock-up's shape it fits."""

    enabled: bool = True
    """Estimate the motion and publish it (TargetMotion); False: neither, and the ports stay fixed."""
    window_s: Annotated[float, Meta(gt=0.0, le=60.0)] = 9.0
    """The frames of this long before the newest make the estimate: 18 per camera at the paper's 2 FPS.
    The rate's noise falls as the window's length to the power 1.5 and the precession model follows the
    axis's turn over it (45 deg at 5 + 5 deg/s); the cost grows with it. On the calibrated detections
    (bench/apf.py --motion-suite, tuning seeds of docs/decisions/0008) 6 s gave 0.91 deg/s RMS over the
    tumble suite's rates, 9 s 0.78, 12 s 0.72 for a third more points again."""
    min_frames: Annotated[int, Meta(ge=2, le=1000)] = 4
    """Fewer frames in the window: not valid."""
    min_span_s: Annotated[float, Meta(ge=0.0, le=60.0)] = 1.5
    """The window's frames must span at least this long before the rates mean anything."""
    max_attitude_sigma_deg: Annotated[float, Meta(gt=0.0, le=180.0)] = 5.0
    """Not valid while the attitude's one-sigma is above this (the issue's 5 deg)."""
    max_rate_sigma_dps: Annotated[float, Meta(gt=0.0, le=100.0)] = 1.5
    """Not valid while the angular velocity's one-sigma is above this: a port 0.44 m out then moves
    at most 3.5 cm more or less than predicted over the 3 s final approach."""
    lost_s: Annotated[float, Meta(gt=0.0, le=60.0)] = 2.0
    """No fused frame for this long: the estimate is dropped and starts afresh."""
    response_s: Annotated[float, Meta(ge=0.0, le=10.0)] = 0.5
    """The Tello's response to a Go and the first part of its move, beyond the cycle: a command takes
    effect about mission.cycle_s + response_s after the cycle that sends it, which is when guidance
    predicts the target's pose to."""
    point_gate_m: Annotated[float, Meta(gt=0.0, le=5.0)] = 0.1
    """A point further than this from the fitted surface does not count in the pose fit."""
    reacquire_frames: Annotated[int, Meta(ge=1, le=1000)] = 3
    """After this many frames in a row with fewer than half their body points within the gate, the pose
    is searched for afresh over every attitude."""
    panel_size_m: tuple[Size, Size, Size] = (0.3, 0.6, 0.02)
    """Each solar panel: x depth, y span, z thickness (body frame)."""
    panel_gap_m: Annotated[float, Meta(ge=0.0, le=10.0)] = 0.05
    """Between the body's +-y faces and the panels."""
    antenna_size_m: tuple[Size, Size, Size] = (0.04, 0.04, 0.15)
    """The antenna on the body's +z face."""
    thruster_size_m: tuple[Size, Size, Size] = (0.1, 0.1, 0.08)
    """The thruster on the body's -z face."""

    @property
    def max_attitude_sigma_rad(self) -> float:
        return math.radians(self.max_attitude_sigma_deg)

    @property
    def max_rate_sigma_radps(self) -> float:
        return math.radians(self.max_rate_sigma_dps)


# ---- the mock-up's shape, body frame ---------------------------------------------------------------


@dataclass(frozen=True)
class MockupModel:
    """The mock-up's parts as boxes in the body frame: body, panel +y, panel -y, antenna, thruster."""

    centres: np.ndarray
    halves: np.ndarray
    candidates: np.ndarray
    """(4, 2) per part code (fusion.PART_CODES), the two boxes a point of that part may lie on."""

    @classmethod
    def of(cls, body_size_m: Sequence[float], settings: MotionSettings) -> MockupModel:
        bx, by, bz = (s / 2 for s in body_size_m)
        px, py, pz = (s / 2 for s in settings.panel_size_m)
        ax, ay, az = (s / 2 for s in settings.antenna_size_m)
        tx, ty, tz = (s / 2 for s in settings.thruster_size_m)
        span = by + settings.panel_gap_m + py
        centres = np.array([[0, 0, 0], [0, span, 0], [0, -span, 0], [0, 0, bz + az], [0, 0, -bz - tz]], float)
        halves = np.array([[bx, by, bz], [px, py, pz], [px, py, pz], [ax, ay, az], [tx, ty, tz]], float)
        return cls(centres, halves, np.array([[0, 0], [1, 2], [3, 3], [4, 4]]))

    def distance(self, q: np.ndarray, part: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distances (..., N) of body-frame points q (..., N, 3) to the nearer of their part's
        boxes, and its outward unit gradient (..., N, 3). A part's two boxes are the panels, one the
        other mirrored about the body's x-z plane: the nearer is the one on the point's side of that
        plane, the one whose centre is nearer."""
        box = self.candidates[part, 0]
        other = self.candidates[part, 1]
        two = box != other
        if two.any():
            to_first = ((q - self.centres[box]) ** 2).sum(axis=-1)
            to_other = ((q - self.centres[other]) ** 2).sum(axis=-1)
            box = np.where(two & (to_other < to_first), other, box)
        return _box_distance(q, self.centres[box], self.halves[box])


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise a x b of (N, 3) arrays (np.cross's axis handling costs more than the product here)."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _box_distance(q: np.ndarray, centre: np.ndarray, half: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    rel = q - centre
    sign = np.where(rel < 0.0, -1.0, 1.0)
    excess = np.abs(rel) - half
    out = np.maximum(excess, 0.0)
    outside = np.sqrt((out * out).sum(axis=-1))
    d = outside + np.minimum(excess.max(axis=-1), 0.0)
    # Outside: along the way out; inside: the normal of the face nearest.
    grad = out * sign / np.maximum(outside, 1e-12)[..., None]
    inside = outside <= 1e-12
    if inside.any():
        face = np.argmax(excess, axis=-1)
        one_hot = (np.arange(3) == face[..., None]) * sign
        grad = np.where(inside[..., None], one_hot, grad)
    return d, grad


@functools.cache
def _grid() -> np.ndarray:
    """(M, 3, 3) attitudes every 30 deg of yaw, pitch and roll about the rest attitude."""
    yaw, pitch, roll = np.meshgrid(
        np.radians(np.arange(0, 360, 30)), np.radians(np.arange(-90, 91, 30)), np.radians(np.arange(0, 360, 30))
    )
    axes = np.eye(3)
    turn = (
        rotation.exp(yaw.reshape(-1, 1) * axes[2])
        @ rotation.exp(pitch.reshape(-1, 1) * axes[1])
        @ rotation.exp(roll.reshape(-1, 1) * axes[0])
    )
    return REST_ATTITUDE @ turn


# ---- stage 1: one frame's pose -------------------------------------------------------------------


@dataclass(frozen=True)
class PoseFit:
    attitude: np.ndarray
    centroid: np.ndarray
    residual_m: np.ndarray
    """(N,) signed distance of every point to its part's surface."""
    sigma_m: np.ndarray
    """(N,) its expected error along the surface normal."""
    info: np.ndarray
    """(6, 6) information of (attitude, centroid) from the frame's new points (Schur-complemented below)."""
    cost: float
    """Mean truncated squared residual (m^2): min(r, point_gate)^2."""
    inliers: float
    """Share of the points within point_gate_m."""


def fit_pose(
    fused: FusedPoints,
    mockup: MockupModel,
    start: np.ndarray,
    centroid: np.ndarray,
    motion: MotionSettings,
    fusion: FusionSettings,
    iterations: int = 8,
    prior_sigma: tuple[float, float] = (0.3, 0.3),
) -> PoseFit:
    """The pose that puts the points on their parts' surfaces, from `start` (R) and `centroid` (module).

    prior_sigma: (rad, m) a weak pull towards the start, so a frame that cannot fix a direction (one face
    seen, nothing else) keeps the start's there instead of wandering; not counted in `info`."""
    p, part = fused.points, fused.part
    r_mat, c = np.array(start, dtype=float), np.array(centroid, dtype=float)
    prior = np.diag([1 / prior_sigma[0] ** 2] * 3 + [1 / prior_sigma[1] ** 2] * 3)
    gate = motion.point_gate_m
    for _ in range(iterations):
        d, _n, _sigma, w, jac = _linearise(p, part, r_mat, c, mockup, fused, fusion, gate)
        pull = np.concatenate([rotation.log(r_mat @ start.T), c - centroid])
        h = jac.T @ (w[:, None] * jac) + prior
        g = jac.T @ (w * d) + prior @ pull
        step = -np.linalg.solve(h, g)
        r_mat = rotation.exp(step[:3]) @ r_mat
        c = c + step[3:]
        if float(np.abs(step).max()) < 1e-6:
            break
    d, _normals, sigma, w, jac = _linearise(p, part, r_mat, c, mockup, fused, fusion, gate)
    new = fused.new
    info = jac[new].T @ (w[new, None] * jac[new])
    truncated = np.minimum(np.abs(d), gate)
    cost = float((truncated**2).mean()) if len(d) else math.inf
    inliers = float((np.abs(d) < gate).mean()) if len(d) else 0.0
    return PoseFit(r_mat, c, d, sigma, info, cost, inliers)


def _linearise(p, part, r_mat, c, mockup, fused, fusion, gate):  # type: ignore[no-untyped-def]
    v = p - c
    d, grad = mockup.distance(v @ r_mat, part)
    n = grad @ r_mat.T
    sigma = normal_sigma(fused, n, fusion)
    w = 1.0 / sigma**2
    big = np.abs(d) > 1.5 * sigma
    w = np.where(big, w * 1.5 * sigma / np.maximum(np.abs(d), 1e-12), w)
    if (np.abs(d) <= gate).sum() >= 6:
        w = np.where(np.abs(d) > gate, 0.0, w)
    jac = np.concatenate([_cross(n, v), -n], axis=1)
    return d, n, sigma, w, jac


def grid_start(fused: FusedPoints, mockup: MockupModel, centroid: np.ndarray, gate: float, keep: int) -> np.ndarray:
    """The `keep` attitudes of the coarse grid whose truncated residual at `centroid` is least."""
    grid = _grid()
    q = (fused.points - centroid) @ grid  # (M, N, 3): R^T v for each attitude
    d, _ = mockup.distance(q, fused.part)
    cost = np.minimum(np.abs(d), gate * 2).__pow__(2).mean(axis=1)
    return grid[np.argsort(cost)[:keep]]


def acquire(
    fused: FusedPoints,
    mockup: MockupModel,
    centroid: np.ndarray,
    prior: np.ndarray,
    motion: MotionSettings,
    fusion: FusionSettings,
) -> PoseFit:
    """The best pose from the coarse grid; of the poses that fit alike, the one nearest `prior`."""
    fits = [
        fit_pose(fused, mockup, start, centroid, motion, fusion, prior_sigma=(3.0, 0.3))
        for start in grid_start(fused, mockup, centroid, motion.point_gate_m, keep=6)
    ]
    best = min(f.cost for f in fits)
    alike = [f for f in fits if f.cost <= best * 1.15 + 1e-6]
    return min(alike, key=lambda f: rotation.angle_between(f.attitude, prior))


# ---- stage 2: the window ---------------------------------------------------------------------------


@dataclass(frozen=True)
class MotionEstimate:
    """The target's motion as of `t_s` (capture time of the newest frame, the cameras' clock, s)."""

    valid: bool
    t_s: float
    attitude: np.ndarray
    """(3, 3) target body -> APF at t_s."""
    omega_space: np.ndarray
    """w_s: the part of the rotation constant in the APF frame (rad/s)."""
    omega_body: np.ndarray
    """w_b: the part constant in the body frame (rad/s)."""
    centroid: np.ndarray
    velocity: np.ndarray
    attitude_sigma_rad: float
    rate_sigma_radps: float
    frames: int
    cameras: tuple[str, ...] = ()

    @property
    def angular_velocity(self) -> np.ndarray:
        """The body's angular velocity at t_s, APF frame."""
        return self.omega_space + self.attitude @ self.omega_body

    def predict(self, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """(R, c) at t_s by the precession model and the centroid's velocity."""
        tau = t_s - self.t_s
        r_mat = rotation.exp(self.omega_space * tau) @ self.attitude @ rotation.exp(self.omega_body * tau)
        return r_mat, self.centroid + self.velocity * tau

    def angular_velocity_at(self, t_s: float) -> np.ndarray:
        r_mat, _ = self.predict(t_s)
        return self.omega_space + r_mat @ self.omega_body


def concat(frames: Sequence[FusedPoints]) -> FusedPoints:
    """One FusedPoints of several (detections renumbered)."""
    offsets = np.cumsum([0] + [len(f.detections) for f in frames[:-1]])
    return FusedPoints(
        max(f.t_s for f in frames),
        np.concatenate([f.points for f in frames]),
        np.concatenate([f.part for f in frames]),
        np.concatenate([f.ray for f in frames]),
        np.concatenate([f.range_m for f in frames]),
        np.concatenate([f.hole_scale for f in frames]),
        np.concatenate([f.detection + o for f, o in zip(frames, offsets, strict=True)]),
        np.concatenate([f.new for f in frames]),
        np.concatenate([f.time_s for f in frames]),
        [d for f in frames for d in f.detections],
        tuple(sorted({c for f in frames for c in f.cameras})),
    )


def _anonymous(points: FusedPoints) -> FusedPoints:
    points.detection = np.zeros(len(points), dtype=np.int64)
    points.detections = []
    return points


class WindowFit:
    """The sliding-window precession fit over every point of the window's frames (module, stage 2)."""

    OMEGA_BODY_PRIOR_RADPS = math.radians(3.0)
    """The prior on w_b that makes the split unique. Each extra rate the data must fix costs noise in
    the rate at the window's end (the precession shows only as the axis's slow turn), so w_b is held
    to the size of the platform's second rate: a single rate goes to w_s at the noise of a constant
    angular velocity fit, and a second one of a few deg/s is followed."""
    OMEGA_PRIOR_RADPS = math.radians(90.0)
    """A prior on w_s wide enough to say nothing but keep the first frames' fit well posed."""
    VELOCITY_PRIOR_MPS = 0.2
    """The centroid's velocity prior: the platform holds it; a drift shows within the window."""
    STEP_TOLERANCE = 2e-3
    """A Gauss-Newton step below this (rad, rad/s, m, m/s on every axis) ends the fit."""

    def __init__(self, settings: MotionSettings, fusion: FusionSettings, mockup: MockupModel) -> None:
        self.settings, self.fusion, self.mockup = settings, fusion, mockup
        self.frames: deque[FusedPoints] = deque()
        self.state: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None
        """R_r, w_s, w_b, c_r, v at t_r."""
        self.t_r = 0.0
        self.estimate: MotionEstimate | None = None
        self.last_residual: tuple[FusedPoints, np.ndarray] | None = None
        """The window's points and their residuals at the last solve."""
        self._points: FusedPoints | None = None
        """Every point of the window's frames, in their order (kept as frames join and leave)."""

    def reset(self) -> None:
        self.frames.clear()
        self.state, self.estimate, self.last_residual, self._points = None, None, None, None

    def start(self, frames: Sequence[FusedPoints], attitude: np.ndarray, centroid: np.ndarray) -> None:
        """Begin at a pose found at the newest of `frames`, at rest."""
        self.frames = deque(sorted(frames, key=lambda f: f.t_s))
        self.t_r = self.frames[-1].t_s
        self.state = (attitude.copy(), np.zeros(3), np.zeros(3), centroid.copy(), np.zeros(3))
        self._points = None

    def add(self, frame: FusedPoints) -> None:
        """One camera frame's points (all on its capture time); moves t_r to the newest frame."""
        self.frames.append(frame)
        if self._points is not None:
            self._points = _anonymous(concat([self._points, frame]))
        if frame.t_s > self.t_r and self.state is not None:
            r_mat, w_s, w_b, c, v = self.state
            tau = frame.t_s - self.t_r
            self.state = (rotation.exp(w_s * tau) @ r_mat @ rotation.exp(w_b * tau), w_s, w_b, c + v * tau, v)
            self.t_r = frame.t_s
        limit = self.t_r - self.settings.window_s
        if any(f.t_s < limit for f in self.frames):
            self.frames = deque(f for f in self.frames if f.t_s >= limit)
            if self._points is not None:
                # A point's time is its frame's: the same rows as the frames left.
                self._points = self._points.subset(self._points.time_s >= limit)

    def points(self) -> FusedPoints:
        """Every point of the window's frames, in order (`concat`, without the detections: the window
        fits points, and a list of every detection it ever held would only grow)."""
        if self._points is None:
            self._points = _anonymous(concat(list(self.frames)))
        return self._points

    def relabel(self, flip: np.ndarray) -> None:
        """The body's axes turned by `flip` (a symmetry the fit resolved late): R -> R flip."""
        if self.state is not None:
            r_mat, w_s, w_b, c, v = self.state
            self.state = (r_mat @ flip, w_s, flip.T @ w_b, c, v)

    def cost(self) -> float:
        """Mean truncated squared residual of the window's points at the current state."""
        pts = self.points()
        d = self._residuals(pts, self.state)[0]  # type: ignore[arg-type]
        return float((np.minimum(np.abs(d), self.settings.point_gate_m) ** 2).mean())

    def _residuals(self, pts: FusedPoints, state: tuple) -> tuple[np.ndarray, ...]:  # type: ignore[type-arg]
        r_mat, w_s, w_b, c, v = state
        tau = pts.time_s - self.t_r
        # Points come in frames, each on one capture time, in order: one rotation per frame.
        starts = np.flatnonzero(np.concatenate([[True], tau[1:] != tau[:-1]])) if len(tau) else np.zeros(0, int)
        frame_tau = tau[starts]
        index = np.repeat(np.arange(len(starts)), np.diff(np.append(starts, len(tau))))
        a = rotation.exp(w_s * frame_tau[:, None])
        b = rotation.exp(w_b * frame_tau[:, None])
        model = a @ r_mat @ b
        m = model[index]
        rel = pts.points - (c + v * tau[:, None])
        q = np.einsum("nji,nj->ni", m, rel)
        d, grad = self.mockup.distance(q, pts.part)
        n = np.einsum("nij,nj->ni", m, grad)
        return d, n, rel, tau, frame_tau, index, a, model

    def solve(self, iterations: int = 4) -> MotionEstimate:
        """Gauss-Newton from the current state until its step is below STEP_TOLERANCE (rad, rad/s, m, m/s) or
        after `iterations`: warm from the last cycle's state, one or two steps."""
        s = self.settings
        pts = self.points()
        state = self.state
        gate = s.point_gate_m
        prior = np.eye(15) * 1e-6  # keeps a frame that fixes nothing (every point gated) solvable
        prior[3:6, 3:6] = np.eye(3) / self.OMEGA_PRIOR_RADPS**2
        prior[6:9, 6:9] = np.eye(3) / self.OMEGA_BODY_PRIOR_RADPS**2
        prior[12:15, 12:15] = np.eye(3) / self.VELOCITY_PRIOR_MPS**2
        h, chi2, used, d = prior, 0.0, 0, np.zeros(0)
        for _ in range(iterations):
            d, n, rel, tau, frame_tau, index, a, model = self._residuals(pts, state)  # type: ignore[arg-type]
            sigma = normal_sigma(pts, n, self.fusion)
            magnitude = np.abs(d)
            w = np.minimum(1.0, 1.5 * sigma / np.maximum(magnitude, 1e-12)) / sigma**2
            w[magnitude > gate] = 0.0
            used = int((w > 0).sum())
            chi2 = float((w * d * d).sum())
            r_mat, w_s, w_b, c, v = state  # type: ignore[misc]
            jl = rotation.left_jacobian(w_s * frame_tau[:, None])
            mjr = model @ rotation.left_jacobian(-w_b * frame_tau[:, None])
            # Gated points weigh nothing: their rows are left out of the Jacobian.
            rows = np.flatnonzero(w > 0.0)
            n_u, tau_u, index_u = n[rows], tau[rows, None], index[rows]
            lever = _cross(n_u, rel[rows])
            jac = np.empty((len(rows), 15))
            jac[:, 0:3] = np.einsum("ni,nij->nj", lever, a[index_u])
            jac[:, 3:6] = tau_u * np.einsum("ni,nij->nj", lever, jl[index_u])
            jac[:, 6:9] = tau_u * np.einsum("ni,nij->nj", lever, mjr[index_u])
            jac[:, 9:12] = -n_u
            jac[:, 12:15] = -tau_u * n_u
            h = jac.T @ (w[rows, None] * jac) + prior
            g = jac.T @ (w[rows] * d[rows])
            g[3:6] += prior[3:6, 3:6] @ w_s
            g[6:9] += prior[6:9, 6:9] @ w_b
            g[12:15] += prior[12:15, 12:15] @ v
            step = -np.linalg.solve(h, g)
            state = (rotation.exp(step[0:3]) @ r_mat, w_s + step[3:6], w_b + step[6:9], c + step[9:12], v + step[12:15])
            if float(np.abs(step).max()) < self.STEP_TOLERANCE:
                break
        self.state = state
        self.last_residual = (pts, d)
        dof = used - 15
        scale = max(1.0, chi2 / dof) if dof > 0 else 1.0
        cov = np.linalg.inv(h) * scale
        r_mat, w_s, w_b, c, v = state  # type: ignore[misc]
        rate = np.zeros((3, 15))
        rate[:, 3:6], rate[:, 6:9] = np.eye(3), r_mat
        attitude_sigma = math.sqrt(max(float(np.linalg.eigvalsh(cov[0:3, 0:3]).max()), 0.0))
        rate_sigma = math.sqrt(max(float(np.linalg.eigvalsh(rate @ cov @ rate.T).max()), 0.0))
        span = self.t_r - min(f.t_s for f in self.frames)
        times = len({f.t_s for f in self.frames})
        valid = (
            times >= s.min_frames
            and span >= s.min_span_s
            and attitude_sigma <= s.max_attitude_sigma_rad
            and rate_sigma <= s.max_rate_sigma_radps
        )
        self.estimate = MotionEstimate(
            valid, self.t_r, r_mat, w_s, w_b, c, v, attitude_sigma, rate_sigma, len(self.frames), pts.cameras
        )
        return self.estimate


# ---- between cycles --------------------------------------------------------------------------------


@dataclass
class _Pending:
    observation: TargetObservation
    received_s: float


@dataclass
class MotionTracker:
    """The estimate between cycles: the frames not yet fused, the window, and the cameras' clock."""

    settings: MotionSettings
    fusion: FusionSettings
    body_size_m: tuple[float, float, float]
    camera_positions_m: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    window: WindowFit = field(init=False)
    mockup: MockupModel = field(init=False)
    outliers: set[tuple[str, int, int]] = field(default_factory=set)
    """(camera, capture stamp, detection index) of the newest frames' detections that disagree with the
    fit of every camera's points (fusion.outlier_detections)."""
    acquisitions: int = 0
    """Searches over every attitude (the first frame, and every reacquisition)."""
    flips: int = 0
    """Poses flipped about body x or y because the antenna or thruster said so."""
    _pending: list[_Pending] = field(default_factory=list)
    _last_added: dict[str, float] = field(default_factory=dict)
    """Per camera, the capture time of its newest frame in the window."""
    _bad: int = 0
    _offset_s: float | None = None
    """Service clock minus the cameras' clock at capture (the newest frame's receipt less its latency)."""
    _last_fused_s: float | None = None
    _flip_checked_s: float = -math.inf
    _collections: dict[tuple[str, int, bytes], FusedPoints] = field(default_factory=dict)
    """Observations' points by (camera, capture stamp, prior centroid), newest last."""

    MAX_PENDING = 64
    WARM_STEPS = 2
    """Gauss-Newton steps of the window fit per update once it runs (from the last update's optimum)."""
    FLIP_CHECK_S = 2.0
    """The flipped poses are tried at most this often (each try fits the window twice more)."""
    MAX_FRAME_RATE_HZ = 5.0
    """Frames of one camera closer than 1 / this to its previous one in the window are not added: a
    15 FPS camera's neighbouring frames share most of their error (the detector's box placement is
    correlated from frame to frame), so they add cost more than information."""

    def __post_init__(self) -> None:
        self.mockup = MockupModel.of(self.body_size_m, self.settings)
        self.window = WindowFit(self.settings, self.fusion, self.mockup)

    @property
    def estimate(self) -> MotionEstimate | None:
        return self.window.estimate

    def reset(self) -> None:
        self.window.reset()
        self._pending, self._last_added, self._bad, self.outliers = [], {}, 0, set()
        self._last_fused_s, self._flip_checked_s = None, -math.inf
        self._collections = {}

    def observe(self, observation: TargetObservation, received_s: float) -> None:
        """A frame guidance kept (the newest of its camera): it joins the window at the next update."""
        if len(self._pending) >= self.MAX_PENDING:
            self._pending.pop(0)
        self._pending.append(_Pending(observation, received_s))

    def capture_time_at(self, now_s: float) -> float | None:
        """The cameras' clock reading at `now_s` on the service's."""
        return None if self._offset_s is None else now_s - self._offset_s

    def valid_at(self, now_s: float) -> MotionEstimate | None:
        """The estimate when it is valid and its newest frame is not older than lost_s."""
        est = self.estimate
        t = self.capture_time_at(now_s)
        if est is None or not est.valid or t is None or t - est.t_s > self.settings.lost_s:
            return None
        return est

    def update(
        self, fresh: Sequence[tuple[TargetObservation, float]], prior_centroid: np.ndarray, now_s: float
    ) -> bool:
        """Add the frames that arrived since the last update to the window and fit it; False when none
        was added (and after lost_s without one the estimate is dropped)."""
        pending, self._pending = self._pending, []
        prior = np.asarray(prior_centroid, dtype=float)
        frames: list[FusedPoints] = []
        for item in sorted(pending, key=lambda p: p.observation.capture_stamp_ns):
            obs = item.observation
            t = obs.capture_stamp_ns / 1e9
            self._offset_s = item.received_s - obs.latency_ns / 1e9 - t
            last = self._last_added.get(obs.camera_id)
            if last is not None and t - last < 1.0 / self.MAX_FRAME_RATE_HZ - 1e-9:
                continue
            frame = self._near_target(self._collected(obs, prior), prior)
            if len(frame):
                self._last_added[obs.camera_id] = t
                frames.append(frame)
        if not frames:
            if self._last_fused_s is not None and now_s - self._last_fused_s > self.settings.lost_s:
                self.window.reset()
                self._last_fused_s = None
            return False
        self._last_fused_s = now_s
        window = self.window
        try:
            fresh_start = window.state is None or self._bad >= self.settings.reacquire_frames
            if fresh_start:
                self._acquire(frames, prior)
            else:
                for frame in frames:
                    window.add(frame)
            # Warm from the last cycle's optimum, which the new frames move a little: the fit is nearly
            # linear there and WARM_STEPS Gauss-Newton steps land on it; from an acquisition it takes more.
            est = window.solve(6 if fresh_start else self.WARM_STEPS)
        except np.linalg.LinAlgError:
            # Points that fix no pose at all (a degenerate frame): start again from the next one.
            window.reset()
            return False
        newest = frames[-1]
        inliers = self._inliers(newest)
        self._bad = self._bad + 1 if inliers < 0.5 else 0
        if self._misplaced(newest):
            self._try_flips()
            est = window.estimate  # type: ignore[assignment]
        self.outliers = self._outliers(fresh, prior)
        return est is not None

    def _collected(self, observation: TargetObservation, prior: np.ndarray) -> FusedPoints:
        """One observation's points (fusion.collect_points, as new), collected once: a camera's newest
        frame is judged for outliers on every cycle until the next comes."""
        key = (observation.camera_id, observation.capture_stamp_ns, prior.tobytes())
        found = self._collections.get(key)
        if found is None:
            t = observation.capture_stamp_ns / 1e9
            found = collect_points([observation], [t], [True], self.camera_positions_m, prior)
            if len(self._collections) >= self.MAX_PENDING:
                self._collections.pop(next(iter(self._collections)))
            self._collections[key] = found
        return found

    def _near_target(self, frame: FusedPoints, prior_centroid: np.ndarray) -> FusedPoints:
        """The frame's points within reach of the mock-up around its predicted centroid: a detection
        beyond (a box on the background, a drone) says nothing about the pose and only costs."""
        est = self.estimate
        centre = prior_centroid if est is None else est.predict(frame.t_s)[1]
        reach = float(np.max(np.linalg.norm(self.mockup.centres, axis=1) + np.linalg.norm(self.mockup.halves, axis=1)))
        keep = np.linalg.norm(frame.points - centre, axis=1) <= reach + 2.0 * self.settings.point_gate_m
        return frame if keep.all() else frame.subset(keep)

    def _acquire(self, frames: list[FusedPoints], prior_centroid: np.ndarray) -> None:
        window = self.window
        newest = frames[-1].t_s
        used = [f for f in frames if newest - f.t_s <= self.fusion.max_skew_s]
        est = window.estimate
        prior = REST_ATTITUDE if est is None else est.predict(newest)[0]
        centroid = prior_centroid if est is None else est.predict(newest)[1]
        fit = acquire(concat(used), self.mockup, centroid, prior, self.settings, self.fusion)
        self.acquisitions += 1
        self._bad = 0
        if fit.inliers < 0.5 and window.state is not None:
            # No better pose found: keep following the old one rather than start from a worse.
            for frame in frames:
                window.add(frame)
            return
        window.reset()
        window.start(used, fit.attitude, fit.centroid)

    def _inliers(self, frame: FusedPoints) -> float:
        """The share of the frame's body points on the predicted body (all its points without a body
        point): the other parts' detections include the detector's false positives near the target."""
        est = self.estimate
        if est is None or not len(frame):
            return 0.0
        body = frame.part == 0
        if body.any():
            frame = frame.subset(body)
        r_mat, c = est.predict(frame.t_s)
        d, _ = self.mockup.distance((frame.points - c) @ r_mat, frame.part)
        return float((np.abs(d) < self.settings.point_gate_m).mean())

    def _misplaced(self, frame: FusedPoints) -> bool:
        """Most antenna or thruster points of the newest frame off their parts but on the body's ends:
        perhaps a flipped pose. Points further out are something else (a dark drone reads as a
        thruster) and say nothing about it. Tried at most once per FLIP_CHECK_S."""
        est = self.estimate
        fragile = np.isin(frame.part, (2, 3))
        if est is None or not fragile.any() or frame.t_s - self._flip_checked_s < self.FLIP_CHECK_S:
            return False
        r_mat, c = est.predict(frame.t_s)
        rel = frame.points[fragile] - c
        reach = float(np.linalg.norm(self.mockup.centres[3])) + self.settings.point_gate_m
        near = np.linalg.norm(rel, axis=1) <= reach
        if not near.any():
            return False
        d, _ = self.mockup.distance(rel[near] @ r_mat, frame.part[fragile][near])
        off = np.abs(d) > self.settings.point_gate_m
        if off.mean() <= 0.5:
            return False
        self._flip_checked_s = frame.t_s
        return True

    def _try_flips(self) -> None:
        window = self.window
        kept = (window.state, window.estimate)
        best = window.cost()
        for flip in (_HALF_TURN_X, _HALF_TURN_Y):
            window.state, window.estimate = kept
            window.relabel(flip)
            # The turned pose fits the body and the panels as well as before (the half turn is their
            # symmetry): only the antenna's and thruster's points move, and warm steps settle them.
            window.solve(self.WARM_STEPS)
            if window.cost() < 0.6 * best:
                self.flips += 1
                return
        window.state, window.estimate = kept

    def _outliers(
        self, fresh: Sequence[tuple[TargetObservation, float]], prior: np.ndarray
    ) -> set[tuple[str, int, int]]:
        est = self.estimate
        observations = [obs for obs, _ in fresh]
        if est is None or len({o.camera_id for o in observations}) < 2:
            return set()
        frames = [self._collected(o, prior) for o in observations]
        pts = concat(frames)
        # As one collection of them all: none new, each detection named by its observation's index here.
        pts.new = np.zeros(len(pts), dtype=bool)
        pts.detections = [(i, k) for i, f in enumerate(frames) for _, k in f.detections]
        if not len(pts):
            return set()
        d, n, *_ = self.window._residuals(pts, self.window.state)  # type: ignore[arg-type]
        sigma = normal_sigma(pts, n, self.fusion)
        found = outlier_detections(pts, d, sigma, self.fusion)
        return {(observations[i].camera_id, observations[i].capture_stamp_ns, k) for i, k in found}


__all__ = [
    "REST_ATTITUDE",
    "MockupModel",
    "MotionEstimate",
    "MotionSettings",
    "MotionTracker",
    "PoseFit",
    "WindowFit",
    "acquire",
    "concat",
    "fit_pose",
]
