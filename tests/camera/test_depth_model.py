"""D435i-like depth model: holes are 0, nothing below 0.3 m, error grows with range squared, faults act."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from sim.camera.depth_model import D435I_SIGMA_PER_M2, DepthModel
from sim.camera.geometry import D435I_COLOR_848X480, CameraPose
from sim.camera.rig import LabCameraRig
from sim.world import Target

W, H = 160, 120


def _plane(distance_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    depth = np.full((H, W), distance_m, np.float32)
    return depth, np.zeros((H, W), np.int16), np.zeros((H, W), np.float32)


def _measured(model: DepthModel, distance_m: float) -> np.ndarray:
    out = model.apply(*_plane(distance_m)).astype(float) * model.config.depth_scale_m
    return out[out > 0]


def test_error_grows_with_range_squared() -> None:
    model = DepthModel(W, H, seed=3)
    near, far = _measured(model, 1.0), _measured(model, 4.0)
    ratio = far.std() / near.std()
    assert 10.0 < ratio < 25.0  # 16 for a range-squared law
    assert abs(far.std() - D435I_SIGMA_PER_M2 * 16) < 0.3 * D435I_SIGMA_PER_M2 * 16


def test_depth_error_scale_and_bias_faults() -> None:
    model = DepthModel(W, H, seed=4)
    clean = _measured(model, 3.0)
    model.faults.depth_error_scale = 5.0
    model.faults.depth_bias_m = 0.2
    faulty = _measured(model, 3.0)
    assert 3.5 < faulty.std() / clean.std() < 6.5
    assert abs(np.median(faulty) - np.median(clean) - 0.2) < 0.02


def test_nothing_below_minimum_range_and_no_surface_is_zero() -> None:
    model = DepthModel(W, H, seed=5)
    depth, ids, holes = _plane(0.25)
    depth[:, : W // 2] = 0.0  # no surface at all on the left
    out = model.apply(depth, ids, holes)
    assert out.max() == 0
    # Across a real scene too: every non-zero value is at least the minimum range.
    rig = LabCameraRig(D435I_COLOR_848X480, CameraPose.look_at((-0.8, 0.0, 0.0)), seed=5)
    shot = rig.capture(Target(), [], 0.0)
    valid = shot.depth_u16[shot.depth_u16 > 0]
    assert valid.size > 0 and valid.min() >= 300


def test_camera_inside_minimum_range_sees_holes_only() -> None:
    rig = LabCameraRig(D435I_COLOR_848X480, CameraPose.look_at((-0.27, 0.0, 0.0)), floor_depth_m=None, seed=6)
    shot = rig.capture(Target(), [], 0.0)  # the body face fills the view 2 cm away
    assert shot.depth_u16[200:280, 380:460].max() == 0


def test_edges_and_dark_surfaces_have_holes() -> None:
    model = DepthModel(W, H, seed=7)
    depth, ids, hole_prob = _plane(2.0)
    ids[:, W // 2 :] = 1  # an object boundary down the middle
    hole_prob[: H // 2, :] = 0.35  # a dark surface on the top half
    out = model.apply(depth, ids, hole_prob)
    edge = out[H // 2 :, W // 2 - 2 : W // 2 + 2]
    bright = out[H // 2 :, : W // 4]
    dark = out[: H // 2, : W // 4]
    assert (edge == 0).mean() > 0.4
    assert (bright == 0).mean() < 0.02
    assert 0.25 < (dark == 0).mean() < 0.45


def test_hole_rate_fault() -> None:
    model = DepthModel(W, H, seed=8)
    model.faults.hole_rate = 0.5
    out = model.apply(*_plane(2.0))
    assert 0.4 < (out == 0).mean() < 0.6


def test_a_depth_step_loses_its_edge_whichever_way_it_runs() -> None:
    model = DepthModel(W, H, seed=9)
    for axis in (0, 1):
        depth, ids, hole_prob = _plane(2.0)
        if axis == 0:
            depth[H // 2 :, :] = 3.5  # one surface, a step across the rows (a floor's far edge)
        else:
            depth[:, W // 2 :] = 3.5
        out = model.apply(depth, ids, hole_prob)
        step = (
            out[H // 2 - 2 : H // 2 + 2, W // 4 : 3 * W // 4]
            if axis == 0
            else out[H // 4 : 3 * H // 4, W // 2 - 2 : W // 2 + 2]
        )
        assert (step == 0).mean() > 0.4, f"no edge holes along a step across axis {axis}"


def test_the_lab_s_dark_thruster_and_the_drones_lose_depth_as_dark_paint_does() -> None:
    from sim.camera.materials import lab_materials

    materials = lab_materials()
    assert materials["thruster"].hole_prob == materials["drone"].hole_prob > 10 * materials["antenna"].hole_prob


def test_the_lab_depth_error_is_the_render_s_own_resolution_s() -> None:
    from sim.camera.depth_model import depth_sigma_per_m2, lab_depth_config

    assert depth_sigma_per_m2(848) == pytest.approx(D435I_SIGMA_PER_M2)
    assert depth_sigma_per_m2(424) == pytest.approx(2.0 * D435I_SIGMA_PER_M2)  # half the focal, twice the error
    w, h = 424, 240

    def std_at_3_m(model: DepthModel) -> float:
        out = model.apply(np.full((h, w), 3.0, np.float32), np.zeros((h, w), np.int16), np.zeros((h, w), np.float32))
        return float((out[out > 0] * model.config.depth_scale_m).std())

    ideal, lab = std_at_3_m(DepthModel(w, h, seed=10)), std_at_3_m(DepthModel(w, h, 10, lab_depth_config(w)))
    assert ideal == pytest.approx(9 * D435I_SIGMA_PER_M2, rel=0.15)  # 3.2 cm at 3 m
    assert lab == pytest.approx(18 * D435I_SIGMA_PER_M2, rel=0.15) and lab > 1.7 * ideal  # 6.4 cm


def test_the_lab_s_surface_holes_are_patches_not_single_pixels() -> None:
    from sim.camera.depth_model import lab_depth_config

    w, h = 424, 240
    depth, ids = np.full((h, w), 2.0, np.float32), np.zeros((h, w), np.int16)
    foil = np.full((h, w), 0.12, np.float32)  # the lab's foil (sim.camera.materials)

    def holes(model: DepthModel) -> tuple[float, float]:
        out = model.apply(depth, ids, foil)
        _count, _labels, stats, _ = cv2.connectedComponentsWithStats((out == 0).astype(np.uint8), connectivity=4)
        sizes = stats[1:, cv2.CC_STAT_AREA]
        return float((out == 0).mean()), float(sizes.mean())

    ideal_share, ideal_size = holes(DepthModel(w, h, seed=11))
    lab_share, lab_size = holes(DepthModel(w, h, 11, lab_depth_config(w)))
    # The same share of the foil is lost, in blobs of tens of pixels rather than pixels alone.
    assert ideal_share == pytest.approx(0.12, abs=0.02) and lab_share == pytest.approx(0.12, abs=0.04)
    assert ideal_size < 1.5 and lab_size > 10.0


def test_the_lab_camera_rig_uses_the_lab_depth_and_the_ideal_rig_the_ideal_one() -> None:
    from sim.camera.depth_model import lab_depth_config
    from sim.camera.geometry import scaled_intrinsics
    from sim.camera.optics import lab_camera_realism

    small = scaled_intrinsics(D435I_COLOR_848X480, 424, 240)
    pose = CameraPose.look_at((-3.0, 0.0, 1.2))
    assert LabCameraRig(small, pose, seed=1).depth_model.config == DepthModel(424, 240).config
    lab = LabCameraRig(small, pose, seed=1, realism=lab_camera_realism()).depth_model.config
    assert lab == lab_depth_config(424)
