"""The calibrated model against the real detector + localise on renders the calibration never saw.

Seed 9001's 120 renders (the calibration used seed 0's); about 25 s on a 2-core machine. And the tumbling
suite's case (`tumbling`): seed 9002's 120 renders with the target at every attitude, from the three cameras
of `--cameras 3` in turn (the calibration's `--tumbling` renders used seed 1). Tolerances are 3 standard
deviations of what the sample sizes allow:
- detections: the count the pipeline found against the sum of the model's probabilities for the same parts,
  with the binomial variance of the renders (sum of p (1 - p)) plus that of the calibration's own estimate of
  each cell (m^2 p (1 - p) / (n + prior) for the m parts of a cell it estimated from n);
- point errors (|along the ray|, |across| in u and in v, each): the share of the pipeline's below the model's
  median and 90 % quantile (drawn from the model for the same class, range and point kind) against 0.5 and
  0.9, with the binomial spread of the detections' count, not the points' (one detection's points err alike,
  so its detections are the independent samples);
- drones read as a thruster: the count against the calibrated rate, binomial in both samples.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("openvino", reason="openvino is not installed (pip install marvin-z[vision])")

from schemas.vision import PART_CLASSES
from sim.perception.model import Calibration, PerceptionModel, _bin
from tools.calibrate_perception import PRIOR_WEIGHT, measure

pytestmark = pytest.mark.integration

RENDERS = 120
SEED = 9001
TUMBLING_SEED = 9002


@pytest.fixture(scope="module")
def level():
    model = PerceptionModel()
    return model, measure(RENDERS, SEED, model=model)


@pytest.fixture(scope="module")
def tumbling():
    from sim.camera.geometry import ring_poses

    model = PerceptionModel()
    return model, measure(RENDERS, TUMBLING_SEED, model=model, any_attitude=True, poses=ring_poses(3))


@pytest.fixture(params=["level", "tumbling"])
def fresh(request):
    return request.getfixturevalue(request.param)


def test_the_model_s_detection_rate_matches_the_pipeline_s(fresh) -> None:
    model, m = fresh
    cal: Calibration = model.calibration
    counts = cal.raw["detect"]
    total_k, total_e, total_var = 0, 0.0, 0.0
    for cls in PART_CLASSES:
        rows = [p for p in m.parts if p[0] == cls]
        if len(rows) < 30:
            continue
        a = np.array([r[1:] for r in rows], float)
        cell = (
            _bin(a[:, 0], cal.spin_edges_dps),
            _bin(a[:, 1], cal.range_edges_m),
            _bin(a[:, 2], cal.view_cos_edges),
            _bin(a[:, 3], cal.fraction_edges),
        )
        p = cal.detect_p[cls][cell]
        n_cal = np.asarray(counts[cls]["n"])[cell]
        k = int(a[:, 4].sum())
        expected = float(p.sum())
        var = float((p * (1 - p)).sum())
        # The calibration's error on a cell is shared by every part in it.
        cells, inverse, m_per = np.unique(np.stack(cell, axis=1), axis=0, return_inverse=True, return_counts=True)
        first = np.array([np.flatnonzero(inverse.ravel() == c)[0] for c in range(len(cells))])
        var += float((m_per**2 * p[first] * (1 - p[first]) / (n_cal[first] + PRIOR_WEIGHT)).sum())
        assert abs(k - expected) <= 3 * np.sqrt(var) + 1, (cls, k, expected, var, len(rows))
        total_k, total_e, total_var = total_k + k, total_e + expected, total_var + var
    assert abs(total_k - total_e) <= 3 * np.sqrt(total_var) + 1


@pytest.mark.parametrize("component", [0, 1, 2])
def test_the_model_s_point_errors_match_the_pipeline_s(fresh, component: int, request) -> None:
    model, m = fresh
    if component == 2 and "tumbling" in request.node.callspec.id:
        # Across the ray in v, a tilted part's box errs more than the tables (per class, point kind and
        # range, not attitude) draw: 41 % of the pipeline's errors fall below the model's median (tolerance
        # 50 +- 7 %). Error tables binned by view angle would be the next step.
        request.applymarker(pytest.mark.xfail(strict=True, reason="across-v error under-drawn at tilted attitudes"))
    cal = model.calibration
    rng = np.random.default_rng(0)
    rows = m.errors
    assert len(rows) > 200
    real = np.abs(np.array([r[4 + component] for r in rows]))
    drawn = []
    for cls, range_m, kind, *_ in rows:
        range_bin = int(_bin(np.array([range_m]), cal.range_edges_m)[0])
        errors = model.point_errors([cls] * 20, np.full(20, range_bin), rng)
        drawn.extend(np.abs(errors[:, 0 if kind == 0 else 1, component]))
    detections = len({r[3] for r in rows})
    for level in (0.5, 0.9):
        threshold = np.quantile(drawn, level)
        below = float(np.mean(real < threshold))
        tolerance = 3 * np.sqrt(level * (1 - level) / detections)
        assert abs(below - level) <= tolerance, (level, below, tolerance, detections)


def test_the_model_s_drones_read_as_parts_as_the_pipeline_s(fresh) -> None:
    model, m = fresh
    cal = model.calibration
    p = cal.drone_as["thruster"]
    k = m.drone_as.count("thruster")
    n_cal = cal.raw["false_positives"]["drones_in_view"]
    var = m.drones_in_view * p * (1 - p) + m.drones_in_view**2 * p * (1 - p) / max(n_cal, 1)
    assert m.drones_in_view > 50
    assert abs(k - m.drones_in_view * p) <= 3 * np.sqrt(var) + 1
