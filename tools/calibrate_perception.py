"""Calibrate the Monte Carlo's perception model (sim/perception) on the real vision pipeline.

    PYTHONPATH=$PWD python -m tools.calibrate_perception --renders 2000 --seed 0 --tumbling 1000

(the committed calibration: about 2 CPU-minutes of rendering and inference, 12 minutes' wall time on a
loaded 2-core machine). Each render is the lab camera (sim.camera.rig.LabCameraRig at the campaign pose
`recommended_pose`, the campaign's 424x240 intrinsics, floor, lighting drift, D435i depth model) looking
at the target at a random attitude (yaw any, pitch and roll within +-15 deg, centroid within +-0.4 m of
the lab centre), spinning at 0-5 deg/s, with 0-3 drones at random places 0.5-1.6 m from it. `--tumbling N`
adds N renders (seed + 1) with the target at every attitude, from the three cameras of `--cameras 3` in
turn. The frame goes through the vision service's own pipeline (services.vision: the shipped model,
OpenVINO, the service's default thresholds and depth policy, that camera's extrinsics). Detections are
matched to the renderer's truth boxes (same class, IoU >= MATCH_IOU, best score first); the model's
geometry (sim.perception.geometry) gives each part its range, view angle, visible fraction and the points
a perfect pipeline would read. The fit writes sim/perception/calibration.json:
- detection probability per class x spin x range x view x visible-fraction bin, each cell shrunk towards its
  class x fraction rate, that towards its class rate (`shrink`, PRIOR_WEIGHT pseudo-counts): a thin cell
  says little and falls back to its parent; spin bins are pooled unless a class's rates differ between them
  (two-proportion z > 3), since a render is a snapshot and spin can only act through the attitude;
- point errors: real minus perfect point, along the ray and across it; quantiles per class, point kind (centre,
  corner) and range bin (below MIN_SAMPLES: the class's pooled ones, then all classes'), and how alike one
  detection's points err (a box off as a whole moves them all); the share of points the real pipeline loses
  where the perfect one has depth;
- false positives: per drone in view, the probability it is reported as each class; per frame, the rate of
  other unmatched detections by class, and their boxes;
- latency: the wall time of the pipeline's synchronous `process` per frame on this machine.

    PYTHONPATH=$PWD python -m tools.calibrate_perception --timing-from RUN/test-01/bus.mcap [...]

replaces only the `timing` block (sim.perception.model.LiveTiming, the lab Monte Carlo's clocks) with what
live campaign recordings at `--rate 1` show: each observation's `latency_ns`; each guidance cycle's clock
reading past its slot on the APF's grid (GuidanceRecord.cycle_ns); each DroneCommand's publish after its
cycle (lab clock) plus its bus hop (the recorder's log time after the command's wall stamp). A full fit
keeps the timing block the output file already has.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from schemas.vision import PART_CLASSES
from sim.camera.geometry import CAMERA_INTRINSICS, recommended_pose
from sim.camera.optics import lab_camera_realism
from sim.camera.rig import LabCameraRig
from sim.campaign.scenarios import FLOOR_DEPTH_M
from sim.perception.model import CALIBRATION_PATH, COMPONENTS, PerceptionModel, scene_of
from sim.world import Target
from tools.detect_utils import box_iou

MATCH_IOU = 0.3
"""A detection is on a part when its box overlaps the part's visible box this much: looser than AP's 0.5,
because what guidance uses is whether its points land on the part, and a loose box's still do."""
PRIOR_WEIGHT = 4.0
"""Pseudo-counts of the parent rate in each table cell (Beta prior): a cell of 4 samples is half its own."""
MIN_SAMPLES = 30
"""An error quantile table needs this many samples (its 5 % quantile then rests on 1-2 of them)."""
MIN_FRACTION = 0.01
"""Below this visible fraction (about one grid sample of 75) a part counts as hidden."""
LEVELS = (0.0, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 0.975, 0.99, 1.0)
BINS = {
    "spin_dps": [0.0, 2.5, 5.0001],
    "range_m": [0.0, 3.0, 3.5, 20.0],
    "view_cos": [0.0, 0.5, 0.8, 1.0001],
    "visible_fraction": [0.0, 0.35, 0.75, 1.0001],
}
"""Wide bins: three per axis at most, so each cell of 4 x 3 x 3 x 3 holds tens of parts in 1500 renders."""
RIG_EVERY = 50
"""Renders per rig: each rig draws its own textures and depth noise banks, as each campaign test's camera does."""


def build_pipeline(pose=None):
    """The vision service's pipeline with its default settings and the campaign camera's extrinsics."""
    import openvino as ov

    from services.vision.config import VisionConfig, shipped_model
    from services.vision.detector import CompiledDetector, load_model
    from services.vision.localise import Extrinsics
    from services.vision.pipeline import Pipeline

    config = VisionConfig()
    core = ov.Core()
    loaded = load_model(core, shipped_model())
    detector = CompiledDetector(core, loaded, config.detector, config.thresholds)
    extrinsics = Extrinsics.from_matrix((pose or recommended_pose()).camera_to_apf_matrix())
    return Pipeline(detector, config.depth, extrinsics)


def random_scene(rng: np.random.Generator, any_attitude: bool = False) -> tuple[Target, list[np.ndarray], float]:
    """The target at a random place and attitude (yaw any, pitch and roll within +-15 deg; `any_attitude`:
    uniform over every attitude, as a target tumbling for minutes reaches), spinning, and 0-3 drones."""
    position = tuple(rng.uniform(-0.4, 0.4, 3))
    yaw = float(rng.uniform(0, 2 * np.pi))
    if any_attitude:
        # Uniform over the rotations in z-y-x angles: yaw and roll uniform, sin(pitch) uniform.
        pitch, roll = float(np.arcsin(rng.uniform(-1.0, 1.0))), float(rng.uniform(-np.pi, np.pi))
    else:
        pitch, roll = float(np.radians(rng.uniform(-15, 15))), float(np.radians(rng.uniform(-15, 15)))
    target = Target(
        position_m=position,
        yaw_rad=yaw,
        pitch_rad=pitch,
        roll_rad=roll,
        yaw_rate_dps=float(rng.uniform(0.0, 5.0)),
    )
    centroid = np.asarray(target.position_m)
    drones: list[np.ndarray] = []
    parts = target.parts_world()
    while len(drones) < int(rng.integers(0, 4)):
        direction = rng.normal(0, 1, 3)
        candidate = centroid + direction / np.linalg.norm(direction) * rng.uniform(0.5, 1.6)
        if candidate[2] < -FLOOR_DEPTH_M + 0.1:
            continue
        # Not inside a part (a drone docks beside the mock-up, never in it).
        if any(np.all(np.abs(r.T @ (candidate - c)) < np.asarray(p.half_extents_m) + 0.08) for p, c, r in parts):
            continue
        drones.append(candidate)
    return target, drones, target.yaw_rate_dps


@dataclass
class Measurements:
    """Everything the fit and the validation test read, one row per part / point / detection."""

    renders: int = 0
    parts: list[tuple] = field(default_factory=list)
    """(class, spin, range, view_cos, fraction, detected)"""
    hidden_detected: int = 0
    """Detections matched to a part the geometry calls hidden (fraction < MIN_FRACTION): the test's residual."""
    errors: list[tuple] = field(default_factory=list)
    """(class, range, kind 0 centre / 1 corner, detection index, along, across_u, across_v)"""
    lost: list[tuple] = field(default_factory=list)
    """(class, kind, lost) for each point the perfect pipeline has."""
    gained: int = 0
    confidence: list[tuple] = field(default_factory=list)
    drones_in_view: int = 0
    drone_as: list[str] = field(default_factory=list)
    background: list[tuple] = field(default_factory=list)
    """(class, x1, y1, x2, y2)"""
    latency_s: list[float] = field(default_factory=list)
    detections: int = 0


def _ray_frame(points: np.ndarray) -> np.ndarray:
    along = points / np.linalg.norm(points, axis=1, keepdims=True)
    across_u = np.cross(np.array([0.0, 1.0, 0.0]), along)
    across_u /= np.linalg.norm(across_u, axis=1, keepdims=True)
    return np.stack([along, across_u, np.cross(along, across_u)], axis=1)


def measure(
    renders: int,
    seed: int,
    pipeline=None,
    model: PerceptionModel | None = None,
    *,
    any_attitude: bool = False,
    poses: list | None = None,
) -> Measurements:
    """Render, run the real pipeline, match, and measure against the model's geometry. `poses`: the cameras
    the renders are taken from, one rig after another (None: the campaign camera's alone); `any_attitude`:
    the target at every attitude (`random_scene`)."""
    from services.vision.frames import Frame
    from services.vision.localise import Extrinsics

    poses = poses or [recommended_pose()]
    pipeline = pipeline or build_pipeline(poses[0])
    base = model or PerceptionModel(calibration=geometry_only(), pose=poses[0])
    rng = np.random.default_rng(seed)
    out = Measurements()
    rig = None
    geometry, ext = base, pipeline.extrinsics
    for index in range(renders):
        if index % RIG_EVERY == 0:
            pose = poses[(index // RIG_EVERY) % len(poses)]
            if len(poses) > 1:
                # The vision service of that camera: the same detector, its own extrinsics.
                pipeline.extrinsics = Extrinsics.from_matrix(pose.camera_to_apf_matrix())
                geometry, ext = base.at(pose), pipeline.extrinsics
            # The lab world's camera: its optics (glints, exposure blur, glare, read noise) included.
            rig = LabCameraRig(
                CAMERA_INTRINSICS, pose, FLOOR_DEPTH_M, seed=int(rng.integers(2**31)), realism=lab_camera_realism()
            )
        target, drones, spin = random_scene(rng, any_attitude)
        capture = rig.capture(target, drones, float(rng.uniform(0, 40)), with_boxes=True)
        frame = Frame("cam0", index, 0, capture.color_bgr8, capture.depth_u16, 0.001, CAMERA_INTRINSICS)
        t0 = time.perf_counter()
        result = pipeline.process(frame)
        out.latency_s.append(time.perf_counter() - t0)
        out.renders += 1
        scene = scene_of(target.parts_world(), drones)
        seen, model_boxes, nominal, _ = geometry.nominal(scene)
        n_parts = len(target.parts_world())
        truth = {b.label: np.asarray(b.box_px) for b in capture.boxes}
        det_boxes = np.asarray(result.boxes.xyxy, float).reshape(-1, 4)
        det_classes = np.asarray(result.boxes.classes).astype(int)
        order = np.argsort(-np.asarray(result.boxes.scores))
        out.detections += len(det_boxes)
        matched_part: dict[int, int] = {}
        taken: set[int] = set()
        for d in order:
            cls = PART_CLASSES[det_classes[d]]
            best, best_iou = -1, MATCH_IOU
            for label, box in truth.items():
                if label in taken or label >= n_parts or scene[label].part != cls:
                    continue
                iou = float(box_iou(det_boxes[d : d + 1], box[None])[0, 0])
                if iou >= best_iou:
                    best, best_iou = label, iou
            if best >= 0:
                matched_part[int(d)] = best
                taken.add(best)
        for i in range(n_parts):
            if seen.fraction[i] >= MIN_FRACTION:
                out.parts.append((scene[i].part, spin, seen.range_m[i], seen.view_cos[i], seen.fraction[i], i in taken))
            elif i in taken:
                out.hidden_detected += 1
        for d, i in matched_part.items():
            cls = scene[i].part
            out.confidence.append((cls, float(result.boxes.scores[d])))
            real = result.detections[d].points
            real_cam = np.array([(p.x_m, p.y_m, p.z_m) for p in real]) - ext.translation_m
            real_cam = real_cam @ ext.rotation  # APF -> camera
            real_ok = np.array([p.valid for p in real])
            perfect = nominal[i]
            perfect_ok = np.isfinite(perfect).all(axis=1)
            both = real_ok & perfect_ok
            for j in range(5):
                if perfect_ok[j]:
                    out.lost.append((cls, int(j > 0), not real_ok[j]))
                elif real_ok[j]:
                    out.gained += 1
            if both.any():
                frame_ = _ray_frame(perfect[both])
                residual = np.einsum("pcx,px->pc", frame_, real_cam[both] - perfect[both])
                for j, r in zip(np.flatnonzero(both), residual, strict=True):
                    out.errors.append((cls, float(seen.range_m[i]), int(j > 0), len(out.confidence), *r.tolist()))
        drone_ids = [k for k in range(n_parts, len(scene)) if seen.fraction[k] >= 0.5]
        out.drones_in_view += len(drone_ids)
        claimed: set[int] = set()
        for d in range(len(det_boxes)):
            if d in matched_part:
                continue
            cls = PART_CLASSES[det_classes[d]]
            on_drone = -1
            for k in drone_ids:
                if k not in claimed and box_iou(det_boxes[d : d + 1], model_boxes[k][None])[0, 0] >= MATCH_IOU:
                    on_drone = k
                    break
            if on_drone >= 0:
                claimed.add(on_drone)
                out.drone_as.append(cls)
            else:
                out.background.append((cls, *det_boxes[d].tolist()))
    return out


def shrink(k: np.ndarray, n: np.ndarray, parent: np.ndarray | float) -> np.ndarray:
    """Beta-prior estimate of a rate: the cell's own k / n pulled towards the parent rate by PRIOR_WEIGHT."""
    return (k + PRIOR_WEIGHT * parent) / (n + PRIOR_WEIGHT)


def _detect_tables(parts: list[tuple], spin_edges: list[float]) -> dict:
    from sim.perception.model import _bin

    tables = {}
    for cls in PART_CLASSES:
        rows = [p for p in parts if p[0] == cls]
        shape = (len(spin_edges) - 1, len(BINS["range_m"]) - 1, len(BINS["view_cos"]) - 1, 3)
        k, n = np.zeros(shape), np.zeros(shape)
        if rows:
            a = np.array([r[1:] for r in rows], float)
            idx = (
                _bin(a[:, 0], spin_edges),
                _bin(a[:, 1], BINS["range_m"]),
                _bin(a[:, 2], BINS["view_cos"]),
                _bin(a[:, 3], BINS["visible_fraction"]),
            )
            np.add.at(n, idx, 1)
            np.add.at(k, idx, a[:, 4])
        class_rate = shrink(k.sum(), n.sum(), 0.5)
        by_fraction = shrink(k.sum(axis=(0, 1, 2)), n.sum(axis=(0, 1, 2)), class_rate)
        p = shrink(k, n, by_fraction[None, None, None, :])
        tables[cls] = {"p": np.round(p, 4).tolist(), "k": k.astype(int).tolist(), "n": n.astype(int).tolist()}
    return tables


def _spin_test(parts: list[tuple]) -> dict:
    """Per class: two-proportion z between the two spin bins (pooled over the other axes)."""
    out = {}
    for cls in PART_CLASSES:
        rows = np.array([(p[1], p[5]) for p in parts if p[0] == cls], float).reshape(-1, 2)
        slow, fast = rows[rows[:, 0] < BINS["spin_dps"][1], 1], rows[rows[:, 0] >= BINS["spin_dps"][1], 1]
        if len(slow) < 10 or len(fast) < 10:
            continue
        pooled = rows[:, 1].mean()
        se = np.sqrt(max(pooled * (1 - pooled), 1e-9) * (1 / len(slow) + 1 / len(fast)))
        out[cls] = {"slow": round(float(slow.mean()), 4), "fast": round(float(fast.mean()), 4)}
        out[cls]["z"] = round(float((slow.mean() - fast.mean()) / se), 2)
    return out


def _quantiles(values: np.ndarray) -> list[float]:
    return [round(float(v), 4) for v in np.quantile(values, LEVELS)]


def _error_tables(errors: list[tuple]) -> dict:
    """Per class: each point kind's error quantiles per range bin and component, and how alike the errors of
    one detection's points are (`rho`, per component: see PerceptionModel.point_errors)."""
    from sim.perception.model import _bin

    a = np.array([e[1:] for e in errors], float).reshape(-1, 6)  # range, kind, detection, along, u, v
    classes = np.array([e[0] for e in errors])
    det = a[:, 2].astype(int)
    kind = a[:, 1].astype(int)
    rbin = _bin(a[:, 0], BINS["range_m"])
    n_range = len(BINS["range_m"]) - 1
    # Each point's rank in its own cell (class, kind, range): uniform if the cell's table is its distribution.
    rank = np.zeros((len(a), 3))
    for key in set(zip(classes, kind, rbin, strict=True)):
        rows = (classes == key[0]) & (kind == key[1]) & (rbin == key[2])
        rank[rows] = (np.argsort(np.argsort(a[rows, 3:6], axis=0), axis=0) + 0.5) / rows.sum()
    out = {}
    for cls in PART_CLASSES:
        mine = classes == cls
        tables, counts = [[], []], [[], []]
        for k in (0, 1):
            sel = mine & (kind == k)
            for r in range(n_range):
                cell = sel & (rbin == r)
                rows = next((x for x in (cell, sel, kind == k) if x.sum() >= MIN_SAMPLES), None)
                if rows is None:
                    tables[k].append([[0.0] * len(LEVELS)] * 3)
                else:
                    tables[k].append([_quantiles(a[rows, 3 + c]) for c in range(3)])
                counts[k].append(int(cell.sum()))
        out[cls] = {"point": tables, "n": counts, "rho": _within_detection_rho(rank[mine], det[mine], rank, det)}
    return out


def _within_detection_rho(rank: np.ndarray, det: np.ndarray, all_rank: np.ndarray, all_det: np.ndarray) -> list:
    """Per component: the correlation of the ranks of two points of one detection, as the model's share of
    points that take the detection's common draw (two points share it with probability rho^2)."""

    def pairs(rank: np.ndarray, det: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        first, second = [], []
        for d in np.unique(det):
            rows = np.flatnonzero(det == d)
            for i in range(len(rows)):
                for j in range(i + 1, len(rows)):
                    first.append(rank[rows[i]])
                    second.append(rank[rows[j]])
        return np.array(first).reshape(-1, 3), np.array(second).reshape(-1, 3)

    x, y = pairs(rank, det)
    if len(x) < MIN_SAMPLES:
        x, y = pairs(all_rank, all_det)
    corr = [float(np.corrcoef(x[:, c], y[:, c])[0, 1]) for c in range(3)]
    return [round(float(np.sqrt(max(c, 0.0))), 4) for c in corr]


def _error_summary(errors: list[tuple]) -> dict:
    """Per class and range bin, per component: the measured point error's median, 5 % and 95 % and its count."""
    from sim.perception.model import _bin

    out: dict = {}
    for cls in PART_CLASSES:
        rows = np.array([e[1:] for e in errors if e[0] == cls], float).reshape(-1, 6)
        rbin = _bin(rows[:, 0], BINS["range_m"])
        out[cls] = []
        for r in range(len(BINS["range_m"]) - 1):
            sel = rows[rbin == r, 3:6]
            out[cls].append(
                {"n": len(sel)}
                | {
                    c: [round(float(v), 4) for v in np.quantile(sel[:, k], (0.5, 0.05, 0.95))] if len(sel) else None
                    for k, c in enumerate(COMPONENTS)
                }
            )
    return out


def fit(m: Measurements, command: str, wall_s: float) -> dict:
    spin = _spin_test(m.parts)
    spin_matters = any(abs(v["z"]) > 3 for v in spin.values())
    spin_edges = BINS["spin_dps"] if spin_matters else [0.0, 1e9]
    lost = {}
    for cls in PART_CLASSES:
        overall = np.mean([x[2] for x in m.lost]) if m.lost else 0.0
        lost[cls] = [
            round(
                float(
                    shrink(
                        sum(x[2] for x in m.lost if x[0] == cls and x[1] == kind),
                        sum(1 for x in m.lost if x[0] == cls and x[1] == kind),
                        overall,
                    )
                ),
                4,
            )
            for kind in (0, 1)
        ]
    confidence = {}
    all_scores = np.array([c[1] for c in m.confidence])
    for cls in PART_CLASSES:
        scores = np.array([c[1] for c in m.confidence if c[0] == cls])
        confidence[cls] = _quantiles(scores if len(scores) >= MIN_SAMPLES else all_scores)
    drone_as = {cls: round(m.drone_as.count(cls) / max(m.drones_in_view, 1), 4) for cls in PART_CLASSES}
    background = {
        cls: round(sum(1 for b in m.background if b[0] == cls) / max(m.renders, 1), 4) for cls in PART_CLASSES
    }
    boxes = {cls: [[round(v, 1) for v in b[1:]] for b in m.background if b[0] == cls][:40] for cls in PART_CLASSES}
    return {
        "source": {
            "command": command,
            "renders": m.renders,
            "wall_s": round(wall_s, 1),
            "detections": m.detections,
            "camera": "recommended_pose (with --tumbling also ring_poses(3)), CAMERA_INTRINSICS 424x240, floor at "
            "-1 m, LabCameraRig",
            "pipeline": "services.vision Pipeline.process, shipped model, VisionConfig defaults",
        },
        "bins": {**BINS, "spin_dps": spin_edges},
        "min_fraction": MIN_FRACTION,
        "spin_test": {"z_threshold": 3, "pooled": not spin_matters, "per_class": spin},
        "detect": _detect_tables(m.parts, spin_edges),
        "hidden_detected": m.hidden_detected,
        "levels": list(LEVELS),
        "components": list(COMPONENTS),
        "errors": _error_tables(m.errors),
        "error_summary": _error_summary(m.errors),
        "lost": lost,
        "gained_points": m.gained,
        "confidence": confidence,
        "false_positives": {
            "drones_in_view": m.drones_in_view,
            "drone_as": drone_as,
            "background_per_frame": background,
            "background_boxes": boxes,
        },
        "latency_s": _quantiles(np.asarray(m.latency_s)),
        "latency_source": "wall time of Pipeline.process (preprocess, OpenVINO inference, NMS, localise) per frame "
        "on the calibration machine; the frame's bus hop (~1 ms) is not in it",
    }


TUMBLING_CAMERAS = 3
"""The tumbling suite's cameras (`--cameras 3`): the campaign camera and the ring's two others."""


def merged(a: Measurements, b: Measurements) -> Measurements:
    """Two measurements as one (b's detection indices moved past a's, so a detection's points stay one)."""
    shift = len(a.confidence)
    return Measurements(
        renders=a.renders + b.renders,
        parts=a.parts + b.parts,
        hidden_detected=a.hidden_detected + b.hidden_detected,
        errors=a.errors + [(*e[:3], e[3] + shift, *e[4:]) for e in b.errors],
        lost=a.lost + b.lost,
        gained=a.gained + b.gained,
        confidence=a.confidence + b.confidence,
        drones_in_view=a.drones_in_view + b.drones_in_view,
        drone_as=a.drone_as + b.drone_as,
        background=a.background + b.background,
        latency_s=a.latency_s + b.latency_s,
        detections=a.detections + b.detections,
    )


TIMING_MIN_SAMPLES = 20
"""A timing table needs this many samples: fewer say nothing of a tail."""


def lateness_on_grid(cycles_ns: np.ndarray, cycle_ns: int) -> np.ndarray:
    """How far past its slot each cycle ran (ns), on a grid of `cycle_ns` whose phase is unknown (the APF's
    grid starts with the service): the phase is taken where the widest gap of the cycles' phases (mod one
    cycle) ends, so cycles on time read 0 and late ones their lateness, whatever the phase."""
    phase = np.sort(cycles_ns % cycle_ns)
    gaps = np.diff(np.append(phase, phase[0] + cycle_ns))
    grid_phase = int(phase[(int(np.argmax(gaps)) + 1) % len(phase)])
    return (cycles_ns - grid_phase) % cycle_ns


def measure_timing(recordings: list[Path]) -> dict:
    """The `timing` block (LiveTiming's fields) from live campaign recordings (one bus.mcap per test)."""
    from schemas.mission import GuidanceRecord
    from schemas.tello import DroneCommand
    from schemas.vision import TargetObservation
    from services.apf.mission import MissionSettings
    from services.recording.replay import read_recording

    cycle_ns = round(MissionSettings().cycle_s * 1e9)
    vision: list[float] = []
    lateness: list[float] = []
    command: list[float] = []
    for path in recordings:
        cycles: list[int] = []
        commands: list[tuple[int, int]] = []  # (publish stamp on the lab clock, bus hop ns)
        observations: list[tuple[int, int]] = []  # (capture stamp, latency ns)
        for record in read_recording(path, ["vision/**", "apf/**"]):
            message = record.message
            if isinstance(message, TargetObservation):
                observations.append((message.capture_stamp_ns, message.latency_ns))
            elif isinstance(message, GuidanceRecord) and message.cycle_ns is not None:
                cycles.append(message.cycle_ns)
            elif isinstance(message, DroneCommand):
                commands.append((message.header.stamp_mono_ns, record.log_time_ns - message.header.stamp_wall_ns))
        if not cycles:
            continue
        ordered = np.sort(np.asarray(cycles, dtype=np.int64))
        # The mission's frames only: the first ones, before it, wait for a vision service still warming up.
        vision += [latency / 1e9 for capture, latency in observations if capture >= ordered[0]]
        lateness += (lateness_on_grid(ordered, cycle_ns) / 1e9).tolist()
        for stamp_ns, hop_ns in commands:
            k = int(np.searchsorted(ordered, stamp_ns, side="right")) - 1
            if k >= 0:
                command.append((stamp_ns - int(ordered[k]) + max(0, hop_ns)) / 1e9)
    for name, values in (("vision latency", vision), ("cycle lateness", lateness), ("command latency", command)):
        if len(values) < TIMING_MIN_SAMPLES:
            where = ", ".join(map(str, recordings))
            raise SystemExit(f"{name}: {len(values)} samples in {where}, need {TIMING_MIN_SAMPLES}")
    return {
        "source": f"python -m tools.calibrate_perception --timing-from {' '.join(str(p) for p in recordings)}",
        "samples": {"observations": len(vision), "cycles": len(lateness), "moves": len(command)},
        "levels": list(LEVELS),
        "vision_latency_s": _quantiles(np.asarray(vision)),
        "cycle_lateness_s": _quantiles(np.asarray(lateness)),
        "command_latency_s": _quantiles(np.asarray(command)),
    }


def geometry_only():
    """A Calibration with no tables: the model's geometry (`nominal`) needs none."""
    from sim.perception.model import Calibration

    zero = np.zeros(len(LEVELS))
    return Calibration(
        spin_edges_dps=[0.0, 1e9],
        range_edges_m=BINS["range_m"],
        view_cos_edges=BINS["view_cos"],
        fraction_edges=BINS["visible_fraction"],
        min_fraction=MIN_FRACTION,
        detect_p={},
        levels=np.asarray(LEVELS),
        rho={},
        point_error={},
        lost={},
        confidence={},
        drone_as={},
        background_rate={},
        background_boxes={},
        latency_s=zero,
        raw={},
    )


def summary(cal: dict) -> str:
    """The tables a reader checks first: detection rate per part and range bin, point error per part."""
    lines = ["detection rate (k/n) by range bin " + str(cal["bins"]["range_m"][1:-1]) + " m:"]
    for cls, t in cal["detect"].items():
        k, n = np.asarray(t["k"]), np.asarray(t["n"])
        per_range = [f"{int(k[:, r].sum())}/{int(n[:, r].sum())}" for r in range(k.shape[1])]
        lines.append(f"  {cls:12s} " + "  ".join(f"{s:>9s}" for s in per_range))
    lines.append("point error, metres, real minus perfect pipeline: median [5 %, 95 %] per range bin:")
    for cls, per_range in cal["error_summary"].items():
        for r, cell in enumerate(per_range):
            if not cell["n"]:
                continue
            text = "; ".join(f"{c} {cell[c][0]:+.3f} [{cell[c][1]:+.3f}, {cell[c][2]:+.3f}]" for c in COMPONENTS)
            lines.append(f"  {cls:12s} range bin {r} n={cell['n']:5d}: {text}")
    fp = cal["false_positives"]
    lines.append(f"drone in view reported as: {fp['drone_as']} ({fp['drones_in_view']} drones)")
    lines.append(f"background detections per frame: {fp['background_per_frame']}")
    lat = cal["latency_s"]
    lines.append(f"latency s: median {lat[LEVELS.index(0.5)]:.3f}, 95 % {lat[LEVELS.index(0.95)]:.3f}")
    lines.append(f"lost points (centre, corner): {cal['lost']}; hidden parts detected: {cal['hidden_detected']}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--renders", type=int, default=1500)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=CALIBRATION_PATH)
    parser.add_argument(
        "--timing-from",
        type=Path,
        nargs="+",
        default=None,
        metavar="BUS_MCAP",
        help="live campaign recordings (rate 1): replace only the timing block of --out with theirs",
    )
    parser.add_argument("--source-run", default="", help="with --timing-from: the command line that recorded them")
    parser.add_argument(
        "--tumbling",
        type=int,
        default=0,
        metavar="N",
        help="N more renders with the target at every attitude, from each of the ring's cameras in turn "
        f"(sim.camera.geometry.ring_poses({TUMBLING_CAMERAS})), fitted together with the others",
    )
    args = parser.parse_args(argv)
    existing = json.loads(args.out.read_text()) if args.out.exists() else {}
    if args.timing_from:
        timing = measure_timing(args.timing_from)
        if args.source_run:
            timing["recorded_by"] = args.source_run
        existing["timing"] = timing
        args.out.write_text(json.dumps(existing, separators=(",", ":")) + "\n")
        lat = timing["vision_latency_s"]
        print(f"timing from {timing['samples']}: vision latency median {lat[LEVELS.index(0.5)]:.3f} s -> {args.out}")
        return 0
    started = time.monotonic()
    model = PerceptionModel(calibration=geometry_only())
    m = measure(args.renders, args.seed, model=model)
    command = f"python -m tools.calibrate_perception --renders {args.renders} --seed {args.seed}"
    if args.tumbling:
        from sim.camera.geometry import ring_poses

        tumbling = measure(
            args.tumbling, args.seed + 1, model=model, any_attitude=True, poses=ring_poses(TUMBLING_CAMERAS)
        )
        m = merged(m, tumbling)
        command += f" --tumbling {args.tumbling}"
    cal = fit(m, command, time.monotonic() - started)
    if "timing" in existing:
        cal["timing"] = existing["timing"]  # measured on the live campaign, not by these renders
    args.out.write_text(json.dumps(cal, separators=(",", ":")) + "\n")
    print(summary(cal))
    print(f"{cal['source']['renders']} renders in {cal['source']['wall_s']} s -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
