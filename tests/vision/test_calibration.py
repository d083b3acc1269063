"""The camera -> APF calibration from point pairs (services.vision.calibration) and `marvin vision
calibrate`: a fit recovers the pose the pairs were made with, and a check passes a configured pose only
within the stated tolerance."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from schemas.vision import CameraIntrinsics
from services.apf.rotation import exp
from services.cli import main
from services.vision import calibration
from services.vision.deproject import project
from services.vision.localise import Extrinsics

TRUTH = Extrinsics.from_matrix(
    [[0, -0.371391, 0.928477, -3], [1, 0, 0, 0], [0, 0.928477, 0.371391, -1.2], [0, 0, 0, 1]]
)
"""The simulated lab's camera pose (compose.yaml's dev stack)."""
K = CameraIntrinsics(width=848, height=480, fx=615.0, fy=615.0, ppx=424.0, ppy=240.0)


def spots(n: int = 8, seed: int = 0) -> np.ndarray:
    """Camera-frame points in the view, 2-4 m out (a marker moved around the target's place)."""
    rng = np.random.default_rng(seed)
    uv = np.column_stack([rng.uniform(100, 748, n), rng.uniform(60, 420, n)])
    z = rng.uniform(2.0, 4.0, n)
    return np.column_stack([(uv[:, 0] - K.ppx) / K.fx * z, (uv[:, 1] - K.ppy) / K.fy * z, z])


def seen_by_motive(camera_m: np.ndarray, noise_m: float = 0.002, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return camera_m @ TRUTH.rotation.T + TRUTH.translation_m + rng.normal(0.0, noise_m, camera_m.shape)


def moved(extrinsics: Extrinsics, by_m: tuple[float, float, float], turned_deg: float = 0.0) -> Extrinsics:
    """`extrinsics` with the camera moved by `by_m` (APF frame) and turned about its own optical axis."""
    turn = exp(np.array([0.0, 0.0, math.radians(turned_deg)]))
    return Extrinsics(extrinsics.rotation @ turn, extrinsics.translation_m + np.asarray(by_m))


def test_the_fit_recovers_the_pose_the_pairs_were_made_with() -> None:
    camera_m = spots()
    fit = calibration.fit_extrinsics(camera_m, seen_by_motive(camera_m))
    assert np.linalg.norm(fit.extrinsics.translation_m - TRUTH.translation_m) < 0.01
    assert np.allclose(fit.extrinsics.rotation, TRUTH.rotation, atol=3e-3)
    assert 0.0005 < fit.rms_m < 0.005  # the 2 mm of noise, not more


@pytest.mark.parametrize(
    ("by_m", "turned_deg", "passed"),
    [
        ((0.0, 0.0, 0.0), 0.0, True),
        ((0.015, -0.01, 0.01), 0.5, True),
        ((0.05, 0.0, 0.0), 0.0, False),  # 5 cm off: past the 3 cm
        ((0.0, 0.0, 0.0), 2.0, False),  # 2 deg off: past the 1 deg
    ],
)
def test_a_configured_pose_passes_only_within_the_tolerance(
    by_m: tuple[float, float, float], turned_deg: float, passed: bool
) -> None:
    camera_m = spots()
    check = calibration.check_extrinsics(moved(TRUTH, by_m, turned_deg), camera_m, seen_by_motive(camera_m))
    assert check.passed is passed
    assert check.position_error_m == pytest.approx(np.linalg.norm(by_m), abs=0.01)
    assert check.angle_error_deg == pytest.approx(turned_deg, abs=0.2)


def test_pairs_that_disagree_fail_the_check_even_for_the_true_pose() -> None:
    camera_m = spots()
    apf_m = seen_by_motive(camera_m)
    apf_m[3] += (0.0, 0.3, 0.0)  # one spot typed in wrong
    check = calibration.check_extrinsics(TRUTH, camera_m, apf_m)
    assert not check.pairs_agree and not check.passed


def test_too_few_pairs_or_pairs_on_a_line_are_refused() -> None:
    camera_m = spots()
    with pytest.raises(ValueError, match="at least 4 point pairs"):
        calibration.fit_extrinsics(camera_m[:3], seen_by_motive(camera_m[:3]))
    on_a_line = np.outer(np.linspace(2.0, 4.0, 6), [0.1, 0.0, 1.0])
    with pytest.raises(ValueError, match="not along one line"):
        calibration.fit_extrinsics(on_a_line, seen_by_motive(on_a_line))


def write_pixel_pairs(path: Path, camera_m: np.ndarray, apf_m: np.ndarray) -> Path:
    uv = project(K, camera_m)
    lines = ["# u,v: the marker in the colour image; depth_m: its aligned depth", "u,v,depth_m,x_apf,y_apf,z_apf"]
    lines += [",".join(f"{x:.4f}" for x in (*p, z, *a)) for p, z, a in zip(uv, camera_m[:, 2], apf_m, strict=True)]
    path.write_text("\n".join(lines) + "\n")
    return path


def intrinsics_flags() -> list[str]:
    return ["--fx", str(K.fx), "--fy", str(K.fy), "--ppx", str(K.ppx), "--ppy", str(K.ppy)]


def test_the_command_prints_the_fit_as_a_matrix_the_vision_board_takes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    camera_m = spots()
    pairs = write_pixel_pairs(tmp_path / "pairs.csv", camera_m, seen_by_motive(camera_m))
    assert main(["vision", "calibrate", str(pairs), *intrinsics_flags()]) == 0
    printed = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    fitted = Extrinsics.from_matrix(printed)
    assert np.linalg.norm(fitted.translation_m - TRUTH.translation_m) < 0.01


@pytest.mark.parametrize(
    ("by_m", "exit_code", "verdict"), [((0.01, 0.0, 0.0), 0, "PASS"), ((0.0, 0.06, 0.0), 1, "FAIL")]
)
def test_the_command_checks_a_configured_matrix(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], by_m: tuple[float, float, float], exit_code: int, verdict: str
) -> None:
    camera_m = spots()
    pairs = write_pixel_pairs(tmp_path / "pairs.csv", camera_m, seen_by_motive(camera_m))
    configured = json.dumps(calibration.matrix_of(moved(TRUTH, by_m)))
    assert main(["vision", "calibrate", str(pairs), "--check", configured, *intrinsics_flags()]) == exit_code
    assert capsys.readouterr().out.splitlines()[-1].startswith(verdict)


def test_the_command_refuses_pixels_without_intrinsics_and_a_file_without_the_columns(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    camera_m = spots()
    pairs = write_pixel_pairs(tmp_path / "pairs.csv", camera_m, seen_by_motive(camera_m))
    assert main(["vision", "calibrate", str(pairs)]) == 2
    assert "intrinsics" in capsys.readouterr().err
    (tmp_path / "bad.csv").write_text("a,b,c\n1,2,3\n")
    assert main(["vision", "calibrate", str(tmp_path / "bad.csv")]) == 2
    assert "Expected columns x_apf,y_apf,z_apf" in capsys.readouterr().err


def test_pairs_read_from_camera_frame_columns_skip_comments_and_name_a_bad_line(tmp_path: Path) -> None:
    camera_m = spots(5)
    apf_m = seen_by_motive(camera_m)
    rows = [",".join(f"{x:.5f}" for x in (*c, *a)) for c, a in zip(camera_m, apf_m, strict=True)]
    good = tmp_path / "cam.csv"
    good.write_text("# measured 2026-12-24\nx_cam,y_cam,z_cam,x_apf,y_apf,z_apf\n" + "\n".join(rows) + "\n")
    read_cam, read_apf = calibration.read_pairs(good)
    assert np.allclose(read_cam, camera_m, atol=1e-5) and np.allclose(read_apf, apf_m, atol=1e-5)
    bad = tmp_path / "bad.csv"
    bad.write_text("x_cam,y_cam,z_cam,x_apf,y_apf,z_apf\n" + rows[0] + "\n1,2,three,4,5,6\n")
    with pytest.raises(ValueError, match="three"):
        calibration.read_pairs(bad)
