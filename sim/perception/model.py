"""The vision pipeline as a measurement model, calibrated on the real detector and localisation.

`PerceptionModel.detect` turns one scene (the target's parts and the drones, world frame) into the Detections
the vision service would publish for it, without an image:
- occlusion by geometry (`geometry.visibility`): a part hidden behind the body, another part or a drone, or out
  of the image, is never reported; a part with less than `min_fraction` of its projected area visible neither;
- detection probability per class, spin rate, range, view angle and visible fraction: a binned table measured
  by tools/calibrate_perception.py, each cell shrunk towards its parent (see `shrink` there);
- the five points as localise places them: P1 the centre and P2..P5 the inset corners of the part's visible box,
  each read at the first surface along its pixel's ray, background points (off the part by more than its size)
  and out-of-range ones invalid, by the vision service's own `reject_background`; then the measured residual
  of the real pipeline against that: a share of points lost (depth holes, boxes off the part), and an error
  along the ray and across it, drawn from the measured quantiles of its class, point kind and range bin (tails
  as measured, not Gaussian), the points of one detection alike as measured (a box off as a whole);
- false positives: each drone in view is reported as a part class with its measured probability (a dark drone
  reads as a thruster), and background detections come per frame by class (Poisson, measured rate) at boxes
  the real detector drew in the calibration renders;
- the RealSense fault's extra holes (`hole_rate`): each point's depth window is traced pixel by pixel, with the
  depth model's edge holes, and a point whose window keeps fewer valid pixels than localise needs is lost;
- latency: capture-to-publish drawn from the quantiles the live campaign measured (`timing`, see `LiveTiming`),
  or where a calibration has none, those measured on the calibration machine (`latency_s`).

Pure: the rng is passed in, nothing is read from a clock or a file after `load`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from schemas.vision import CORNER_INSET, PART_CLASSES, CameraIntrinsics, Detection, TargetPoint
from services.vision.localise import DepthPolicy, Extrinsics, image_points, reject_background
from sim.camera.depth_model import DepthModelConfig
from sim.camera.geometry import CAMERA_INTRINSICS, CameraPose, recommended_pose
from sim.camera.render import drone_box
from sim.perception.geometry import SceneBoxes, Visibility, surface_depth, visibility

CALIBRATION_PATH = Path(__file__).resolve().parent / "calibration.json"
"""The calibration tools/calibrate_perception.py wrote for the lab's cameras and the shipped detector."""
DRONE_HALF_EXTENTS_M = np.asarray(drone_box(np.zeros(3), None).half_extents_m)  # type: ignore[arg-type]
"""The drone as the lab's renderer draws it (Tello, 98 x 93 x 41 mm)."""
COMPONENTS = ("along", "across_u", "across_v")
"""Point error components: along the ray (depth), across it in the image's u and v directions."""

_INVALID = TargetPoint(0.0, 0.0, 0.0, False)
_KINDS = np.array([0, 1, 1, 1, 1])
"""Point kind of P1..P5: 0 the centre, 1 an inset corner (their errors and losses are measured apart)."""


def _bin(values: np.ndarray, edges: list[float]) -> np.ndarray:
    """Bin index of each value in `edges` (len(edges) - 1 bins; values outside go to the end bins)."""
    return np.clip(np.searchsorted(np.asarray(edges), values, side="right") - 1, 0, len(edges) - 2)


def _draw(rng: np.random.Generator, quantiles: np.ndarray, levels: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """Inverse-CDF draws from a table of quantiles (piecewise linear between the measured levels)."""
    return np.interp(rng.random(shape), levels, quantiles)


def _draw_rows(tables: np.ndarray, u: np.ndarray, levels: np.ndarray) -> np.ndarray:
    """Inverse-CDF draws, each from its own quantile table: tables (..., L) at levels (L,), u (...) in [0, 1)."""
    hi = np.clip(np.searchsorted(levels, u, side="right"), 1, len(levels) - 1)
    lo = hi - 1
    w = (u - levels[lo]) / (levels[hi] - levels[lo])
    low = np.take_along_axis(tables, lo[..., None], axis=-1)[..., 0]
    high = np.take_along_axis(tables, hi[..., None], axis=-1)[..., 0]
    return low + w * (high - low)


@dataclass(frozen=True)
class LiveTiming:
    """How late things happen in the live campaign at `--rate 1`, measured from one of its recordings by
    `python -m tools.calibrate_perception --timing-from RUN/test-NN/bus.mcap` (the run is named in `source`).
    Each table is quantiles at `levels` (drawn piecewise linear between them, `draw`)."""

    levels: np.ndarray
    vision_latency_s: np.ndarray
    """Capture to publish of each observation, as its vision service stamps it (`latency_ns`): rendering,
    the frame's bus hop, inference and localisation on the loaded campaign machine."""
    cycle_lateness_s: np.ndarray
    """How far past its slot on its own grid each guidance cycle read its clock (GuidanceRecord.cycle_ns)."""
    command_latency_s: np.ndarray
    """From a cycle to its move reaching the gateway: the cycle's own work up to the DroneCommand's publish
    (its stamp after `cycle_ns`, lab clock) and the bus hop to the recorder (wall clocks of one machine)."""
    source: str

    @classmethod
    def from_json(cls, data: dict) -> LiveTiming:
        arr = np.asarray
        return cls(
            levels=arr(data["levels"]),
            vision_latency_s=arr(data["vision_latency_s"]),
            cycle_lateness_s=arr(data["cycle_lateness_s"]),
            command_latency_s=arr(data["command_latency_s"]),
            source=data["source"],
        )

    def draw(self, table: np.ndarray, rng: np.random.Generator) -> float:
        """One draw from one of the tables above, seconds."""
        return float(_draw(rng, table, self.levels, ()))


@dataclass(frozen=True)
class Calibration:
    """The tables tools/calibrate_perception.py fits (see its docstring for how each is measured)."""

    spin_edges_dps: list[float]
    range_edges_m: list[float]
    view_cos_edges: list[float]
    fraction_edges: list[float]
    min_fraction: float
    detect_p: dict[str, np.ndarray]
    """class -> (spin, range, view, fraction) probability a visible part is reported."""
    levels: np.ndarray
    """Quantile levels of every error table, 0..1."""
    point_error: dict[str, np.ndarray]
    """class -> (kind: centre/corner, range, component, level): a point's error, metres."""
    rho: dict[str, np.ndarray]
    """class -> (component,): share of a detection's points whose error takes the detection's common draw."""
    lost: dict[str, np.ndarray]
    """class -> (kind,) probability a point localise would place is invalid in the real pipeline."""
    confidence: dict[str, np.ndarray]
    """class -> (level,) detector score of a true detection."""
    drone_as: dict[str, float]
    """class -> probability a drone in view (visible fraction >= 0.5) is reported as that class."""
    background_rate: dict[str, float]
    """class -> mean false detections per frame off every part and drone."""
    background_boxes: dict[str, np.ndarray]
    """class -> (K, 4) boxes those false detections had, pixels."""
    latency_s: np.ndarray
    """(level,) capture-to-publish seconds of the pipeline alone, on the calibration machine as it was."""
    raw: dict
    timing: LiveTiming | None = None
    """The live campaign's timing, when the calibration carries it (`LiveTiming`)."""

    @classmethod
    def load(cls, path: Path | str = CALIBRATION_PATH) -> Calibration:
        data = json.loads(Path(path).read_text())
        arr = np.asarray
        return cls(
            spin_edges_dps=data["bins"]["spin_dps"],
            range_edges_m=data["bins"]["range_m"],
            view_cos_edges=data["bins"]["view_cos"],
            fraction_edges=data["bins"]["visible_fraction"],
            min_fraction=data["min_fraction"],
            detect_p={c: arr(v["p"]) for c, v in data["detect"].items()},
            levels=arr(data["levels"]),
            point_error={c: arr(v["point"]) for c, v in data["errors"].items()},
            rho={c: arr(v["rho"]) for c, v in data["errors"].items()},
            lost={c: arr(v) for c, v in data["lost"].items()},
            confidence={c: arr(v) for c, v in data["confidence"].items()},
            drone_as=data["false_positives"]["drone_as"],
            background_rate=data["false_positives"]["background_per_frame"],
            background_boxes={
                c: arr(v, dtype=float).reshape(-1, 4) for c, v in data["false_positives"]["background_boxes"].items()
            },
            latency_s=arr(data["latency_s"]),
            raw=data,
            timing=LiveTiming.from_json(data["timing"]) if "timing" in data else None,
        )


@dataclass(frozen=True)
class ScenePart:
    """One box of the scene to observe: a target part (its class) or a drone (part None)."""

    part: str | None
    center_m: np.ndarray
    rotation: np.ndarray
    half_extents_m: np.ndarray


def scene_of(
    parts_world: list[tuple[object, np.ndarray, np.ndarray]], drone_positions_m: list[np.ndarray]
) -> list[ScenePart]:
    """`Target.parts_world()` and the drones' positions -> the boxes the model looks at."""
    boxes = [
        ScenePart(p.part, np.asarray(c, float), np.asarray(r, float), np.asarray(p.half_extents_m, float))  # type: ignore[attr-defined]
        for p, c, r in parts_world
    ]
    boxes += [ScenePart(None, np.asarray(d, float), np.eye(3), DRONE_HALF_EXTENTS_M) for d in drone_positions_m]
    return boxes


class PerceptionModel:
    """The calibrated camera + vision pipeline for one camera (by default the campaign's)."""

    def __init__(
        self,
        calibration: Calibration | None = None,
        pose: CameraPose | None = None,
        intrinsics: CameraIntrinsics | None = None,
        floor_z_m: float | None = -1.0,
        policy: DepthPolicy | None = None,
    ) -> None:
        self.calibration = calibration or Calibration.load()
        self.pose = pose or recommended_pose()
        self.intrinsics = intrinsics or CAMERA_INTRINSICS
        self.floor_z_m = floor_z_m
        self.policy = policy or DepthPolicy()
        self.extrinsics = Extrinsics.from_matrix(self.pose.camera_to_apf_matrix())

    def at(self, pose: CameraPose) -> PerceptionModel:
        """The same calibrated pipeline on a camera at `pose` (another of the lab's cameras). The tables are
        binned by what a camera sees (range, view angle, visible fraction, spin), not by where it stands, and
        fitted on renders from the three places of `--cameras 3` (`--tumbling`); a fourth camera's own
        glints were never rendered."""
        return PerceptionModel(self.calibration, pose, self.intrinsics, self.floor_z_m, self.policy)

    def latency_s(self, rng: np.random.Generator) -> float:
        """One capture-to-publish latency, seconds: as the live campaign measured it where the calibration
        carries its timing (the lab Monte Carlo's), else the pipeline's alone on the calibration machine."""
        cal = self.calibration
        if cal.timing is not None:
            return cal.timing.draw(cal.timing.vision_latency_s, rng)
        return float(_draw(rng, cal.latency_s, cal.levels, ()))

    def nominal(self, scene: list[ScenePart]) -> tuple[Visibility, np.ndarray, np.ndarray, SceneBoxes]:
        """What a perfect detector + localise would give for every box: (visibility, boxes (B, 4), points in the
        camera frame (B, 5, 3) NaN where invalid, the SceneBoxes)."""
        boxes = SceneBoxes(
            np.array([s.center_m for s in scene]).reshape(-1, 3),
            np.array([s.rotation for s in scene]).reshape(-1, 3, 3),
            np.array([s.half_extents_m for s in scene]).reshape(-1, 3),
            self.floor_z_m,
        )
        seen = visibility(boxes, self.pose, self.intrinsics)
        return seen, seen.box_px, self.points_for(boxes, seen.box_px), boxes

    def points_for(self, boxes: SceneBoxes, box_px: np.ndarray) -> np.ndarray:
        """Boxes (N, 4) in pixels -> (N, 5, 3) camera-frame points as localise reads them off a perfect depth image."""
        n = len(box_px)
        if n == 0:
            return np.zeros((0, 5, 3))
        safe = np.nan_to_num(box_px)
        uv = image_points(safe, CORNER_INSET).reshape(-1, 2) - 0.5
        depth, _ = surface_depth(boxes, self.pose, self.intrinsics, uv)
        depth = np.where((depth >= self.policy.min_depth_m) & (depth <= self.policy.max_depth_m), depth, np.nan)
        depth = reject_background(depth.reshape(n, 5), safe, self.intrinsics, self.policy).reshape(-1)
        x = (uv[:, 0] - self.intrinsics.ppx) / self.intrinsics.fx * depth
        y = (uv[:, 1] - self.intrinsics.ppy) / self.intrinsics.fy * depth
        points = np.stack([x, y, depth], axis=1).reshape(n, 5, 3)
        points[~np.isfinite(box_px).all(axis=1)] = np.nan
        return points

    def point_error(self, cls: str, range_bin: int, rng: np.random.Generator) -> np.ndarray:
        """(5, 3) errors of one detection's points (along, across u, across v), metres."""
        return self.point_errors([cls], np.array([range_bin]), rng)[0]

    def point_errors(self, classes: list[str], range_bins: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """(N, 5, 3) errors of N detections' points, one class and range bin each.

        Each point's error follows its own measured quantiles exactly; the points of one detection are tied by
        a mixture copula: each takes the detection's common uniform with probability rho (per class and
        component), else its own, so two points share a draw with probability rho^2, the rank correlation
        measured between points of one detection."""
        cal = self.calibration
        tables = np.array([cal.point_error[c][:, r] for c, r in zip(classes, range_bins, strict=True)])
        tables = tables[:, _KINDS]  # (N, 5, component, level)
        rho = np.array([cal.rho[c] for c in classes])  # (N, component)
        common = rng.random((len(classes), 1, 3))
        own = rng.random((len(classes), 5, 3))
        u = np.where(rng.random((len(classes), 5, 3)) < rho[:, None, :], common, own)
        return _draw_rows(tables, u, cal.levels)

    def detect(
        self,
        scene: list[ScenePart],
        rng: np.random.Generator,
        spin_dps: float = 0.0,
        depth_scale: float = 1.0,
        depth_bias_m: float = 0.0,
        told: Extrinsics | None = None,
        hole_rate: float = 0.0,
    ) -> list[Detection]:
        """The detections the vision service would publish for this scene; points in the APF frame.

        `depth_scale` > 1 widens the error along the ray by the D435i's range-squared noise times
        sqrt(depth_scale^2 - 1), `depth_bias_m` adds to every depth and `hole_rate` drops that share of the
        depth pixels more (the paper's RealSense failure: the camera's noise scaled and biased, extra holes;
        see `window_losses`). `told`: the extrinsics vision deprojects with (the lab's calibration, a few cm
        and a degree off); None: the true pose's."""
        cal = self.calibration
        seen, box_px, points, boxes = self.nominal(scene)
        classes = [s.part for s in scene]
        reported: list[tuple[str, np.ndarray, np.ndarray, float]] = []  # class, box, points, range
        visible = seen.fraction >= cal.min_fraction
        spin_bin = int(_bin(np.array([spin_dps]), cal.spin_edges_dps)[0])
        range_bin = _bin(seen.range_m, cal.range_edges_m)
        view_bin = _bin(seen.view_cos, cal.view_cos_edges)
        fraction_bin = _bin(seen.fraction, cal.fraction_edges)
        draws = rng.random(len(scene))
        for i, part in enumerate(classes):
            if not visible[i]:
                continue
            if part is not None:
                p = cal.detect_p[part][spin_bin, range_bin[i], view_bin[i], fraction_bin[i]]
                if draws[i] < p:
                    reported.append((part, box_px[i], points[i], seen.range_m[i]))
            elif seen.fraction[i] >= 0.5:
                # A drone in view: at most one class (the detector's NMS keeps one box per class, and the
                # measured rates are per drone); the classes are drawn in turn from one uniform.
                u = draws[i]
                for cls, p in cal.drone_as.items():
                    if u < p:
                        reported.append((cls, box_px[i], points[i], seen.range_m[i]))
                        break
                    u -= p
        for cls, rate in cal.background_rate.items():
            k = int(rng.poisson(rate))
            pool = cal.background_boxes.get(cls)
            if k and pool is not None and len(pool):
                chosen = pool[rng.integers(len(pool), size=k)]
                pts = self.points_for(boxes, chosen)
                for box, p in zip(chosen, pts, strict=True):
                    # Its range bin picks its error table: its centre's range, else the lab centre's.
                    where = p[0] if np.isfinite(p[0]).all() else self.pose.position_m
                    reported.append((cls, box, p, float(np.linalg.norm(where))))
        holes = None
        if hole_rate > 0.0 and reported:
            holes = self.window_losses(boxes, np.array([r[1] for r in reported]).reshape(-1, 4), hole_rate, rng)
        return self._with_errors(reported, rng, depth_scale, depth_bias_m, told or self.extrinsics, holes)

    def window_losses(
        self, boxes: SceneBoxes, box_px: np.ndarray, hole_rate: float, rng: np.random.Generator
    ) -> np.ndarray:
        """(N, 5) True where a point of these boxes loses its depth to `hole_rate` extra holes alone.

        Localise reads a point as the median of the valid pixels in its window (`DepthPolicy.window_px`
        square) and needs `min_valid_px` of them. Each window pixel is traced (its first surface, the floor
        included), holed as the campaign's depth model holes it (no surface or out of range; within
        `edge_width_px` of a part boundary or a 5 cm depth step with `edge_hole_prob`), then each survivor
        is dropped with `hole_rate`. A point is lost here when the drop takes its window below the need
        and the window met it before: the holes without the fault are already in the measured `lost`."""
        cfg, policy = DepthModelConfig(), self.policy
        n = len(box_px)
        losses = np.zeros(n * 5, bool)
        half = policy.window_px // 2
        reach = half + cfg.edge_width_px  # the pixels whose edge marks can reach the window
        side = 2 * reach + 2  # one more row and column before: an edge mark compares a pixel with those
        offsets = np.arange(-reach - 1, reach + 1)
        centres = np.rint(image_points(np.nan_to_num(box_px), CORNER_INSET).reshape(-1, 2) - 0.5)
        # Only the points on some surface can lose their depth (tracing costs most of the model's time).
        points = np.flatnonzero(np.isfinite(box_px).all(axis=1).repeat(5))
        width, height = self.intrinsics.width, self.intrinsics.height
        cols = np.clip(centres[points, 0:1] + offsets, 0, width - 1)
        rows = np.clip(centres[points, 1:2] + offsets, 0, height - 1)
        pixels = np.stack(np.broadcast_arrays(cols[:, None, :], rows[:, :, None]), axis=-1).reshape(-1, 2)
        depth, hit = surface_depth(boxes, self.pose, self.intrinsics, pixels)
        depth = depth.reshape(-1, side, side)
        hit = hit.reshape(-1, side, side)
        on_surface = np.isfinite(depth[:, 1 + reach, 1 + reach])
        surface = np.nan_to_num(depth, nan=0.0)
        # Edge marks as the depth model sets them: a pixel whose part or depth differs from its left or
        # upper neighbour, then grown by edge_width_px in every direction.
        mark = np.zeros(depth.shape, bool)
        mark[:, :, 1:] |= (hit[:, :, 1:] != hit[:, :, :-1]) | (np.abs(np.diff(surface, axis=2)) > 0.05)
        mark[:, 1:, :] |= (hit[:, 1:, :] != hit[:, :-1, :]) | (np.abs(np.diff(surface, axis=1)) > 0.05)
        grow = cfg.edge_width_px
        first = 1 + reach - half
        near_edge = np.zeros((len(depth), policy.window_px, policy.window_px), bool)
        for dy in range(-grow, grow + 1):
            for dx in range(-grow, grow + 1):
                near_edge |= mark[
                    :, first + dy : first + dy + policy.window_px, first + dx : first + dx + policy.window_px
                ]
        seen = depth[:, first : first + policy.window_px, first : first + policy.window_px]
        lo, hi = max(cfg.min_range_m, policy.min_depth_m), min(cfg.max_range_m, policy.max_depth_m)
        valid = np.isfinite(seen) & (seen >= lo) & (seen <= hi)
        valid &= ~(near_edge & (rng.random(valid.shape) < cfg.edge_hole_prob))
        kept = valid & (rng.random(valid.shape) >= hole_rate)
        need = policy.min_valid_px
        before = valid.reshape(len(valid), -1).sum(axis=1) >= need
        after = kept.reshape(len(kept), -1).sum(axis=1) >= need
        losses[points] = on_surface & before & ~after
        return losses.reshape(n, 5)

    def _with_errors(
        self,
        reported: list[tuple[str, np.ndarray, np.ndarray, float]],
        rng: np.random.Generator,
        depth_scale: float,
        depth_bias_m: float,
        extrinsics: Extrinsics,
        holes: np.ndarray | None = None,
    ) -> list[Detection]:
        cal = self.calibration
        if not reported:
            return []
        n = len(reported)
        pts = np.array([r[2] for r in reported]).reshape(n, 5, 3)
        ranges = np.array([r[3] for r in reported])
        range_bin = _bin(ranges, cal.range_edges_m)
        # The ray frame at each point: along the ray, across it in u (camera x) and in v.
        along = pts / np.linalg.norm(pts, axis=2, keepdims=True)
        across_u = np.cross(np.array([0.0, 1.0, 0.0]), along)
        across_u /= np.linalg.norm(across_u, axis=2, keepdims=True)
        across_v = np.cross(along, across_u)
        frame = np.stack([along, across_u, across_v], axis=2)  # (n, 5, component, xyz)
        classes = [r[0] for r in reported]
        error = self.point_errors(classes, range_bin, rng)
        lost = rng.random((n, 5)) < np.array([cal.lost[c][_KINDS] for c in classes])
        if holes is not None:
            lost |= holes
        if depth_scale > 1.0:
            from sim.camera.depth_model import D435I_SIGMA_PER_M2

            r = np.linalg.norm(pts, axis=2)
            error[:, :, 0] += rng.normal(0.0, 1.0, (n, 5)) * D435I_SIGMA_PER_M2 * r**2 * np.sqrt(depth_scale**2 - 1.0)
        if depth_bias_m:
            # A bias on the depth (camera z) moves a point along its ray by bias / cos(angle off the axis).
            error[:, :, 0] += depth_bias_m * np.linalg.norm(pts, axis=2) / np.abs(pts[:, :, 2])
        noisy = pts + np.einsum("npc,npcx->npx", error, frame)
        valid = np.isfinite(noisy).all(axis=2) & ~lost
        apf = extrinsics.apply(np.nan_to_num(noisy).reshape(-1, 3)).reshape(n, 5, 3)
        detections = []
        for k, (cls, box, _, _) in enumerate(reported):
            confidence = float(np.clip(_draw(rng, cal.confidence[cls], cal.levels, ()), 0.0, 1.0))
            points = [
                TargetPoint(float(p[0]), float(p[1]), float(p[2]), True) if ok else _INVALID
                for p, ok in zip(apf[k].tolist(), valid[k].tolist(), strict=True)
            ]
            detections.append(
                Detection(
                    part=cls,  # type: ignore[arg-type]
                    confidence=confidence,
                    box_px=tuple(float(v) for v in np.nan_to_num(box)),  # type: ignore[arg-type]
                    points=points,
                )
            )
        return detections


__all__ = [
    "CALIBRATION_PATH",
    "COMPONENTS",
    "PART_CLASSES",
    "Calibration",
    "LiveTiming",
    "PerceptionModel",
    "ScenePart",
    "scene_of",
]
