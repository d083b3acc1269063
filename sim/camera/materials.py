"""Procedural surface materials: foil, solar cells, painted metal; each a tiled texture plus depth behaviour.

Textures are float32 BGR in [0, 1], tiled over a face in metres (`texel_m` per texture pixel), so a
crinkle or a solar cell keeps its physical size at every distance. `hole_prob` is the chance that the
D435i-like depth model drops a pixel on this surface (dark or specular surfaces defeat stereo matching).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True, eq=False)
class Material:
    name: str
    texture: np.ndarray
    """(h, w, 3) float32 BGR albedo in [0, 1], tiled."""
    texel_m: float
    specular: float
    """Blinn-Phong specular weight (0 = matte)."""
    shininess: float
    hole_prob: float
    """Per-pixel depth dropout probability on this surface."""


def _smooth_noise(rng: np.random.Generator, size: int, sigma: float) -> np.ndarray:
    noise = rng.standard_normal((size, size)).astype(np.float32)
    # Blurring a wrap-padded copy keeps the texture tileable.
    pad = int(3 * sigma) + 1
    noise = cv2.GaussianBlur(np.pad(noise, pad, mode="wrap"), (0, 0), sigma)[pad:-pad, pad:-pad]
    noise -= noise.mean()
    return noise / (noise.std() + 1e-6)


def foil(rng: np.random.Generator, base_bgr: tuple[float, float, float], crinkle_m: float = 0.01) -> Material:
    """Multi-layer insulation: a crinkled metallic foil with facet highlights."""
    size = 128
    facets = _smooth_noise(rng, size, 1.2)
    folds = _smooth_noise(rng, size, 6.0)
    shade = 0.75 + 0.18 * folds + 0.12 * facets
    tex = np.clip(np.asarray(base_bgr, np.float32)[None, None, :] * shade[..., None], 0.0, 1.0)
    return Material("foil", tex.astype(np.float32), crinkle_m / 4.0, specular=0.6, shininess=20.0, hole_prob=0.12)


def solar_cells(
    rng: np.random.Generator,
    cell_bgr: tuple[float, float, float],
    grid_bgr: tuple[float, float, float] = (0.75, 0.75, 0.75),
    cell_m: float = 0.1,
) -> Material:
    """One solar cell per tile, with a bright grid line on two edges (so the tiling draws the grid)."""
    size = 64
    tex = np.empty((size, size, 3), np.float32)
    tex[:] = np.asarray(cell_bgr, np.float32)
    grain = 0.04 * _smooth_noise(rng, size, 1.0)
    tex *= (1.0 + grain)[..., None]
    line = max(2, size // 20)
    tex[:line, :, :] = grid_bgr
    tex[:, :line, :] = grid_bgr
    # Thin busbars across each cell.
    for frac in (0.33, 0.66):
        row = int(frac * size)
        tex[row : row + 1, :, :] = np.asarray(grid_bgr, np.float32) * 0.8
    return Material("solar_cells", np.clip(tex, 0, 1), cell_m / size, specular=0.5, shininess=40.0, hole_prob=0.2)


DARK_PAINT_LUMINANCE = 0.25
"""Paint darker than this (mean albedo) loses a third of its depth pixels."""


def painted(
    rng: np.random.Generator, base_bgr: tuple[float, float, float], roughness: float = 0.05, specular: float = 0.15
) -> Material:
    """Painted or anodised metal: nearly uniform with slight mottling. Dark paint loses depth."""
    size = 64
    mottle = 1.0 + roughness * _smooth_noise(rng, size, 3.0)
    tex = np.clip(np.asarray(base_bgr, np.float32)[None, None, :] * mottle[..., None], 0, 1)
    luminance = float(np.mean(base_bgr))
    # The D435i's IR pattern returns weakly from dark paint: the lab's dark grey thruster (0.19) and
    # the drones (0.21) lose depth as black would, white paint hardly any.
    hole_prob = 0.35 if luminance < DARK_PAINT_LUMINANCE else 0.02
    return Material("painted", tex.astype(np.float32), 0.005, specular=specular, shininess=10.0, hole_prob=hole_prob)


def lab_floor(rng: np.random.Generator) -> Material:
    """A grey concrete-like floor with faint tiles."""
    size = 128
    tex = np.full((size, size, 3), 0.42, np.float32)
    tex *= (1.0 + 0.08 * _smooth_noise(rng, size, 2.0))[..., None]
    tex[:2, :, :] *= 0.7
    tex[:, :2, :] *= 0.7
    return Material("floor", np.clip(tex, 0, 1), 0.5 / size, specular=0.05, shininess=5.0, hole_prob=0.01)


def second_mockup_materials(seed: int = 0) -> dict[str, Material]:
    """The second mock-up's (sim.world.SECOND_MOCKUP): silver foil, near-black cells half the size on a dark grid,
    a red mast, a white nozzle; the same floor and drones as the lab's."""
    rng = np.random.default_rng([seed, 2])
    lab = lab_materials(seed)
    return {
        **lab,
        "body": foil(rng, (0.78, 0.78, 0.8), crinkle_m=0.02),
        "solar_panel": solar_cells(rng, (0.12, 0.1, 0.1), grid_bgr=(0.35, 0.35, 0.38), cell_m=0.05),
        "antenna": painted(rng, (0.15, 0.15, 0.75)),
        "thruster": painted(rng, (0.85, 0.85, 0.85), specular=0.3),
    }


def lab_materials(seed: int = 0) -> dict[str, Material]:
    """The lab mock-up's materials by part class: gold foil body, blue cells, white antenna, dark thruster."""
    rng = np.random.default_rng(seed)
    return {
        "body": foil(rng, (0.25, 0.62, 0.85)),
        "solar_panel": solar_cells(rng, (0.42, 0.16, 0.08)),
        "antenna": painted(rng, (0.85, 0.85, 0.82)),
        "thruster": painted(rng, (0.18, 0.18, 0.2), specular=0.4),
        "drone": painted(rng, (0.2, 0.2, 0.22)),
        "floor": lab_floor(rng),
    }
