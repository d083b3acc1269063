"""GuidanceSettings: everything one mission's guidance core reads, with the one place `guidance = "paper"`
turns MARVIN-Z's additions off. A leaf of the APF: the guidance core and its steps (field_step, target_input)
import it, it imports only their settings sections."""

from __future__ import annotations

from typing import Literal

import msgspec

from services.apf.centroid import CentroidSettings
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

GuidanceMode = Literal["full", "paper"]


class GuidanceSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """Everything one mission's guidance core reads; the APF service assembles it from its config sections."""

    gains: Gains = Gains()
    model: ModelSettings = ModelSettings()
    command: CommandSettings = CommandSettings()
    mission: MissionSettings = MissionSettings()
    w: float = 0.0
    """Orbital rate for the Hill term (0 in the lab, which is not in orbit)."""
    w_dot: float = 0.0
    """Its rate of change."""
    centroid: CentroidSettings = CentroidSettings()
    guard: GuardSettings = GuardSettings()
    drift: DriftSettings = DriftSettings()
    fusion: FusionSettings = FusionSettings()
    motion: MotionSettings = MotionSettings()
    ports: PortSettings = PortSettings()
    final: FinalApproachSettings = FinalApproachSettings()
    guidance: GuidanceMode = "full"
    """`full`: MARVIN-Z. `paper`: the paper's algorithm alone, as a baseline: Eq. 1-3, the target model,
    the docking checker with its freeze, landing and the inspection orbit. Its field has the classes the
    paper's had and no others: "the APF algorithm updates its repulsive points (solar panels) and
    attractive points (bodies)"; antennas and thrusters the detector "can be used for ... but these
    components are not used in the current article". Off whatever `guard`, `model`, `centroid`, `drift`,
    `ports` and `mission` say (applied here, once): the panel guard and the way out before landing, the
    chaser filter, antennas and thrusters as repulsive nodes, the gated centroid filter (the paper
    rebuilds the target every cycle), the drift monitor, the fusion of several cameras beyond
    concatenation, the moving ports, the final approach and the docking check at the face (the paper's checker
    measures at its inflated nodes), and "a reversal is stuck". The motion estimate still runs and is
    published, for the figures. What stays on in both, because a real lab needs it (`PAPER_KEEPS`): each
    Go turned into the drone's body frame by its mocap heading (the Tello's command interface), one
    command in flight per drone, the failure rules that land a chaser, a timed-out Go judged by the
    mocap, no move below the floor margin, and the keep-alive of held chasers (a Tello lands itself
    after 15 s without a command)."""

    def __post_init__(self) -> None:
        if self.guidance == "paper":
            # The one place `paper` overrides MARVIN-Z's additions; everything downstream reads the result.
            replace, force = msgspec.structs.replace, msgspec.structs.force_setattr
            force(self, "guard", replace(self.guard, enabled=False, clear_before_landing=False))
            force(
                self, "model", replace(self.model, chaser_exclusion_m=0.0, fragile_repulsive=False, check_at_face=False)
            )
            force(self, "centroid", replace(self.centroid, filtered=False))
            force(self, "drift", replace(self.drift, enabled=False))
            force(self, "ports", replace(self.ports, moving=False))
            force(self, "final", replace(self.final, enabled=False))
            force(self, "mission", replace(self.mission, reversal_is_stuck=False))
        elif self.guidance != "full":
            raise ValueError(f"Expected guidance 'full' or 'paper', got {self.guidance!r} - at GuidanceSettings")

    @property
    def centroid_m(self) -> tuple[float, float, float]:
        """The configured centroid (`centroid.position_m`)."""
        return self.centroid.position_m

    def features(self) -> dict[str, bool]:
        """The effective switches of what MARVIN-Z adds to the paper (after `guidance`), for logs and health;
        those in PAPER_KEEPS are on in both modes."""
        return {
            "panel_guard": self.guard.enabled,
            "clear_before_landing": self.guard.enabled and self.guard.clear_before_landing,
            "chaser_filter": self.model.chaser_exclusion_m > 0,
            "fragile_repulsive": self.model.fragile_repulsive,
            "centroid_filter": self.centroid.filtered,
            "dock_check_at_face": self.model.check_at_face,
            "drift_check": self.drift.enabled,
            "camera_fusion": self.guidance == "full",
            "moving_ports": self.ports.moving and self.motion.enabled,
            "final_approach": self.final.enabled,
            "reversal_is_stuck": self.mission.reversal_is_stuck,
            **dict.fromkeys(PAPER_KEEPS, True),
        }


PAPER_KEEPS: dict[str, str] = {
    "heading_compensation": "a Tello flies `go` in its body frame and its heading drifts (no compass): turning "
    "each move by the mocap heading is the command interface, not part of the algorithm",
    "one_command_in_flight": "a Tello ignores commands while it moves: the next Go waits for the last one's "
    "reply (or pending_timeout_s)",
    "failure_rules": "lost link, tracking, battery, command errors and a drone down on its own land a chaser "
    "or close its record; they steer nothing, and a real lab cannot fly without them",
    "timeout_judged_by_mocap": "a timed-out Go counts as a drone error only when the mocap shows the drone did "
    "not fly it: a lost `ok` on a lossy link is the radio's fault, not the drone's",
    "floor_clearance": "no move takes a drone below 0.3 m (integrate.MIN_HEIGHT_CM): the field knows no floor, "
    "a Tello's downward positioning works from 0.3 m up, and one flown into the floor is down",
    "hover_keepalive": "a chaser held by the freeze gets a keep-alive before a Tello's 15 s auto-land: the "
    "paper's freeze assumes the held drones stay in the air",
}
"""MARVIN-Z additions on in `paper` mode too, each with why a real lab needs it (README, docs/decisions/0010)."""
