"""The campaign's outputs: a table like the paper's Table 2, summary.json, Monte Carlo statistics; every
outcome in them is the truth judge's (sim.campaign.judge), with guidance's own word counted beside it."""

from __future__ import annotations

import json
import statistics
from collections.abc import Sequence
from pathlib import Path

from sim.campaign.judge import percentiles
from sim.campaign.motion import NO_ESTIMATE
from sim.campaign.results import TestResult
from sim.campaign.scenarios import rates_label

LONG = {"docked": "Docked", "inspection_orbit": "Inspection Orbit", "failed": "Failed", "unfinished": "Unfinished"}


def success_rate(results: Sequence[TestResult]) -> float:
    """Share of chasers that docked or hold an inspection orbit (the paper counts both as success)."""
    drones = [d for r in results for d in r.drones]
    return sum(d.outcome in ("docked", "inspection_orbit") for d in drones) / len(drones) if drones else 0.0


def docking_rate(results: Sequence[TestResult]) -> float:
    drones = [d for r in results for d in r.drones]
    return sum(d.outcome == "docked" for d in drones) / len(drones) if drones else 0.0


def test_success_rate(results: Sequence[TestResult]) -> float:
    """Share of tests in which no chaser failed: the paper's 70 % (9 of its 13 tests) counts this way."""
    return sum(all(d.outcome in ("docked", "inspection_orbit") for d in r.drones) for r in results) / max(
        1, len(results)
    )


def paper_counts(results: Sequence[TestResult]) -> dict[str, int]:
    """The paper's own per-chaser outcomes for the same tests (Table 2: D, IO, F (...))."""
    counts = {"docked": 0, "inspection_orbit": 0, "failed": 0}
    for r in results:
        for cell in r.paper_outcome:
            if cell == "D":
                counts["docked"] += 1
            elif cell == "IO":
                counts["inspection_orbit"] += 1
            elif cell.startswith("F"):
                counts["failed"] += 1
    return counts


def paper_test_success(results: Sequence[TestResult]) -> tuple[int, int]:
    """(tests without a failure in the paper, tests the paper flew) over the same tests."""
    flown = [r for r in results if r.paper_outcome and "-" not in r.paper_outcome]
    return sum(not any(c.startswith("F") for c in r.paper_outcome) for r in flown), len(flown)


def comparison(results: Sequence[TestResult]) -> dict:
    """Ours against the paper's, per chaser and per test, on the tests run."""
    ours = {k: sum(d.outcome == k for r in results for d in r.drones) for k in ("docked", "inspection_orbit")}
    chasers = sum(len(r.drones) for r in results)
    ours["failed"] = chasers - ours["docked"] - ours["inspection_orbit"]
    paper_ok, paper_tests = paper_test_success(results)
    return {
        "chasers": chasers,
        "per_chaser": ours,
        "paper_per_chaser": paper_counts(results) if paper_tests else None,
        "tests": len(results),
        "tests_without_failure": sum(
            all(d.outcome in ("docked", "inspection_orbit") for d in r.drones) for r in results
        ),
        "paper_tests_without_failure": paper_ok if paper_tests else None,
    }


def truth_summary(results: Sequence[TestResult]) -> dict:
    """Guidance's word against the truth's: chasers docked by each, every disagreement per test, and the
    world at guidance's docks (true stand-off from the face, distance to the port, approach speed)."""
    drones = [d for r in results for d in r.drones]
    docks = [d.truth for d in drones if d.truth is not None]
    per_test = {str(r.test): r.disagreements() for r in results}
    return {
        "docked_by_guidance": sum(d.guidance_outcome == "docked" for d in drones),
        "docked_by_truth": sum(d.outcome == "docked" for d in drones),
        "disagreements": {
            "count": sum(len(v) for v in per_test.values()),
            "per_test": {test: v for test, v in per_test.items() if v},
        },
        "crashes": sum(bool(d.crash) for d in drones),
        "standoff_m": percentiles(t.standoff_m for t in docks),
        "distance_to_port_m": percentiles(t.distance_m for t in docks),
        "approach_speed_mps": percentiles(t.closing_speed_mps for t in docks),
    }


def outcome_cell(outcome: str, reason: str) -> str:
    text = LONG.get(outcome, outcome)
    return f"{text} ({reason})" if outcome == "failed" and reason else text


def with_motion_columns(results: Sequence[TestResult]) -> bool:
    """The estimate's columns show once a TargetMotion arrived, and in every tumbling run (saying "no
    estimate" until one does): a yaw-only Table 2 without an estimator prints the paper's table."""
    received = any(r.target_motion and r.target_motion.get("messages") for r in results)
    return received or any(r.tumbling for r in results)


def motion_cells(motion: dict | None) -> list[str]:
    """Rate error RMS, attitude error RMS / max, valid TargetMotion messages (of all received)."""
    if not motion:
        return ["-", "-", "-"]
    counts = f"{motion['valid']}/{motion['messages']}"
    if "estimate" in motion:
        return [str(motion["estimate"]), NO_ESTIMATE, counts]
    attitude = f"{motion['attitude_error_deg_rms']:.1f} / {motion['attitude_error_deg_max']:.1f}"
    return [f"{motion['rate_error_dps_rms']:.2f}", attitude, counts]


def table_rows(results: Sequence[TestResult], *, motion: bool = False) -> list[list[str]]:
    tumbling = any(r.tumbling for r in results)
    rows = []
    for r in results:
        spin = rates_label(r.yaw_dps, r.pitch_dps, r.roll_dps) if tumbling else f"{r.yaw_dps:g}"
        row = [str(r.test), r.layout, spin]
        row += [outcome_cell(d.outcome, d.reason) for d in r.drones]
        row += [" ".join(r.paper_outcome) if r.paper_outcome else "", ",".join(r.faults) or "-"]
        row.append(str(len(r.contacts)))
        if motion:
            row += motion_cells(r.target_motion)
        rows.append(row)
    return rows


HEADERS = ["Test", "Layout", "Yaw deg/s", "Drone 1", "Drone 2", "Drone 3", "Paper", "Faults", "Contacts"]
MOTION_HEADERS = ["Rate err deg/s RMS", "Att err deg RMS / max", "TargetMotion valid"]
"""The estimate's columns (after sim.campaign.motion.SETTLE_S of each test)."""


def headers(results: Sequence[TestResult], *, motion: bool) -> list[str]:
    out = list(HEADERS)
    if any(r.tumbling for r in results):
        out[2] = "Yaw/pitch/roll deg/s"
    return out + (MOTION_HEADERS if motion else [])


def format_table(results: Sequence[TestResult]) -> str:
    motion = with_motion_columns(results)
    names = headers(results, motion=motion)
    rows = [names, *table_rows(results, motion=motion)]
    widths = [max(len(row[i]) for row in rows) for i in range(len(names))]
    lines = [" | ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)) for row in rows]
    lines.insert(1, "-+-".join("-" * w for w in widths))
    c = comparison(results)
    ours, n = c["per_chaser"], c["chasers"]
    lines.append(
        f"per chaser: {ours['docked']} docked, {ours['inspection_orbit']} inspection orbit, {ours['failed']} failed "
        f"of {n} ({100 * success_rate(results):.0f} % success, {100 * docking_rate(results):.0f} % docked)"
    )
    if c["paper_per_chaser"] is not None:
        paper = c["paper_per_chaser"]
        lines[-1] += (
            f"; paper: {paper['docked']} docked, {paper['inspection_orbit']} inspection orbit, {paper['failed']} failed"
        )
    lines.append(f"per test: {c['tests_without_failure']} of {c['tests']} without a failed chaser")
    if c["paper_tests_without_failure"] is not None:
        lines[-1] += f"; paper: {c['paper_tests_without_failure']} of {c['tests']}"
    lines.append(truth_line(truth_summary(results)))
    return "\n".join(lines)


def truth_line(truth: dict) -> str:
    """The table's last line: outcomes are the truth's, and how far guidance's own count differs."""
    standoff = truth["standoff_m"]
    text = (
        f"outcomes judged by the truth: {truth['docked_by_truth']} docked by the truth, "
        f"{truth['docked_by_guidance']} by guidance, {truth['disagreements']['count']} disagreements, "
        f"{truth['crashes']} crashes"
    )
    if standoff["p50"] is not None:
        text += f"; true stand-off at guidance's docks p50 / p95 / max {standoff['p50']:.2f} / "
        text += f"{standoff['p95']:.2f} / {standoff['max']:.2f} m"
    return text


def write_summary(path: Path, results: Sequence[TestResult], extra: dict | None = None) -> dict:
    summary = {
        "tests": [r.to_json() for r in results],
        "success_rate": round(success_rate(results), 4),
        "docking_rate": round(docking_rate(results), 4),
        "test_success_rate": round(test_success_rate(results), 4),
        "comparison": comparison(results),
        "contacts": sum(len(r.contacts) for r in results),
        "truth": truth_summary(results),
        **(extra or {}),
    }
    path.write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def monte_carlo_stats(results: Sequence[TestResult]) -> dict:
    drones = [d for r in results for d in r.drones]
    times = [d.time_to_dock_s for d in drones if d.outcome == "docked" and d.time_to_dock_s is not None]
    seps = [d.min_sep_m for d in drones if d.min_sep_m is not None]
    panels = [d.min_panel_m for d in drones if d.min_panel_m is not None]
    failures: dict[str, int] = {}
    for d in drones:
        if d.outcome in ("failed", "unfinished"):
            kind = (d.reason or d.outcome).split(":")[0]  # "IMU drift: 0.6 m ..." -> "IMU drift"
            failures[kind] = failures.get(kind, 0) + 1
    return {
        "runs": len(results),
        "chasers": len(drones),
        "docking_rate": round(docking_rate(results), 4),
        "inspection_orbit_rate": round(sum(d.outcome == "inspection_orbit" for d in drones) / max(1, len(drones)), 4),
        "failure_rate": round(sum(d.outcome in ("failed", "unfinished") for d in drones) / max(1, len(drones)), 4),
        "min_chaser_separation_m": round(min(seps), 3) if seps else None,
        "min_panel_separation_m": round(min(panels), 3) if panels else None,
        "contacts": sum(len(r.contacts) for r in results),
        "time_to_dock_s": {
            "median": round(statistics.median(times), 2) if times else None,
            "p90": round(sorted(times)[int(0.9 * (len(times) - 1))], 2) if times else None,
            "max": round(max(times), 2) if times else None,
        },
        "failure_reasons": failures,
        "truth": truth_summary(results),
    }


def plot_time_to_dock(path: Path, results: Sequence[TestResult]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    times = [d.time_to_dock_s for r in results for d in r.drones if d.outcome == "docked" and d.time_to_dock_s]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.hist(times, bins=30, color="#3b6ea8")
    ax.set_xlabel("time to dock (s, simulated)")
    ax.set_ylabel("chasers")
    ax.set_title(f"Time to dock, {len(results)} Monte Carlo runs")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
