"""Deprojection: analytic pinhole cases, distortion round trips, and agreement with librealsense."""

from __future__ import annotations

import numpy as np
import pytest

from schemas.vision import CameraIntrinsics
from services.vision.deproject import deproject, project
from tests.conftest import pyrealsense2_or_skip

MODELS = ("none", "brown_conrady", "inverse_brown_conrady", "modified_brown_conrady")
COEFFS = (0.12, -0.08, 0.0015, -0.001, 0.02)


def intrinsics(model: str = "none", coeffs: tuple[float, ...] = (0.0,) * 5) -> CameraIntrinsics:
    return CameraIntrinsics(width=848, height=480, fx=615.0, fy=612.0, ppx=421.5, ppy=243.0, model=model, coeffs=coeffs)  # type: ignore[arg-type]


def pixel_grid(step: int = 16) -> np.ndarray:
    u, v = np.meshgrid(np.arange(0, 848, step, dtype=float), np.arange(0, 480, step, dtype=float))
    return np.stack([u.ravel(), v.ravel()], axis=1)


def test_plane_at_known_distance_pinhole() -> None:
    pixels = pixel_grid()
    points = deproject(intrinsics(), pixels, np.full(len(pixels), 2.5))
    assert np.allclose(points[:, 2], 2.5)
    assert np.allclose(points[:, 0], (pixels[:, 0] - 421.5) / 615.0 * 2.5)
    assert np.allclose(points[:, 1], (pixels[:, 1] - 243.0) / 612.0 * 2.5)


def test_principal_point_lies_on_the_optical_axis_for_every_model() -> None:
    for model in MODELS:
        point = deproject(intrinsics(model, COEFFS), np.array([[421.5, 243.0]]), np.array([1.7]))[0]
        assert np.allclose(point, [0.0, 0.0, 1.7], atol=1e-9), model


def test_tilted_plane_points_lie_on_the_plane() -> None:
    # Plane n . p = d with n tilted 20 degrees about y: depth per pixel from the ray, then deproject.
    k = intrinsics()
    normal = np.array([np.sin(np.radians(20)), 0.0, np.cos(np.radians(20))])
    pixels = pixel_grid(32)
    rays = np.stack([(pixels[:, 0] - k.ppx) / k.fx, (pixels[:, 1] - k.ppy) / k.fy, np.ones(len(pixels))], axis=1)
    depth = 3.0 / (rays @ normal)
    points = deproject(k, pixels, depth)
    assert np.allclose(points @ normal, 3.0)


@pytest.mark.parametrize("model", MODELS)
def test_distortion_round_trip(model: str) -> None:
    k = intrinsics(model, COEFFS)
    pixels = pixel_grid(24)
    depth = np.linspace(0.4, 5.5, len(pixels))
    points = deproject(k, pixels, depth)
    assert np.allclose(project(k, points), pixels, atol=1e-3)
    assert np.allclose(points[:, 2], depth)


@pytest.mark.parametrize("model", ["brown_conrady", "inverse_brown_conrady", "modified_brown_conrady"])
def test_distortion_moves_off_axis_rays(model: str) -> None:
    pixels = np.array([[10.0, 10.0]])
    undistorted = deproject(intrinsics(), pixels, np.array([2.0]))
    distorted = deproject(intrinsics(model, COEFFS), pixels, np.array([2.0]))
    assert np.linalg.norm(undistorted - distorted) > 0.01


def test_matches_librealsense() -> None:
    rs = pyrealsense2_or_skip()
    rs_models = {
        "none": rs.distortion.none,
        "brown_conrady": rs.distortion.brown_conrady,
        "inverse_brown_conrady": rs.distortion.inverse_brown_conrady,
    }
    rng = np.random.default_rng(3)
    pixels = rng.uniform([0, 0], [848, 480], (60, 2))
    depth = rng.uniform(0.3, 6.0, 60)
    for model, rs_model in rs_models.items():
        k = intrinsics(model, COEFFS)
        ri = rs.intrinsics()
        ri.width, ri.height, ri.fx, ri.fy, ri.ppx, ri.ppy = 848, 480, k.fx, k.fy, k.ppx, k.ppy
        ri.model, ri.coeffs = rs_model, list(COEFFS)
        expected = np.array(
            [rs.rs2_deproject_pixel_to_point(ri, list(p), float(z)) for p, z in zip(pixels, depth, strict=False)]
        )
        ours = deproject(k, pixels, depth)
        assert np.allclose(ours, expected, atol=2e-5), model  # librealsense computes in float32
        rs_pixels = np.array([rs.rs2_project_point_to_pixel(ri, list(p)) for p in ours])
        assert np.allclose(project(k, ours), rs_pixels, atol=2e-3), model


def test_mismatched_lengths_raise() -> None:
    with pytest.raises(ValueError, match="one depth per pixel"):
        deproject(intrinsics(), np.zeros((3, 2)), np.ones(2))


@pytest.mark.parametrize("model", MODELS)
def test_zero_coefficients_are_the_pinhole_model_and_skip_the_iterations(
    model: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A D435i colour stream reports inverse Brown-Conrady with zero coefficients: the pinhole result, bit for bit,
    without the 10 (or 200) rounds of iterations."""
    import services.vision.deproject as module

    pixels = pixel_grid(24)
    depth = np.linspace(0.4, 5.5, len(pixels))
    pinhole = deproject(intrinsics(), pixels, depth)
    for table in (module._UNDISTORT, module._DISTORT):
        for key, lens in list(table.items()):
            monkeypatch.setitem(table, key, lambda *_, lens=lens: pytest.fail(f"{lens.__name__} ran for zero coeffs"))
    zero = intrinsics(model)
    np.testing.assert_array_equal(deproject(zero, pixels, depth), pinhole)
    np.testing.assert_array_equal(project(zero, pinhole), project(intrinsics(), pinhole))
