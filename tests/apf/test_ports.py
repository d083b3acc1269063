"""Moving docking ports (services/apf/ports.py): on the body's faces, turned by the motion estimate; each
chaser's way in along its port's normal; the docking check against where the port is at the check."""

from __future__ import annotations

import math

import numpy as np

from services.apf import rotation
from services.apf.docking import dock
from services.apf.drift import DriftSettings
from services.apf.field_step import compute_commands
from services.apf.guidance import Guidance
from services.apf.mission import MissionSettings
from services.apf.model import ModelSettings, build_target_model
from services.apf.motion import REST_ATTITUDE, MotionEstimate
from services.apf.ports import PortPlanner, PortSettings, approach_node, body_pose
from services.apf.settings import GuidanceSettings
from services.apf.state import Mission, Snapshot
from tests.apf.scene import chaser_states, mockup_observation, status
from tests.apf.tumble import TumblingScene, cameras_around

HALF = np.array([0.25, 0.2, 0.2])
INFLATION = 1.75


def yawing(rate_dps: float, at_deg: float = 0.0) -> MotionEstimate:
    """A target turning about APF z at rate_dps, yawed at_deg at t = 0."""
    w = np.array([0.0, 0.0, math.radians(rate_dps)])
    attitude = rotation.exp(np.array([0.0, 0.0, math.radians(at_deg)])) @ REST_ATTITUDE
    return MotionEstimate(True, 0.0, attitude, w, np.zeros(3), np.zeros(3), np.zeros(3), 0.01, 0.001, 10, ("a", "b"))


def test_the_ports_sit_on_the_body_s_x_faces_as_it_will_be_when_the_command_lands() -> None:
    estimate = yawing(10.0, at_deg=30.0)
    pose = body_pose(estimate, 0.5, 1.5, HALF, INFLATION, False, PortSettings())
    model = build_target_model([mockup_observation()], np.zeros(3), pose=pose, body_frame_half_m=HALF, views=None)
    expected = [INFLATION * 0.25 * np.array([math.cos(a), math.sin(a), 0.0]) for a in np.radians([45.0, 225.0])]
    np.testing.assert_allclose(model.ports, expected, atol=1e-9)
    np.testing.assert_allclose(model.port_normals, np.array(expected) / (INFLATION * 0.25), atol=1e-9)
    # The docking check's ports are on the body's faces (not inflated) where the body is at the check
    # (30 + 5 deg), not at the command.
    checked = [0.25 * np.array([math.cos(a), math.sin(a), 0.0]) for a in np.radians([35.0, 215.0])]
    np.testing.assert_allclose(model.dock_ports, checked, atol=1e-9)
    at_node = build_target_model(
        [mockup_observation()],
        np.zeros(3),
        pose=pose,
        body_frame_half_m=HALF,
        views=None,
        settings=ModelSettings(check_at_face=False),
    )
    np.testing.assert_allclose(at_node.dock_ports, INFLATION * np.array(checked), atol=1e-9)
    # Over the final approach (3 s at 10 deg/s) a port at 0.44 m moves 0.23 m.
    np.testing.assert_allclose(pose.port_motion_m, 2 * INFLATION * 0.25 * math.sin(math.radians(15.0)), rtol=1e-9)


def test_a_chaser_flies_to_the_node_out_along_its_port_s_normal_then_to_the_port_once_it_turns_slowly() -> None:
    settings = PortSettings()
    ports = np.array([[0.44, 0.0, 0.0], [-0.44, 0.0, 0.0]])
    normals = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
    planner = PortPlanner()
    far = np.array([[2.5, 0.8, -0.5]])
    slow, fast = np.array([0.05, 0.05]), np.array([0.5, 0.5])
    node = planner.nodes(["d1"], far, np.array([True]), ports, normals, slow, {}, settings)
    np.testing.assert_allclose(node[0], [0.44 + settings.standoff_m, 0.0, 0.0])
    at_standoff = np.array([[1.3, 0.1, 0.0]])
    node = planner.nodes(["d1"], at_standoff, np.array([True]), ports, normals, fast, {}, settings)
    np.testing.assert_allclose(node[0], [1.24, 0.0, 0.0]), "held: the port swings away faster than a Tello follows"
    assert planner.holds == 1
    node = planner.nodes(["d1"], at_standoff, np.array([True]), ports, normals, slow, {}, settings)
    np.testing.assert_allclose(node[0], ports[0]), "cleared for the final approach"
    node = planner.nodes(["d1"], np.array([[0.9, 0.0, 0.0]]), np.array([True]), ports, normals, fast, {}, settings)
    np.testing.assert_allclose(node[0], [1.24, 0.0, 0.0]), "back out once it turns away fast"


def test_two_chasers_take_the_two_ports_nearest_them_and_a_third_flies_the_shared_field() -> None:
    ports = np.array([[0.44, 0.0, 0.0], [-0.44, 0.0, 0.0]])
    normals = np.sign(ports)
    positions = np.array([[-2.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]])
    nodes = PortPlanner().nodes(
        ["a", "b", "c"], positions, np.ones(3, bool), ports, normals, np.zeros(2), {}, PortSettings()
    )
    assert nodes[0, 0] < 0 < nodes[1, 0] and np.isnan(nodes[2]).all()


def test_the_field_pulls_a_chaser_with_its_own_node_towards_it() -> None:
    model = build_target_model([mockup_observation()])
    positions, velocities = np.array([[0.0, 2.0, 0.0]]), np.zeros((1, 3))
    node = np.array([[1.5, 2.0, 0.0]])
    settings = GuidanceSettings()
    shared = compute_commands(model, positions, velocities, np.array([True]), np.array([0.25]), settings)[0]
    own = compute_commands(model, positions, velocities, np.array([True]), np.array([0.25]), settings, None, node)[0]
    assert own[0, 0] > 1.0 and abs(shared[0, 0]) < own[0, 0] / 5, "along +x to its node, not to the centroid"


def test_the_docking_check_measures_the_port_where_it_is_now_which_the_fixed_check_misses() -> None:
    settings = MissionSettings(preset="newer")  # 0.3 m
    estimate = yawing(0.0, at_deg=90.0)  # turned a quarter: the +x face looks along APF +y
    pose = body_pose(estimate, 0.0, 1.0, HALF, INFLATION, False, PortSettings())
    moving = build_target_model([mockup_observation()], np.zeros(3), pose=pose, body_frame_half_m=HALF)
    fixed = build_target_model([mockup_observation()], np.zeros(3))
    chaser = np.array([[0.0, 0.5, 0.0]])  # 0.06 m from the turned +x port, 0.66 m from the fixed one
    outcomes = {}
    for name, model in (("moving", moving), ("fixed", fixed)):
        mission = Mission.begin("m", ["d1"], 0.0, 0.25, DriftSettings())
        mission.chasers["d1"].phase = "approaching"
        snapshot = Snapshot(["d1"], chaser, np.zeros((1, 3)), np.array([True]), np.array([True]))
        dock(mission, model, snapshot, lambda _c: True, 0.25, settings)
        outcomes[name] = mission.chasers["d1"].phase
    assert outcomes == {"moving": "docking", "fixed": "approaching"}


def _feed(guidance: Guidance, scene: TumblingScene, cameras: list[np.ndarray], now: float, rng) -> None:  # type: ignore[no-untyped-def]
    for k, camera in enumerate(cameras):
        guidance.on_observation(scene.observation(now - 0.1, camera, rng, camera_id=f"cam{k}", seq=int(now * 4)), now)
    # A chaser far out and busy: the mission runs, nothing is commanded.
    guidance.on_chasers(chaser_states({"d1": np.array([4.0, 4.0, -1.0])}), now)
    guidance.on_status(status("d1", flying=True, busy=True), now)


def test_guidance_moves_the_ports_with_three_cameras_and_keeps_the_paper_s_with_one_or_under_paper() -> None:
    scene = TumblingScene(0.0, 5.0, 0.0)
    truth_ports = []
    results = {}
    for name, cameras, mode in (
        ("three", cameras_around(3), "full"),
        ("one", cameras_around(1), "full"),
        ("paper", cameras_around(3), "paper"),
    ):
        rng = np.random.default_rng(3)
        guidance = Guidance(GuidanceSettings(guidance=mode), iter(range(1, 10_000)))
        guidance.start("m", ["d1"], 0.0)
        now, model = 0.0, None
        while now < 8.0:
            now += 0.25
            _feed(guidance, scene, cameras, now, rng)
            out = guidance.cycle(now)
            model = out.model or model
        assert guidance.running
        results[name] = model
        if name == "three":
            t_command = now - 0.1 + 0.25 + 0.5  # the cameras' clock now (captured 0.1 s ago), the cycle, the response
            attitude = scene.attitude(t_command)
            truth_ports = [INFLATION * attitude @ np.array([s * 0.25, 0.0, 0.0]) for s in (1, -1)]
    assert results["three"].moving_ports
    assert np.linalg.norm(results["three"].ports - np.array(truth_ports), axis=1).max() < 0.05
    for name in ("one", "paper"):
        assert not results[name].moving_ports
        np.testing.assert_allclose(results[name].ports[:, 1:], 0.0, atol=0.1), "the paper's ports on the APF x axis"


def _tilted(down_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """The +-x ports of a body pitched so that the +x face looks down_deg below the horizontal (APF z down)."""
    a = math.radians(down_deg)
    normals = np.array([[math.cos(a), 0.0, math.sin(a)], [-math.cos(a), 0.0, -math.sin(a)]])
    return 0.44 * normals, normals


def test_the_way_in_never_comes_from_below_the_port() -> None:
    # The +x face looks 30 deg down: straight out along its normal the node would lie 0.4 m below the
    # port, where the platform and the floor are; it lies level with the port instead.
    settings = PortSettings()
    ports, normals = _tilted(30.0)
    node = PortPlanner().nodes(
        ["d1"], np.array([[2.0, 0.0, 0.3]]), np.array([True]), ports, normals, np.zeros(2), {}, settings
    )
    np.testing.assert_allclose(node[0], ports[0] + [settings.standoff_m, 0.0, 0.0])
    # The port facing up keeps its way in along the normal (from above).
    node = PortPlanner().nodes(
        ["d1"], np.array([[-2.0, 0.0, -0.5]]), np.array([True]), ports, normals, np.zeros(2), {}, settings
    )
    np.testing.assert_allclose(node[0], ports[1] + settings.standoff_m * normals[1])


def test_a_port_facing_too_far_down_is_not_docked_at_and_a_dockable_one_is_preferred() -> None:
    settings = PortSettings()
    ports, normals = _tilted(70.0)
    slow = np.zeros(2)
    planner = PortPlanner()
    # Nearer the down-facing +x port, it still takes the -x one (facing 70 deg up: dockable).
    node = planner.nodes(["d1"], np.array([[1.5, 0.0, 0.5]]), np.array([True]), ports, normals, slow, {}, settings)
    assert planner.assigned == {"d1": 1}
    np.testing.assert_allclose(node[0], ports[1] + settings.standoff_m * normals[1])
    # With the -x port taken, it goes to the +x one's level node and holds there: no final approach.
    planner = PortPlanner()
    level = approach_node(ports[0], normals[0], np.array([1.5, 0.0, 0.5]), settings)
    assert level[2] == ports[0][2], "level with the port, not below it"
    for _ in range(3):
        node = planner.nodes(["d1"], level[None, :], np.array([True]), ports, normals, slow, {1: "d2"}, settings)
        np.testing.assert_allclose(node[0], level)
    assert planner.low_holds == 3 and "d1" not in planner.final
    # Once the face turns back up within the limit the final approach begins.
    ports, normals = _tilted(40.0)
    level = approach_node(ports[0], normals[0], level, settings)
    node = planner.nodes(["d1"], level[None, :], np.array([True]), ports, normals, slow, {1: "d2"}, settings)
    np.testing.assert_allclose(node[0], ports[0])
