"""`guidance = paper`: the paper's algorithm alone, MARVIN-Z's additions off, on the same inputs as `full`."""

from __future__ import annotations

import itertools
import logging
import threading
from pathlib import Path

import msgspec
import numpy as np
import pytest

from schemas.keys import Keys
from schemas.mission import Failed
from schemas.tello import Go, Land
from schemas.vision import TargetObservation, TargetPoint
from services.apf.config import ApfConfig, guidance_settings
from services.apf.drift import DriftSettings
from services.apf.field_step import field_move
from services.apf.guard import GuardSettings
from services.apf.guidance import Guidance
from services.apf.mission import ChaserProgress
from services.apf.model import ModelSettings
from services.apf.service import ApfService
from services.apf.settings import PAPER_KEEPS, GuidanceSettings
from services.common.clock import ManualClock
from services.common.config import ConfigError, build_parser, load_config
from services.common.health import Health
from sim.campaign.labsetup import PAPER_TRACKER_TRACK, TRACKER_TRACK, tracker_settings
from sim.campaign.montecarlo import LabMocap, run_closed_loop
from sim.campaign.scenarios import scenario_for
from sim.campaign.service_plan import CampaignOptions, service_env
from sim.sample_messages import mockup_observation
from sim.world import MockupGeometry
from tests.apf.scene import flown_apf_m, status
from tests.apf.test_guard import _moving, _seen_with_phantom, frozen_next_to_a_panel
from tests.apf.test_mission import PORT, Script, goes

pytestmark = pytest.mark.integration

_CENTROID = np.zeros(3)
"""The mock-up's centroid in the APF frame as sim.sample_messages builds it: the lab's origin."""

FEATURES = (
    "panel_guard",
    "clear_before_landing",
    "chaser_filter",
    "fragile_repulsive",
    "centroid_filter",
    "dock_check_at_face",
    "drift_check",
    "camera_fusion",
    "moving_ports",
    "final_approach",
    "reversal_is_stuck",
)
KEPT = dict.fromkeys(PAPER_KEEPS, True)


def test_the_setting_is_read_from_env_and_flags_and_paper_turns_the_additions_off_in_one_place() -> None:
    assert ApfConfig().guidance == "full"
    full = guidance_settings(ApfConfig())
    assert full.features() == {**dict.fromkeys(FEATURES, True), **KEPT}
    paper = guidance_settings(load_config(ApfConfig, [], env={"MARVIN_GUIDANCE": "paper"}))
    assert paper.guidance == "paper"
    assert paper.features() == {**dict.fromkeys(FEATURES, False), **KEPT}
    assert "heading_compensation" in KEPT and "hover_keepalive" in KEPT
    # The additions' own settings say on; `paper` wins over them.
    flag = guidance_settings(
        load_config(
            ApfConfig,
            ["--guidance", "paper", "--guard.enabled", "true", "--model.fragile-repulsive", "true"],
        )
    )
    assert not flag.guard.enabled and flag.model.chaser_exclusion_m == 0.0 and not flag.drift.enabled
    assert not flag.model.fragile_repulsive and not flag.centroid.filtered and not flag.mission.reversal_is_stuck
    assert msgspec.structs.replace(flag.mission, reversal_is_stuck=True) == full.mission
    assert flag.gains == full.gains, "the algorithm itself is untouched"
    assert "MARVIN_GUIDANCE" in build_parser(ApfConfig).format_help()
    with pytest.raises(ConfigError, match="guidance"):
        load_config(ApfConfig, ["--guidance", "half"])
    with pytest.raises(ValueError, match="guidance"):
        GuidanceSettings(guidance="half")  # type: ignore[arg-type]


def _frozen_next_to_a_panel(settings: GuidanceSettings) -> tuple[Guidance, dict[str, Go]]:
    guidance, out = frozen_next_to_a_panel(settings)
    return guidance, {c.drone_id: c.action for c in out.commands if isinstance(c.action, Go)}


def test_the_panel_guard_never_intervenes() -> None:
    # d1 docks at a port, d2 is frozen 15 cm off a panel: MARVIN-Z steps it away, the paper leaves it.
    full, full_moves = _frozen_next_to_a_panel(GuidanceSettings())
    assert sum(full.guard_interventions.values()) > 0 and "d2" in full_moves
    paper, paper_moves = _frozen_next_to_a_panel(GuidanceSettings(guidance="paper"))
    assert paper.frozen_by == "d1"
    assert sum(paper.guard_interventions.values()) == 0 and "d2" not in paper_moves


def test_no_chaser_points_are_filtered() -> None:
    position = np.array([-0.6, -0.9, 0.0])
    counts = {}
    for mode in ("full", "paper"):
        guidance = Guidance(GuidanceSettings(guidance=mode), itertools.count(1))
        guidance.start("m", ["d1"], 0.0)
        guidance.on_status(status("d1", flying=True, last_command_id=guidance.last_issued_id), 1.0)
        # The drone read as a panel: the paper's field takes panels, and without the filter keeps this one.
        seen = _seen_with_phantom(position, 0.05)
        phantom = msgspec.structs.replace(seen.detections[-1], part="solar_panel")
        guidance.on_observation(msgspec.structs.replace(seen, detections=[*seen.detections[:-1], phantom]), 1.0)
        guidance.on_chasers(_moving("d1", position, np.zeros(3)), 1.0)
        out = guidance.cycle(1.0)
        counts[mode] = guidance.chaser_points
        assert out.model is not None
        nearest = float(np.linalg.norm(out.model.keepout - position, axis=1).min())
        assert (nearest > 0.35) == (mode == "full"), "paper keeps the chaser's own image in the model"
    assert counts == {"full": 5, "paper": 0}


def _drifting(mode: str, cycles: int = 60) -> list[Failed]:
    """A chaser that flies every Go as told plus 8 cm/cycle sideways its IMU does not see (0.32 m/s,
    the paper's tests 3 and 7 drifted out of the flight area); the mocap sees it all."""
    script = Script({"d1": (4.5, 2.5, -1.5)}, drift=DriftSettings(), guidance=mode)
    for _ in range(cycles):
        out = script.step()
        for cid, go in goes(out).items():
            script.positions[cid] = script.positions[cid] + flown_apf_m(0.0, go)
        script.positions["d1"] = script.positions["d1"] + np.array([0.0, 0.08, 0.0])
        if script.phase("d1") in ("failed", "docked"):
            break
    return script.events(Failed)


def test_a_drifting_chaser_is_not_landed_by_the_drift_monitor() -> None:
    failed = _drifting("full")
    assert failed and failed[0].reason.startswith("IMU drift"), failed
    assert not _drifting("paper")


def test_a_docked_chaser_lands_straight_down() -> None:
    start = {"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))}
    full = Script(start, guard=GuardSettings(clear_before_landing=True))
    full.step(2)
    assert full.phase("d1") == "docked" and isinstance(full.all_commands[-1].action, Go), "MARVIN-Z flies out first"
    paper = Script(start, guard=GuardSettings(clear_before_landing=True), guidance="paper")
    out = paper.step(2)
    assert paper.phase("d1") == "docked"
    assert [type(c.action) for c in out.commands] == [Land]


def test_the_service_reports_which_additions_run(caplog: pytest.LogCaptureFixture) -> None:
    class _Bus:
        def publisher(self, *_args: object, **_kwargs: object) -> object:
            return None

        def subscribe(self, *_args: object, **_kwargs: object) -> None:
            return None

    for mode, on in (("paper", 0.0), ("full", 1.0)):
        health = Health()
        ctx = type(
            "Ctx",
            (),
            {
                "config": ApfConfig(lab="x", instance="t", plot_dir="", guidance=mode),
                "clock": ManualClock(),
                "stop": threading.Event(),
                "bus": _Bus(),
                "keys": Keys("x"),
                "health": health,
                "log": logging.getLogger("apf-mode-test"),
            },
        )()
        with caplog.at_level(logging.INFO, logger="apf-mode-test"):
            ApfService(ctx)  # type: ignore[arg-type]
        gauges = health.snapshot()[3]
        assert {f: gauges[f"feature_{f}"] for f in FEATURES} == dict.fromkeys(FEATURES, on)
        assert gauges["feature_heading_compensation"] == 1.0
        assert f"guidance {mode}: panel_guard {'on' if on else 'off'}" in caplog.text


def test_model_settings_other_than_the_chaser_filter_are_the_paper_s_own() -> None:
    custom = ModelSettings(inflation=1.5, mirror="always", chaser_exclusion_m=0.3)
    paper = GuidanceSettings(model=custom, guidance="paper")
    assert paper.model == ModelSettings(
        inflation=1.5, mirror="always", chaser_exclusion_m=0.0, fragile_repulsive=False, check_at_face=False
    )


def _repulsive(mode: str, geometry: MockupGeometry) -> np.ndarray:
    """The repulsive nodes of one cycle's model of the mock-up as `geometry` builds it."""
    guidance = Guidance(GuidanceSettings(guidance=mode), itertools.count(1))
    guidance.start("m", ["d1"], 0.0)
    guidance.on_observation(mockup_observation(geometry), 1.0)
    out = guidance.cycle(1.0)
    assert out.model is not None
    return out.model.repulsive


def test_only_solar_panels_are_repulsive_nodes() -> None:
    # The paper's field: panels repulsive, bodies attractive; antennas and thrusters "not used".
    bare = MockupGeometry(with_antenna=False, with_thruster=False)
    dressed = MockupGeometry(with_antenna=True, with_thruster=True)
    assert len(_repulsive("full", dressed)) > len(_repulsive("full", bare)) > 0
    assert len(_repulsive("paper", dressed)) == len(_repulsive("paper", bare)) > 0
    np.testing.assert_allclose(_repulsive("paper", dressed), _repulsive("paper", bare))


def _shifted(observation: TargetObservation, dx_m: float) -> TargetObservation:
    """The observation with every point moved dx_m along APF x."""
    detections = [
        msgspec.structs.replace(d, points=[TargetPoint(p.x_m + dx_m, p.y_m, p.z_m, p.valid) for p in d.points])
        for d in observation.detections
    ]
    return msgspec.structs.replace(observation, detections=detections)


def _centroid_after_a_far_frame(mode: str) -> np.ndarray:
    """The centroid guidance flies on after one frame of the body 0.6 m away from the frames before it."""
    guidance = Guidance(GuidanceSettings(guidance=mode), itertools.count(1))
    guidance.start("m", ["d1"], 0.0)
    for k in range(4):
        guidance.on_observation(mockup_observation(seq=k, stamp_ns=k), 0.5 * k)
        guidance.cycle(0.5 * k)
    guidance.on_observation(_shifted(mockup_observation(seq=9, stamp_ns=9), 0.6), 2.0)
    out = guidance.cycle(2.0)
    assert out.model is not None
    return out.model.centroid - _CENTROID


def test_the_centroid_is_each_frame_s_own() -> None:
    # MARVIN-Z's gate ignores a frame 0.6 m off (a box on a drone); the paper rebuilds the target each cycle.
    assert np.linalg.norm(_centroid_after_a_far_frame("full")) < 0.05
    np.testing.assert_allclose(_centroid_after_a_far_frame("paper"), [0.6, 0.0, 0.0], atol=0.05)


def test_a_reversal_is_not_a_stuck_cycle() -> None:
    # The paper's stuck chaser is one whose field is too weak for a minimum move, not one that rocks.
    counts = {}
    for mode in ("full", "paper"):
        settings = GuidanceSettings(guidance=mode).mission
        chaser = ChaserProgress(chaser_id="d1", dt_s=0.25, phase="approaching")
        for sign in (1, -1, 1, -1):
            go, _ = field_move(chaser, np.array([20 * sign, 0, 0, 100]), True, np.zeros(3), 0.0, settings)
            assert go is not None and go.x_cm == 20 * sign
        counts[mode] = chaser.stuck_cycles
    assert counts == {"full": 3, "paper": 0}


def test_paper_runs_believe_every_mocap_sample() -> None:
    # The paper took OptiTrack's broadcast as it came; the lab's jump gate and 10 s confirmation are MARVIN-Z's.
    assert tracker_settings("full")["track"] == {"confirm_frames": 600, "v_max_mps": 1.5, "max_jump_m": 0.3}
    paper = tracker_settings("paper")["track"]
    assert paper == {"confirm_frames": 1, "acquire_frames": 1, "v_max_mps": 1e6, "max_jump_m": 100.0}
    env = {
        mode: service_env("tracker_bridge", "lab", Path("."), CampaignOptions(out_dir=Path("."), guidance=mode))
        for mode in ("full", "paper")
    }
    assert env["full"]["MARVIN_TRACK_CONFIRM_FRAMES"] == "600"
    assert env["paper"]["MARVIN_TRACK_CONFIRM_FRAMES"] == "1"
    assert LabMocap(1, "", 12.5, "paper").core.settings.track.v_max_mps == PAPER_TRACKER_TRACK.v_max_mps
    assert LabMocap(1, "", 12.5).core.settings.track.v_max_mps == TRACKER_TRACK.v_max_mps


def test_the_paper_mode_monte_carlo_flies_a_test_to_its_end() -> None:
    result = run_closed_loop(scenario_for(1, faults="none"), guidance_mode="paper", max_s=120.0)
    assert result.error == ""
    assert {d.outcome for d in result.drones} <= {"docked", "failed", "inspection_orbit"}
    # The paper's own checker docks it (the truth, at the face, judges the figure elsewhere).
    assert any(d.guidance_outcome == "docked" for d in result.drones)
