"""Labels for free: the measured mock-up, placed by the mocap and seen through the calibrated camera, drawn
into each captured frame and kept only where the depth camera agrees.

`expected_depth` casts a ray per pixel at every part (`services.vision.mockup`) and keeps the nearest: the
depth the camera should see and which part it should see at each pixel. The calibration is a few cm and a
degree off (1 deg is 5 px at 3 m in a 424-wide frame), so `label_frame` first slides that drawing over
the measured depth, up to `LabelPolicy.search_px`, to where the two agree best; then each part keeps the
pixels where the depth is its own or a hole, and drops those where something nearer stands in front (an
occluder) or where the depth lies behind it (the drawing overhangs the part). A part is labelled when
enough of it agrees; a frame where too little of the whole mock-up agrees (the mocap's pose is not where
the depth shows the target) is flagged and gets no labels.
"""

from __future__ import annotations

from dataclasses import dataclass

import msgspec
import numpy as np

from schemas.vision import CameraIntrinsics
from services.vision.mockup import Mockup

NO_PART = -1
D435I_RMS_PER_M2_848 = 0.0036
"""The D435i's RMS depth error per metre^2 of range at 848 px wide (Intel's depth tuning guide: subpixel 0.08 /
(focal 447 px x baseline 50 mm)); it grows as the frame narrows (7 cm at 3.2 m and 424 px wide)."""


@dataclass(frozen=True)
class LabelPolicy:
    """How close the depth must be, how far the drawing may slide, how much of a part must agree."""

    tolerance_m: float = 0.06
    """Depth agrees with the drawing within this..."""
    tolerance_sigmas: float = 3.0
    """...or this many times the D435i's RMS depth error at the frame's range and width, where larger."""
    search_px: int = 12
    """The drawing slides up to this many pixels each way: a 2 deg calibration error at 424 px wide."""
    edge_px: float = 0.4
    """A pixel belongs to a part's drawing where the part covers a point this far from its centre: a box round
    the pixels a part touches, as a labeller or the renderer draws it (a mast 5 px wide is 0.8 IoU at most
    with a box one pixel short)."""
    min_agreement: float = 0.6
    """A frame is flagged where fewer of the mock-up's pixels with depth agree after the slide."""
    min_visible_px: int = 12
    """A part needs this many pixels not hidden (gen_dataset's MIN_VISIBLE_PX)..."""
    min_agreeing_px: int = 4
    """...of which this many with depth that agrees (a mast is often more holes than depth)."""
    min_visible_share: float = 0.25
    """...and this share of its drawn pixels not hidden by something nearer."""


@dataclass(frozen=True)
class PartLabel:
    part_index: int
    """Into the mock-up's parts."""
    class_index: int
    box_px: tuple[int, int, int, int]
    """(x1, y1, x2, y2), pixel edges (x2 = last column + 1), as the renderer's ground truth."""
    visible_px: int
    agreeing_px: int


@dataclass(frozen=True)
class FrameLabels:
    labels: list[PartLabel]
    shift_px: tuple[float, float]
    """How far the drawing slid to meet the depth (dx, dy)."""
    agreement: float
    """Share of the mock-up's drawn pixels with depth that agree, after the slide."""
    flagged: str
    """Why the frame got no labels; empty when it was labelled."""


def target_to_camera(camera_to_apf: np.ndarray, target_to_apf: np.ndarray) -> np.ndarray:
    """4x4: the target frame in the camera's, from both poses in the APF frame."""
    return np.linalg.inv(np.asarray(camera_to_apf, float)) @ np.asarray(target_to_apf, float)


def pixel_rays(intrinsics: CameraIntrinsics) -> np.ndarray:
    """(H, W, 3) camera rays through every pixel centre, z = 1 (pinhole: captured frames are undistorted)."""
    u = (np.arange(intrinsics.width) - intrinsics.ppx) / intrinsics.fx
    v = (np.arange(intrinsics.height) - intrinsics.ppy) / intrinsics.fy
    uu, vv = np.meshgrid(u, v)
    return np.stack([uu, vv, np.ones_like(uu)], axis=-1)


def expected_depth(
    mockup: Mockup, intrinsics: CameraIntrinsics, target_in_camera: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) float depth the camera should see of the mock-up (0: none) and (H, W) the index of the part
    it sees there (NO_PART: none)."""
    h, w = intrinsics.height, intrinsics.width
    rays = pixel_rays(intrinsics)
    depth = np.full((h, w), np.inf)
    which = np.full((h, w), NO_PART, np.int16)
    for k, part in enumerate(mockup.parts):
        local = np.eye(4)
        local[:3, :3], local[:3, 3] = part.rotation(), part.center_m
        part_to_camera = target_in_camera @ local
        rows, cols = _part_window(part.corners(), target_in_camera, intrinsics)
        z = part.entry_depth(rays[rows, cols].reshape(-1, 3), part_to_camera).reshape(
            rows.stop - rows.start, cols.stop - cols.start
        )
        nearer = z < depth[rows, cols]
        depth[rows, cols] = np.where(nearer, z, depth[rows, cols])
        which[rows, cols] = np.where(nearer, k, which[rows, cols])
    depth[~np.isfinite(depth)] = 0.0
    return depth, which


def _part_window(corners: np.ndarray, target_in_camera: np.ndarray, k: CameraIntrinsics) -> tuple[slice, slice]:
    """The pixel rows and columns a part can cover: its projected corners, or the whole image where a corner is
    behind the camera."""
    cam = corners @ target_in_camera[:3, :3].T + target_in_camera[:3, 3]
    if np.any(cam[:, 2] <= 0.05):
        return slice(0, k.height), slice(0, k.width)
    u = k.fx * cam[:, 0] / cam[:, 2] + k.ppx
    v = k.fy * cam[:, 1] / cam[:, 2] + k.ppy
    x0, x1 = int(np.clip(np.floor(u.min()) - 1, 0, k.width)), int(np.clip(np.ceil(u.max()) + 2, 0, k.width))
    y0, y1 = int(np.clip(np.floor(v.min()) - 1, 0, k.height)), int(np.clip(np.ceil(v.max()) + 2, 0, k.height))
    return slice(y0, max(y0, y1)), slice(x0, max(x0, x1))


def _tolerance(depth_m: np.ndarray, width_px: int, policy: LabelPolicy) -> np.ndarray:
    sigma = D435I_RMS_PER_M2_848 * (848 / width_px) * depth_m**2
    return np.maximum(policy.tolerance_m, policy.tolerance_sigmas * sigma)


def best_shift(
    model_depth: np.ndarray, measured_m: np.ndarray, policy: LabelPolicy, radius: int | None = None
) -> tuple[tuple[float, float], float, int]:
    """The slide (dx, dy) of the drawing within `radius` pixels (default `policy.search_px`) that most of its
    pixels agree with: coarse, then every pixel about the best, the smaller slide on a tie, then to a tenth of
    a pixel by a parabola through the scores either side. Also the share of drawn pixels with depth that agree
    at the best whole-pixel slide, and how many had depth."""
    rows, cols = np.nonzero(model_depth > 0)
    if rows.size == 0:
        return (0.0, 0.0), 0.0, 0
    z = model_depth[rows, cols]
    tol = _tolerance(z, measured_m.shape[1], policy)
    h, w = measured_m.shape

    def score(dx: int, dy: int) -> tuple[int, int]:
        r, c = rows + dy, cols + dx
        inside = (r >= 0) & (r < h) & (c >= 0) & (c < w)
        seen = np.zeros(rows.size)
        seen[inside] = measured_m[r[inside], c[inside]]
        valid = seen > 0
        agree = valid & (np.abs(seen - z) <= tol)
        return int(agree.sum()) - int((valid & ~agree).sum()), int(valid.sum())

    def rank(s: tuple[int, int]) -> tuple[int, int]:
        return score(*s)[0], -abs(s[0]) - abs(s[1])

    radius = policy.search_px if radius is None else radius
    step = 3 if radius > 3 else 1
    span = range(-radius, radius + 1, step)
    best = max(((dx, dy) for dx in span for dy in span), key=rank)
    if step > 1:
        best = max(((best[0] + dx, best[1] + dy) for dx in range(-2, 3) for dy in range(-2, 3)), key=rank)
    net, valid = score(*best)
    agreement = (net + valid) / (2 * valid) if valid else 0.0
    x_minus, x_plus = score(best[0] - 1, best[1])[0], score(best[0] + 1, best[1])[0]
    y_minus, y_plus = score(best[0], best[1] - 1)[0], score(best[0], best[1] + 1)[0]
    return (best[0] + _vertex(x_minus, net, x_plus), best[1] + _vertex(y_minus, net, y_plus)), agreement, valid


def _vertex(left: float, centre: float, right: float) -> float:
    """Offset in (-0.5, 0.5) of the peak of the parabola through three scores one pixel apart."""
    curvature = left - 2 * centre + right
    if curvature >= 0:
        return 0.0
    return float(np.clip(0.5 * (left - right) / curvature, -0.5, 0.5))


def slid(target_in_camera: np.ndarray, shift_px: tuple[float, float], intrinsics: CameraIntrinsics) -> np.ndarray:
    """The target turned about the camera so that its drawing moves by `shift_px` (dx, dy) near the image
    centre: what a calibration error of a degree or so does, undone."""
    yaw = np.arctan2(shift_px[0], intrinsics.fx)
    pitch = -np.arctan2(shift_px[1], intrinsics.fy)
    about_y = np.array([[np.cos(yaw), 0, np.sin(yaw)], [0, 1, 0], [-np.sin(yaw), 0, np.cos(yaw)]])
    about_x = np.array([[1, 0, 0], [0, np.cos(pitch), -np.sin(pitch)], [0, np.sin(pitch), np.cos(pitch)]])
    turn = np.eye(4)
    turn[:3, :3] = about_x @ about_y
    return turn @ target_in_camera


def shifted(image: np.ndarray, dx: int, dy: int, fill: float = 0) -> np.ndarray:
    """`image` moved by (dx, dy) pixels, `fill` where nothing moved in."""
    out = np.full_like(image, fill)
    h, w = image.shape[:2]
    src_r, dst_r = slice(max(0, -dy), min(h, h - dy)), slice(max(0, dy), min(h, h + dy))
    src_c, dst_c = slice(max(0, -dx), min(w, w - dx)), slice(max(0, dx), min(w, w + dx))
    out[dst_r, dst_c] = image[src_r, src_c]
    return out


def label_frame(
    mockup: Mockup,
    intrinsics: CameraIntrinsics,
    target_in_camera: np.ndarray,
    measured_m: np.ndarray,
    policy: LabelPolicy | None = None,
    correction_px: tuple[float, float] | None = None,
) -> FrameLabels:
    """Each part's box where the depth agrees (`measured_m`: (H, W) metres, 0 a hole), or the frame flagged.

    `correction_px`: the slide that undoes the calibration's error, found over the whole capture
    (`capture_correction`); None: this frame's own slide, searched over `policy.search_px`."""
    policy = policy or LabelPolicy()
    model_depth, which = expected_depth(mockup, intrinsics, target_in_camera)
    if not (which != NO_PART).any():
        return FrameLabels([], (0.0, 0.0), 0.0, "the mock-up is out of the picture at the mocap's pose")
    if correction_px is None:
        shift, agreement, valid = best_shift(model_depth, measured_m, policy)
        if max(abs(shift[0]), abs(shift[1])) >= policy.search_px:
            return FrameLabels([], shift, agreement, f"the drawing slid to the edge of its search {shift} px")
    else:
        shift = correction_px
    placed = slid(target_in_camera, shift, intrinsics)
    model_depth, which = expected_depth(mockup, intrinsics, placed)
    touched = _touched(mockup, intrinsics, placed, policy.edge_px)
    _, agreement, valid = best_shift(model_depth, measured_m, policy, radius=0)
    if valid == 0:
        return FrameLabels([], shift, 0.0, "no depth where the mock-up should be")
    if agreement < policy.min_agreement:
        return FrameLabels([], shift, agreement, f"mocap and depth disagree: {agreement:.0%} of the mock-up agrees")
    tol = _tolerance(model_depth, intrinsics.width, policy)
    valid_px = measured_m > 0
    nearer = valid_px & (measured_m < model_depth - tol)
    behind = valid_px & (measured_m > model_depth + tol)
    labels = []
    for k, part in enumerate(mockup.parts):
        drawn = (which == k) | touched[k]
        drawn_px = int(drawn.sum())
        keep = drawn & ~nearer & ~behind
        agreeing = int((keep & valid_px).sum())
        if not drawn_px or int(keep.sum()) < policy.min_visible_px or agreeing < policy.min_agreeing_px:
            continue
        if (drawn_px - int((drawn & nearer).sum())) / drawn_px < policy.min_visible_share:
            continue
        r, c = np.nonzero(keep)
        box = (int(c.min()), int(r.min()), int(c.max()) + 1, int(r.max()) + 1)
        labels.append(PartLabel(k, part.class_index, box, int(keep.sum()), agreeing))
    return FrameLabels(labels, shift, agreement, "")


def _touched(mockup: Mockup, intrinsics: CameraIntrinsics, placed: np.ndarray, edge_px: float) -> np.ndarray:
    """(parts, H, W): where each part is the nearest surface at any of four points `edge_px` from the pixel
    centre; a box round the pixels a part touches, as a labeller (or the renderer) draws it."""
    found = np.zeros((len(mockup.parts), intrinsics.height, intrinsics.width), bool)
    if edge_px <= 0:
        return found
    for du, dv in ((-edge_px, -edge_px), (edge_px, -edge_px), (-edge_px, edge_px), (edge_px, edge_px)):
        moved = msgspec.structs.replace(intrinsics, ppx=intrinsics.ppx - du, ppy=intrinsics.ppy - dv)
        _, which = expected_depth(mockup, moved, placed)
        for k in range(len(mockup.parts)):
            found[k] |= which == k
    return found


def capture_correction(frames: list[FrameLabels]) -> tuple[float, float] | None:
    """The median slide of the frames labelled on their own: one camera, one calibration, one error, found to
    a fraction of a pixel where each frame's own is a pixel or so off. None: no frame was labelled."""
    shifts = np.array([f.shift_px for f in frames if not f.flagged])
    if not len(shifts):
        return None
    return float(np.median(shifts[:, 0])), float(np.median(shifts[:, 1]))
