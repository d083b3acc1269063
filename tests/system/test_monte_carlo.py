"""`marvin campaign --monte-carlo N`: the in-process closed loop and its report."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from services.cli import main
from sim.campaign.montecarlo import run_closed_loop
from sim.campaign.scenarios import scenario_for


def test_monte_carlo_reports_rates_separations_and_the_time_to_dock_plot(tmp_path: Path) -> None:
    """The README's "the test's run": seeded and deterministic, so the figure is exact. Guidance docks
    every chaser of the 6 runs; the truth agrees with 10: eight were docked by the paper checker's 0.5 m
    while on their way in, stopped there (a chaser that docks mid-move is told `stop`) and stood 0.50-0.56 m
    from the true port, guidance's face estimate a few cm off. No contact: run 4's d2, whose last move
    carried it on into a panel after guidance docked it, stops at the dock."""
    assert main(["campaign", "--monte-carlo", "6", "--seed", "4", "--out", str(tmp_path), "--quiet"]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    stats = summary["monte_carlo"]
    assert stats["runs"] == 6 and stats["chasers"] == 18
    said = [d["guidance_outcome"] for t in summary["tests"] for d in t["drones"]].count("docked")
    assert (said, stats["truth"]["docked_by_guidance"]) == (18, 18), stats
    docked = [d["outcome"] for t in summary["tests"] for d in t["drones"]].count("docked")
    assert (docked, stats["docking_rate"], stats["truth"]["docked_by_truth"]) == (10, 0.5556, 10), stats
    assert stats["truth"]["disagreements"]["count"] == 8 and stats["failure_reasons"] == {"truth": 8}
    assert stats["inspection_orbit_rate"] == 0.0 and stats["failure_rate"] == 0.4444
    assert stats["contacts"] == 0 and [c for t in summary["tests"] for c in t["contacts"]] == []
    assert stats["min_chaser_separation_m"] > 0.25
    assert stats["time_to_dock_s"]["median"] > 0
    assert (tmp_path / "time_to_dock.png").stat().st_size > 5_000
    assert len({t["layout"] for t in summary["tests"]}) == 1 and len(summary["tests"]) == 6


def test_paper_faults_are_detected_and_named_in_the_closed_loop() -> None:
    # A drifting d3 that reaches its port within the drift monitor's 8 s window docks, as it would in the
    # lab: over a few placements some dock and some fail, and every failure is named as the drift. What is
    # tested is guidance's detection, so its own word is read (the truth judges the docks elsewhere).
    d3_failures = []
    for seed in range(4):
        drones = run_closed_loop(scenario_for(3, seed=seed)).drones
        outcomes = {d.id: (d.guidance_outcome, d.guidance_reason) for d in drones}
        assert outcomes["d1"][0] == outcomes["d2"][0] == "docked"
        if outcomes["d3"][0] != "docked":
            d3_failures.append(outcomes["d3"])
    assert d3_failures and all(o == "failed" and r.startswith("IMU drift") for o, r in d3_failures)
    clean = run_closed_loop(scenario_for(3, faults="none"))
    assert {d.guidance_outcome for d in clean.drones} == {"docked"} and clean.contacts == []


@pytest.mark.parametrize("yaw_deg", [0.0, 90.0, 180.0, 270.0])
def test_the_closed_loop_camera_reports_the_body_face_that_faces_it(yaw_deg: float) -> None:
    import numpy as np

    from schemas.frames import WORLD_TO_APF
    from sim.camera.geometry import RECOMMENDED_CAMERA_POSITION_M
    from sim.campaign.montecarlo import observe
    from sim.world import Target, World

    world = World(target=Target(yaw_rad=np.radians(yaw_deg)))
    camera = np.asarray(RECOMMENDED_CAMERA_POSITION_M)
    part, center, rotation = next(p for p in world.target.parts_world() if p[0].part == "body")
    half = np.asarray(part.half_extents_m)
    faces = [(center + sign * rotation[:, i] * half[i], i) for i in range(3) for sign in (1.0, -1.0)]
    # The face that fills most of the view: its area times the cosine between its normal and the camera.
    seen = [
        np.prod(np.delete(half, i))
        * (face - center)
        / np.linalg.norm(face - center)
        @ (camera - face)
        / np.linalg.norm(camera - face)
        for face, i in faces
    ]
    expected = WORLD_TO_APF @ faces[int(np.argmax(seen))][0]
    body = next(d for d in observe(world, np.random.default_rng(0), 0.0).detections if d.part == "body")
    p1 = np.array([body.points[0].x_m, body.points[0].y_m, body.points[0].z_m])
    assert np.linalg.norm(p1 - expected) < 0.05


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, 60.0])
def test_the_closed_loop_camera_reports_a_level_panel_by_its_broad_face_not_its_edge(yaw_deg: float) -> None:
    import numpy as np

    from schemas.frames import WORLD_TO_APF
    from sim.campaign.montecarlo import observe
    from sim.world import Target, World

    # The camera looks down on the level panels: their top faces fill its view, though their long edges
    # face it more squarely. Reporting an edge put the guard's keep-out on a 2 cm strip (Monte Carlo
    # run 552 of seed 0: a chaser flew into the panel's far half, 8 cm from it).
    world = World(target=Target(yaw_rad=np.radians(yaw_deg)))
    noiseless = observe(world, np.random.default_rng(0), 0.0, depth_scale=0.0)
    panels = [d for d in noiseless.detections if d.part == "solar_panel"]
    part, _, rotation = next(p for p in world.target.parts_world() if p[0].part == "solar_panel")
    half = np.asarray(part.half_extents_m)
    chord_apf = WORLD_TO_APF @ rotation[:, int(np.argsort(half)[1])]
    assert len(panels) == 2
    for panel in panels:
        points = np.array([(p.x_m, p.y_m, p.z_m) for p in panel.points])
        # The top face's inset corners lie +-0.7 half chords from its centre; the edge's all lie on it.
        across_chord = np.abs((points[1:] - points[0]) @ chord_apf)
        assert across_chord.min() > 0.5 * 0.7 * half[np.argsort(half)[1]]


def test_the_closed_loop_camera_s_range_error_grows_with_range_squared() -> None:
    import numpy as np

    from schemas.frames import WORLD_TO_APF
    from sim.camera.depth_model import D435I_SIGMA_PER_M2
    from sim.camera.geometry import RECOMMENDED_CAMERA_POSITION_M
    from sim.campaign.montecarlo import observe
    from sim.world import World

    world, rng = World(), np.random.default_rng(1)
    camera = np.asarray(RECOMMENDED_CAMERA_POSITION_M)
    ranges = []
    for _ in range(400):
        body = next(d for d in observe(world, rng, 0.0).detections if d.part == "body")
        p1 = WORLD_TO_APF.T @ np.array([body.points[0].x_m, body.points[0].y_m, body.points[0].z_m])
        ranges.append(float(np.linalg.norm(p1 - camera)))
    distance = float(np.mean(ranges))
    assert np.std(ranges) == pytest.approx(D435I_SIGMA_PER_M2 * distance**2, rel=0.2)


def test_a_chaser_docked_above_the_target_flies_out_of_its_way_before_it_lands() -> None:
    import numpy as np

    from services.apf.guard import GuardSettings
    from sim.campaign.montecarlo import run_closed_loop
    from sim.campaign.scenarios import random_scenario

    # Run 266 of the tumbling Monte Carlo's seed 0 (ideal world): d2, landing straight down from where it
    # docked, meets a panel of the target turning under it. The truth watches every landing to the floor.
    rng = np.random.default_rng(0)
    scenario = [random_scenario(i + 1, rng, with_faults=False, tumble=True) for i in range(266)][-1]
    straight_down = run_closed_loop(scenario, guard=GuardSettings(clear_before_landing=False))
    assert any(c.startswith("d2-solar_panel") for c in straight_down.contacts)
    assert straight_down.drones[1].crash == "solar_panel" and straight_down.drones[1].guidance_outcome == "docked"
    cleared = run_closed_loop(scenario)
    assert cleared.contacts == [] and {d.guidance_outcome for d in cleared.drones} == {"docked"}


def test_the_closed_loop_flies_the_mission_s_last_landings_and_watches_them_down(monkeypatch) -> None:
    import numpy as np

    import sim.campaign.montecarlo as montecarlo
    from sim.campaign.scenarios import random_scenario

    # The mission ends in the cycle that tells its last docked chaser to land: that Land must still
    # reach the drone, or the truth judges a chaser hovering by the target instead of its landing.
    worlds, build = [], montecarlo.build_world

    def keep(scenario, lab_world=None):
        world = build(scenario, lab_world)
        worlds.append(world)
        return world

    monkeypatch.setattr(montecarlo, "build_world", keep, raising=True)
    rng = np.random.default_rng(0)
    scenario = [random_scenario(i + 1, rng, with_faults=False) for i in range(3)][-1]
    result = montecarlo.run_closed_loop(scenario)
    assert {d.guidance_outcome for d in result.drones} == {"docked"}
    assert {k: d.flying for k, d in worlds[0].drones.items()} == dict.fromkeys(worlds[0].drones, False)


def test_the_lab_monte_carlo_s_mocap_loses_a_drone_the_target_hides_and_keeps_one_in_the_open() -> None:
    """The lab world's mocap chain (simulated Motive's core through the tracker bridge's): a drone right
    under a panel is hidden from every mocap camera and never fixed where it is; the ideal `track` fixes it."""
    import numpy as np

    from sim.campaign.montecarlo import LabMocap, track
    from sim.drone import TelloDrone
    from sim.world import World

    world = World()
    rng = np.random.default_rng(0)
    world.drones["d1"] = TelloDrone("d1", (0.0, 0.55, -0.06), np.random.default_rng(1))  # under the +y panel
    world.drones["d2"] = TelloDrone("d2", (2.0, 0.0, 0.0), np.random.default_rng(2))  # in the open
    mocap = LabMocap(seed=3, ghost_drone="", rate_hz=12.5)
    states = [mocap.frame(world, k / 12.5, ghost_on=False) for k in range(1, 26)]
    last = {body.id: body for body in states[-1].chasers}
    assert last["d2"].tracking_valid and not last["d2"].stale
    assert np.linalg.norm(np.array(last["d2"].position_m) - np.array([2.0, 0.0, 0.0])) < 0.02
    # The hidden one is never fixed where it is: unsolved, stale, or (Motive's foil ghost) on the target.
    hidden_at = np.array([0.0, -0.55, 0.06])  # APF
    for frame in states:
        for body in frame.chasers:
            if body.id == "d1" and body.tracking_valid and not body.stale:
                assert np.linalg.norm(np.array(body.position_m) - hidden_at) > 0.05
    ideal = {body.id: body for body in track(world, rng, 2.0).chasers}
    assert ideal["d1"].tracking_valid and np.linalg.norm(np.array(ideal["d1"].position_m) - hidden_at) < 0.01


def test_the_lab_camera_tells_guidance_where_it_is_and_the_body_estimate_lands_on_the_target() -> None:
    """The lab Monte Carlo's camera stands in for the vision service, which sends its position with every
    frame (services/vision/service.py): guidance measures the body's depth along the rays from there. A
    camera whose position is not sent is taken for a far one, and the centroid lands 0.2-0.3 m off."""
    import numpy as np

    from schemas.frames import WORLD_TO_APF
    from services.apf.centroid import CentroidFilter, CentroidSettings, estimate_body
    from sim.campaign.labsetup import LabWorld, build_world
    from sim.campaign.montecarlo import observe
    from sim.perception.model import PerceptionModel

    perception = PerceptionModel()
    world = build_world(scenario_for(1), LabWorld())
    rng = np.random.default_rng(7)
    settings = CentroidSettings()  # no configured camera positions: only the frames say where it is
    body = CentroidFilter(settings)
    for k in range(40):
        world.step(0.25)
        observation = observe(world, rng, 0.25 * (k + 1), perception=perception)
        assert observation.camera_position_m == tuple(float(v) for v in perception.extrinsics.translation_m)
        prior = np.zeros(3) if body.centroid is None else body.centroid
        estimate = estimate_body([observation], body.half_extents_m, settings.camera_positions_m, prior)
        if estimate is not None:
            body.update(estimate, 0.25 * (k + 1))
    assert body.centroid is not None
    truth = WORLD_TO_APF @ np.asarray(world.target.position_m, dtype=float)
    assert np.linalg.norm(body.centroid - truth) < 0.06


def test_the_lab_monte_carlo_s_vision_deprojects_with_the_calibrated_pose_not_the_true_one() -> None:
    """The campaign's vision is told the calibrated extrinsics (3 cm and 1 deg off): the Monte Carlo's
    points and camera position must carry the same error, or it would see better than the lab."""
    import numpy as np

    from sim.campaign.labsetup import LabWorld
    from sim.campaign.montecarlo import observe
    from sim.perception.model import PerceptionModel
    from sim.world import World

    perception, told = PerceptionModel(), LabWorld().camera_pose_for_vision()
    true_at = perception.pose.camera_to_apf_matrix()[:3, 3]
    exact = observe(World(), np.random.default_rng(5), 1.0, perception=perception)
    calibrated = observe(World(), np.random.default_rng(5), 1.0, perception=perception, vision_pose=told)
    np.testing.assert_allclose(exact.camera_position_m, true_at)
    assert abs(np.linalg.norm(np.array(calibrated.camera_position_m) - true_at) - 0.03) < 1e-9
    shifts = [
        np.linalg.norm(np.array([a.x_m, a.y_m, a.z_m]) - np.array([b.x_m, b.y_m, b.z_m]))
        for da, db in zip(calibrated.detections, exact.detections, strict=True)
        for a, b in zip(da.points, db.points, strict=True)
        if a.valid and b.valid
    ]
    # 3 cm of translation and 1 deg of turn at the target's ~3.2 m: between 0 and 3 + 5.6 cm, never nothing.
    assert shifts and 0.005 < float(np.median(shifts)) < 0.09


@pytest.mark.parametrize(("seed", "rule"), [(2, "oks_seen_in_state"), (27, "motions_resent")])
def test_the_monte_carlo_s_radio_is_the_gateway_s_core_over_a_lossy_link(seed: int, rule: str) -> None:
    """Commands reach the drone through the gateway's own rules: over a link that loses 15 % of all
    datagrams the takeoff still happens, its lost `ok` read from the state (seed 2) or its lost datagram
    sent again (seed 27), and guidance hears it as the gateway's CommandReply and DroneStatus."""
    import numpy as np

    from schemas.common import Header
    from schemas.tello import DroneCommand, Takeoff
    from sim.campaign.radio import Radio
    from sim.drone import TelloDrone

    drone = TelloDrone("d1", (0.0, 0.0, -1.0), np.random.default_rng(seed))
    drone.faults.packet_loss_rate = 0.15
    radio = Radio({"d1": drone})
    now = 0.0
    while now < 3.0:
        now += 0.02
        drone.step(0.02)
        radio.step(now)
    assert drone.sdk_mode
    header = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, source="apf/0")
    radio.submit(DroneCommand(header=header, drone_id="d1", command_id=5, action=Takeoff()), now)
    replies = []
    while now < 15.0 and not replies:
        now += 0.02
        drone.step(0.02)
        radio.step(now)
        replies += [r for r in radio.take_replies() if r.command_id == 5]
    assert drone.flying and [r.outcome for r in replies] == ["ok"]
    assert radio.core.links["d1"].counters.get(rule, 0) == 1
    statuses = radio.take_statuses()
    assert statuses and statuses[-1].flying and statuses[-1].drone_id == "d1"


@pytest.mark.parametrize(("fps", "share"), [(2.0, 0.5), (5.0, 1.0)])
def test_the_monte_carlo_s_camera_sends_frames_at_its_frame_rate(monkeypatch, fps: float, share: float) -> None:
    """At the paper's 2 FPS guidance gets a new frame every other 0.25 s cycle, not one every cycle."""
    import sim.campaign.montecarlo as montecarlo
    from services.apf.guidance import Guidance
    from sim.campaign.labsetup import LabWorld

    frames, cycles = [], []
    observe, cycle = montecarlo.observe, Guidance.cycle
    monkeypatch.setattr(montecarlo, "observe", lambda *a, **k: frames.append(1) or observe(*a, **k))
    monkeypatch.setattr(Guidance, "cycle", lambda self, now: cycles.append(now) or cycle(self, now))
    montecarlo.run_closed_loop(scenario_for(1, faults="none"), lab_world=LabWorld(kind="ideal", camera_fps=fps))
    assert len(cycles) > 40
    assert abs(len(frames) / len(cycles) - share) <= 0.03


def test_the_monte_carlo_s_pi_vision_board_sees_older_frames_by_its_latency() -> None:
    """`--vision-board pi`: the Monte Carlo's vision, like the lab's camera, publishes each frame the
    board's extra latency later, stamped when it was captured."""
    import numpy as np

    from sim.campaign.labsetup import PI_NCS2_EXTRA_LATENCY_S, LabWorld
    from sim.campaign.montecarlo import observe
    from sim.perception.model import PerceptionModel
    from sim.world import World

    perception = PerceptionModel()
    x86 = observe(World(), np.random.default_rng(3), 5.0, perception=perception)
    delay = LabWorld(vision_board="pi").frame_delay_s
    pi = observe(World(), np.random.default_rng(3), 5.0, perception=perception, board_latency_s=delay)
    assert delay == PI_NCS2_EXTRA_LATENCY_S
    assert x86.capture_stamp_ns - pi.capture_stamp_ns == pytest.approx(delay * 1e9, abs=2)
    assert pi.latency_ns - x86.latency_ns == pytest.approx(delay * 1e9, abs=2)
