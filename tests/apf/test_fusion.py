"""Several cameras fused (services/apf/fusion.py, target_input): weights by expected error, outliers
across cameras, no mirroring where the views cover the target, one camera untouched."""

from __future__ import annotations

import dataclasses

import msgspec
import numpy as np

from schemas.vision import TargetPoint
from services.apf.fusion import FusionSettings, collect_points, mirror_mask, normal_sigma
from services.apf.guidance import Guidance
from services.apf.model import ModelSettings, build_target_model
from services.apf.settings import GuidanceSettings
from services.apf.target_input import TargetInput
from tests.apf.scene import mockup_observation
from tests.apf.tumble import TumblingScene, cameras_around, track


def _fused_at(distances: list[float]):  # type: ignore[no-untyped-def]
    scene = TumblingScene(start_deg=(0.0, 0.0, 0.0))
    observations = [
        scene.observation(0.0, np.array([d, 0.0, 0.0]), None, camera_id=f"c{k}") for k, d in enumerate(distances)
    ]
    return collect_points(observations, [0.0] * len(observations), [True] * len(observations), {}, np.zeros(3))


def test_a_point_s_sigma_grows_with_range_squared_with_the_view_angle_and_with_depth_holes() -> None:
    settings = FusionSettings(surface_sigma_m=1e-6, depth_sigma_floor_m=0.0)
    fused = _fused_at([2.0, 4.0])
    facing = np.tile([1.0, 0.0, 0.0], (len(fused), 1))
    sigma = normal_sigma(fused, facing, settings)
    near = sigma[(fused.time_s == 0.0) & (fused.range_m < 3.0) & (fused.part == 0)]
    far = sigma[(fused.range_m > 3.0) & (fused.part == 0)]
    # Head on, the normal error is the depth error: range squared (the body's face is at about r - 0.25).
    assert 3.0 < float(far.mean() / near.mean()) < 5.0
    oblique = normal_sigma(fused, np.tile([0.0, 1.0, 0.0], (len(fused), 1)), settings)
    # Seen along the face (the normal across the ray), the box placement across the ray counts instead.
    np.testing.assert_allclose(oblique, settings.across_sigma_per_m * fused.range_m * fused.hole_scale, rtol=0.05)
    holes = dataclasses.replace(fused, hole_scale=fused.hole_scale * np.sqrt(5.0 / 3.0))
    assert (normal_sigma(holes, facing, settings) > sigma).all()


def test_a_camera_whose_points_disagree_with_the_others_is_left_out_of_the_model() -> None:
    result = track(TumblingScene(0.0, 4.0, 0.0), cameras_around(3), 2.0, seed=5, duration_s=6.0)
    tracker = result.tracker
    scene = TumblingScene(0.0, 4.0, 0.0)
    rng = np.random.default_rng(9)
    fresh = []
    for k, camera in enumerate(cameras_around(3)):
        obs = scene.observation(6.0, camera, rng, camera_id=f"cam{k}", seq=100)
        if k == 2:
            # cam2's body box is off the body (its depth read on something 0.4 m nearer the camera).
            body = obs.detections[0]
            moved = [
                TargetPoint(p.x_m + 0.4 * camera[0] / 3, p.y_m + 0.4 * camera[1] / 3, p.z_m, p.valid)
                for p in body.points
            ]
            obs = msgspec.structs.replace(
                obs, detections=[msgspec.structs.replace(body, points=moved), *obs.detections[1:]]
            )
        fresh.append((obs, 6.1))
    tracker.outliers = tracker._outliers(fresh, np.zeros(3))  # type: ignore[attr-defined]
    assert (fresh[2][0].camera_id, fresh[2][0].capture_stamp_ns, 0) in tracker.outliers
    assert all(key[0] == "cam2" for key in tracker.outliers), "the consistent cameras' detections stay"


def test_with_cameras_all_round_nothing_seen_is_mirrored() -> None:
    centre = np.zeros(3)
    nodes = np.array([[0.25, 0.0, 0.0], [0.0, 0.2, 0.0], [-0.25, 0.1, 0.0]])
    around = cameras_around(3)
    assert not mirror_mask(nodes, centre, around).any()
    # Two cameras on the +x side: the nodes whose image falls on the unseen -x side are mirrored.
    front = [np.array([3.0, 0.5, -1.0]), np.array([3.0, -0.5, -1.0])]
    np.testing.assert_array_equal(mirror_mask(nodes, centre, front), [True, False, False])


def test_the_model_of_three_cameras_mirrors_nothing_and_of_one_mirrors_everything() -> None:
    scene = TumblingScene(start_deg=(0.0, 0.0, 0.0))
    cameras = cameras_around(3)
    observations = [scene.observation(0.0, c, None, camera_id=f"c{k}") for k, c in enumerate(cameras)]
    settings = ModelSettings()
    three = build_target_model(observations, (0, 0, 0), settings, views=cameras)
    seen = sum(len([p for p in d.points if p.valid]) for o in observations for d in o.detections if d.part == "body")
    ports = 2
    assert len(three.attractive) == seen + ports, "every body point as seen, no mirror image"
    one = build_target_model(observations[:1], (0, 0, 0), settings, views=cameras[:1])
    assert len(one.attractive) > 2 * 5, "the single view mirrors (and adds the adjacent faces)"
    # Two cameras that only see the front: the back is mirrored from them.
    front = [np.array([3.0, 0.6, -1.0]), np.array([3.0, -0.6, -1.0])]
    pair = [scene.observation(0.0, c, None, camera_id=f"f{k}") for k, c in enumerate(front)]
    two = build_target_model(pair, (0, 0, 0), settings, views=front)
    assert (two.attractive[:, 0] < -0.3).any(), "the unseen -x face stands in mirrored"


def test_one_camera_builds_exactly_the_paper_s_model_under_full_guidance() -> None:
    settings = GuidanceSettings()
    target = TargetInput(settings.centroid, settings.motion, settings.fusion)
    guidance = Guidance(settings, iter(range(1, 100)))
    observation = mockup_observation()
    for k in range(12):
        guidance.on_observation(msgspec.structs.replace(observation, capture_stamp_ns=k * 500_000_000), 0.5 * k)
        target.observe(guidance.observations["cam0"][0], 0.5 * k, guidance._inputs)  # type: ignore[attr-defined]
        model, _ = target.build(guidance._inputs, settings, 0.5 * k)  # type: ignore[attr-defined]
    assert model is not None and not model.moving_ports and target.pose is None
    body = target.centroid_filter
    direct = build_target_model(
        [guidance.observations["cam0"][0]], body.centroid, settings.model, [np.zeros((0, 3))], body.half_extents_m
    )
    np.testing.assert_array_equal(model.attractive, direct.attractive)
    np.testing.assert_array_equal(model.repulsive, direct.repulsive)
    np.testing.assert_array_equal(model.ports, direct.ports)
