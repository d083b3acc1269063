"""The tumbling target reaches every consumer of its pose: the renders, the mocap, the contact checks, the
Monte Carlo's camera and the perception model. Each test fails if only the yaw were applied."""

from __future__ import annotations

import dataclasses
import math
import threading

import numpy as np

from schemas.frames import WORLD_TO_APF, WORLD_TO_MOTIVE, quaternion_xyzw
from services.common.clock import ManualClock
from sim.camera.frontend import SyntheticCamera
from sim.camera.geometry import D435I_COLOR_848X480, recommended_pose, scaled_intrinsics
from sim.campaign.labsetup import LabWorld, build_world
from sim.campaign.montecarlo import observe
from sim.campaign.scenarios import scenario_for
from sim.campaign.truth import TruthRecorder
from sim.drone import TelloDrone
from sim.natnet.frames import TARGET_ID, FrameBuilder, NatNetFaults, snapshot
from sim.natnet.realism import lab_mocap_realism
from sim.perception.model import PerceptionModel, scene_of
from sim.world import Target, World, rotation_zyx

SMALL = scaled_intrinsics(D435I_COLOR_848X480, 212, 120)


def _pitched_world(seconds: float = 10.0) -> World:
    """Tumble test 3 (pitch alone at 2 deg/s), `seconds` in: pitched 20 deg, no yaw, no roll."""
    world = build_world(scenario_for(3, suite="tumble"), LabWorld(kind="ideal"))
    world.target.step(seconds)
    return world


class _Publisher:
    def header(self, frame_id: str = "") -> object:
        from schemas.common import Header

        return Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, frame_id=frame_id, source="test/0")


def _depth(world: World) -> bytes:
    camera = SyntheticCamera(world, threading.RLock(), ManualClock(), _Publisher(), "cam0", recommended_pose(), SMALL)
    return camera.capture().depth_u16


def test_the_scenarios_pitch_reaches_the_world() -> None:
    world = _pitched_world()
    assert math.isclose(math.degrees(world.target.pitch_rad), 20.0)
    assert world.target.yaw_rad == 0.0 and world.target.roll_rad == 0.0


def test_the_camera_renders_the_pitched_target() -> None:
    world = _pitched_world()
    exact = dataclasses.replace(world, target=Target(pitch_rad=math.radians(20.0)), drones=dict(world.drones))
    level = dataclasses.replace(world, target=Target(), drones=dict(world.drones))
    tumbled = _depth(world)
    assert tumbled == _depth(exact)
    changed = np.frombuffer(tumbled, "<u2") != np.frombuffer(_depth(level), "<u2")
    assert changed.mean() > 0.01  # the body's faces and panels moved in the image


def _to_world_quaternion(q_motive: tuple[float, float, float, float]) -> np.ndarray:
    vector = WORLD_TO_MOTIVE.T @ np.asarray(q_motive[:3], float)
    return np.array([*vector, q_motive[3]])


def test_the_mocap_streams_the_pitched_and_rolled_target() -> None:
    world = World(target=Target(yaw_rate_dps=1.0, pitch_rate_dps=2.0, roll_rate_dps=3.0))
    world.target.step(10.0)
    expected = np.array(quaternion_xyzw(rotation_zyx(*np.radians([10.0, 20.0, 30.0]))))
    for realism in (None, lab_mocap_realism(0)):
        builder = FrameBuilder(NatNetFaults(), 0, realism=realism)
        bodies = builder.rigid_bodies(snapshot(world, include_target=True), world.target.foil_point_world(), [])
        target = next(b for b in bodies if b.id == TARGET_ID)
        q = _to_world_quaternion(target.orientation)
        assert min(np.linalg.norm(q - expected), np.linalg.norm(q + expected)) < 1e-9


def test_a_drone_at_the_pitched_docking_port_touches_no_thruster() -> None:
    # Pitched 90 deg the +x docking face looks down, where the level body's thruster hangs; the drone is
    # 13 cm beside the platform's post, its top 5 mm under the face.
    def hovering_under(target: Target) -> TruthRecorder:
        world = World(target=target)
        half_x = world.target.geometry.body_size_m[0] / 2
        drone = TelloDrone("d1", (0.0, 0.13, -half_x - 0.05), np.random.default_rng(0), floor_z_m=-1.0)
        drone.mode = "hovering"
        world.drones["d1"] = drone
        truth = TruthRecorder(world)
        world.step(0.01)
        truth.sample()
        return truth

    assert hovering_under(Target(pitch_rad=math.radians(90.0))).found == []
    assert [c.what for c in hovering_under(Target()).found] == ["thruster"]


def test_the_monte_carlos_ideal_camera_sees_the_pitched_body() -> None:
    world = World(target=Target(pitch_rad=math.radians(30.0)))
    seen = observe(world, np.random.default_rng(0), 0.0)
    body = next(d for d in seen.detections if d.part == "body")
    p1 = WORLD_TO_APF.T @ np.array([body.points[0].x_m, body.points[0].y_m, body.points[0].z_m])
    # P1 is the centre of the body face the camera sees most of: on a pitched axis, not a level one.
    local = world.target.rotation.T @ p1
    axis = int(np.argmax(np.abs(local)))
    assert abs(abs(local[axis]) - world.target.geometry.body_size_m[axis] / 2) < 0.01
    level = world.target.geometry.body_size_m[0] / 2
    assert np.linalg.norm(p1 - np.array([-level, 0.0, 0.0])) > 0.05


def test_the_perception_model_sees_the_rolled_target() -> None:
    model = PerceptionModel()

    def panel_box(target: Target) -> np.ndarray:
        _, boxes, _, _ = model.nominal(scene_of(target.parts_world(), []))
        return boxes[[p.part for p in target.geometry.parts()].index("solar_panel")]

    rolled = Target(roll_rate_dps=3.0)
    rolled.step(15.0)
    np.testing.assert_allclose(panel_box(rolled), panel_box(Target(roll_rad=math.radians(45.0))))
    assert np.abs(panel_box(rolled) - panel_box(Target())).max() > 5.0
