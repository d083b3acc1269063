"""marvin-apf settings: a few service leaves and one section per guidance concern, each the very settings
object its core reads (`[mission]`, `[gains]`, `[model]`, `[command]`, `[centroid]`, `[guard]`, `[drift]`,
`[fusion]`, `[motion]`, `[ports]`, `[final]`, and `[checkpoint]`, the mission a restart resumes; env
`MARVIN_MISSION_T_FAIL_S`, flag `--mission.t-fail-s`)."""

from __future__ import annotations

import msgspec

from services.apf.centroid import CentroidSettings
from services.apf.checkpoint import CheckpointSettings
from services.apf.drift import DriftSettings
from services.apf.field import Gains
from services.apf.final_approach import FinalApproachSettings
from services.apf.fusion import FusionSettings
from services.apf.guard import GuardSettings
from services.apf.integrate import CommandSettings
from services.apf.mission import MissionSettings
from services.apf.model import ModelSettings
from services.apf.motion import MotionSettings
from services.apf.ports import PortSettings
from services.apf.settings import GuidanceMode, GuidanceSettings
from services.common.config import ChunkId, ConfigError, RuntimeConfig


class ApfConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    """APF guidance: observations + chaser states + drone status -> drone commands and mission events."""

    guidance: GuidanceMode = "full"
    """`paper`: the paper's algorithm alone as a baseline (Eq. 1-3, the target model, the docking checker
    with its freeze, landing, the inspection orbit); guard.enabled, guard.clear_before_landing,
    drift.enabled, the chaser filter (model.chaser_exclusion_m), antennas and thrusters as repulsive
    nodes (model.fragile_repulsive), the gated centroid filter (centroid.filtered), ports.moving,
    mission.reversal_is_stuck, the final approach (final.enabled), the docking check at the face
    (model.check_at_face) and the fusion of several cameras beyond concatenation are then off whatever
    they say. `full`: MARVIN-Z. What stays on in both is `settings.PAPER_KEEPS`, each with why (the
    first: every Go turned into the drone's body frame by its mocap heading, the Tello's interface)."""
    chaser_ids: list[ChunkId] = msgspec.field(default_factory=lambda: ["d1", "d2", "d3"])
    """Used when a MissionControl start names no chasers, and by auto_start."""
    auto_start: bool = False
    """Start a mission at once (deployments without an orchestrator)."""
    plot_dir: str = "runs/apf"
    """Figure 9 PNGs go here (`<mission_id>.png`); empty = no plot."""
    record_guidance: bool = True
    """Publish a GuidanceRecord every cycle."""
    mission: MissionSettings = MissionSettings()
    gains: Gains = Gains()
    model: ModelSettings = ModelSettings()
    command: CommandSettings = CommandSettings()
    centroid: CentroidSettings = CentroidSettings()
    guard: GuardSettings = GuardSettings()
    drift: DriftSettings = DriftSettings()
    fusion: FusionSettings = FusionSettings()
    motion: MotionSettings = MotionSettings()
    ports: PortSettings = PortSettings()
    final: FinalApproachSettings = FinalApproachSettings()
    checkpoint: CheckpointSettings = CheckpointSettings()


EXTRA_OVERRIDES = frozenset(
    {"mission_timeout_s", "stuck_timeout_s", "stuck_cycles", "t_stale_s", "t_fail_s", "takeoff_timeout_s"}
)
"""The `mission` settings a MissionControl's `extra` may override (numbers only), e.g. {"mission_timeout_s": 120}."""


def guidance_settings(
    config: ApfConfig, preset: str | msgspec.UnsetType | None = None, extra: dict[str, float] | None = None
) -> GuidanceSettings:
    """The core settings of one mission: the config's sections as they are, the mission section with the
    MissionControl's preset and extra; ConfigError naming the key for a bad override. `preset` None or
    unset (a MissionControl that names none): the configured one."""
    mission = msgspec.structs.asdict(config.mission)
    mission["preset"] = preset or config.mission.preset
    for key, value in (extra or {}).items():
        if key not in EXTRA_OVERRIDES:
            raise ConfigError(f"MissionControl.extra: Expected one of {sorted(EXTRA_OVERRIDES)}, got {key!r}")
        mission[key] = int(value) if key == "stuck_cycles" else float(value)
    try:
        # Through convert, so an override meets the same checks as the configured value.
        checked = msgspec.convert(mission, MissionSettings)
    except msgspec.ValidationError as exc:
        raise ConfigError(f"MissionControl.extra: {exc}") from None
    return GuidanceSettings(
        gains=config.gains,
        model=config.model,
        command=config.command,
        mission=checked,
        centroid=config.centroid,
        guard=config.guard,
        drift=config.drift,
        fusion=config.fusion,
        motion=config.motion,
        ports=config.ports,
        final=config.final,
        guidance=config.guidance,
    )


__all__ = ["EXTRA_OVERRIDES", "ApfConfig", "guidance_settings"]
