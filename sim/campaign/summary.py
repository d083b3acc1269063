"""A campaign's summary: summary.json in the output folder, and what the command prints at the end."""

from __future__ import annotations

import json
from pathlib import Path

from sim.campaign.labsetup import LabWorld
from sim.campaign.report import format_table, monte_carlo_stats, plot_time_to_dock, write_summary
from sim.campaign.results import TestResult, input_age_summary
from sim.lab import real_time_at


def _pace(results: list[TestResult]) -> tuple[float, float, float]:
    """(simulated seconds flown, the tests' wall seconds, their ratio: NaN without any wall time)."""
    flown_s, flying_wall_s = sum(r.sim_duration_s for r in results), sum(r.wall_s for r in results)
    return flown_s, flying_wall_s, flown_s / flying_wall_s if flying_wall_s > 0 else float("nan")


def camera_rates(results: list[TestResult]) -> dict[str, dict]:
    """Per camera, over the tests' missions: the lowest and the mean of its rendered frames and of its
    vision service's observations per simulated second."""
    out: dict[str, dict] = {}
    ids = sorted({cid for r in results for cid in (r.cameras or {})})
    for cid in ids:
        per_test = [r.cameras[cid] for r in results if r.cameras and cid in r.cameras]
        frames = [c["frames_per_s"] for c in per_test]
        seen = [c["observations_per_s"] for c in per_test]
        out[cid] = {
            "frames_per_s_mean": round(sum(frames) / len(frames), 2),
            "frames_per_s_min": min(frames),
            "observations_per_s_mean": round(sum(seen) / len(seen), 2),
            "observations_per_s_min": min(seen),
            "frames_skipped": sum(c["frames_skipped"] for c in per_test),
        }
    return out


def table_2_extra(
    results: list[TestResult], lab_world: LabWorld, *, guidance: str, rate: float, preset: str, seed: int, wall_s: float
) -> dict:
    """summary.json's campaign-wide fields: the world, and how the lab kept pace with the asked rate."""
    _, flying_wall_s, pace = _pace(results)
    return {
        "world": lab_world.kind,
        "guidance": guidance,
        "target_at_m": list(lab_world.target_at_m),
        "camera_fps": lab_world.camera_fps,
        "cameras": lab_world.cameras,
        "vision_board": lab_world.vision_board,
        "camera_rates": camera_rates(results),
        "wall_s": round(wall_s, 1),
        "rate": rate,
        "pace": round(pace, 2) if flying_wall_s > 0 else None,
        "lab_holds": sum(r.lab_holds for r in results),
        "lab_slowdowns": sum(r.lab_slowdowns for r in results),
        "lab_max_lag_s": round(max((r.lab_max_lag_s for r in results), default=0.0), 3),
        "lab_lag_episodes": sum(r.lab_lag_episodes for r in results),
        "command_input_age_s": input_age_summary(
            [a for r in results for a in r.observation_ages_s], [a for r in results for a in r.mocap_ages_s]
        ),
        "preset": preset,
        "seed": seed,
    }


def report_table_2(
    results: list[TestResult],
    lab_world: LabWorld,
    out: Path,
    *,
    guidance: str,
    rate: float,
    preset: str,
    seed: int,
    wall_s: float,
) -> None:
    """Print the results table and the pace, and write summary.json."""
    extra = table_2_extra(results, lab_world, guidance=guidance, rate=rate, preset=preset, seed=seed, wall_s=wall_s)
    print(f"world {lab_world.kind}, guidance {guidance}, rate {rate:g}x, preset {preset}: outcomes judged by the truth")
    print(format_table(results))
    write_summary(out / "summary.json", results, extra)
    # The lab slows below the asked rate where the machine cannot keep up (sim/lab.py): say so.
    flown_s, flying_wall_s, pace = _pace(results)
    if real_time_at(rate):
        # A real-time lab never slows nor holds: what it can show is how far it fell behind the wall clock.
        lag_text = (
            f"the world fell behind the wall clock by up to {extra['lab_max_lag_s']:.2f} s, "
            f"{extra['lab_lag_episodes']} times by more than 0.1 s"
        )
    else:
        lag_text = (
            f"the lab slowed {extra['lab_slowdowns']} times and held time {extra['lab_holds']} times for a late service"
        )
    ages = extra["command_input_age_s"]
    print(
        "inputs' age as each move left the gateway (p50 / p99): observation "
        f"{ages['observation']['p50']} / {ages['observation']['p99']} s, mocap "
        f"{ages['mocap']['p50']} / {ages['mocap']['p99']} s over {ages['observation']['moves']} moves"
    )
    rates = extra["camera_rates"]
    if rates:
        cells = ", ".join(
            f"{cid} {r['frames_per_s_mean']:.2f} frames/s ({r['frames_skipped']} skipped), "
            f"vision {r['observations_per_s_mean']:.2f} observations/s"
            for cid, r in rates.items()
        )
        print(f"cameras at {lab_world.camera_fps:g} FPS asked, per simulated second over the missions: {cells}")
    print(
        f"campaign wall time {wall_s:.0f} s; {flown_s:.0f} simulated s in {flying_wall_s:.0f} s of the tests' wall "
        f"time, start-up included: {pace:.1f}x (asked {rate:g}x); {lag_text}; outputs in {out}"
    )


def report_monte_carlo(
    results: list[TestResult], lab_world: LabWorld, out: Path, *, guidance: str, preset: str, seed: int, wall_s: float
) -> None:
    """Write the time-to-dock plot and summary.json, and print the Monte Carlo statistics."""
    stats = monte_carlo_stats(results)
    stats["wall_s"] = round(wall_s, 1)
    plot_time_to_dock(out / "time_to_dock.png", results)
    extra = {"monte_carlo": stats, "seed": seed, "preset": preset, "cameras": lab_world.cameras}
    write_summary(out / "summary.json", results, {"world": lab_world.kind, "guidance": guidance, **extra})
    print(json.dumps(stats, indent=2))
    print(f"outputs in {out}")


__all__ = ["report_monte_carlo", "report_table_2", "table_2_extra"]
