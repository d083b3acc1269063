"""The target's centroid and body size estimated from the body detections (centroid_source vision).

Frames come from the simulated lab's camera rig (renderer + D435i depth model, seeded) through vision's own
localise with the ground-truth boxes: what the APF service receives from a perfect detector.
"""

from __future__ import annotations

import itertools
import math

import msgspec
import numpy as np
import pytest

from schemas.frames import WORLD_TO_APF
from schemas.tracker import ChaserStates, RigidBodyState
from schemas.vision import TargetObservation, TargetPoint
from services.apf.centroid import BodyEstimate, CentroidFilter, CentroidSettings, estimate_body
from services.apf.config import ApfConfig, guidance_settings
from services.apf.guidance import Guidance
from services.apf.model import ModelSettings, build_target_model
from services.apf.settings import GuidanceSettings
from services.common.config import config_from_mapping
from services.vision.boxes import Boxes
from services.vision.localise import DepthPolicy, Extrinsics, localise
from sim.camera.geometry import D435I_COLOR_848X480, RECOMMENDED_CAMERA_POSITION_M, CameraPose, scaled_intrinsics
from sim.camera.rig import LabCameraRig
from sim.world import MockupGeometry, Target
from tests.apf.scene import header, status

INTRINSICS = scaled_intrinsics(D435I_COLOR_848X480, 424, 240)
"""The campaign camera's stream (sim/campaign/labsetup.py)."""
TRUTH_APF = np.array([0.4, -0.3, 0.0])
CAMERA_APF = WORLD_TO_APF @ np.array(RECOMMENDED_CAMERA_POSITION_M)
FRAME_S = 0.2
"""The campaign camera's 5 FPS."""
PORT_OFFSET = np.array([1.75 * 0.25, 0.0, 0.0])
"""The nominal body's port offset from the centroid (inflation x half depth)."""


class Camera:
    """One simulated camera and vision's localise with its extrinsics: frames -> TargetObservations."""

    def __init__(self, camera_id: str, position_world_m: tuple[float, float, float], seed: int) -> None:
        self.camera_id = camera_id
        pose = CameraPose.look_at(position_world_m, (0.0, 0.0, 0.0))
        self.rig = LabCameraRig(INTRINSICS, pose, seed=seed)
        self.extrinsics = Extrinsics.from_matrix(pose.camera_to_apf_matrix())
        self.position_apf = tuple((WORLD_TO_APF @ np.asarray(position_world_m)).tolist())
        self.seq = 0

    def realsense_fault(self, bias_m: float = 0.0) -> None:
        """The paper's test 5 (sim/campaign/labsetup.py): 8 x the noise, 30 % extra holes, and a bias."""
        self.rig.faults.depth_error_scale, self.rig.faults.hole_rate = 8.0, 0.3
        self.rig.faults.depth_bias_m = bias_m

    def observe(self, target: Target, *, says_where: bool = False) -> TargetObservation:
        """says_where: the observation carries the camera's position, as vision of minor 1 sends it."""
        self.seq += 1
        capture = self.rig.capture(target, [], self.seq * FRAME_S, with_boxes=True)
        boxes = Boxes(
            np.array([b.box_px for b in capture.boxes], dtype=float),
            np.full(len(capture.boxes), 0.9),
            np.array([b.class_index for b in capture.boxes]),
        )
        depth = np.asarray(capture.depth_u16).reshape(INTRINSICS.height, INTRINSICS.width)
        detections = localise(boxes, depth, 0.001, INTRINSICS, self.extrinsics, DepthPolicy())
        stamp = int(self.seq * FRAME_S * 1e9)
        return TargetObservation(
            header=header(self.seq, stamp),
            camera_id=self.camera_id,
            frame_seq=self.seq,
            capture_stamp_ns=stamp,
            detections=detections,
            camera_position_m=self.position_apf if says_where else None,
        )


def moved_target(apf: np.ndarray = TRUTH_APF, geometry: MockupGeometry | None = None) -> Target:
    offset = WORLD_TO_APF.T @ apf
    return Target(geometry=geometry or MockupGeometry(), position_m=tuple(offset.tolist()))


def vision_settings(**centroid: object) -> GuidanceSettings:
    positions = {"cam0": tuple(CAMERA_APF.tolist())}
    return GuidanceSettings(centroid=CentroidSettings(camera_positions_m=positions, **centroid))  # type: ignore[arg-type]


def guidance(settings: GuidanceSettings) -> Guidance:
    g = Guidance(settings, itertools.count(1))
    g.start("m1", ["d1"], 0.0)
    return g


def step(g: Guidance, observations: list[TargetObservation], now_s: float):  # type: ignore[no-untyped-def]
    for observation in observations:
        g.on_observation(observation, now_s)
    g.on_status(status("d1", flying=False), now_s)
    return g.cycle(now_s)


def filtered_errors(camera: Camera, frames: int, settings: CentroidSettings | None = None) -> np.ndarray:
    """(frames, 3) error of the smoothed centroid after each frame of the moved target."""
    body = CentroidFilter(settings or CentroidSettings())
    target, errors = moved_target(), []
    for k in range(frames):
        cameras = {"cam0": camera.position_apf}
        estimate = estimate_body([camera.observe(target)], body.half_extents_m, cameras, (0, 0, 0))
        assert estimate is not None
        body.update(estimate, k * FRAME_S)
        assert body.centroid is not None
        errors.append(body.centroid - TRUTH_APF)
    return np.array(errors)


def test_a_moved_target_is_found_within_a_few_cm_where_the_fixed_origin_is_half_a_metre_off() -> None:
    camera = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=0)
    target = moved_target()
    vision, fixed = guidance(vision_settings()), guidance(vision_settings(source="fixed"))
    for k in range(1, 21):
        observation = camera.observe(target)
        seen, today = step(vision, [observation], k * 0.25).model, step(fixed, [observation], k * 0.25).model
    assert seen is not None and today is not None
    assert np.linalg.norm(seen.centroid - TRUTH_APF) < 0.04
    assert np.linalg.norm(today.centroid - TRUTH_APF) == pytest.approx(0.5)
    # The ports follow: the body's face centres on the APF x axis through the estimated centroid.
    true_ports = TRUTH_APF + np.array([PORT_OFFSET, -PORT_OFFSET])
    assert np.linalg.norm(seen.ports - true_ports, axis=1).max() < 0.05
    assert np.linalg.norm(today.ports - true_ports, axis=1).min() > 0.3
    # The mirror turns the seen face about the estimated vertical axis: the guard's body box is centred on
    # the real body, not on the origin.
    assert abs(seen.body_keepout[:, 0].mean() - TRUTH_APF[0]) < 0.05
    assert abs(today.body_keepout[:, 0].mean() - TRUTH_APF[0]) > 0.3


def test_noise_and_holes_of_the_realsense_fault_keep_the_smoothed_error_under_10_cm() -> None:
    camera = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=0)
    camera.realsense_fault()
    errors = np.linalg.norm(filtered_errors(camera, 40), axis=1)
    # After 4 s (20 frames) and on: seeds 0..5 stay within 9 cm, the fixed origin 50 cm.
    assert errors[20:].max() < 0.1


def test_a_depth_bias_moves_the_estimate_by_itself_along_the_view_ray_and_no_further() -> None:
    """The bias lengthens every ray: it cannot be told from a body 10 cm further away. With the same noise
    (same seed), the estimate moves by the bias along the view ray, and hardly across it."""
    clean, biased = (Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=3) for _ in range(2))
    clean.realsense_fault()
    biased.realsense_fault(bias_m=0.1)
    shift = filtered_errors(biased, 30)[-1] - filtered_errors(clean, 30)[-1]
    ray = (TRUTH_APF - CAMERA_APF) / np.linalg.norm(TRUTH_APF - CAMERA_APF)
    along = float(shift @ ray)
    assert 0.07 < along < 0.11
    assert np.linalg.norm(shift - along * ray) < 0.02


def test_one_bad_frame_does_not_move_the_smoothed_centroid() -> None:
    camera = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=1)
    target = moved_target()
    g = guidance(vision_settings())
    now = 0.0
    for _ in range(20):
        now += FRAME_S
        good = camera.observe(target)
        step(g, [good], now)
    settled = g.centroid_filter.centroid.copy()

    def shifted(by: np.ndarray, seq: int) -> TargetObservation:
        """The good frame with its body box on something else, `by` away (a panel, a drone)."""
        detections = [
            msgspec.structs.replace(
                d,
                points=[TargetPoint(p.x_m + by[0], p.y_m + by[1], p.z_m + by[2], p.valid) for p in d.points],
            )
            if d.part == "body"
            else d
            for d in good.detections
        ]
        return msgspec.structs.replace(good, detections=detections, capture_stamp_ns=good.capture_stamp_ns + seq)

    now += FRAME_S
    step(g, [shifted(np.array([0.0, 0.6, 0.0]), 1)], now)
    np.testing.assert_array_equal(g.centroid_filter.centroid, settled)
    assert g.centroid_filter.outliers >= 1
    # One inside the gate moves it by at most the gain (the time since the last frame taken, two frames,
    # against tau_s) times the gate.
    now += FRAME_S
    step(g, [shifted(np.array([0.0, 0.3, 0.0]), 2)], now)
    gain = 1.0 - math.exp(-2 * FRAME_S / CentroidSettings().tau_s)
    assert 0.0 < np.linalg.norm(g.centroid_filter.centroid - settled) <= gain * CentroidSettings().gate_m
    # A target that has really moved: max_rejects frames beyond the gate restart the estimate there.
    for k in range(CentroidSettings().max_rejects):
        now += FRAME_S
        step(g, [shifted(np.array([0.0, 0.6, 0.0]), 3 + k)], now)
    assert np.linalg.norm(g.centroid_filter.centroid - (settled + np.array([0.0, 0.6, 0.0]))) < 0.05


def test_filter_gain_bound_for_a_single_frame() -> None:
    body = CentroidFilter(CentroidSettings())
    still = BodyEstimate(np.zeros(3), np.array([0.25, 0.2, 0.2]), np.zeros(3, dtype=bool), 1)
    for k in range(50):
        body.update(still, k * FRAME_S)
    off = BodyEstimate(np.array([0.34, 0.0, 0.0]), still.half_extents_m, still.measured, 1)
    assert body.update(off, 50 * FRAME_S)
    assert body.centroid is not None and body.centroid[0] <= 0.34 * (1 - math.exp(-FRAME_S / 4.0)) + 1e-12
    far = BodyEstimate(np.array([0.4, 0.0, 0.0]), still.half_extents_m, still.measured, 1)
    before = body.centroid.copy()
    assert not body.update(far, 51 * FRAME_S)
    np.testing.assert_array_equal(body.centroid, before)


def test_no_model_and_no_command_before_the_body_is_seen() -> None:
    camera = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=0)
    observation = camera.observe(moved_target())
    others = [d for d in observation.detections if d.part != "body"]
    without_body = msgspec.structs.replace(observation, detections=others)
    g = guidance(vision_settings())
    out = step(g, [without_body], 0.25)
    assert out.model is None and not out.commands
    assert any(getattr(e, "held", False) and "body" in e.reason for e in out.events)
    assert step(g, [camera.observe(moved_target())], 0.5).model is not None


def tracker_states(position: tuple[float, float, float]) -> ChaserStates:
    body = RigidBodyState(
        id="target",
        position_m=position,
        velocity_mps=(0.0, 0.0, 0.0),
        orientation_xyzw=(0.0, 0.0, 0.0, 1.0),
        tracking_valid=True,
        mocap_stamp_ns=0,
    )
    return ChaserStates(header=header(), chasers=[], target=body)


def test_source_tracker_uses_the_tracked_body_and_vision_ignores_it() -> None:
    camera = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=0)
    observation = camera.observe(moved_target())
    models = {}
    for source in ("tracker", "vision"):
        g = guidance(vision_settings(source=source))
        g.on_chasers(tracker_states((0.1, 0.2, 0.0)), 0.25)
        models[source] = step(g, [observation], 0.25).model
    np.testing.assert_allclose(models["tracker"].centroid, [0.1, 0.2, 0.0])
    assert np.linalg.norm(models["vision"].centroid - TRUTH_APF) < 0.07


def test_source_fixed_is_the_model_of_the_configured_centroid() -> None:
    camera = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=0)
    observation = camera.observe(moved_target())
    settings = GuidanceSettings(centroid=CentroidSettings(source="fixed", position_m=(0.1, 0.0, 0.0)))
    g = guidance(settings)
    g.on_chasers(tracker_states((0.4, -0.3, 0.0)), 0.25)
    model = step(g, [observation], 0.25).model
    expected = build_target_model([observation], (0.1, 0.0, 0.0), ModelSettings())
    assert model is not None
    for name in ("attractive", "repulsive", "ports", "centroid", "body_half_extents_m", "keepout", "body_keepout"):
        np.testing.assert_array_equal(getattr(model, name), getattr(expected, name))


def test_two_cameras_on_opposite_sides_measure_the_body_depth_and_the_ports_follow() -> None:
    deep = MockupGeometry(body_size_m=(0.7, 0.4, 0.4))
    target = moved_target(geometry=deep)
    west = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=0)
    east = Camera("cam1", (3.0, 0.0, 1.2), seed=1)
    positions = {"cam0": west.position_apf, "cam1": east.position_apf}
    g = guidance(GuidanceSettings(centroid=CentroidSettings(camera_positions_m=positions)))
    one = guidance(vision_settings())
    for k in range(1, 16):
        frames = [west.observe(target), east.observe(target)]
        model = step(g, frames, k * 0.25).model
        single = step(one, frames[:1], k * 0.25).model
    assert model is not None and single is not None
    assert model.body_half_extents_m[0] == pytest.approx(0.35, abs=0.03)
    assert np.linalg.norm(model.centroid - TRUTH_APF) < 0.04
    true_ports = TRUTH_APF + np.array([[1.75 * 0.35, 0, 0], [-1.75 * 0.35, 0, 0]])
    assert np.linalg.norm(model.ports - true_ports, axis=1).max() < 0.06
    # One camera sees one face per axis: the depth stays the nominal one.
    assert single.body_half_extents_m[0] == pytest.approx(0.25)


def test_config_reaches_the_centroid_settings() -> None:
    config = config_from_mapping(
        ApfConfig,
        {"centroid": {"source": "tracker", "camera_positions_m": {"cam0": [-3, 0, -1.2]}}},
    )
    centroid = guidance_settings(config).centroid
    assert centroid.source == "tracker" and centroid is config.centroid, "the section itself, not a copy"
    assert centroid.camera_positions_m == {"cam0": (-3.0, 0.0, -1.2)}
    assert guidance_settings(config_from_mapping(ApfConfig, {})).centroid == CentroidSettings()
    with pytest.raises(ValueError, match="body_size_m"):
        CentroidSettings(body_size_m=(0.5, 0.0, 0.4))


def test_the_camera_position_an_observation_carries_serves_where_no_setting_names_it() -> None:
    camera, target = Camera("cam0", RECOMMENDED_CAMERA_POSITION_M, seed=3), moved_target()
    told, untold = camera.observe(target, says_where=True), camera.observe(target)
    half, prior = np.array([0.25, 0.2, 0.2]), np.zeros(3)
    from_message = estimate_body([told], half, {}, prior)
    unknown = estimate_body([untold], half, {}, prior)
    assert from_message is not None and unknown is not None
    assert np.linalg.norm(from_message.centroid - TRUTH_APF) < 0.06
    # Without it, the camera is guessed from the prior: the moved target is then placed well off.
    assert np.linalg.norm(unknown.centroid - TRUTH_APF) > 0.1
