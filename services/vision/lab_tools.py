"""`marvin capture --out DIR`: colour, depth and the target's pose at each frame, from the vision board's own
source, into a folder (`services.vision.capture`). `marvin label DIR --mockup FILE`: YOLO labels for every
captured frame from the measured mock-up (`services.vision.labelled`). Thin shells: the work is in those."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

from schemas.tracker import ChaserStates
from services.common.config import load_config
from services.common.service import ServiceContext, install_signal_handlers
from services.vision.autolabel import LabelPolicy
from services.vision.capture import (
    MAX_POSE_AGE_S,
    CaptureDir,
    CaptureError,
    CaptureSummary,
    FixedPlacement,
    LatestTargetPose,
    PoseSource,
    record,
)
from services.vision.config import VisionConfig, extrinsics_of
from services.vision.frames import SourceEndedError, SourceError
from services.vision.labelled import label_capture
from services.vision.mockup import PAPER_MOCKUP, load_mockup


def register_capture(parser: argparse.ArgumentParser) -> None:
    parser.description = (
        "Record colour + depth frames and the target's pose at each into DIR, from the source the vision"
        " service is configured with (vision settings after the options: --source playback"
        " --realsense.playback-path FILE.bag, --camera-id cam1, --extrinsics.matrix ...; `marvin settings"
        " vision` lists them). The pose is the tracker bridge's `target` body (set its target_body) unless"
        " --placement gives where an unmarked mock-up stands. Run again to resume: frames on disk count."
    )
    parser.add_argument("--out", type=Path, required=True, metavar="DIR")
    parser.add_argument("--frames", type=int, default=500, metavar="N", help="stop once DIR holds N frames (500)")
    parser.add_argument(
        "--placement",
        metavar="MATRIX",
        help="the 4x4 target -> APF matrix of a mock-up that does not move (JSON), instead of the mocap's",
    )
    parser.add_argument(
        "--max-pose-age-s",
        type=float,
        default=MAX_POSE_AGE_S,
        help=f"a mocap pose further from a frame's time than this is not its pose (default {MAX_POSE_AGE_S})",
    )
    parser.set_defaults(func=run_capture, runtime_flags=True)


def placement(text: str) -> FixedPlacement:
    matrix = np.asarray(json.loads(text), float)
    if matrix.shape != (4, 4) or not np.allclose(matrix[3], [0, 0, 0, 1]):
        raise ValueError(f"Expected a 4x4 rigid transform (last row 0 0 0 1), got shape {matrix.shape}")
    return FixedPlacement(matrix)


def run_capture(args: argparse.Namespace) -> int:
    if args.frames < 1:
        print("marvin capture: Expected --frames >= 1", file=sys.stderr)
        return 2
    config = load_config(VisionConfig, getattr(args, "settings", []), os.environ, prog="marvin capture")
    extrinsics = extrinsics_of(config)
    camera_to_apf = np.eye(4)
    camera_to_apf[:3, :3], camera_to_apf[:3, 3] = extrinsics.rotation, extrinsics.translation_m
    try:
        poses: PoseSource = placement(args.placement) if args.placement else LatestTargetPose(args.max_pose_age_s)
    except ValueError as exc:  # json.JSONDecodeError is one
        print(f"marvin capture: --placement: {exc}", file=sys.stderr)
        return 2
    out = CaptureDir(args.out)
    from services.vision.service import make_source  # OpenVINO and the sources: only once the arguments hold

    def progress(summary: CaptureSummary) -> None:
        if summary.written % 10 == 0 or summary.total >= args.frames:
            print(f"{summary.total}/{args.frames} frames ({summary.without_pose} skipped: no pose)", flush=True)

    with ServiceContext.open("capture", config) as ctx:
        install_signal_handlers(ctx.stop)
        if isinstance(poses, LatestTargetPose):
            ctx.bus.subscribe(ctx.keys.chasers(), poses.on_states, schema=ChaserStates)
        source = make_source(ctx)
        print(f"capturing {source.name} into {out.root}: {out.done()} frames there already", flush=True)
        try:
            source.open()
            summary = record(source.frames(ctx.stop), poses, out, camera_to_apf, args.frames, progress)
        except SourceEndedError as exc:
            print(f"marvin capture: {exc}", flush=True)
            summary = CaptureSummary(total=out.done())
        except (SourceError, CaptureError, OSError) as exc:
            print(f"marvin capture: {exc}", file=sys.stderr)
            return 1
        finally:
            source.close()
    print(f"{summary.total} frames in {out.root} ({summary.written} this run)")
    return 0 if summary.total >= args.frames else 1


def register_label(parser: argparse.ArgumentParser) -> None:
    parser.description = (
        "YOLO labels for every frame `marvin capture` wrote into DIR: the measured mock-up drawn with the"
        " calibrated camera at the mocap's pose, kept where the depth agrees. Writes DIR/labels/, labels.json"
        " and contact_sheet.png; frames where mocap and depth disagree are flagged, not labelled."
    )
    parser.add_argument("capture", type=Path, metavar="DIR")
    parser.add_argument(
        "--mockup", type=Path, default=PAPER_MOCKUP, metavar="FILE", help="the lab's mock-up (default: the paper's)"
    )
    parser.add_argument(
        "--min-agreement",
        type=float,
        default=LabelPolicy.min_agreement,
        help=f"flag a frame where less of the mock-up agrees with the depth (default {LabelPolicy.min_agreement})",
    )
    parser.set_defaults(func=run_label)


def run_label(args: argparse.Namespace) -> int:
    try:
        mockup = load_mockup(args.mockup)
        summary = label_capture(CaptureDir(args.capture), mockup, LabelPolicy(min_agreement=args.min_agreement))
    except (ValueError, OSError) as exc:  # CaptureError is a ValueError
        print(f"marvin label: {exc}", file=sys.stderr)
        return 2
    correction = "none" if summary.correction_px is None else "({:+.1f}, {:+.1f}) px".format(*summary.correction_px)
    print(
        f"{summary.labelled} of {summary.frames} frames labelled ({summary.boxes} boxes), {summary.flagged} flagged;"
        f" calibration correction {correction}; contact sheet {args.capture / 'contact_sheet.png'}"
    )
    return 0 if summary.labelled else 1
