"""`guidance = paper`: the paper's algorithm alone, MARVIN-Z's additions off, on the same inputs as `full`."""

from __future__ import annotations

import itertools
import logging
import threading

import numpy as np
import pytest

from schemas.keys import Keys
from schemas.mission import Failed
from schemas.tello import Go, Land
from services.apf.config import ApfConfig, guidance_settings
from services.apf.drift import DriftSettings
from services.apf.guard import GuardSettings
from services.apf.guidance import Guidance, GuidanceSettings
from services.apf.model import ModelSettings
from services.apf.service import ApfService
from services.common.clock import ManualClock
from services.common.config import ConfigError, build_parser, load_config
from services.common.health import Health
from tests.apf.scene import flown_apf_m, status
from tests.apf.test_guard import _moving, _seen_with_phantom, frozen_next_to_a_panel
from tests.apf.test_mission import PORT, Script, goes

pytestmark = pytest.mark.integration

FEATURES = (
    "panel_guard",
    "clear_before_landing",
    "chaser_filter",
    "dock_check_at_face",
    "drift_check",
    "camera_fusion",
    "moving_ports",
    "final_approach",
)


def test_the_setting_is_read_from_env_and_flags_and_paper_turns_the_additions_off_in_one_place() -> None:
    assert ApfConfig().guidance == "full"
    full = guidance_settings(ApfConfig())
    assert full.features() == {**dict.fromkeys(FEATURES, True), "heading_compensation": True}
    paper = guidance_settings(load_config(ApfConfig, [], env={"MARVIN_GUIDANCE": "paper"}))
    assert paper.guidance == "paper"
    assert paper.features() == {**dict.fromkeys(FEATURES, False), "heading_compensation": True}
    # The additions' own settings say on; `paper` wins over them.
    flag = guidance_settings(load_config(ApfConfig, ["--guidance", "paper", "--guard.enabled", "true"]))
    assert not flag.guard.enabled and flag.model.chaser_exclusion_m == 0.0 and not flag.drift.enabled
    assert flag.mission == full.mission and flag.gains == full.gains, "the algorithm itself is untouched"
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
        guidance.on_observation(_seen_with_phantom(position, 0.05), 1.0)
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
    assert paper.model == ModelSettings(inflation=1.5, mirror="always", chaser_exclusion_m=0.0, check_at_face=False)
