"""APF guidance cost: one cycle (model + field + integration) against a plain-Python loop of Eq. 1-2 and
the obvious numpy broadcast, measured in the same run, and how the cost grows with the chaser count.

    .venv/bin/python bench/apf.py [--quick]

Goals (issue 5): field 3 x 40 < 30 us, whole cycle 3 x 40 < 150 us; 100 x 1000 < 5 ms;
1000 chasers x 1000 nodes < 60 ms. Issue 26: fusion and motion estimate < 2 ms per cycle for 3 cameras
(the tracker's update on a tumbling mock-up, window full, at 2 and 15 FPS). Figures are per call: the
best and the median of several batches.
"""

from __future__ import annotations

import argparse
import functools
import itertools
import math
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from schemas.common import Header
from schemas.vision import Detection, TargetObservation, TargetPoint
from services.apf import field
from services.apf.centroid import estimate_body
from services.apf.field import Gains, chaser_acceleration, field_acceleration
from services.apf.guidance import Guidance, compute_commands
from services.apf.model import build_target_model
from services.apf.settings import GuidanceSettings

GAINS = Gains()
SETTINGS = GuidanceSettings()


def timed(func: Callable[[], object], budget_s: float = 0.4, batches: int = 15) -> tuple[float, float]:
    """(best, median) seconds per call over `batches` batches sized to fill the budget."""
    func()
    start = time.perf_counter()
    func()
    once = max(time.perf_counter() - start, 1e-7)
    per_batch = max(1, int(budget_s / batches / once))
    results = []
    for _ in range(batches):
        start = time.perf_counter()
        for _ in range(per_batch):
            func()
        results.append((time.perf_counter() - start) / per_batch)
    return min(results), statistics.median(results)


def fmt(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:8.1f} us"
    if seconds < 1.0:
        return f"{seconds * 1e3:8.2f} ms"
    return f"{seconds:8.2f} s "


def loop_reference(positions, velocities, repulsive, attractive, g: Gains) -> list[list[float]]:
    """Eq. 1 and Eq. 2 as printed, in plain Python."""
    out = []
    for r, v in zip(positions, velocities, strict=True):
        ax = ay = az = 0.0
        for nodes, repel in ((repulsive, True), (attractive, False)):
            for p in nodes:
                dx, dy, dz = r[0] - p[0], r[1] - p[1], r[2] - p[2]
                d = math.sqrt(dx * dx + dy * dy + dz * dz)
                if d == 0.0:
                    continue
                s = (g.mu_r * (g.r_d - d) if repel else g.mu_a * d) + g.c * (v[0] * dx + v[1] * dy + v[2] * dz)
                ax -= s * dx / d
                ay -= s * dy / d
                az -= s * dz / d
        for other in positions:
            dx, dy, dz = r[0] - other[0], r[1] - other[1], r[2] - other[2]
            d = math.sqrt(dx * dx + dy * dy + dz * dz)
            if 0.0 < d < g.r_cc:
                k = g.mu_c * math.exp(-d) / d
                ax -= k * dx
                ay -= k * dy
                az -= k * dz
        out.append([ax, ay, az])
    return out


def broadcast_reference(positions, velocities, repulsive, attractive, g: Gains) -> np.ndarray:
    """The obvious numpy version: (N, K, 3) differences and a dense (N, N) chaser term."""
    out = np.zeros_like(positions)
    for nodes, repel in ((repulsive, True), (attractive, False)):
        rho = positions[:, None, :] - nodes[None, :, :]
        d = np.linalg.norm(rho, axis=2)
        radial = np.einsum("nj,nkj->nk", velocities, rho)
        s = (g.mu_r * (g.r_d - d) if repel else g.mu_a * d) + g.c * radial
        out -= ((s / d)[:, :, None] * rho).sum(axis=1)
    rho = positions[:, None, :] - positions[None, :, :]
    d = np.linalg.norm(rho, axis=2)
    inside = (d < g.r_cc) & (d > 0)
    k = np.where(inside, g.mu_c * np.exp(-d) / np.where(inside, d, 1.0), 0.0)
    return out - (k[:, :, None] * rho).sum(axis=1)


def observation(detections: int, rng: np.random.Generator) -> TargetObservation:
    """One body and `detections - 1` panel-like parts: 5 points each (about 10 * detections nodes)."""
    header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, frame_id="apf", source="bench/0")
    parts = []
    for k in range(detections):
        center = rng.uniform(-0.8, 0.8, 3) if k else np.array([0.25, 0.0, 0.0])
        points = [TargetPoint(*(center + rng.uniform(-0.1, 0.1, 3)).tolist(), True) for _ in range(5)]
        parts.append(
            Detection(part="body" if k == 0 else "solar_panel", confidence=0.9, box_px=(0, 0, 1, 1), points=points)
        )
    return TargetObservation(header=header, camera_id="cam0", frame_seq=0, capture_stamp_ns=0, detections=parts)


def scene(chasers: int, nodes: int, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    # Constant density (about one chaser per m^3), so each has a handful of neighbours inside r_cc.
    side = max(3.0, chasers ** (1 / 3))
    positions = rng.uniform(-side / 2, side / 2, (chasers, 3))
    velocities = rng.normal(0.0, 0.2, (chasers, 3))
    repulsive = rng.uniform(-1, 1, (nodes // 2, 3))
    attractive = rng.uniform(-1, 1, (nodes - nodes // 2, 3))
    return positions, velocities, repulsive, attractive


def cycle_case(chasers: int, detections: int, rng: np.random.Generator, quick: bool) -> None:
    obs = observation(detections, rng)
    model = build_target_model([obs])
    k = len(model.attractive) + len(model.repulsive)
    positions, velocities, repulsive, attractive = scene(chasers, k, rng)
    active = np.ones(chasers, dtype=bool)
    dt = np.full(chasers, 0.25)

    def whole_cycle() -> None:
        m = build_target_model([obs])
        compute_commands(m, positions, velocities, active, dt, SETTINGS)

    budget = 0.2 if quick else 0.5
    f_best, f_med = timed(lambda: field_acceleration(positions, velocities, repulsive, attractive, GAINS), budget)
    m_best, _ = timed(lambda: build_target_model([obs]), budget)
    # The chaser filter (every point against every chaser's position at capture) on the same model.
    x_best, _ = timed(lambda: build_target_model([obs], chasers_m=[positions]), budget)
    c_best, c_med = timed(whole_cycle, budget)
    # The centroid estimate runs once per new frame, before the build: the body's points, camera unknown.
    e_best, _ = timed(lambda: estimate_body([obs], (0.25, 0.2, 0.2), {}, (0.0, 0.0, 0.0)), budget)
    b_best, _ = timed(lambda: broadcast_reference(positions, velocities, repulsive, attractive, GAINS), budget)
    loops = 1 if chasers * k > 20_000 else 5
    l_best, _ = timed(lambda: loop_reference(positions, velocities, repulsive, attractive, GAINS), budget, loops)
    ours = field_acceleration(positions, velocities, repulsive, attractive, GAINS)
    error = float(np.abs(ours - np.array(loop_reference(positions, velocities, repulsive, attractive, GAINS))).max())
    print(f"\n{chasers} chasers x {k} nodes (model from {detections} detections = {5 * detections} points)")
    print(f"  field (Eq. 1-2)       best {fmt(f_best)}   median {fmt(f_med)}")
    print(f"  target model build    best {fmt(m_best)}   with the chaser filter {fmt(x_best)}")
    print(f"  centroid estimate     best {fmt(e_best)}   (once per new frame)")
    print(f"  whole cycle           best {fmt(c_best)}   median {fmt(c_med)}   (model + field + integration)")
    print(f"  numpy broadcast       best {fmt(b_best)}   -> field is {b_best / f_best:6.1f}x faster")
    print(f"  plain-Python loop     best {fmt(l_best)}   -> field is {l_best / f_best:6.0f}x faster")
    print(f"  max |field - loop|    {error:.2e} m/s^2")


def guidance_cycle_case(quick: bool) -> None:
    """The core's full cycle (state machine, docking checker, events, record) for the lab's 3 chasers."""
    from sim.sample_messages import chaser_states, mockup_observation, status

    guidance = Guidance(SETTINGS, itertools.count(1))
    guidance.start("bench", ["d1", "d2", "d3"], 0.0)
    positions = {"d1": (1.9, 0.7, -0.6), "d2": (-1.7, 0.5, -0.4), "d3": (1.6, -0.4, 0.5)}
    obs, states = mockup_observation(), chaser_states(positions)
    statuses = [status(c) for c in positions]
    clock = itertools.count(1)

    def one() -> None:
        now = next(clock) * 1e-6  # stays inside t_stale: every cycle is a full guidance cycle
        guidance.on_observation(obs, now)
        guidance.on_chasers(states, now)
        for s in statuses:
            guidance.on_status(s, now)
        for progress in guidance.chasers.values():
            progress.pending_id = None
        guidance.cycle(now)

    best, median = timed(one, 0.2 if quick else 0.5)
    print("\nGuidance.cycle, 3 chasers, lab mock-up (54 nodes), with inputs, state machine, events, record:")
    print(f"  best {fmt(best)}   median {fmt(median)}")


@dataclass
class MotionRun:
    """One run of the motion estimate against the truth: per guidance cycle once `settle_s` has passed."""

    rate_error_dps: list[float]
    attitude_error_deg: list[float]
    cost_s: list[float]
    """Every update's time (the window full or not)."""

    @property
    def rms_rate_dps(self) -> float:
        return math.sqrt(float(np.mean(np.square(self.rate_error_dps))))


BENCH_EYES = ((-3.0, 0.0, 1.2), (1.5, 2.6, 0.6), (1.5, -2.6, 1.6))
"""The motion case's three cameras (world, m), looking at the centroid."""


def motion_run(
    rates_dps: tuple[float, float, float],
    fps: float,
    seed: int,
    duration_s: float,
    eyes: Sequence[Sequence[float]] = BENCH_EYES,
    settle_s: float = 5.0,
    settings: object = None,
) -> MotionRun:
    """The tracker driven as guidance drives it (a cycle every 0.25 s with every camera's newest frame, 0.1 s
    after capture, the cameras out of phase) on the simulated lab's calibrated detections (sim.perception:
    occlusion, the real pipeline's point errors and losses, false positives) of a mock-up turning at
    (yaw, pitch, roll) deg/s from rest; its errors against the true attitude and angular velocity."""
    from schemas.frames import WORLD_TO_APF
    from services.apf import rotation
    from services.apf.fusion import FusionSettings
    from services.apf.motion import MotionSettings, MotionTracker
    from sim.camera.geometry import CameraPose
    from sim.perception.model import PerceptionModel, scene_of
    from sim.world import Target

    cameras = [PerceptionModel(pose=CameraPose.look_at(tuple(eye))) for eye in eyes]
    where = [tuple(float(v) for v in WORLD_TO_APF @ np.array(eye)) for eye in eyes]
    rng = np.random.default_rng(seed)
    tracker = MotionTracker(settings or MotionSettings(), FusionSettings(), (0.5, 0.4, 0.4))  # type: ignore[arg-type]
    cycle, latency, period = 0.25, 0.1, 1.0 / fps

    def target_at(t: float) -> Target:
        yaw, pitch, roll = (math.radians(r * t) for r in rates_dps)
        return Target(
            yaw_rad=yaw,
            pitch_rad=pitch,
            roll_rad=roll,
            yaw_rate_dps=rates_dps[0],
            pitch_rate_dps=rates_dps[1],
            roll_rate_dps=rates_dps[2],
        )

    next_t = [k * period / len(eyes) for k in range(len(eyes))]
    newest: dict[int, tuple[TargetObservation, float]] = {}
    run, now, seq = MotionRun([], [], []), 0.0, 0
    while now < duration_s:
        now += cycle
        for k, camera in enumerate(cameras):
            while next_t[k] + latency <= now + 1e-9:
                t = next_t[k]
                detections = camera.detect(scene_of(target_at(t).parts_world(), []), rng, spin_dps=7.0)
                header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=seq, frame_id="apf", source="bench/0")
                obs = TargetObservation(
                    header=header,
                    camera_id=f"cam{k}",
                    frame_seq=seq,
                    capture_stamp_ns=round(t * 1e9),
                    latency_ns=round(latency * 1e9),
                    detections=detections,
                    camera_position_m=where[k],
                )
                seq += 1
                tracker.observe(obs, t + latency)
                newest[k] = (obs, t + latency)
                next_t[k] += period
        started = time.perf_counter()
        tracker.update(list(newest.values()), np.zeros(3), now)
        run.cost_s.append(time.perf_counter() - started)
        est = tracker.estimate
        if est is None or now < settle_s:
            continue
        truth = target_at(est.t_s)
        run.attitude_error_deg.append(math.degrees(rotation.angle_between(est.attitude, WORLD_TO_APF @ truth.rotation)))
        w_true = WORLD_TO_APF @ truth.angular_velocity_world()
        run.rate_error_dps.append(math.degrees(float(np.linalg.norm(est.angular_velocity - w_true))))
    return run


def motion_case(quick: bool) -> None:
    """The motion estimate's cost per guidance cycle (fusion of every new frame + the window fit) and its
    errors on the simulated lab's calibrated detections of 3 cameras around a mock-up turning at 5 deg/s
    of yaw and 5 of pitch, once the window is full."""
    print("\nMotion estimate per cycle (fusion + sliding-window fit), 3 calibrated cameras, window full:")
    for fps in (2.0, 15.0):
        run = motion_run((5.0, 5.0, 0.0), fps, seed=1, duration_s=8.0 if quick else 14.0)
        full = run.cost_s[len(run.cost_s) // 2 :]
        print(
            f"  {fps:4.0f} FPS: median {fmt(statistics.median(full))}   p95 {fmt(float(np.quantile(full, 0.95)))}   "
            f"(rate error {run.rms_rate_dps:.2f} deg/s RMS, attitude error <= {max(run.attitude_error_deg):.1f} deg)"
        )


def motion_suite(seeds: Sequence[int], fps: float, duration_s: float = 20.0) -> None:
    """The estimate's errors over the tumble suite's 8 rate sets (sim/campaign/scenarios.py TUMBLE) from
    the campaign's three cameras (sim/camera/geometry.py CAMERA_RING), on the given seeds: the offline
    figure of docs/decisions/0008 (its tuning and reporting seeds are named there)."""
    from sim.camera.geometry import ring_poses
    from sim.campaign.scenarios import TUMBLE

    eyes = [pose.position_m for pose in ring_poses(3)]
    print(f"\nMotion estimate vs truth, tumble suite rate sets, 3 ring cameras, {fps:g} FPS, seeds {list(seeds)}:")
    print("  test  yaw pitch roll   rate RMS deg/s   attitude max deg   median / p95 per update")
    everything: list[float] = []
    for scenario in TUMBLE:
        rates = (scenario.yaw_dps, scenario.pitch_dps, scenario.roll_dps)
        runs = [motion_run(rates, fps, seed, duration_s, eyes) for seed in seeds]
        errors = [e for r in runs for e in r.rate_error_dps]
        costs = [c for r in runs for c in r.cost_s[len(r.cost_s) // 2 :]]
        everything += errors
        print(
            f"  {scenario.test:4d} {rates[0]:4.0f} {rates[1]:5.0f} {rates[2]:4.0f}   "
            f"{math.sqrt(float(np.mean(np.square(errors)))):14.2f}   "
            f"{max(a for r in runs for a in r.attitude_error_deg):16.1f}   "
            f"{fmt(statistics.median(costs))} / {fmt(float(np.quantile(costs, 0.95)))}"
        )
    print(f"  all: rate error RMS {math.sqrt(float(np.mean(np.square(everything)))):.2f} deg/s")


def growth(quick: bool) -> None:
    rng = np.random.default_rng(2)
    print("\nGrowth with N chasers at 1000 nodes (field incl. chaser-chaser):")
    for n in (3, 10, 30, 100, 300, 1000):
        positions, velocities, repulsive, attractive = scene(n, 1000, rng)
        call = functools.partial(field_acceleration, positions, velocities, repulsive, attractive, GAINS)
        best, _ = timed(call, 0.15 if quick else 0.4)
        print(f"  N = {n:5d}: {fmt(best)}   ({best / n * 1e6:6.2f} us per chaser)")
    print("\nChaser-chaser term alone (constant density ~1 chaser/m^3): cell list vs dense pairwise")
    for n in (100, 300, 1000, 3000, 10000):
        positions = scene(n, 2, rng)[0]
        best, _ = timed(functools.partial(chaser_acceleration, positions, GAINS), 0.15 if quick else 0.4)
        dense = ""
        if n <= 3000:
            dense_pairs = functools.partial(field._pairs_dense, positions, GAINS.r_cc)
            d_best, _ = timed(dense_pairs, 0.15 if quick else 0.4, 3)
            dense = f"   dense pair search alone {fmt(d_best)}"
        print(f"  N = {n:5d}: cell list {fmt(best)} ({best / n * 1e6:5.2f} us per chaser){dense}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="shorter timing budgets")
    parser.add_argument("--motion", action="store_true", help="the motion estimate's case only")
    parser.add_argument(
        "--motion-suite",
        metavar="SEEDS",
        help="the motion estimate against the truth over the tumble suite's rate sets on these seeds "
        "(comma list; docs/decisions/0008 names the tuning and the reporting seeds)",
    )
    parser.add_argument("--fps", type=float, default=5.0, help="--motion-suite: camera frame rate")
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    print("APF guidance benchmark (numpy", np.__version__, ")")
    if args.motion_suite:
        motion_suite([int(v) for v in args.motion_suite.split(",")], args.fps)
        return 0
    if args.motion:
        motion_case(args.quick)
        return 0
    cycle_case(3, 4, rng, args.quick)
    guidance_cycle_case(args.quick)
    motion_case(args.quick)
    cycle_case(100, 100, rng, args.quick)
    cycle_case(1000, 100, rng, args.quick)
    growth(args.quick)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
