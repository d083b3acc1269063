"""Captured frames on disk, as a lab can read them: colour PNG, 16-bit depth PNG and one JSON per frame with
the target's pose, plus the camera's calibration, in one folder.

    DIR/calibration.json        camera id, colour intrinsics, camera -> APF (4x4)
    DIR/frames/000000.json      seq, stamp, depth scale, target -> APF (4x4), where the pose came from
    DIR/frames/000000_color.png DIR/frames/000000_depth.png

A frame's JSON is written last and renamed into place, so a frame without one is an interrupted write;
`CaptureDir.done` counts only complete frames and `record` carries on after them (resume). Poses come from
a `PoseSource`: `LatestTargetPose` (the mocap's `target` rigid body as the tracker bridge publishes it) or
`FixedPlacement` (an unmarked mock-up where the lab placed it).
"""

from __future__ import annotations

import json
import os
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import cv2
import msgspec
import numpy as np

from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import CameraIntrinsics
from services.vision.frames import Frame

MAX_POSE_AGE_S = 0.05
"""A mocap pose older (or newer) than this beside a frame is not its pose: 1.5 deg of a 30 deg/s spin."""


def pose_matrix(position_m: Iterable[float], orientation_xyzw: Iterable[float]) -> np.ndarray:
    """4x4 rigid transform from a position and a unit quaternion."""
    x, y, z, w = np.asarray(list(orientation_xyzw), float) / np.linalg.norm(list(orientation_xyzw))
    matrix = np.eye(4)
    matrix[:3, :3] = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]
    matrix[:3, 3] = list(position_m)
    return matrix


class PoseSource(Protocol):
    """The target -> APF pose at a frame, or None where there is none to trust (the frame is skipped)."""

    name: str

    def pose_at(self, frame: Frame) -> np.ndarray | None: ...


@dataclass(frozen=True)
class FixedPlacement:
    """A mock-up that does not move, placed where the lab measured it."""

    target_to_apf: np.ndarray
    name: str = "placement"

    def pose_at(self, frame: Frame) -> np.ndarray | None:
        return self.target_to_apf


class LatestTargetPose:
    """The tracker bridge's `target` body (ChaserStates.target, APF frame), nearest in time to each frame.

    `on_states` is the bus callback; a frame gets the kept pose nearest its capture stamp, None where that is
    more than `max_age_s` away, stale or not tracking-valid."""

    name = "mocap"

    def __init__(self, max_age_s: float = MAX_POSE_AGE_S, keep: int = 64) -> None:
        self._max_age_ns = int(max_age_s * 1e9)
        self._keep = keep
        self._states: list[RigidBodyState] = []
        self._lock = threading.Lock()

    def on_states(self, message: ChaserStates, _key: str = "") -> None:
        target = message.target
        if target is None or target.stale or not target.tracking_valid:
            return
        with self._lock:
            self._states = [*self._states[-(self._keep - 1) :], target]

    def pose_at(self, frame: Frame) -> np.ndarray | None:
        with self._lock:
            states = list(self._states)
        if not states:
            return None
        nearest = min(states, key=lambda s: abs(s.mocap_stamp_ns - frame.capture_stamp_ns))
        if abs(nearest.mocap_stamp_ns - frame.capture_stamp_ns) > self._max_age_ns:
            return None
        return pose_matrix(nearest.position_m, nearest.orientation_xyzw)


@dataclass(frozen=True)
class Calibration:
    camera_id: str
    intrinsics: CameraIntrinsics
    camera_to_apf: np.ndarray


@dataclass(frozen=True)
class CapturedFrame:
    index: int
    color_bgr: np.ndarray
    depth: np.ndarray
    depth_scale_m: float
    target_to_apf: np.ndarray
    record: dict[str, Any]

    @property
    def depth_m(self) -> np.ndarray:
        return self.depth.astype(np.float64) * self.depth_scale_m


class CaptureError(ValueError):
    """A folder that is not a capture, or one of another camera."""


class CaptureDir:
    """One capture's folder (module docstring)."""

    def __init__(self, root: Path) -> None:
        self.root = Path(root)
        self.frames_dir = self.root / "frames"

    def indices(self) -> list[int]:
        """The complete frames, in order."""
        if not self.frames_dir.is_dir():
            return []
        return sorted(int(p.stem) for p in self.frames_dir.glob("[0-9]*.json") if p.stem.isdigit())

    def done(self) -> int:
        return len(self.indices())

    def write_calibration(self, calibration: Calibration) -> None:
        """Written once; a resumed capture must be of the same camera, calibrated the same."""
        path = self.root / "calibration.json"
        record = {
            "camera_id": calibration.camera_id,
            "intrinsics": json.loads(msgspec.json.encode(calibration.intrinsics)),
            "camera_to_apf": np.asarray(calibration.camera_to_apf, float).tolist(),
        }
        if path.exists():
            before = json.loads(path.read_text())
            same = before["intrinsics"] == record["intrinsics"] and np.allclose(
                before["camera_to_apf"], record["camera_to_apf"], atol=1e-9
            )
            if not same or before["camera_id"] != record["camera_id"]:
                raise CaptureError(f"Expected the camera and calibration of {path}, got another: capture elsewhere")
            return
        self.root.mkdir(parents=True, exist_ok=True)
        _write_json(path, record)

    def read_calibration(self) -> Calibration:
        path = self.root / "calibration.json"
        try:
            record = json.loads(path.read_text())
            return Calibration(
                record["camera_id"],
                msgspec.convert(record["intrinsics"], CameraIntrinsics),
                np.asarray(record["camera_to_apf"], float),
            )
        except (OSError, ValueError, KeyError, msgspec.ValidationError) as exc:
            raise CaptureError(f"Expected a capture's calibration.json in {self.root}, got: {exc}") from None

    def write_frame(self, index: int, frame: Frame, target_to_apf: np.ndarray, pose_source: str) -> None:
        if frame.depth is None:
            raise CaptureError(f"Expected a depth stream, got none - at frame {frame.seq}")
        self.frames_dir.mkdir(parents=True, exist_ok=True)
        stem = f"{index:06d}"
        if not cv2.imwrite(str(self.frames_dir / f"{stem}_color.png"), frame.color_bgr):
            raise OSError(f"cannot write {self.frames_dir / stem}_color.png")
        if not cv2.imwrite(str(self.frames_dir / f"{stem}_depth.png"), np.ascontiguousarray(frame.depth)):
            raise OSError(f"cannot write {self.frames_dir / stem}_depth.png")
        record = {
            "index": index,
            "seq": frame.seq,
            "capture_stamp_ns": frame.capture_stamp_ns,
            "color": f"{stem}_color.png",
            "depth": f"{stem}_depth.png",
            "depth_scale_m": frame.depth_scale_m,
            "target_to_apf": np.asarray(target_to_apf, float).tolist(),
            "pose_source": pose_source,
        }
        _write_json(self.frames_dir / f"{stem}.json", record)

    def read_frame(self, index: int) -> CapturedFrame:
        record = json.loads((self.frames_dir / f"{index:06d}.json").read_text())
        color = cv2.imread(str(self.frames_dir / record["color"]), cv2.IMREAD_COLOR)
        depth = cv2.imread(str(self.frames_dir / record["depth"]), cv2.IMREAD_UNCHANGED)
        if color is None or depth is None or depth.dtype != np.uint16:
            raise CaptureError(f"Expected a colour PNG and a 16-bit depth PNG, got unreadable files - at frame {index}")
        return CapturedFrame(
            index, color, depth, float(record["depth_scale_m"]), np.asarray(record["target_to_apf"], float), record
        )


def _write_json(path: Path, record: dict[str, Any]) -> None:
    partial = path.with_suffix(".json.partial")
    partial.write_text(json.dumps(record, indent=1))
    os.replace(partial, path)


@dataclass
class CaptureSummary:
    written: int = 0
    """Frames written by this run."""
    total: int = 0
    """Complete frames in the folder afterwards."""
    without_pose: int = 0
    """Frames skipped: no pose to trust beside them."""


def record(
    frames: Iterable[Frame],
    poses: PoseSource,
    out: CaptureDir,
    camera_to_apf: np.ndarray,
    budget: int,
    progress: Callable[[CaptureSummary], None] | None = None,
) -> CaptureSummary:
    """Write frames until the folder holds `budget` complete ones (those already there count: a resume)."""
    summary = CaptureSummary(total=out.done())
    next_index = max(out.indices(), default=-1) + 1
    if summary.total >= budget:
        return summary
    calibrated = False
    for frame in frames:
        if not calibrated:
            out.write_calibration(Calibration(frame.camera_id, frame.intrinsics, camera_to_apf))
            calibrated = True
        pose = poses.pose_at(frame)
        if pose is None:
            summary.without_pose += 1
            continue
        out.write_frame(next_index, frame, pose, poses.name)
        next_index += 1
        summary.written += 1
        summary.total += 1
        if progress is not None:
            progress(summary)
        if summary.total >= budget:
            break
    return summary
