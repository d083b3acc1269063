"""Eq. 1-3: each term's sign and magnitude, symmetry, superposition, the neighbour search, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from services.apf import field
from services.apf.field import Gains, chaser_acceleration, field_acceleration, hill_acceleration

NONE = np.zeros((0, 3))
QUIET = Gains(c=0.0, mu_c=0.0)


def one(position, node, *, repulsive: bool, gains: Gains = QUIET, velocity=(0.0, 0.0, 0.0)) -> np.ndarray:
    nodes = np.array([node], dtype=float)
    rep, att = (nodes, NONE) if repulsive else (NONE, nodes)
    return field_acceleration([position], [velocity], rep, att, gains)[0]


def reference(positions, velocities, repulsive, attractive, g: Gains) -> np.ndarray:
    """Plain loops over Eq. 1 and Eq. 2 as printed in the SPEC."""
    out = np.zeros((len(positions), 3))
    for c, (r, v) in enumerate(zip(positions, velocities, strict=True)):
        for nodes, repel in ((repulsive, True), (attractive, False)):
            for p in nodes:
                rho = r - p
                d = np.linalg.norm(rho)
                scalar = (g.mu_r * (g.r_d - d) if repel else g.mu_a * d) + g.c * (v @ rho)
                out[c] -= scalar * rho / d
        for n, other in enumerate(positions):
            rho = r - other
            d = np.linalg.norm(rho)
            if n != c and 0 < d < g.r_cc:  # rho = 0 has no direction: skipped
                out[c] -= g.mu_c * math.exp(-d) * rho / d
    return out


def test_repulsive_node_pushes_inside_r_d_and_pulls_beyond_it() -> None:
    inside = one((1.0, 0.0, 0.0), (0.0, 0.0, 0.0), repulsive=True)
    assert inside[0] == pytest.approx(0.015 * (2.0 - 1.0)) and inside[0] > 0
    beyond = one((3.0, 0.0, 0.0), (0.0, 0.0, 0.0), repulsive=True)
    assert beyond[0] == pytest.approx(-0.015 * (3.0 - 2.0)) and beyond[0] < 0
    assert np.allclose(one((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), repulsive=True), 0.0)
    np.testing.assert_allclose(inside[1:], 0.0, atol=1e-15)


@pytest.mark.parametrize("distance", [0.1, 1.0, 2.5, 10.0])
def test_attractive_node_always_pulls_with_mu_a_times_rho(distance: float) -> None:
    direction = np.array([1.0, -2.0, 2.0]) / 3.0
    node = np.array([0.5, 0.5, -0.5])
    accel = one(node + distance * direction, node, repulsive=False)
    np.testing.assert_allclose(accel, -0.1 * distance * direction, rtol=1e-12)


def test_damping_opposes_radial_velocity_with_c_times_v_dot_rho() -> None:
    gains = Gains(mu_a=0.0, mu_r=0.0, mu_c=0.0)
    receding = one((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), repulsive=False, gains=gains, velocity=(0.5, 0.0, 0.0))
    assert receding[0] == pytest.approx(-0.08 * 0.5 * 2.0)
    closing = one((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), repulsive=True, gains=gains, velocity=(-0.5, 0.0, 0.0))
    assert closing[0] == pytest.approx(+0.08 * 0.5 * 2.0)
    tangential = one((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), repulsive=False, gains=gains, velocity=(0.0, 0.7, 0.0))
    np.testing.assert_allclose(tangential, 0.0, atol=1e-15)


def test_chasers_repel_each_other_only_inside_r_cc() -> None:
    close = field_acceleration([[0, 0, 0], [0.5, 0, 0]], np.zeros((2, 3)), NONE, NONE, Gains())
    expected = 2.5 * math.exp(-0.5)
    np.testing.assert_allclose(close, [[-expected, 0, 0], [expected, 0, 0]], rtol=1e-12)
    far = field_acceleration([[0, 0, 0], [1.2, 0, 0]], np.zeros((2, 3)), NONE, NONE, Gains())
    np.testing.assert_array_equal(far, 0.0)
    wider = field_acceleration([[0, 0, 0], [1.2, 0, 0]], np.zeros((2, 3)), NONE, NONE, Gains(r_cc=1.5))
    assert wider[1, 0] == pytest.approx(2.5 * math.exp(-1.2))


def test_matches_the_plain_loop_reference() -> None:
    rng = np.random.default_rng(7)
    positions = rng.uniform(-2, 2, (12, 3))
    velocities = rng.normal(0, 0.5, (12, 3))
    repulsive, attractive = rng.uniform(-1, 1, (9, 3)), rng.uniform(-1, 1, (7, 3))
    np.testing.assert_allclose(
        field_acceleration(positions, velocities, repulsive, attractive, Gains()),
        reference(positions, velocities, repulsive, attractive, Gains()),
        rtol=1e-9,
        atol=1e-12,
    )


def test_symmetry_a_mirrored_scene_gives_a_mirrored_field_and_order_does_not_matter() -> None:
    rng = np.random.default_rng(3)
    positions, velocities = rng.uniform(-2, 2, (5, 3)), rng.normal(0, 0.3, (5, 3))
    repulsive, attractive = rng.uniform(-1, 1, (6, 3)), rng.uniform(-1, 1, (4, 3))
    flip = np.array([1.0, -1.0, 1.0])
    base = field_acceleration(positions, velocities, repulsive, attractive)
    mirrored = field_acceleration(positions * flip, velocities * flip, repulsive * flip, attractive * flip)
    np.testing.assert_allclose(mirrored, base * flip, atol=1e-12)
    order = rng.permutation(5)
    shuffled = field_acceleration(positions[order], velocities[order], repulsive[::-1], attractive[::-1])
    np.testing.assert_allclose(shuffled, base[order], atol=1e-12)


def test_superposition_of_node_sets() -> None:
    rng = np.random.default_rng(5)
    positions, velocities = rng.uniform(-3, 3, (4, 3)), rng.normal(0, 0.3, (4, 3))
    a, b = rng.uniform(-1, 1, (5, 3)), rng.uniform(-1, 1, (3, 3))
    gains = Gains(mu_c=0.0)
    both = field_acceleration(positions, velocities, np.vstack((a, b)), np.vstack((b, a)), gains)
    parts = field_acceleration(positions, velocities, a, b, gains) + field_acceleration(
        positions, velocities, b, a, gains
    )
    np.testing.assert_allclose(both, parts, atol=1e-12)


def test_inactive_chasers_get_nothing_and_repel_nobody() -> None:
    positions = np.array([[0.0, 0, 0], [0.3, 0, 0], [5.0, 0, 0]])
    nodes = np.array([[1.0, 1.0, 0.0]])
    out = field_acceleration(positions, np.zeros((3, 3)), nodes, nodes, active=[True, False, True])
    np.testing.assert_array_equal(out[1], 0.0)
    alone = field_acceleration(positions[[0, 2]], np.zeros((2, 3)), nodes, nodes)
    np.testing.assert_allclose(out[[0, 2]], alone)


def test_cell_list_agrees_with_the_dense_pairwise_sum() -> None:
    rng = np.random.default_rng(11)
    positions = rng.uniform(-4, 4, (400, 3))
    positions[1] = positions[0]  # coincident pair: skipped by both
    gains = Gains()
    assert len(positions) > field.DENSE_PAIR_LIMIT
    cells = chaser_acceleration(positions, gains)
    i, j = field._pairs_dense(positions, gains.r_cc)
    dense = np.zeros_like(positions)
    for a, b in zip(i, j, strict=True):
        rho = positions[a] - positions[b]
        d = np.linalg.norm(rho)
        if d >= field.COINCIDENT_M:
            dense[a] -= gains.mu_c * math.exp(-d) * rho / d
    np.testing.assert_allclose(cells, dense, atol=1e-12)
    assert np.count_nonzero(np.abs(cells).sum(axis=1)) > 300


def test_bad_input_never_produces_nan() -> None:
    positions = np.array([[1.0, 0, 0], [np.nan, 0, 0], [0.0, np.inf, 0], [2.0, 2.0, 0.0], [2.0, 2.0, 0.0]])
    velocities = np.zeros((5, 3))
    velocities[3] = (np.inf, 0, 0)
    repulsive = np.array([[0.0, 0, 0], [np.nan, 1, 1], [1.0, 0.0, 0.0]])  # the last one coincides with chaser 0
    out = field_acceleration(positions, velocities, repulsive, [[0.0, 0.0, 1.0]])
    assert np.isfinite(out).all()
    np.testing.assert_array_equal(out[[1, 2, 3]], 0.0)
    # The origin pushes +0.015 along x, the attractive node pulls -0.1 (1, 0, -1); the coincident node is skipped.
    np.testing.assert_allclose(out[0], [0.015 - 0.1, 0.0, 0.1], atol=1e-12)
    assert np.isfinite(field_acceleration([[1e300, 1e300, 1e300]], [[1e300, 0, 0]], [[0, 0, 0]], NONE)).all()


def test_coincident_chasers_and_empty_inputs() -> None:
    same = field_acceleration([[1.0, 1, 1], [1.0, 1, 1]], np.zeros((2, 3)), NONE, NONE)
    np.testing.assert_array_equal(same, 0.0)
    assert field_acceleration(NONE, NONE, [[0, 0, 0]], NONE).shape == (0, 3)
    np.testing.assert_array_equal(field_acceleration([[1.0, 2, 3]], [[0.0, 0, 0]], NONE, NONE), 0.0)


def test_shape_and_gain_errors_are_named() -> None:
    with pytest.raises(ValueError, match=r"positions of shape \(N, 3\)"):
        field_acceleration([[1.0, 2.0]], [[0.0, 0.0]], NONE, NONE)
    with pytest.raises(ValueError, match="velocities of shape"):
        field_acceleration([[1.0, 2, 3]], np.zeros((2, 3)), NONE, NONE)
    with pytest.raises(ValueError, match="active of shape"):
        field_acceleration([[1.0, 2, 3]], [[0.0, 0, 0]], NONE, NONE, active=[True, False])
    with pytest.raises(ValueError, match=r"Gains\.mu_a"):
        Gains(mu_a=float("nan"))
    with pytest.raises(ValueError, match="r_cc"):
        Gains(r_cc=-1.0)


def test_hill_term_is_zero_in_the_lab_and_eq_3_in_orbit() -> None:
    positions, velocities = np.array([[1.0, 2.0, 3.0]]), np.array([[0.1, 0.2, 0.3]])
    np.testing.assert_array_equal(hill_acceleration(positions, velocities, 0.0, 0.0), 0.0)
    w, w_dot = 0.01, 0.001
    expected = [2 * w * 0.3 + w_dot * 3.0, -(w**2) * 2.0, 3 * w**2 * 3.0 - 2 * w * 0.1 - w_dot * 1.0]
    np.testing.assert_allclose(hill_acceleration(positions, velocities, w, w_dot)[0], expected)
    with pytest.raises(ValueError, match="finite w"):
        hill_acceleration(positions, velocities, math.nan, 0.0)


def test_the_small_and_the_table_paths_agree_with_the_reference() -> None:
    rng = np.random.default_rng(13)
    positions = rng.uniform(-3, 3, (60, 3))
    velocities = rng.normal(0, 0.5, (60, 3))
    repulsive, attractive = rng.uniform(-1, 1, (50, 3)), rng.uniform(-1, 1, (40, 3))
    assert len(positions) * 90 > field.SMALL_PAIRS  # the table (matrix) path, with the cell list
    expected = reference(positions, velocities, repulsive, attractive, Gains())
    np.testing.assert_allclose(field_acceleration(positions, velocities, repulsive, attractive), expected, atol=1e-11)
    table = field.node_table(repulsive, attractive, Gains())
    np.testing.assert_allclose(
        field.target_acceleration(positions[:3], velocities[:3], table, Gains().c),
        field._target_small(positions[:3], velocities[:3], repulsive, attractive, Gains()),
        atol=1e-12,
    )


def test_the_three_chaser_term_paths_agree() -> None:
    rng = np.random.default_rng(17)
    positions = rng.uniform(-0.8, 0.8, (6, 3))
    positions[5] = positions[4]  # coincident: skipped
    gains = Gains()
    tiny = field._chaser_tiny(positions, gains)
    np.testing.assert_allclose(tiny, field._chaser_dense(positions, gains), atol=1e-12)
    np.testing.assert_allclose(tiny, reference(positions, np.zeros((6, 3)), NONE, NONE, gains), atol=1e-12)
    assert np.abs(tiny).sum() > 0
