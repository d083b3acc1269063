"""A campaign test's result records, judged by the truth: per chaser (`DroneResult`) and per test
(`TestResult`), as `result.json` and the summaries write them, and `build_result`, which makes one from
the APF's MissionSummary, the truth recorder and the docking judge. Both run loops build theirs here: the
campaign's (sim.campaign.runner) and the in-process Monte Carlo's (sim.campaign.montecarlo).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

from schemas.mission import MissionSummary
from sim.campaign.judge import CrashRecord, DockingJudge, DockTruth, first_crashes, judged_outcome
from sim.campaign.scenarios import DRONE_IDS, Scenario
from sim.campaign.truth import TruthRecorder


@dataclass
class DroneResult:
    id: str
    outcome: str
    """By the truth: docked only when guidance said so and the world agrees (sim.campaign.judge)."""
    reason: str = ""
    time_to_dock_s: float | None = None
    min_sep_m: float | None = None
    min_panel_m: float | None = None
    guidance_outcome: str = ""
    """What the APF's MissionSummary said (empty: as `outcome`, for results built by hand)."""
    guidance_reason: str = ""
    truth: DockTruth | None = None
    """The world at guidance's Docked event, None when guidance never docked this chaser."""
    crash: str = ""
    """What the chaser crashed into, if it did (a crash after its dock leaves it docked)."""

    @property
    def disagrees(self) -> bool:
        """The truth's word differs from guidance's: a dock it does not confirm, or a crash guidance called
        something else (an inspection orbit, "down on its own", unfinished)."""
        return (self.guidance_outcome, self.guidance_reason) != (self.outcome, self.reason)

    def to_json(self) -> dict:
        out = {k: v for k, v in vars(self).items() if k != "truth"}
        return {**out, "truth": self.truth.to_json() if self.truth is not None else None}


@dataclass
class TestResult:
    test: int
    layout: str
    yaw_dps: float
    faults: list[str]
    drones: list[DroneResult]
    contacts: list[str]
    sim_duration_s: float
    wall_s: float
    paper_outcome: list[str]
    messages_recorded: int = 0
    service_restarts: dict[str, int] = field(default_factory=dict)
    lab_holds: int = 0
    """Times the lab stood still for a late drone status or mocap frame (sim/lab.py hold_checks)."""
    lab_slowdowns: int = 0
    """Times the lab's stepping fell behind and lowered its pace."""
    lab_max_lag_s: float = 0.0
    """The most real seconds the lab's clock was ever behind its pace."""
    lab_lag_episodes: int = 0
    """Stretches in which the lab's clock fell more than 0.1 s behind its pace (sim.lab.LAG_EPISODE_S)."""
    observation_ages_s: list[float] = field(default_factory=list)
    """Per move the gateway sent: how old the newest observation behind it was as its datagram left."""
    mocap_ages_s: list[float] = field(default_factory=list)
    """Likewise for the moved drone's mocap fix."""
    error: str = ""
    pitch_dps: float = 0.0
    roll_dps: float = 0.0
    cameras: dict[str, dict] | None = None
    """Per camera, over the mission: frames rendered per simulated second, the skipped ones, and its vision
    service's observations per simulated second (the campaign only; the Monte Carlo has no frames)."""
    target_motion: dict | None = None
    """The estimate against the truth (sim.campaign.motion.MotionRecorder.summary; the campaign only)."""

    def to_json(self) -> dict:
        return {
            "test": self.test,
            "layout": self.layout,
            "yaw_dps": self.yaw_dps,
            "faults": self.faults,
            "drones": [d.to_json() for d in self.drones],
            "disagreements": self.disagreements(),
            "contacts": self.contacts,
            "sim_duration_s": round(self.sim_duration_s, 2),
            "wall_s": round(self.wall_s, 2),
            "paper_outcome": self.paper_outcome,
            "messages_recorded": self.messages_recorded,
            "service_restarts": self.service_restarts,
            "lab_holds": self.lab_holds,
            "lab_slowdowns": self.lab_slowdowns,
            "lab_max_lag_s": round(self.lab_max_lag_s, 3),
            "lab_lag_episodes": self.lab_lag_episodes,
            "command_input_age_s": input_age_summary(self.observation_ages_s, self.mocap_ages_s),
            "error": self.error,
            "pitch_dps": self.pitch_dps,
            "roll_dps": self.roll_dps,
            **({"cameras": self.cameras} if self.cameras is not None else {}),
            **({"target_motion": self.target_motion} if self.target_motion is not None else {}),
        }

    @property
    def tumbling(self) -> bool:
        return self.pitch_dps != 0.0 or self.roll_dps != 0.0

    def disagreements(self) -> list[dict]:
        """Every chaser guidance calls docked and the truth does not, with the truth's reason."""
        return [
            {"drone": d.id, "guidance": d.guidance_outcome, "truth": d.outcome, "reason": d.reason}
            for d in self.drones
            if d.disagrees
        ]


def input_age_summary(observation_ages_s: list[float], mocap_ages_s: list[float]) -> dict:
    """p50 and p99 of the input ages of the moves sent (seconds), and how many moves they cover."""

    def stats(ages: list[float]) -> dict:
        if not ages:
            return {"moves": 0, "p50": None, "p99": None}
        ordered = sorted(ages)
        p50, p99 = (round(ordered[min(len(ordered) - 1, int(q * len(ordered)))], 3) for q in (0.5, 0.99))
        return {"moves": len(ordered), "p50": p50, "p99": p99}

    return {"observation": stats(observation_ages_s), "mocap": stats(mocap_ages_s)}


def build_result(
    scenario: Scenario,
    summary: MissionSummary | None,
    truth: TruthRecorder,
    *,
    sim_duration_s: float,
    wall_s: float,
    judge: DockingJudge,
    error: str = "",
    missing_reason: str = "no summary",
    crashes: Iterable[CrashRecord] | None = None,
) -> TestResult:
    """A test's result judged by the truth: what the APF's summary says is kept as guidance's word, the
    outcome is the judge's (a dock the world does not confirm, or any crash before it, fails the chaser);
    separations and contacts are the truth recorder's. `crashes`: crash records (None: the truth recorder's
    world's, `World.crashes`)."""
    outcomes = {c.chaser_id: c for c in summary.chasers} if summary else {}
    crashed = first_crashes(truth.crashes if crashes is None else crashes)
    drones = []
    for drone_id in DRONE_IDS:
        said = outcomes.get(drone_id)
        guidance_outcome = said.outcome if said else "unfinished"
        guidance_reason = said.reason if said else missing_reason
        dock, crash = judge.docks.get(drone_id), crashed.get(drone_id)
        outcome, reason = judged_outcome(guidance_outcome, guidance_reason, dock, crash)
        drones.append(
            DroneResult(
                id=drone_id,
                outcome=outcome,
                reason=reason,
                time_to_dock_s=_rounded(said.time_to_dock_s) if said and outcome == "docked" else None,
                min_sep_m=_rounded(truth.min_pair_m.get(drone_id)),
                min_panel_m=_rounded(truth.min_panel_m.get(drone_id)),
                guidance_outcome=guidance_outcome,
                guidance_reason=guidance_reason,
                truth=dock,
                crash=crash.what if crash is not None else "",
            )
        )
    return TestResult(
        test=scenario.test,
        layout=scenario.layout,
        yaw_dps=scenario.yaw_dps,
        faults=[f.label() for f in scenario.faults],
        drones=drones,
        contacts=list(truth.contacts),
        sim_duration_s=sim_duration_s,
        wall_s=wall_s,
        paper_outcome=list(scenario.paper_outcome),
        error=error,
        pitch_dps=scenario.pitch_dps,
        roll_dps=scenario.roll_dps,
    )


def _rounded(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else round(float(value), 3)
