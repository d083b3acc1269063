"""The lab Monte Carlo's camera timing (drawn from the live campaign's) and the RealSense fault's holes."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from sim.perception.model import Calibration, LiveTiming, PerceptionModel, scene_of
from sim.world import Target
from tools.calibrate_perception import lateness_on_grid


def _exact_model() -> PerceptionModel:
    """Every visible part reported, no false positives, no point lost to the measured residual."""
    cal = Calibration.load()
    exact = dataclasses.replace(
        cal,
        background_rate={},
        drone_as={},
        lost={c: np.zeros_like(v) for c, v in cal.lost.items()},
        detect_p={c: np.ones_like(v) for c, v in cal.detect_p.items()},
    )
    return PerceptionModel(calibration=exact)


@pytest.mark.parametrize("table", ["vision_latency_s", "cycle_lateness_s", "command_latency_s"])
def test_timing_draws_follow_the_live_campaign_s_quantiles(table: str) -> None:
    timing = Calibration.load().timing
    assert timing is not None and "rate 1" in timing.source + Calibration.load().raw["timing"]["recorded_by"]
    rng = np.random.default_rng(0)
    n = 4000
    draws = np.array([timing.draw(getattr(timing, table), rng) for _ in range(n)])
    quantiles = getattr(timing, table)
    for level, q in zip(timing.levels[1:-1], quantiles[1:-1], strict=True):
        if quantiles[0] == quantiles[-1]:
            break
        # The share drawn at or below each fitted quantile is its level, within 4 binomial sigmas (a table
        # with a flat run, such as the cycles' lateness that is 0 up to its 99 %, puts the run's whole mass
        # at its value: the share there is at least the level).
        share = float(np.mean(draws <= q + 1e-12))
        sigma = np.sqrt(level * (1 - level) / n)
        assert share >= level - 4 * sigma - 1e-9
        if q < quantiles[np.searchsorted(timing.levels, level) + 1]:
            assert share <= level + 4 * sigma + 1e-9


def test_the_model_s_latency_is_the_live_campaign_s_not_the_calibration_machine_s() -> None:
    cal = Calibration.load()
    assert cal.timing is not None
    # The pipeline's own latency set far from the live one: the draws say which table they come from.
    pipeline_alone = np.full_like(cal.latency_s, 1.0)
    live = PerceptionModel(calibration=dataclasses.replace(cal, latency_s=pipeline_alone))
    bench = PerceptionModel(calibration=dataclasses.replace(cal, latency_s=pipeline_alone, timing=None))
    rng = np.random.default_rng(1)
    live_draws = [live.latency_s(rng) for _ in range(2000)]
    assert np.median(live_draws) == pytest.approx(cal.timing.vision_latency_s[6], abs=0.01)
    assert max(live_draws) <= cal.timing.vision_latency_s[-1]
    assert bench.latency_s(rng) == 1.0


def test_a_timing_table_loads_from_its_json_and_draws_inside_its_range() -> None:
    timing = LiveTiming.from_json(
        {
            "levels": [0.0, 0.5, 1.0],
            "vision_latency_s": [0.1, 0.2, 0.4],
            "cycle_lateness_s": [0.0, 0.0, 0.01],
            "command_latency_s": [0.001, 0.01, 0.05],
            "source": "test",
        }
    )
    rng = np.random.default_rng(2)
    draws = [timing.draw(timing.vision_latency_s, rng) for _ in range(500)]
    assert min(draws) >= 0.1 and max(draws) <= 0.4
    assert 0.4 < float(np.mean(np.array(draws) <= 0.2)) < 0.6


@pytest.mark.parametrize("phase_ns", [0, 130_000_000, 249_000_000])
def test_cycle_lateness_is_read_off_the_apf_s_grid_whatever_its_phase(phase_ns: int) -> None:
    cycle_ns = 250_000_000
    late_ns = np.zeros(40, dtype=np.int64)
    late_ns[[3, 17, 30]] = [10_000_000, 20_000_000, 60_000_000]
    cycles = 5_000_000_000 + phase_ns + cycle_ns * np.arange(40) + late_ns
    np.testing.assert_array_equal(lateness_on_grid(cycles, cycle_ns), late_ns)


def test_the_realsense_fault_s_holes_starve_a_point_s_depth_window_only_when_they_take_most_of_it() -> None:
    """Localise needs 3 valid pixels of the 5 x 5 window: the body's centre, on its broad face, keeps them
    under the fault's 30 % of extra holes, and loses them under 95 % (P(Binomial(25, 0.05) < 3) = 0.87)."""
    model = _exact_model()
    scene = scene_of(Target().parts_world(), [])
    _, box_px, _, boxes = model.nominal(scene)
    body = [s.part for s in scene].index("body")
    rng = np.random.default_rng(3)
    at_30 = [model.window_losses(boxes, box_px[[body]], 0.3, rng)[0, 0] for _ in range(200)]
    at_95 = [model.window_losses(boxes, box_px[[body]], 0.95, rng)[0, 0] for _ in range(200)]
    none = [model.window_losses(boxes, box_px[[body]], 0.0, rng).any() for _ in range(50)]
    assert sum(at_30) == 0 and not any(none)
    assert 0.75 < np.mean(at_95) < 0.97


def test_the_depth_fault_s_holes_reach_the_model_s_output() -> None:
    model = _exact_model()
    scene = scene_of(Target().parts_world(), [])
    clean = model.detect(scene, np.random.default_rng(4))
    holed = model.detect(scene, np.random.default_rng(4), hole_rate=1.0)
    assert [d.part for d in clean] == [d.part for d in holed]
    assert sum(p.valid for d in clean for p in d.points) > 10
    assert sum(p.valid for d in holed for p in d.points) == 0
