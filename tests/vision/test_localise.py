"""Five points per box: depth windows, holes and range limits, extrinsics."""

from __future__ import annotations

import numpy as np
import pytest

from schemas.vision import CameraIntrinsics
from services.vision.boxes import Boxes
from services.vision.deproject import deproject
from services.vision.localise import DepthPolicy, Extrinsics, image_points, localise, window_depth_m

K = CameraIntrinsics(width=848, height=480, fx=615.0, fy=615.0, ppx=424.0, ppy=240.0)
POLICY = DepthPolicy()


def one_box(xyxy: tuple[float, float, float, float], cls: int = 0) -> Boxes:
    return Boxes(np.array([xyxy], dtype=float), np.array([0.9]), np.array([cls]))


def plane(depth_m: float, scale: float = 0.001) -> np.ndarray:
    return np.full((480, 848), round(depth_m / scale), dtype=np.uint16)


def test_image_points_order_and_inset() -> None:
    pts = image_points(np.array([[100.0, 200.0, 200.0, 300.0]]), 0.15)[0]
    assert np.allclose(pts, [[150, 250], [115, 215], [185, 215], [185, 285], [115, 285]])


def test_plane_points_deproject_to_the_plane() -> None:
    (det,) = localise(one_box((300, 100, 500, 300)), plane(2.0), 0.001, K, Extrinsics.identity(), POLICY)
    assert det.part == "body" and all(p.valid for p in det.points)
    xyz = np.array([[p.x_m, p.y_m, p.z_m] for p in det.points])
    assert np.allclose(xyz[:, 2], 2.0)
    uv = image_points(np.array([[300.0, 100.0, 500.0, 300.0]]), 0.15)[0] - 0.5
    assert np.allclose(xyz, deproject(K, uv, np.full(5, 2.0)))


def test_median_ignores_holes_and_outliers() -> None:
    depth = plane(3.0)
    depth[238:243, 420:425] = 0  # a hole over most of a 5x5 window
    depth[240, 426] = 9000  # a 9 m reading: out of range
    depth[241, 426] = 3100
    z = window_depth_m(depth, 0.001, np.array([[424.0, 240.0]]), DepthPolicy(window_px=9))
    assert z[0] == pytest.approx(3.0)


def test_point_on_a_hole_is_invalid() -> None:
    depth = plane(2.0)
    depth[:, :424] = 0
    (det,) = localise(one_box((100, 100, 300, 300)), depth, 0.001, K, Extrinsics.identity(), POLICY)
    assert not any(p.valid for p in det.points)
    assert all((p.x_m, p.y_m, p.z_m) == (0.0, 0.0, 0.0) for p in det.points)


@pytest.mark.parametrize("depth_m", [0.2, 7.5])
def test_out_of_range_depth_is_invalid(depth_m: float) -> None:
    (det,) = localise(one_box((300, 100, 500, 300)), plane(depth_m), 0.001, K, Extrinsics.identity(), POLICY)
    assert not any(p.valid for p in det.points)


def test_frame_without_depth_marks_every_point_invalid() -> None:
    dets = localise(one_box((300, 100, 500, 300), cls=1), None, 0.001, K, Extrinsics.identity(), POLICY)
    assert dets[0].part == "solar_panel" and not any(p.valid for p in dets[0].points)


def test_depth_scale_is_applied() -> None:
    (det,) = localise(one_box((300, 100, 500, 300)), plane(1.5, 0.0001), 0.0001, K, Extrinsics.identity(), POLICY)
    assert det.points[0].z_m == pytest.approx(1.5)


def test_extrinsics_matrix_and_quaternion_agree() -> None:
    # Camera 3 m behind the target on APF -x, looking along APF +x: cam x -> APF y, cam y -> APF z, cam z -> APF x.
    rotation = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    matrix = np.eye(4)
    matrix[:3, :3], matrix[:3, 3] = rotation, [-3.0, 0.0, 0.0]
    from_matrix = Extrinsics.from_matrix(matrix.tolist())
    from_quat = Extrinsics.from_translation_quaternion((-3.0, 0.0, 0.0), (0.5, 0.5, 0.5, 0.5))
    assert np.allclose(from_matrix.rotation, from_quat.rotation)
    (det,) = localise(one_box((324.5, 140.5, 524.5, 340.5)), plane(3.0), 0.001, K, from_matrix, POLICY)
    assert det.points[0].x_m == pytest.approx(0.0, abs=1e-3)  # the box centre is on the optical axis
    assert abs(det.points[0].y_m) < 1e-3 and abs(det.points[0].z_m) < 1e-3


def test_bad_extrinsics_are_refused() -> None:
    with pytest.raises(ValueError, match="last row"):
        Extrinsics.from_matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]])
    with pytest.raises(ValueError, match="proper rotation"):
        Extrinsics.from_matrix([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    with pytest.raises(ValueError, match="unit quaternion"):
        Extrinsics.from_translation_quaternion((0, 0, 0), (0, 0, 0, 0))


def test_bad_policy_is_refused() -> None:
    with pytest.raises(ValueError, match="odd window_px"):
        DepthPolicy(window_px=4)


def test_corners_that_miss_the_part_and_read_the_floor_behind_it_are_invalid() -> None:
    # A 0.5 m part 3 m away whose lower box corners fall past its edge onto a floor 1.5 m further back.
    depth = plane(3.0)
    depth[260:, :] = 4500
    box = (390, 200, 460, 280)  # ~0.34 m wide at 3 m; the bottom inset corners sit at row 268
    (det,) = localise(one_box(box), depth, 0.001, K, Extrinsics.identity(), POLICY)
    assert [p.valid for p in det.points] == [True, True, True, False, False]


def test_a_tilted_face_keeps_every_point() -> None:
    # The same part seen obliquely: its face recedes 0.3 m across the box, within its own size.
    depth = plane(3.0)
    cols = np.arange(848)
    depth[:, :] = np.clip(3000 + (cols - 390) * 4.2, 2500, 4000).astype(np.uint16)[None, :]
    (det,) = localise(one_box((390, 200, 460, 280)), depth, 0.001, K, Extrinsics.identity(), POLICY)
    assert all(p.valid for p in det.points)


def test_with_the_centroid_on_a_hole_the_corners_median_is_the_reference() -> None:
    # P1 reads a hole; three corners see the part at 3 m, one the wall 1.5 m behind: that one is off.
    depth = plane(3.0)
    box = (390, 200, 460, 280)
    depth[235:245, 420:430] = 0  # the hole under P1 (425, 240)
    depth[262:275, 395:410] = 4500  # the bottom-left inset corner (400.5, 268)
    (det,) = localise(one_box(box), depth, 0.001, K, Extrinsics.identity(), POLICY)
    assert [p.valid for p in det.points] == [False, True, True, True, False]
    assert det.points[1].z_m == pytest.approx(3.0)


def test_a_point_whose_undistortion_diverges_is_invalid_not_a_valid_nan() -> None:
    # Strong modified Brown-Conrady terms: the fixed-point undistortion diverges at the frame's corners.
    k = CameraIntrinsics(
        width=160,
        height=120,
        fx=60.0,
        fy=60.0,
        ppx=80.0,
        ppy=60.0,
        model="modified_brown_conrady",
        coeffs=(0.5, 0.5, 0.1, 0.1, 0.5),
    )
    boxes = Boxes(np.array([[0.0, 0.0, 160.0, 120.0]]), np.array([0.9]), np.array([0]))
    with np.errstate(all="ignore"):
        points = localise(boxes, np.full((120, 160), 2000, np.uint16), 0.001, k, Extrinsics.identity(), DepthPolicy())[
            0
        ].points
    assert points[0].valid and points[0].z_m == pytest.approx(2.0)  # the centre undistorts fine
    assert not all(p.valid for p in points[1:])
    assert all(np.isfinite([p.x_m, p.y_m, p.z_m]).all() for p in points if p.valid)


def test_a_point_that_deprojects_beyond_any_lab_is_invalid() -> None:
    # A focal length of 1e-9 px (a corrupt calibration) puts an off-centre pixel at 1e11 m sideways.
    k = CameraIntrinsics(width=160, height=120, fx=1e-9, fy=1e-9, ppx=80.0, ppy=60.0)
    boxes = Boxes(np.array([[0.0, 0.0, 160.0, 120.0]]), np.array([0.9]), np.array([0]))
    points = localise(boxes, np.full((120, 160), 2000, np.uint16), 0.001, k, Extrinsics.identity(), DepthPolicy())[
        0
    ].points
    assert not any(p.valid for p in points[1:])  # the corners; the centroid sits on the principal point
