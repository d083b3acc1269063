"""A capture labelled on disk: one YOLO label file a frame, a manifest of what each frame got, a contact sheet.

    DIR/labels/000000.txt    one line a part: class cx cy w h, fractions of the frame (YOLO's format)
    DIR/labels.json          per frame: its labels in pixels, the slide, the agreement, why it was flagged
    DIR/contact_sheet.png    labelled frames with their boxes, flagged ones framed in red, to check by eye

`label_capture` labels every frame of a `services.vision.capture.CaptureDir` with `services.vision.autolabel`:
each frame on its own first, then all again with the capture's one calibration correction.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from schemas.vision import PART_CLASSES
from services.vision.autolabel import FrameLabels, LabelPolicy, capture_correction, label_frame, target_to_camera
from services.vision.capture import CaptureDir
from services.vision.mockup import Mockup

CLASS_COLOURS_BGR = ((60, 200, 60), (230, 160, 40), (40, 60, 230), (200, 60, 200))
"""Body, solar panel, antenna, thruster on the contact sheet."""
SHEET_FRAMES = 24
SHEET_COLUMNS = 4
SHEET_WIDTH_PX = 320


@dataclass(frozen=True)
class LabelSummary:
    frames: int
    labelled: int
    flagged: int
    boxes: int
    correction_px: tuple[float, float] | None


def yolo_line(class_index: int, box_px: tuple[float, float, float, float], width: int, height: int) -> str:
    """One YOLO label line of a pixel box (x1, y1, x2, y2) in a frame `width` x `height`."""
    x1, y1, x2, y2 = box_px
    cx, cy, w, h = (x1 + x2) / 2 / width, (y1 + y2) / 2 / height, (x2 - x1) / width, (y2 - y1) / height
    return f"{class_index} {cx:.6f} {cy:.6f} {w:.6f} {h:.6f}"


def yolo_lines(labels: FrameLabels, width: int, height: int) -> list[str]:
    return [yolo_line(label.class_index, label.box_px, width, height) for label in labels.labels]


def read_yolo(path: Path, width: int, height: int) -> np.ndarray:
    """(G, 5) rows (class, x1, y1, x2, y2) in pixels from a YOLO label file; none where it is empty or absent."""
    rows = []
    if path.exists():
        for line in path.read_text().splitlines():
            if line.strip():
                c, cx, cy, w, h = (float(v) for v in line.split())
                x1, y1 = (cx - w / 2) * width, (cy - h / 2) * height
                rows.append((c, x1, y1, x1 + w * width, y1 + h * height))
    return np.array(rows, np.float32).reshape(-1, 5)


def label_capture(
    capture: CaptureDir,
    mockup: Mockup,
    policy: LabelPolicy | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> LabelSummary:
    calibration = capture.read_calibration()
    intrinsics = calibration.intrinsics
    indices = capture.indices()

    def frame_labels(index: int, correction: tuple[float, float] | None) -> FrameLabels:
        frame = capture.read_frame(index)
        placed = target_to_camera(calibration.camera_to_apf, frame.target_to_apf)
        return label_frame(mockup, intrinsics, placed, frame.depth_m, policy, correction)

    own = [frame_labels(i, None) for i in indices]
    correction = capture_correction(own)
    results = []
    for n, index in enumerate(indices):
        results.append(own[n] if correction is None else frame_labels(index, correction))
        if progress is not None:
            progress(n + 1, len(indices))
    labels_dir = capture.root / "labels"
    labels_dir.mkdir(exist_ok=True)
    manifest = []
    for index, result in zip(indices, results, strict=True):
        path = labels_dir / f"{index:06d}.txt"
        if result.flagged:
            path.unlink(missing_ok=True)  # a flagged frame is left out of training, not taught "nothing here"
        else:
            lines = yolo_lines(result, intrinsics.width, intrinsics.height)
            path.write_text("".join(f"{line}\n" for line in lines))
        manifest.append(
            {
                "index": index,
                "flagged": result.flagged,
                "shift_px": list(result.shift_px),
                "agreement": round(result.agreement, 4),
                "labels": [
                    {
                        "part": mockup.parts[lab.part_index].name,
                        "class": PART_CLASSES[lab.class_index],
                        "box_px": list(lab.box_px),
                    }
                    for lab in result.labels
                ],
            }
        )
    (capture.root / "labels.json").write_text(
        json.dumps({"mockup": mockup.name, "correction_px": correction, "frames": manifest}, indent=1)
    )
    write_contact_sheet(capture, indices, results, capture.root / "contact_sheet.png")
    flagged = sum(bool(r.flagged) for r in results)
    return LabelSummary(len(indices), len(indices) - flagged, flagged, sum(len(r.labels) for r in results), correction)


def write_contact_sheet(capture: CaptureDir, indices: list[int], results: list[FrameLabels], path: Path) -> None:
    """Up to SHEET_FRAMES frames spread over the capture, boxes drawn, flagged ones framed in red with why."""
    if not indices:
        return
    chosen = sorted(set(np.linspace(0, len(indices) - 1, min(SHEET_FRAMES, len(indices))).round().astype(int)))
    tiles = []
    for n in chosen:
        frame, result = capture.read_frame(indices[n]), results[n]
        scale = SHEET_WIDTH_PX / frame.color_bgr.shape[1]
        tile = cv2.resize(frame.color_bgr, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
        for label in result.labels:
            x1, y1, x2, y2 = (round(v * scale) for v in label.box_px)
            cv2.rectangle(tile, (x1, y1), (x2, y2), CLASS_COLOURS_BGR[label.class_index], 1)
        caption = f"{indices[n]:06d} " + (result.flagged[:40] if result.flagged else f"{len(result.labels)} parts")
        if result.flagged:
            cv2.rectangle(tile, (0, 0), (tile.shape[1] - 1, tile.shape[0] - 1), (0, 0, 255), 3)
        cv2.putText(tile, caption, (4, 12), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (255, 255, 255), 1, cv2.LINE_AA)
        tiles.append(tile)
    h, w = tiles[0].shape[:2]
    rows = -(-len(tiles) // SHEET_COLUMNS)
    sheet = np.zeros((rows * h, SHEET_COLUMNS * w, 3), np.uint8)
    for k, tile in enumerate(tiles):
        r, c = divmod(k, SHEET_COLUMNS)
        sheet[r * h : r * h + tile.shape[0], c * w : c * w + tile.shape[1]] = tile
    cv2.imwrite(str(path), sheet)
