"""The pure core: transform, finite-difference velocity on mocap time, and the guards."""

from __future__ import annotations

import msgspec
import numpy as np

from schemas.frames import WORLD_TO_APF, WORLD_TO_MOTIVE
from schemas.tracker import RigidBodyState
from services.common.config import config_from_mapping
from services.tracker_bridge.config import TrackerConfig, core_settings, motive_to_apf
from services.tracker_bridge.core import TrackerCore
from services.tracker_bridge.natnet.bodies import RigidBody
from services.tracker_bridge.natnet.frame import FrameOfData
from services.tracker_bridge.natnet.model_def import ModelDefinitions, RigidBodyDescription


def _core(**overrides: object) -> TrackerCore:
    core = TrackerCore(core_settings(config_from_mapping(TrackerConfig, {"track": overrides})))
    core.set_model_definitions(ModelDefinitions(datasets=[RigidBodyDescription(name="d1", id=1)]))
    return core


def _frame(n: int, world_p: np.ndarray, valid: bool = True, body_id: int = 1) -> FrameOfData:
    p = WORLD_TO_MOTIVE @ world_p
    body = RigidBody(id=body_id, position=tuple(p), orientation=(0.0, 0.0, 0.0, 1.0), params=int(valid))  # type: ignore[arg-type]
    return FrameOfData(frame_number=n, rigid_bodies=[body])


def test_default_transform_maps_the_simulated_lab_into_apf_and_velocity_follows_mocap_time() -> None:
    core = _core(confirm_frames=3)
    v_world = np.array([0.5, -0.25, 0.1])
    state = None
    for n in range(40):
        t = n / 120.0
        state = core.process(_frame(n, np.array([1.0, 2.0, 0.5]) + v_world * t), t, n).chasers
    assert state is not None and len(state) == 1
    expected_p = WORLD_TO_APF @ (np.array([1.0, 2.0, 0.5]) + v_world * 39 / 120.0)
    np.testing.assert_allclose(state[0].position_m, expected_p, atol=1e-5)
    np.testing.assert_allclose(state[0].velocity_mps, WORLD_TO_APF @ v_world, atol=1e-3)
    assert state[0].tracking_valid and not state[0].stale and state[0].orientation_xyzw == (0.0, 0.0, 0.0, 1.0)


def test_ghost_jump_rejected_invalid_flag_honoured_stale_marked_and_far_reappearance_confirmed() -> None:
    core = _core(confirm_frames=4, t_stale_s=0.2)
    home = np.array([-2.0, 0.5, 0.0])
    for n in range(10):
        core.process(_frame(n, home), n / 100, n)
    ghost = core.process(_frame(10, np.array([0.25, 0.0, 0.0])), 0.10, 10).chasers[0]
    assert core.stats["jump_rejected"] == 1 and not ghost.tracking_valid
    np.testing.assert_allclose(ghost.position_m, WORLD_TO_APF @ home, atol=1e-6)
    invalid = core.process(_frame(11, home, valid=False), 0.11, 11).chasers[0]
    assert core.stats["invalid"] == 1 and not invalid.tracking_valid and not invalid.stale
    stale = core.process(FrameOfData(frame_number=40), 0.40, 40).chasers[0]
    assert stale.stale and stale.velocity_mps == (0.0, 0.0, 0.0)
    far = np.array([2.0, 2.0, 0.0])
    accepted = [core.process(_frame(41 + k, far), 0.41 + k / 100, 41 + k).chasers[0].tracking_valid for k in range(4)]
    assert accepted == [False, False, False, True]
    assert core.stats["reacquired"] == 1


def test_first_fix_needs_acquire_frames_not_the_longer_reappearance_confirmation() -> None:
    core = _core(confirm_frames=50, acquire_frames=2)
    home = np.array([-2.0, 0.5, 0.0])
    first = [bool(core.process(_frame(n, home), n / 100, n).chasers) for n in range(3)]
    assert first == [False, True, True]
    far = np.array([1.0, 0.0, 0.0])
    held = [core.process(_frame(10 + k, far), 0.1 + k / 100, 10 + k).chasers[0] for k in range(10)]
    assert not any(s.tracking_valid for s in held) and core.stats["reacquired"] == 0


def test_unknown_ids_are_reported_and_rotation_must_be_proper() -> None:
    core = _core()
    assert core.process(_frame(0, np.zeros(3), body_id=9), 0.0, 0).unknown_ids == {9}
    import pytest

    from services.common.config import ConfigError

    with pytest.raises(ConfigError, match="motive_to_apf_rotation"):
        motive_to_apf(TrackerConfig(motive_to_apf_rotation=[1.0, 0, 0, 0, 1, 0, 0, 0, -1]))


def test_a_frame_resent_at_the_same_mocap_instant_keeps_the_fix() -> None:
    core = _core()
    home = np.array([-2.0, 0.5, 0.0])
    for n in range(5):
        core.process(_frame(n, home), n / 100, n)
    again = core.process(_frame(5, home), 4 / 100, 5).chasers[0]
    assert again.tracking_valid and core.stats["duplicate"] == 1
    moved = core.process(_frame(6, home + np.array([0.5, 0.0, 0.0])), 4 / 100, 6).chasers[0]
    assert not moved.tracking_valid, "a different pose at the same instant is not the same fix"


def test_after_a_stream_pause_a_body_resumes_at_once_where_it_could_have_flown() -> None:
    core = _core(confirm_frames=600, t_stale_s=0.5, v_max_mps=1.5)
    home = np.array([-1.0, 0.5, 0.0])
    for n in range(10):
        core.process(_frame(n, home), n / 60, n)
    # No frames for 1 s (a stalled stream); the drone flew 0.6 m meanwhile.
    back = core.process(_frame(70, home + np.array([0.6, 0.0, 0.0])), 70 / 60, 70).chasers[0]
    assert back.tracking_valid and not back.stale and core.stats["resumed"] == 1
    # A ghost turned away while live still needs the long confirmation, even after a pause.
    core.process(_frame(71, np.array([0.25, 0.0, 0.0])), 71 / 60, 71)
    later = core.process(_frame(140, np.array([0.25, 0.0, 0.0])), 140 / 60, 140).chasers[0]
    assert not later.tracking_valid and core.stats["resumed"] == 1


def test_a_mocap_clock_that_restarts_is_a_new_clock_and_the_body_acquires_again() -> None:
    core = _core(acquire_frames=3, t_stale_s=0.5)
    home = np.array([-1.0, 0.5, 0.0])
    for n in range(50):
        core.process(_frame(n, home + np.array([0.005 * n, 0.0, 0.0])), 600.0 + n / 100, n)
    # Motive restarts: its clock begins at 0 again while the drone hovers.
    during = [core.process(_frame(1000 + k, home), k / 100, 1000 + k).chasers for k in range(3)]
    assert core.stats["clock_reset"] == 1 and core.stats["duplicate"] == 0
    assert [len(c) for c in during] == [0, 0, 1]
    fix = during[-1][0]
    assert fix.tracking_valid and not fix.stale and fix.velocity_mps == (0.0, 0.0, 0.0)
    np.testing.assert_allclose(fix.position_m, WORLD_TO_APF @ home, atol=1e-6)


def test_a_frame_a_little_out_of_order_is_a_duplicate_not_a_clock_reset() -> None:
    core = _core(t_stale_s=0.5)
    home = np.array([-1.0, 0.5, 0.0])
    for n in range(10):
        core.process(_frame(n, home), n / 100, n)
    late = core.process(_frame(10, home), 0.05, 10).chasers[0]
    assert core.stats["duplicate"] == 1 and core.stats["clock_reset"] == 0 and not late.tracking_valid


def test_a_position_beyond_any_lab_is_invalid_and_a_huge_marker_error_is_bounded_for_the_bus() -> None:
    core = _core(acquire_frames=3)
    far = [core.process(_frame(n, np.array([1e20, 0.0, 0.0])), n / 100, n).chasers for n in range(5)]
    assert not any(far) and core.stats["invalid"] == 5
    position = tuple(float(v) for v in WORLD_TO_MOTIVE @ np.array([-1.0, 0.5, 0.0]))
    body = RigidBody(id=1, position=position, orientation=(0.0, 0.0, 0.0, 1.0), params=1, mean_error_m=1e20)  # type: ignore[arg-type]
    states = [core.process(FrameOfData(frame_number=n, rigid_bodies=[body]), n / 100, n).chasers for n in range(5, 9)]
    state = states[-1][0]
    assert state.tracking_valid and state.mean_marker_error_m <= 1e15
    msgspec.msgpack.decode(msgspec.msgpack.encode(state), type=RigidBodyState)  # within the bus's limits
