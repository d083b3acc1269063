"""D435i-like depth error model: true depth in metres -> uint16 depth units as the camera delivers them.

What a D435i does (Intel's depth tuning guide): RMS error grows with the square of the range,
sigma(z) = z^2 * subpixel / (focal_px * baseline_m) (about 0.0036 z^2 at 848x480, so ~3 cm at 3 m);
no depth below the minimum range (~0.3 m at 848x480); holes (0) along depth edges and on dark or
specular surfaces; the noise is spatially correlated (stereo matching works on patches).

Faults (the paper's RealSense failure in test 5) are plain attributes on `DepthFaults`:
`depth_error_scale` multiplies sigma, `depth_bias_m` shifts every valid depth, `hole_rate` adds
random dropouts everywhere.

The lab world's depth (`lab_depth_config`): the error at the render's own resolution (the depth stream's
focal length scales with its width, and sigma with 1 / focal, so a 424 x 240 frame has twice the
848 x 480 error), and the surfaces' holes (foil, solar cells, dark paint) in patches of correlated pixels
(`hole_patch_px`), as stereo matching fails over a whole specular or textureless area, not pixel by pixel.
The default `DepthModelConfig()` keeps the 848 x 480 error and independent holes (the ideal world).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

D435I_SUBPIXEL = 0.08
"""The D435i's stereo matching error in pixels of disparity (Intel's depth tuning guide)."""
D435I_BASELINE_M = 0.050
"""The D435i's stereo baseline."""
D435I_DEPTH_WIDTH_PX = 848
D435I_DEPTH_FOCAL_PX = 447.0
"""The depth stream's focal length at D435I_DEPTH_WIDTH_PX wide (87 deg horizontal field of view)."""
D435I_SIGMA_PER_M2 = D435I_SUBPIXEL / (D435I_DEPTH_FOCAL_PX * D435I_BASELINE_M)
"""subpixel 0.08 / (depth focal 447 px at 848x480 * 50 mm baseline), metres of RMS per metre^2."""
LAB_HOLE_PATCH_PX = 3.0
"""Size (Gaussian sigma, pixels at 424 x 240: about 4 cm at 3 m) of the lab's correlated hole patches:
judgment, a foil crinkle or a lamp's reflection blinds one imager over a few cm of the surface."""


def depth_sigma_per_m2(width_px: int) -> float:
    """The D435i's RMS depth error per metre^2 of range for a depth frame `width_px` wide: its focal length
    scales with the width (same field of view), the error with 1 / focal."""
    focal_px = D435I_DEPTH_FOCAL_PX * width_px / D435I_DEPTH_WIDTH_PX
    return D435I_SUBPIXEL / (focal_px * D435I_BASELINE_M)


@dataclass
class DepthFaults:
    """Injectable depth faults; the campaign sets them per test (e.g. `faults.depth_error_scale = 5.0`)."""

    depth_error_scale: float = 1.0
    depth_bias_m: float = 0.0
    hole_rate: float = 0.0
    """Extra random dropout probability on every pixel (0..1)."""


@dataclass(frozen=True)
class DepthModelConfig:
    sigma_per_m2: float = D435I_SIGMA_PER_M2
    min_range_m: float = 0.3
    max_range_m: float = 10.0
    depth_scale_m: float = 0.001
    edge_hole_prob: float = 0.6
    edge_width_px: int = 2
    hole_patch_px: float = 0.0
    """Surface holes come in patches correlated over this many pixels (Gaussian sigma); 0: each pixel alone."""


def lab_depth_config(width_px: int) -> DepthModelConfig:
    """The lab world's depth: the error at the frame's own width, holes in patches (module docstring)."""
    return DepthModelConfig(sigma_per_m2=depth_sigma_per_m2(width_px), hole_patch_px=LAB_HOLE_PATCH_PX)


class DepthModel:
    """Applies the error model; noise comes from pre-drawn banks sliced at random offsets (fast)."""

    def __init__(self, width: int, height: int, seed: int = 0, config: DepthModelConfig | None = None) -> None:
        self.config = config or DepthModelConfig()
        self.faults = DepthFaults()
        self._rng = np.random.default_rng(seed)
        self._width, self._height = width, height
        bank_shape = (2 * height, 2 * width)
        white = self._rng.standard_normal(bank_shape).astype(np.float32)
        # Correlated over a few pixels, renormalised to unit standard deviation.
        correlated = cv2.GaussianBlur(white, (0, 0), 1.5)
        self._noise_bank = correlated / correlated.std()
        self._uniform_bank = self._rng.random(bank_shape, dtype=np.float32)
        self._patch_bank = self._patches(bank_shape) if self.config.hole_patch_px > 0 else None
        self._edge_kernel = np.ones((2 * self.config.edge_width_px + 1,) * 2, np.uint8)

    def _patches(self, shape: tuple[int, int]) -> np.ndarray:
        """A uniform (0, 1) field correlated over `hole_patch_px`: blurred noise, mapped through its ranks so
        every pixel keeps a uniform marginal (a hole probability p still holes a share p of a surface)."""
        blurred = cv2.GaussianBlur(
            self._rng.standard_normal(shape).astype(np.float32), (0, 0), self.config.hole_patch_px
        )
        ranks = np.empty(blurred.size, np.float32)
        ranks[np.argsort(blurred, axis=None)] = (np.arange(blurred.size, dtype=np.float32) + 0.5) / blurred.size
        return ranks.reshape(shape)

    def _slice(self, bank: np.ndarray) -> np.ndarray:
        oy = int(self._rng.integers(0, self._height))
        ox = int(self._rng.integers(0, self._width))
        return bank[oy : oy + self._height, ox : ox + self._width]

    def apply(self, depth_m: np.ndarray, ids: np.ndarray, hole_prob: np.ndarray) -> np.ndarray:
        """(H, W) float32 true depth (0 = no surface) -> (H, W) uint16 in depth_scale_m units, 0 = hole."""
        cfg, faults = self.config, self.faults
        if depth_m.shape != (self._height, self._width):
            raise ValueError(
                f"Expected depth of shape {(self._height, self._width)}, got {depth_m.shape} - at `depth_m`"
            )
        sigma = np.float32(cfg.sigma_per_m2 * faults.depth_error_scale)
        noisy = depth_m + (sigma * depth_m * depth_m) * self._slice(self._noise_bank)
        if faults.depth_bias_m:
            noisy += np.float32(faults.depth_bias_m)
        uniform = self._slice(self._uniform_bank)
        if self._patch_bank is None:
            holes = uniform < hole_prob + np.float32(faults.hole_rate)
        else:
            holes = self._slice(self._patch_bank) < hole_prob
            holes |= uniform < np.float32(faults.hole_rate)
        holes |= self._edges(ids, depth_m) & (self._slice(self._uniform_bank) < cfg.edge_hole_prob)
        holes |= (depth_m <= 0) | (noisy < cfg.min_range_m) | (noisy > cfg.max_range_m)
        units = noisy * np.float32(1.0 / cfg.depth_scale_m) + np.float32(0.5)
        np.clip(units, 0, 65535, out=units)
        out = units.astype(np.uint16)
        out[holes] = 0
        return out

    def _edges(self, ids: np.ndarray, depth_m: np.ndarray) -> np.ndarray:
        """Pixels within edge_width_px of an instance boundary or a depth jump > 5 cm."""
        edge = np.zeros(ids.shape, np.uint8)
        edge[:, 1:] |= ids[:, 1:] != ids[:, :-1]
        edge[1:, :] |= ids[1:, :] != ids[:-1, :]
        edge[:, 1:] |= np.abs(np.diff(depth_m, axis=1)) > 0.05
        edge[1:, :] |= np.abs(np.diff(depth_m, axis=0)) > 0.05
        edge = cv2.dilate(edge, self._edge_kernel)
        return edge.astype(bool)
