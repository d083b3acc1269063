"""The `lab` world's Motive (sim.natnet.realism): noise at the set sigma, dropouts behind the target, an
intermittent foil ghost at the set rate. Pure FrameBuilder calls on simulated frames, seeded."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from schemas.frames import WORLD_TO_MOTIVE
from sim.natnet.frames import TARGET_NAME, BodySnapshot, FrameBuilder, NatNetFaults, target_part_boxes
from sim.natnet.realism import GhostState, MocapRealism, lab_mocap_realism, visible_cameras
from sim.world import Target, World

RATE_HZ = 120.0
OPEN = np.array([-1.5, 1.5, 0.5])
"""In the open: every camera of the lab ring sees it."""
UNDER_PANEL = np.array([0.0, 0.5, -0.1])
"""10 cm under the +y solar panel at zero yaw: most cameras look down through the panel."""


def _drone(position: np.ndarray, name: str = "d1") -> BodySnapshot:
    return BodySnapshot(name, np.asarray(position, float), (0.0, 0.0, 0.0, 1.0))


def _frames(builder: FrameBuilder, bodies: list[BodySnapshot], n: int, target: Target | None = None):
    world = World(target=target or Target())
    boxes, foil = target_part_boxes(world), world.target.foil_point_world()
    return [builder.rigid_bodies(bodies, foil, boxes) for _ in range(n)]


def _world_position(body) -> np.ndarray:
    return WORLD_TO_MOTIVE.T @ np.array(body.position)


def test_noise_has_the_set_sigma_and_ideal_has_none() -> None:
    realism = MocapRealism(position_sigma_m=0.003, orientation_sigma_deg=0.6)
    frames = _frames(FrameBuilder(NatNetFaults(), seed=4, realism=realism), [_drone(OPEN)], 3000)
    errors = np.array([_world_position(f[0]) for f in frames]) - OPEN
    np.testing.assert_allclose(errors.std(axis=0), 0.003, rtol=0.06)
    assert np.all(np.abs(errors.mean(axis=0)) < 0.0003)
    angles = np.array([2.0 * np.degrees(np.arccos(min(abs(f[0].orientation[3]), 1.0))) for f in frames])
    # The angle of a 3-axis Gaussian rotation is Maxwell distributed: mean 2 sqrt(2/pi) sigma.
    assert np.mean(angles) == pytest.approx(2.0 * np.sqrt(2.0 / np.pi) * 0.6, rel=0.06)
    ideal = _frames(FrameBuilder(NatNetFaults(), seed=4), [_drone(OPEN)], 50)
    assert all(np.allclose(_world_position(f[0]), OPEN, atol=1e-6) for f in ideal)


def test_a_drone_under_the_panel_is_dropped_and_the_same_drone_in_the_open_is_not() -> None:
    realism = lab_mocap_realism(0)
    bodies = [_drone(UNDER_PANEL, "d1"), _drone(OPEN, "d2")]
    frame = _frames(FrameBuilder(NatNetFaults(), realism=realism), bodies, 1)[0]
    hidden, seen = frame
    assert not hidden.tracking_valid and hidden.position == (0.0, 0.0, 0.0)
    assert seen.tracking_valid
    ideal = _frames(FrameBuilder(NatNetFaults()), bodies, 1)[0]
    assert all(b.tracking_valid for b in ideal)
    # The shadow turns with the target (parts_world): yawed 90 deg the panel lies along x instead.
    turned = _frames(FrameBuilder(NatNetFaults(), realism=realism), bodies, 1, Target(yaw_rad=np.pi / 2))[0]
    assert turned[0].tracking_valid
    moved = [_drone(np.array([0.5, 0.0, -0.1]), "d1")]
    turned_moved = _frames(FrameBuilder(NatNetFaults(), realism=realism), moved, 1, Target(yaw_rad=np.pi / 2))[0]
    assert not turned_moved[0].tracking_valid


def test_visible_cameras_counts_lines_of_sight_and_field_of_view() -> None:
    cameras = lab_mocap_realism(0).cameras
    boxes = target_part_boxes(World())
    counts = visible_cameras(cameras, np.array([OPEN, UNDER_PANEL, [0.0, 0.0, 0.0], [0.0, 0.0, 9.0]]), boxes).sum(0)
    assert counts[0] == len(cameras)  # in the open
    assert counts[1] < 3  # behind the panel from most cameras
    assert counts[2] == 0  # inside the body
    assert counts[3] == 0  # above every camera's field of view
    assert visible_cameras(cameras, np.array([[0.0, 0.0, 0.0]]), []).sum() == len(cameras)


@pytest.mark.slow  # thousands of frames at 120 Hz: the suite, not the fast loop
def test_noise_grows_as_cameras_are_lost() -> None:
    realism = dataclasses.replace(lab_mocap_realism(0), ghost_rate_occluded_hz=0.0, ghost_rate_near_foil_hz=0.0)
    near_face = np.array([0.3, 0.0, -0.1])  # at the +x port: the target hides it from half the ring
    builder = FrameBuilder(NatNetFaults(), seed=2, realism=realism)
    frames = _frames(builder, [_drone(near_face), _drone(OPEN, "d2")], 2500)
    seen = builder.last_visible["d1"]
    assert realism.min_cameras <= seen < len(realism.cameras)
    near_sd = np.std([_world_position(f[0]) - near_face for f in frames], axis=0)
    open_sd = np.std([_world_position(f[1]) - OPEN for f in frames], axis=0)
    np.testing.assert_allclose(open_sd, 0.003, rtol=0.08)
    np.testing.assert_allclose(near_sd, 0.003 * np.sqrt(len(realism.cameras) / seen), rtol=0.08)


def _ghost_run(realism: MocapRealism, position: np.ndarray, seconds: float, seed: int = 0):
    builder = FrameBuilder(NatNetFaults(), seed=seed, realism=realism, rate_hz=RATE_HZ)
    world = World()
    foil = world.target.foil_point_world()
    frames = _frames(builder, [_drone(position)], round(seconds * RATE_HZ))
    at_foil = np.array([f[0].tracking_valid and np.allclose(_world_position(f[0]), foil, atol=0.05) for f in frames])
    return builder, at_foil, frames


def test_ghost_episodes_of_an_occluded_drone_come_at_the_set_rate_and_end() -> None:
    realism = MocapRealism(ghost_rate_occluded_hz=0.5, ghost_mean_duration_s=0.25, ghost_flicker_on=0.6)
    state = GhostState(np.random.default_rng(3))
    seconds, dt = 3000.0, 1.0 / RATE_HZ
    at_foil = np.array([state.step(realism, k, dt, False, False) for k in range(round(seconds * RATE_HZ))])
    # Episodes start only between episodes: a renewal process with mean cycle 1/rate + duration.
    expected = seconds / (1.0 / 0.5 + 0.25)
    assert abs(state.episodes - expected) < 4.0 * np.sqrt(expected)
    assert at_foil.mean() == pytest.approx(0.25 * 0.6 / (2.0 + 0.25), rel=0.1)
    # Each episode ends: no ghost run outlasts a few mean durations, and within one it flickers.
    runs = np.diff(np.flatnonzero(np.diff(np.r_[0, at_foil.astype(int), 0])))[::2]
    assert runs.max() < 8 * 0.25 * RATE_HZ and np.mean(runs) < 0.25 * RATE_HZ
    # A drone solved and far from the foil, with no recent loss, never ghosts at these rates.
    calm = GhostState(np.random.default_rng(3))
    assert not any(calm.step(realism, k, dt, True, False) for k in range(10_000))


@pytest.mark.slow  # thousands of frames at 120 Hz: the suite, not the fast loop
def test_an_occluded_drone_flickers_between_unsolved_and_the_foil_seeded() -> None:
    realism = lab_mocap_realism(0)
    builder, at_foil, frames = _ghost_run(realism, UNDER_PANEL, 40.0)
    state = builder.ghosts["d1"]
    assert state.episodes >= 5 and at_foil.sum() == state.ghost_frames > 0
    # Outside its ghost frames the hidden drone is reported unsolved.
    assert not any(f[0].tracking_valid for f, ghost in zip(frames, at_foil, strict=True) if not ghost)
    # Seeded: a run of the first 20 s, frame for frame the same draws, begins the same episodes.
    first_20_s = [frame for frame in state.history if frame < round(20.0 * RATE_HZ)]
    again, _, _ = _ghost_run(realism, UNDER_PANEL, 20.0)
    other, _, _ = _ghost_run(realism, UNDER_PANEL, 20.0, seed=9)
    assert first_20_s and again.ghosts["d1"].history == first_20_s != other.ghosts["d1"].history


@pytest.mark.slow  # thousands of frames at 120 Hz: the suite, not the fast loop
def test_no_ghost_in_the_open_far_from_the_foil_nor_in_the_ideal_world() -> None:
    realism = lab_mocap_realism(0)
    _, at_foil, frames = _ghost_run(realism, OPEN, 60.0)
    assert not at_foil.any() and all(f[0].tracking_valid for f in frames)
    _, ideal, _ = _ghost_run(None, UNDER_PANEL, 30.0)  # type: ignore[arg-type]
    assert not ideal.any()


@pytest.mark.slow  # thousands of frames at 120 Hz: the suite, not the fast loop
def test_a_drone_near_the_foil_ghosts_even_when_solved() -> None:
    realism = MocapRealism(ghost_rate_near_foil_hz=0.2, ghost_near_foil_m=0.5)
    _, at_foil, frames = _ghost_run(realism, np.array([0.6, 0.0, 0.0]), 100.0)
    assert at_foil.any() and all(f[0].tracking_valid for f in frames)


def test_the_target_body_is_not_touched_by_the_drone_realism() -> None:
    realism = lab_mocap_realism(0)
    target = BodySnapshot(TARGET_NAME, np.zeros(3), (0.0, 0.0, 0.0, 1.0))
    frame = _frames(FrameBuilder(NatNetFaults(), realism=realism), [_drone(OPEN), target], 1)[0]
    assert frame[1].tracking_valid and frame[1].position == (0.0, 0.0, 0.0)
