"""The panel guard: keep-out points from a detection, and its verdicts on planned moves."""

from __future__ import annotations

import itertools

import msgspec
import numpy as np
import pytest

from schemas.frames import WORLD_TO_APF
from schemas.tello import go_refusal
from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import Detection, TargetObservation, TargetPoint
from services.apf.guard import HOLD, NONE, RETREAT, SLIDE, GuardSettings, guard_commands, keepout_points
from services.apf.guidance import CycleOutput, Guidance
from services.apf.model import build_target_model
from services.apf.settings import GuidanceSettings
from sim.world import MockupGeometry
from tests.apf.scene import chaser_states, mockup_observation, status

SETTINGS = GuardSettings(clearance_m=0.25)


def panel_box_apf(side: int) -> tuple[np.ndarray, np.ndarray]:
    panel = [p for p in MockupGeometry().parts() if p.part == "solar_panel"][0 if side > 0 else 1]
    return WORLD_TO_APF @ np.array(panel.center_m), np.array(panel.half_extents_m)


def test_keepout_points_cover_the_whole_seen_face_of_each_panel() -> None:
    points = keepout_points([mockup_observation()], ("solar_panel",), inset=0.15)
    assert len(points) == 2 * 25
    for side in (1, -1):
        center, half = panel_box_apf(side)
        mine = points[np.abs(points[:, 1] - center[1]) <= half[1] + 1e-9]
        # The grid reaches the panel's true edges, not only the inset corners vision measures.
        assert np.isclose(mine[:, 1].max() - mine[:, 1].min(), 2 * half[1])
        assert np.isclose(mine[:, 2].max() - mine[:, 2].min(), 2 * half[2])
        assert np.allclose(mine[:, 0], center[0] + half[0])


def test_model_keepout_is_mirrored_but_never_inflated() -> None:
    model = build_target_model([mockup_observation()])
    seen = keepout_points([mockup_observation()], ("solar_panel", "antenna", "thruster"), inset=0.15)
    assert len(model.keepout) == 2 * len(seen)
    assert np.abs(model.keepout[:, 1]).max() <= 0.85 + 1e-9  # the panel tips, where inflation would give ~1.3 m


def test_verdicts() -> None:
    keepout = keepout_points([mockup_observation()], ("solar_panel",), inset=0.15)
    center, _half = panel_box_apf(1)
    positions = np.array(
        [
            [2.0, 0.0, 0.0],  # far away: untouched
            [center[0] + 0.6, center[1], center[2]],  # a planned move that would end at the panel: slides
            [center[0] + 0.2, center[1], center[2]],  # already too close: retreats
        ]
    )
    planned = np.array([[-0.2, 0.0, 0.0], [-0.4, 0.0, 0.0], [0.0, 0.0, 0.0]])
    verdict, instead = guard_commands(positions, planned, keepout, SETTINGS)
    assert verdict.tolist() == [NONE, SLIDE, RETREAT]
    end = positions[1] + instead[1]
    assert np.linalg.norm(keepout - end, axis=1).min() >= SETTINGS.clearance_m
    assert instead[2][0] > 0  # straight away from the panel face (APF +x here)
    off, _ = guard_commands(positions, planned, keepout, GuardSettings(enabled=False))
    assert (off == NONE).all()


def test_every_guard_move_is_one_the_tello_accepts() -> None:
    keepout = keepout_points([mockup_observation()], ("solar_panel",), inset=0.15)
    rng = np.random.default_rng(1)
    positions = rng.uniform(-1.2, 1.2, (400, 3))
    planned = rng.choice([-0.2, 0.0, 0.2], (400, 3))
    verdict, instead = guard_commands(positions, planned, keepout, SETTINGS)
    assert set(verdict.tolist()) >= {NONE, SLIDE, RETREAT}
    for k in np.flatnonzero((verdict == SLIDE) | (verdict == RETREAT)):
        x, y, z = (round(v) for v in instead[k] * np.array([100, -100, -100]))
        assert go_refusal(x, y, z, 100) is None
    assert HOLD not in verdict[np.linalg.norm(positions, axis=1) > 1.5]


def frozen_next_to_a_panel(settings: GuidanceSettings) -> tuple[Guidance, CycleOutput]:
    """One cycle with d1 at a port (everyone else frozen) and d2 0.15 m off a panel's edge."""
    guidance = Guidance(settings, itertools.count(1))
    center, half = panel_box_apf(1)
    near = center + np.array([half[0] + 0.15, 0.0, 0.0])
    positions = {"d1": np.array([-0.45, 0.0, 0.0]), "d2": near}
    guidance.start("m", list(positions), 0.0)
    now = 1.0
    for cid in positions:
        guidance.on_status(status(cid, flying=True, last_command_id=guidance.last_issued_id), now)
    guidance.on_chasers(chaser_states(positions), now)
    guidance.on_observation(mockup_observation(), now)
    return guidance, guidance.cycle(now)


def test_a_frozen_chaser_next_to_a_panel_is_moved_away() -> None:
    guidance, out = frozen_next_to_a_panel(GuidanceSettings())
    moves = {c.drone_id: c.action for c in out.commands}
    assert guidance.frozen_by == "d1"
    assert "d2" in moves and moves["d2"].x_cm > 0, f"d2 was left next to the panel: {out.commands}"


def test_a_retreat_from_one_keep_out_does_not_step_towards_another() -> None:
    """Inside an antenna's clearance with a panel straight behind: the step back must not close on the panel."""
    antenna = np.array([[0.0, 0.0, 0.0]])
    s = np.linspace(-0.1, 0.1, 5)
    panel = np.array([(0.7, y, z) for y in s for z in s])
    keepout = np.vstack([antenna, panel])
    settings = GuardSettings(clearance_m=0.35)
    position = np.array([[0.2, 0.0, 0.0]])
    verdict, instead = guard_commands(position, np.zeros((1, 3)), keepout, settings)
    assert verdict.tolist() == [RETREAT]
    end = position[0] + instead[0]
    straight_back = position[0] + np.array([0.2, 0.0, 0.0])

    def margin(point: np.ndarray) -> float:
        return float(np.linalg.norm(keepout - point, axis=1).min() - settings.clearance_m)

    assert np.linalg.norm(end - antenna[0]) > np.linalg.norm(position[0] - antenna[0])  # still away
    assert margin(end) > margin(straight_back)
    assert np.linalg.norm(panel - end, axis=1).min() > np.linalg.norm(panel - straight_back, axis=1).min()


def _seen_with_phantom(phantom_apf: np.ndarray, latency_s: float) -> TargetObservation:
    """The mock-up, plus the chaser itself detected as a thruster (a dark drone looks like one)."""
    plain = mockup_observation()
    offsets = np.eye(3)[[0, 0, 1, 2, 0]] * 0.02
    points = [TargetPoint(*(float(v) for v in phantom_apf + offset), True) for offset in offsets]
    phantom = Detection(part="thruster", confidence=0.8, box_px=(0.0, 0.0, 4.0, 4.0), points=points)
    return msgspec.structs.replace(plain, detections=[*plain.detections, phantom], latency_ns=int(latency_s * 1e9))


def _moving(chaser_id: str, position: np.ndarray, velocity: np.ndarray) -> ChaserStates:
    body = RigidBodyState(
        id=chaser_id,
        position_m=tuple(float(v) for v in position),
        velocity_mps=tuple(float(v) for v in velocity),
        orientation_xyzw=(0.0, 0.0, 0.0, 1.0),
        tracking_valid=True,
        mocap_stamp_ns=0,
    )
    return ChaserStates(header=chaser_states({}).header, chasers=[body])


@pytest.mark.parametrize(
    ("velocity", "latency_s"),
    [((0.0, 0.0, 0.0), 0.05), ((0.5, 0.0, 0.0), 0.5)],
    ids=["hovering", "moving-since-capture"],
)
def test_a_chaser_seen_by_the_camera_is_not_kept_out_of_its_own_position(
    velocity: tuple[float, float, float], latency_s: float
) -> None:
    # Campaign test 12: the detector labelled d2 itself "thruster", and the guard stepped d2 back from
    # its own image, diagonally into the body's lower edge (a graze 8 cm from the body).
    guidance = Guidance(GuidanceSettings(), itertools.count(1))
    position, v = np.array([-0.6, -0.9, 0.0]), np.array(velocity)
    guidance.start("m", ["d1"], 0.0)
    now = 1.0
    guidance.on_status(status("d1", flying=True, last_command_id=guidance.last_issued_id), now)
    guidance.on_observation(_seen_with_phantom(position - v * latency_s, latency_s), now)
    guidance.on_chasers(_moving("d1", position, v), now)
    out = guidance.cycle(now)
    assert guidance.guard_interventions[RETREAT] == 0, "retreated from its own image"
    assert guidance.chaser_points == 5
    assert [type(c.action).__name__ for c in out.commands] == ["Go"]
    assert np.linalg.norm(out.model.keepout - position, axis=1).min() > 0.35
    guidance.cycle(now + 0.25)  # the same frame, still the newest: filtered again, counted once
    assert guidance.chaser_points == 5
