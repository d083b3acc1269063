"""Table 2 of the paper as data (layouts, target spin, faults), the tumble suite beside it, and the Monte Carlo's draws.

Start positions are in the world frame (sim.world: origin at the target centroid, z up, floor at
-1 m). Each drone stands on the floor at (x, y) and takes off to `hover_z_m`: the Tello's own takeoff
climbs 0.8 m, the rest is the operator's pre-positioning climb, folded into its takeoff height.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

DRONE_IDS: tuple[str, ...] = ("d1", "d2", "d3")
FLOOR_DEPTH_M = 1.0

# name -> start (x, y, hover z) per drone, world frame, metres
LAYOUTS: dict[str, tuple[tuple[float, float, float], ...]] = {
    "Scattered": ((-1.7, 0.9, -0.2), (-1.4, -1.2, 0.1), (1.6, 1.1, -0.1)),
    # Above the target along the radial (APF z, world -z) axis, clear of the body and the panel column.
    "R-bar": ((0.5, 0.0, 1.5), (-0.5, -0.2, 1.8), (0.6, 0.4, 2.1)),
    "V-bar": ((-1.6, 0.1, -0.1), (1.5, -0.1, 0.0), (-2.3, -0.3, 0.1)),
    "R-bar and V-bar": ((-1.6, 0.0, -0.1), (1.6, 0.1, 0.0), (-0.5, 0.6, 1.2)),
    "Extreme + Scattered": ((-1.9, 1.0, 0.3), (-1.3, -1.1, -0.1), (1.2, -1.7, 0.5)),
}

PLACEMENT_SCATTER_M = 0.08

FAULT_KINDS = ("imu", "depth", "ghost", "link")
"""imu:<drone> IMU drift; depth RealSense depth error; ghost:<drone> OptiTrack foil misread;
link:<drone> the drone stops answering mid-mission."""


@dataclass(frozen=True)
class Fault:
    kind: str
    drone: str = ""

    def label(self) -> str:
        return f"{self.kind}:{self.drone}" if self.drone else self.kind


@dataclass(frozen=True)
class Scenario:
    test: int
    layout: str
    yaw_dps: float
    paper_outcome: tuple[str, str, str]
    paper_faults: tuple[Fault, ...] = ()
    faults: tuple[Fault, ...] = ()
    seed: int = 0
    starts: tuple[tuple[float, float, float], ...] = field(default=())
    pitch_dps: float = 0.0
    """The motion platform's pitch rate (sim.world.Target: its pitch gimbal, about the yawed y axis)."""
    roll_dps: float = 0.0
    """Its roll rate (the innermost gimbal, about the body's x axis through the docking faces)."""

    @property
    def tumbling(self) -> bool:
        """Pitch or roll as well as (or instead of) yaw: the paper's "will fail" case."""
        return self.pitch_dps != 0.0 or self.roll_dps != 0.0

    def rates_label(self) -> str:
        """`yaw/pitch/roll` in deg/s, e.g. `5/2/0`."""
        return rates_label(self.yaw_dps, self.pitch_dps, self.roll_dps)

    def start_positions(self) -> dict[str, tuple[float, float, float]]:
        """Explicit starts as given; a named layout with the few centimetres of placement scatter
        that separate one lab run from the next (seeded, so a test is reproducible)."""
        if self.starts:
            return dict(zip(DRONE_IDS, self.starts, strict=True))
        jitter = np.random.default_rng(self.seed).uniform(-PLACEMENT_SCATTER_M, PLACEMENT_SCATTER_M, (3, 3))
        starts = [
            tuple(round(float(c + d), 3) for c, d in zip(p, j, strict=True))
            for p, j in zip(LAYOUTS[self.layout], jitter, strict=True)
        ]
        return dict(zip(DRONE_IDS, starts, strict=True))


def rates_label(yaw_dps: float, pitch_dps: float, roll_dps: float) -> str:
    return f"{yaw_dps:g}/{pitch_dps:g}/{roll_dps:g}"


TABLE_2: tuple[Scenario, ...] = (
    Scenario(1, "Scattered", 0.0, ("D", "D", "D")),
    Scenario(2, "R-bar and V-bar", 0.0, ("D", "D", "IO")),
    Scenario(3, "Scattered", 0.0, ("D", "D", "F (IMU)"), (Fault("imu", "d3"),)),
    Scenario(4, "Scattered", 0.0, ("D", "D", "D")),
    Scenario(5, "Extreme + Scattered", 0.0, ("D", "F (RealSense)", "D"), (Fault("depth"),)),
    Scenario(6, "Scattered", 1.0, ("D", "D", "D")),
    Scenario(7, "Scattered", 1.0, ("D", "D", "F (IMU)"), (Fault("imu", "d3"),)),
    Scenario(8, "R-bar", 1.0, ("D", "D", "D")),
    Scenario(9, "V-bar", 1.0, ("IO", "D", "D")),
    Scenario(10, "Extreme + Scattered", 1.0, ("D", "D", "D")),
    Scenario(11, "Scattered", 5.0, ("IO", "D", "F (OptiTrack)"), (Fault("ghost", "d3"),)),
    Scenario(12, "Scattered", 5.0, ("D", "D", "D")),
    Scenario(13, "R-bar", 5.0, ("D", "D", "D")),
)


TUMBLE: tuple[Scenario, ...] = (
    Scenario(1, "Scattered", 1.0, ("-", "-", "-"), pitch_dps=1.0),
    Scenario(2, "R-bar and V-bar", 1.0, ("-", "-", "-"), roll_dps=1.0),
    Scenario(3, "Scattered", 0.0, ("-", "-", "-"), pitch_dps=2.0),
    Scenario(4, "V-bar", 2.0, ("-", "-", "-"), pitch_dps=5.0),
    Scenario(5, "R-bar", 5.0, ("-", "-", "-"), roll_dps=2.0),
    Scenario(6, "Extreme + Scattered", 0.0, ("-", "-", "-"), (Fault("depth"),), pitch_dps=5.0),
    Scenario(7, "Scattered", 3.0, ("-", "-", "-"), (Fault("imu", "d3"),), pitch_dps=3.0, roll_dps=3.0),
    Scenario(8, "Scattered", 5.0, ("-", "-", "-"), (Fault("ghost", "d3"),), pitch_dps=2.0),
)
"""The tumble suite: the target pitches and rolls as well as yaws, in Table 2's layouts. Rates in deg/s,
each gimbal at most 5 (Table 2's fastest yaw); faults are those `--faults paper` gives, placed as Table 2
places its own (IMU drift on d3 in a Scattered test, the RealSense error in Extreme + Scattered, the foil
ghost on d3 in the fastest Scattered test). The paper flew none of these ("if the RSO is yawing and
pitching the implementation will fail"), so its outcome column is "-".

| test | layout              | yaw | pitch | roll | faults   | what it asks                                            |
|------|---------------------|-----|-------|------|----------|---------------------------------------------------------|
| 1    | Scattered           | 1   | 1     | 0    | -        | yaw with pitch, slow: the ports nod as they turn        |
| 2    | R-bar and V-bar     | 1   | 0     | 1    | -        | yaw with roll: panels rise towards the R-bar chaser     |
| 3    | Scattered           | 0   | 2     | 0    | -        | pitch alone: the ports go over the top and under        |
| 4    | V-bar               | 2   | 5     | 0    | -        | fast pitch with yaw, chasers on the port axis           |
| 5    | R-bar               | 5   | 0     | 2    | -        | fast yaw with roll under the chasers' column            |
| 6    | Extreme + Scattered | 0   | 5     | 0    | depth    | fastest pitch alone, with the RealSense error           |
| 7    | Scattered           | 3   | 3     | 3    | imu:d3   | all three gimbals at once, with IMU drift               |
| 8    | Scattered           | 5   | 2     | 0    | ghost:d3 | fastest yaw with pitch, with the foil ghost             |
"""

SUITES: dict[str, tuple[Scenario, ...]] = {"table2": TABLE_2, "tumble": TUMBLE}
"""`marvin campaign --suite`: the paper's Table 2 (the default) or the tumble suite."""


def parse_faults(text: str) -> tuple[Fault, ...] | None:
    """`paper` -> None (each test's own), `none` -> (), or a comma list such as `imu:d3,depth`."""
    text = text.strip().lower()
    if text == "paper":
        return None
    if text in ("", "none"):
        return ()
    faults = []
    for item in text.split(","):
        kind, _, drone = item.strip().partition(":")
        if kind not in FAULT_KINDS:
            raise ValueError(f"Expected faults from {', '.join(FAULT_KINDS)} (or paper/none), got {item!r}")
        if kind in ("imu", "ghost", "link") and drone not in DRONE_IDS:
            raise ValueError(f"Expected {kind}:<drone> with drone in {', '.join(DRONE_IDS)}, got {item!r}")
        faults.append(Fault(kind, drone))
    if sum(f.kind == "ghost" for f in faults) > 1:
        # Simulated Motive misreads one body at a time (sim.natnet), as the paper's foil did.
        raise ValueError(f"Expected at most one ghost:<drone>, got {text!r}")
    return tuple(faults)


def scenario_for(test: int, *, faults: str = "paper", seed: int = 0, suite: str = "table2") -> Scenario:
    if suite not in SUITES:
        raise ValueError(f"Expected a suite in {', '.join(SUITES)}, got {suite!r}")
    tests = SUITES[suite]
    by_number = {s.test: s for s in tests}
    if test not in by_number:
        name = "Table 2" if suite == "table2" else f"{suite} suite"
        raise ValueError(f"Expected a {name} test in 1..{len(tests)}, got {test}")
    base = by_number[test]
    chosen = parse_faults(faults)
    return replace(base, faults=base.paper_faults if chosen is None else chosen, seed=seed * 100 + test)


def random_scenario(index: int, rng: np.random.Generator, *, with_faults: bool, tumble: bool = False) -> Scenario:
    """A Monte Carlo draw: starts 1.2-2.1 m out at random bearings and heights, spin 0-5 deg/s. `tumble`:
    pitch and roll rates as well, each U(-5, 5) deg/s, from a stream of the scenario's own seed (so the
    draws of the yaw-only Monte Carlo stay what they are)."""
    starts = []
    while len(starts) < len(DRONE_IDS):
        bearing = rng.uniform(0, 2 * np.pi)
        radius = rng.uniform(1.2, 2.1)
        candidate = (radius * np.cos(bearing), radius * np.sin(bearing), rng.uniform(-0.3, 0.9))
        if all(np.hypot(candidate[0] - s[0], candidate[1] - s[1]) > 0.8 for s in starts):
            starts.append(tuple(round(float(c), 3) for c in candidate))
    faults: tuple[Fault, ...] = ()
    if with_faults and rng.random() < 0.5:
        kind = str(rng.choice(["imu", "depth", "ghost"]))
        faults = (Fault(kind, "" if kind == "depth" else str(rng.choice(DRONE_IDS))),)
    scenario = Scenario(
        test=index,
        layout="Random",
        yaw_dps=float(rng.choice([0.0, 1.0, 5.0])) * float(rng.uniform(0.5, 1.0)),
        paper_outcome=("-", "-", "-"),
        faults=faults,
        seed=int(rng.integers(2**31)),
        starts=tuple(starts),  # type: ignore[arg-type]
    )
    if not tumble:
        return scenario
    pitch, roll = np.random.default_rng([scenario.seed, 0x7B1E]).uniform(-MAX_TUMBLE_DPS, MAX_TUMBLE_DPS, 2)
    return replace(scenario, pitch_dps=round(float(pitch), 2), roll_dps=round(float(roll), 2))


MAX_TUMBLE_DPS = 5.0
"""The fastest a pitch or roll gimbal turns in the tumble suite and its Monte Carlo (Table 2's fastest yaw)."""
