"""`marvin vision detect IMAGE [--depth DEPTH.png] [--model PATH] [--json]`: check a model on image files.
`marvin vision calibrate PAIRS.csv [--check MATRIX]`: the camera -> APF transform from point pairs, or a
configured one checked against them (services.vision.calibration)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path

import cv2
import msgspec
import numpy as np
import openvino as ov

from schemas.vision import CameraIntrinsics
from services.common.config import ConfigError
from services.vision import calibration
from services.vision.config import VisionConfig, resolve_model_path
from services.vision.detector import CompiledDetector, ModelError, load_model
from services.vision.frames import Frame
from services.vision.localise import DepthPolicy, Extrinsics
from services.vision.pipeline import Pipeline
from services.vision.settings import OvSettings, Thresholds

D435I_COLOR_HFOV_DEG = 69.0


def _number(low: float, high: float, *, low_open: bool = False) -> Callable[[str], float]:
    """An argparse type: a float in [low, high] ((low, high] with `low_open`)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (low < value <= high if low_open else low <= value <= high):
            bounds = f"{'(' if low_open else '['}{low:g}, {high:g}]"
            raise argparse.ArgumentTypeError(f"Expected a number in {bounds}, got {text!r}")
        return value

    return parse


def register(parser: argparse.ArgumentParser) -> None:
    commands = parser.add_subparsers(dest="vision_command", metavar="COMMAND")
    detect = commands.add_parser("detect", help="run the detector on image files and print the detections")
    detect.add_argument("images", nargs="+", metavar="IMAGE")
    detect.add_argument("--depth", metavar="DEPTH.png", help="16-bit depth aligned to the image: adds 3-D points")
    detect.add_argument(
        "--depth-scale", type=_number(0, 1, low_open=True), default=0.001, help="metres per depth unit (default 0.001)"
    )
    detect.add_argument("--model", metavar="PATH", help="YOLOv5-format .onnx or .xml (default: the shipped model)")
    detect.add_argument(
        "--input-size", type=int, default=0, metavar="PX", help="a model with a dynamic H x W: run it at this square"
    )
    detect.add_argument("--conf", type=_number(0, 1), default=0.25)
    detect.add_argument("--iou", type=_number(0, 1), default=0.45)
    detect.add_argument(
        "--fx", type=_number(0, 1e5, low_open=True), help="focal length, pixels (default: a D435i colour lens, 69 deg)"
    )
    detect.add_argument("--json", action="store_true", help="one JSON object per image")
    detect.set_defaults(func=run_detect)
    calibrate = commands.add_parser(
        "calibrate",
        help="fit the camera -> APF transform to point pairs, or --check a configured one against them",
        description="PAIRS.csv: a header, then one spot a line, seen by the camera (x_cam,y_cam,z_cam in metres,"
        " camera axes x right, y down, z forward; or u,v,depth_m: a colour pixel and its aligned depth, with"
        " --fx --fy --ppx --ppy) and by Motive in the APF frame (x_apf,y_apf,z_apf). Exit 0: the fit is"
        " printed (or the checked transform is within tolerance); 1: outside it; 2: unreadable input.",
    )
    calibrate.add_argument("pairs", metavar="PAIRS.csv")
    calibrate.add_argument(
        "--check", metavar="MATRIX", help="the configured 4x4 camera -> APF matrix (CAMERA_EXTRINSICS) to check"
    )
    calibrate.add_argument(
        "--max-position-error-m",
        type=_number(0, 10, low_open=True),
        default=calibration.MAX_POSITION_ERROR_M,
        help=f"the camera position tolerance (default {calibration.MAX_POSITION_ERROR_M})",
    )
    calibrate.add_argument(
        "--max-angle-error-deg",
        type=_number(0, 180, low_open=True),
        default=calibration.MAX_ANGLE_ERROR_DEG,
        help=f"the camera orientation tolerance (default {calibration.MAX_ANGLE_ERROR_DEG})",
    )
    for name, focal in (("fx", True), ("fy", True), ("ppx", False), ("ppy", False)):
        calibrate.add_argument(
            f"--{name}", type=_number(0, 1e5, low_open=focal), help="colour intrinsics, pixels (u,v,depth_m pairs)"
        )
    calibrate.set_defaults(func=run_calibrate)


def run_calibrate(args: argparse.Namespace) -> int:
    try:
        intrinsics = _calibration_intrinsics(args)
        camera_m, apf_m = calibration.read_pairs(Path(args.pairs), intrinsics)
        if not args.check:
            fit = calibration.fit_extrinsics(camera_m, apf_m)
        else:
            configured = Extrinsics.from_matrix(json.loads(args.check))
            check = calibration.check_extrinsics(
                configured,
                camera_m,
                apf_m,
                max_position_error_m=args.max_position_error_m,
                max_angle_error_deg=args.max_angle_error_deg,
            )
            fit = check.fit
    except (OSError, ValueError) as exc:  # json.JSONDecodeError is a ValueError
        print(f"marvin vision calibrate: {exc}", file=sys.stderr)
        return 2
    agree = fit.rms_m <= args.max_position_error_m
    print(f"fit of {len(camera_m)} pairs: RMS residual {fit.rms_m:.3f} m, worst {fit.residuals_m.max():.3f} m")
    if not agree:
        print(f"  the pairs disagree by more than {args.max_position_error_m} m: re-measure the worst ones")
    if not args.check:
        print(json.dumps(calibration.matrix_of(fit.extrinsics), separators=(",", ":")))
        return 0 if agree else 1
    verdict = "PASS" if check.passed else "FAIL"
    print(
        f"{verdict}: camera {check.position_error_m:.3f} m (max {check.max_position_error_m}) and"
        f" {check.angle_error_deg:.2f} deg (max {check.max_angle_error_deg}) from the fit;"
        f" pairs {check.residuals_m.max():.3f} m off at worst with the checked matrix"
    )
    return 0 if check.passed else 1


def _calibration_intrinsics(args: argparse.Namespace) -> CameraIntrinsics | None:
    given = [getattr(args, name) for name in ("fx", "fy", "ppx", "ppy")]
    if all(v is None for v in given):
        return None
    if any(v is None for v in given):
        raise ValueError("Expected all of --fx --fy --ppx --ppy, or none")
    fx, fy, ppx, ppy = given
    # Width and height only bound the pixels; the pairs' pixels need not be checked against them.
    return CameraIntrinsics(width=1, height=1, fx=fx, fy=fy, ppx=ppx, ppy=ppy)


def _intrinsics(width: int, height: int, fx: float | None) -> CameraIntrinsics:
    focal = fx or width / (2.0 * math.tan(math.radians(D435I_COLOR_HFOV_DEG) / 2.0))
    return CameraIntrinsics(width=width, height=height, fx=focal, fy=focal, ppx=(width - 1) / 2, ppy=(height - 1) / 2)


def _read(path: str, flags: int) -> np.ndarray:
    image = cv2.imread(path, flags)
    if image is None:
        raise ValueError(f"Expected a readable image, got {path!r}")
    return image


def run_detect(args: argparse.Namespace) -> int:
    try:
        model_path = Path(args.model) if args.model else resolve_model_path(VisionConfig())
        core = ov.Core()
        loaded = load_model(core, model_path, max(0, args.input_size))
        detector = CompiledDetector(core, loaded, OvSettings(), Thresholds(args.conf, args.iou))
    except (ConfigError, ModelError) as exc:
        print(f"marvin vision detect: {exc}", file=sys.stderr)
        return 2
    pipeline = Pipeline(detector, DepthPolicy(), Extrinsics.identity())
    for path in args.images:
        try:
            color = _read(path, cv2.IMREAD_COLOR)
            depth = _read(args.depth, cv2.IMREAD_UNCHANGED) if args.depth else None
            if depth is not None and (depth.dtype != np.uint16 or depth.shape != color.shape[:2]):
                raise ValueError(f"Expected 16-bit depth of {color.shape[:2]}, got {depth.dtype} {depth.shape}")
        except ValueError as exc:
            print(f"marvin vision detect: {exc}", file=sys.stderr)
            return 2
        k = _intrinsics(color.shape[1], color.shape[0], args.fx)
        result = pipeline.process(Frame("cli", 0, 0, color, depth, args.depth_scale, k))
        _print(path, result.detections, args.json, depth is not None)
    return 0


def _print(path: str, detections: list, as_json: bool, with_points: bool) -> None:
    if as_json:
        print(json.dumps({"image": path, "detections": msgspec.to_builtins(detections)}))
        return
    print(f"{path}: {len(detections)} detection(s)")
    for d in detections:
        x1, y1, x2, y2 = d.box_px
        line = f"  {d.part:<12} {d.confidence:.2f}  box ({x1:.0f}, {y1:.0f}, {x2:.0f}, {y2:.0f})"
        if with_points:
            p = d.points[0]
            line += f"  P1 camera ({p.x_m:.3f}, {p.y_m:.3f}, {p.z_m:.3f}) m" if p.valid else "  P1 no depth"
        print(line)
