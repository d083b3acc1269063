"""The mission state machine on scripted inputs: docking freeze, inspection orbit, holds, failures."""

from __future__ import annotations

import itertools

import msgspec
import numpy as np
import pytest

from schemas.mission import Docked, Failed, Frozen, Hold, InspectionOrbit, MissionSummary, PhaseChanged
from schemas.tello import CommandReply, Go, Land, Stop, Takeoff
from schemas.vision import TargetObservation
from services.apf.drift import DriftSettings
from services.apf.guidance import CycleOutput, Guidance
from services.apf.integrate import CommandSettings
from services.apf.mission import MissionSettings
from services.apf.settings import GuidanceSettings
from tests.apf.scene import chaser_states, header, mockup_observation, status

PORT = np.array([0.25, 0.0, 0.0])
"""The +x docking port as the check measures it: the body face centre (ModelSettings.check_at_face)."""
FAR = {"d1": (2.0, 0.0, -0.5), "d2": (-2.0, 0.5, -0.5), "d3": (0.5, -2.0, -1.0)}


class Script:
    """Drives a Guidance with hand-set positions at 0.25 s per cycle; replies `ok` to every command.

    The hand-set drones never fly the moves they confirm, which is exactly what the drift monitor
    exists to catch, so it is off here (tests/apf/test_drift.py covers it).
    """

    def __init__(self, positions=None, *, mission: MissionSettings | None = None, command=None, **kw) -> None:
        kw.setdefault("drift", DriftSettings(enabled=False))
        settings = GuidanceSettings(mission=mission or MissionSettings(), command=command or CommandSettings(), **kw)
        self.guidance = Guidance(settings, itertools.count(100))
        self.positions = {k: np.array(v, dtype=float) for k, v in (positions or FAR).items()}
        self.now = 0.0
        self.flying = dict.fromkeys(self.positions, True)
        self.observation: TargetObservation | None = mockup_observation()
        self.outputs: list[CycleOutput] = []
        self.start = self.guidance.start("m1", list(self.positions), 0.0)
        self.all_commands = list(self.start.commands)
        self.reply(self.start)

    def reply(self, out: CycleOutput, outcome: str = "ok", detail: str = "") -> None:
        for c in out.commands:
            message = CommandReply(
                header=header(), drone_id=c.drone_id, command_id=c.command_id, outcome=outcome, detail=detail
            )
            self.guidance.on_reply(message, self.now)

    def feed(self) -> None:
        g = self.guidance
        if self.observation is not None:
            g.on_observation(self.observation, self.now)
        g.on_chasers(chaser_states(self.positions), self.now)
        for cid, flying in self.flying.items():
            g.on_status(status(cid, flying=flying), self.now)

    def step(self, n: int = 1, *, feed: bool = True, reply: bool = True) -> CycleOutput:
        for _ in range(n):
            self.now += 0.25
            if feed:
                self.feed()
            out = self.guidance.cycle(self.now)
            self.outputs.append(out)
            self.all_commands += out.commands
            if reply:
                self.reply(out)
        return out

    def events(self, kind=None) -> list:
        found = [e for out in self.outputs for e in out.events]
        return [e for e in found if kind is None or isinstance(e, kind)]

    def phase(self, cid: str) -> str:
        return self.guidance.chasers[cid].phase


def goes(out: CycleOutput) -> dict[str, Go]:
    return {c.drone_id: c.action for c in out.commands if isinstance(c.action, Go)}


def test_start_takes_off_every_chaser_and_waits_for_flying() -> None:
    script = Script()
    assert [type(c.action) for c in script.start.commands] == [Takeoff] * 3
    script.flying = dict.fromkeys(script.positions, False)
    out = script.step()
    assert not goes(out) and script.phase("d1") == "waiting"
    script.flying["d1"] = True
    out = script.step()
    assert script.phase("d1") == "approaching" and set(goes(out)) == {"d1"}


def test_docking_freezes_the_others_then_lands_the_docked_chaser() -> None:
    script = Script({**FAR, "d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    out = script.step()
    assert script.phase("d1") == "docking"
    assert not goes(out), "everyone is frozen while d1 docks"
    assert script.events(Frozen)[0] == Frozen(by="d1", chaser_ids=["d2", "d3"])
    assert {c.phase for c in out.chasers if c.chaser_id != "d1"} == {"frozen"}
    out = script.step()  # n_dock = 2 (paper preset)
    assert script.phase("d1") == "docked"
    assert [e.chaser_id for e in script.events(Docked)] == ["d1"]
    # Docked 0.55 m from the target's axis, inside the 1.21 m circle its panel tips sweep (with the
    # clearance): it flies out along +x before it lands, straight down, past where any part can be.
    departure = goes(out)["d1"]
    assert departure.x_cm == round((np.hypot(0.15, 0.85) + 0.35 + 0.01 - (PORT[0] + 0.3)) * 100)
    assert departure.y_cm == departure.z_cm == 0
    assert not any(isinstance(c.action, Land) for c in out.commands)
    assert {"d2", "d3"} <= set(goes(out)), "the others move again at once"
    assert script.events(Frozen)[-1] == Frozen(by="d1", chaser_ids=[])
    script.positions["d1"] = script.positions["d1"] + np.array([departure.x_cm / 100, 0.0, 0.0])
    out = script.step()
    assert [type(c.action) for c in out.commands if c.drone_id == "d1"] == [Land]
    script.flying["d1"] = False
    script.positions["d1"] = PORT + np.array((0.3, 0.0, 1.0))
    out = script.step()
    assert set(goes(out)) == {"d2", "d3"}
    assert script.guidance.occupied == {}, "lab mode: the port is free once the docked drone has left"


def _dock_mid_move(**kw) -> tuple[Script, CycleOutput]:
    """d1 sent a move on its way in and never answered (still flying it) docks: the cycle it docks in."""
    script = Script({"d1": (1.5, 0.0, -0.2)}, **kw)
    assert "d1" in goes(script.step(reply=False))
    script.positions["d1"] = PORT + np.array((0.3, 0.0, 0.0))
    script.step(2, reply=False)
    assert script.phase("d1") == "docked"
    docked = [o for o in script.outputs if any(isinstance(e, Docked) for e in o.events)]
    assert len(docked) == 1
    return script, docked[0]


def test_a_chaser_that_docks_mid_move_is_stopped_then_departs() -> None:
    script, docked = _dock_mid_move()
    assert [type(c.action) for c in docked.commands if c.drone_id == "d1"] == [Stop]
    assert script.guidance.halted_at_dock == 1
    script.reply(docked)  # the stop answered: d1 is idle, and departs
    assert any(c.drone_id == "d1" for c in script.step().commands)


def test_a_chaser_docking_while_idle_gets_no_stop() -> None:
    script = Script({"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    script.step(2)
    assert script.phase("d1") == "docked"
    assert not any(isinstance(c.action, Stop) for c in script.all_commands)


def test_paper_guidance_does_not_stop_a_chaser_that_docks_mid_move() -> None:
    script, docked = _dock_mid_move(guidance="paper")
    assert [type(c.action) for c in docked.commands if c.drone_id == "d1"] == [Land]  # the paper's landing
    assert script.guidance.halted_at_dock == 0


def test_newer_preset_needs_ten_cycles_within_0_3_m() -> None:
    script = Script({"d1": tuple(PORT + np.array((0.35, 0, 0)))}, mission=MissionSettings(preset="newer"))
    script.step(3)
    assert script.phase("d1") == "approaching"
    script.positions["d1"] = PORT + np.array((0.25, 0, 0))
    script.flying["d1"] = True
    script.step(9)
    assert script.phase("d1") == "docking"
    script.step()
    assert script.phase("d1") == "docked"


def test_leaving_the_docking_range_resets_the_count() -> None:
    script = Script({"d1": tuple(PORT + np.array((0.3, 0, 0)))}, mission=MissionSettings(preset="newer"))
    script.step(5)
    script.positions["d1"] = PORT + np.array((0.6, 0, 0))
    script.step()
    assert script.phase("d1") == "approaching" and script.guidance.chasers["d1"].dock_cycles == 0


def test_stuck_streak_starts_an_inspection_orbit_doubles_dt_and_ends_there() -> None:
    mission = MissionSettings(stuck_cycles=4, stuck_timeout_s=5.0)
    script = Script({"d1": (1.5, 0.0, -0.5)}, mission=mission, command=CommandSettings(deadband_m=5.0))
    script.step(3)
    assert script.phase("d1") == "approaching"
    script.step()
    assert script.phase("d1") == "inspection_orbit"
    assert script.events(InspectionOrbit) == [InspectionOrbit(chaser_id="d1", stuck_cycles=4, dt_s=0.5)]
    script.step(4)
    assert script.guidance.chasers["d1"].dt_s == 1.0
    script.step(30)
    summary = script.events(MissionSummary)[-1]
    assert [(c.chaser_id, c.outcome) for c in summary.chasers] == [("d1", "inspection_orbit")]
    assert isinstance(script.all_commands[-1].action, Land), "land_at_end"
    assert not script.guidance.running


def test_movement_ends_the_inspection_orbit_and_resets_dt() -> None:
    mission = MissionSettings(stuck_cycles=2)
    script = Script({"d1": (1.5, 0.0, -0.5)}, mission=mission, command=CommandSettings(deadband_m=5.0))
    script.step(2)
    assert script.phase("d1") == "inspection_orbit" and script.guidance.chasers["d1"].dt_s == 0.5
    script.positions["d1"] = np.array([1.0, 0.0, -0.5])
    script.step()
    assert script.phase("d1") == "approaching" and script.guidance.chasers["d1"].dt_s == 0.25


def test_stale_observation_holds_and_fresh_ones_resume() -> None:
    script = Script({"d1": (1.5, 0.0, -0.5)})
    assert goes(script.step())
    script.observation = None  # the camera goes quiet
    script.step(4)  # 1 s: still fresh at the edge
    out = script.step()
    assert not goes(out)
    assert script.events(Hold) == [Hold(reason="no target observation for more than 1.0 s", held=True)]
    script.observation = mockup_observation()
    out = script.step()
    assert goes(out) and script.events(Hold)[-1].held is False


def test_observation_without_a_body_holds_with_a_clear_reason() -> None:
    script = Script({"d1": (1.5, 0.0, -0.5)})
    obs = mockup_observation()
    script.observation = msgspec.structs.replace(obs, detections=[d for d in obs.detections if d.part != "body"])
    out = script.step()
    assert not goes(out)
    assert "body" in script.events(Hold)[0].reason


def test_stale_tracking_is_not_flown_on_and_then_fails() -> None:
    script = Script({"d1": (1.5, 0.0, -0.5), "d2": (-1.5, 0.0, -0.5)})
    script.step()
    g = script.guidance
    for _ in range(14):
        script.now += 0.25
        g.on_observation(mockup_observation(), script.now)
        g.on_chasers(chaser_states({"d1": script.positions["d1"]}, valid=False), script.now)
        g.on_chasers(chaser_states({"d2": script.positions["d2"]}), script.now)
        for cid in ("d1", "d2"):
            g.on_status(status(cid), script.now)
        out = g.cycle(script.now)
        assert "d1" not in goes(out)
        script.reply(out)
        script.outputs.append(out)
    failed = script.events(Failed)
    assert failed == [Failed(chaser_id="d1", reason="lost tracking")]
    assert any(c.drone_id == "d1" and isinstance(c.action, Land) for out in script.outputs for c in out.commands)


@pytest.mark.parametrize(
    ("status_kw", "reason"),
    [({"battery": 5}, "battery low (5 %)"), ({"link_up": False}, "drone link down")],
)
def test_battery_and_link_failures(status_kw, reason) -> None:
    script = Script({"d1": (1.5, 0.0, -0.5)})
    g = script.guidance
    for _ in range(16):
        script.now += 0.25
        g.on_observation(mockup_observation(), script.now)
        g.on_chasers(chaser_states(script.positions), script.now)
        g.on_status(status("d1", **status_kw), script.now)
        script.outputs.append(g.cycle(script.now))
    assert script.events(Failed) == [Failed(chaser_id="d1", reason=reason)]
    assert script.events(MissionSummary)[0].chasers[0].outcome == "failed"


def test_drone_error_replies_fail_the_chaser() -> None:
    script = Script({"d1": (1.5, 0.0, -0.5)})
    g = script.guidance
    for _ in range(2):
        script.reply(script.step(reply=False), "error", "error No valid imu")
    script.step()
    del g
    assert script.events(Failed) == [Failed(chaser_id="d1", reason="drone error (error: error No valid imu)")]


def test_busy_or_unanswered_drones_are_not_commanded_and_ids_increase() -> None:
    script = Script({"d1": (1.5, 0.0, -0.5)})
    g = script.guidance
    script.now += 0.25
    script.feed()
    first = goes(g.cycle(script.now))
    assert "d1" in first
    script.now += 0.25
    script.feed()
    assert not goes(g.cycle(script.now)), "no reply yet: the last go is still in flight"
    g.on_status(
        status("d1", busy=False, last_command_id=max(c.command_id for c in script.all_commands) + 1), script.now
    )
    script.now += 0.25
    g.on_observation(mockup_observation(), script.now)
    g.on_status(status("d1", busy=True), script.now)
    assert not goes(g.cycle(script.now)), "busy drone"
    script.step(3)
    ids = [c.command_id for c in script.all_commands]
    assert ids == sorted(set(ids))


def test_orbit_mode_keeps_ports_taken_and_the_rest_orbit() -> None:
    at_ports = {
        "d1": tuple(PORT + np.array((0.2, 0, 0))),
        "d2": tuple(-PORT - np.array((0.2, 0, 0))),
        "d3": (0.0, 1.8, -1.5),
    }
    script = Script(at_ports, mission=MissionSettings(mode="orbit"))
    script.step(3)
    assert script.phase("d1") == script.phase("d2") == "docked"
    assert not any(isinstance(c.action, Land) and c.drone_id in ("d1", "d2") for c in script.all_commands[:-3])
    summary = script.events(MissionSummary)[0]
    outcomes = {c.chaser_id: (c.outcome, c.reason) for c in summary.chasers}
    assert outcomes["d3"] == ("inspection_orbit", "every docking port is taken")


def test_zero_chasers_end_at_once_and_abort_lands_everyone() -> None:
    g = Guidance(GuidanceSettings(), itertools.count(1))
    out = g.start("empty", [], 0.0)
    assert out.finished and out.events == [MissionSummary(mission_id="empty", duration_s=0.0, chasers=[])]
    script = Script()
    script.step()
    out = script.guidance.abort(script.now)
    assert sorted(c.drone_id for c in out.commands if isinstance(c.action, Land)) == ["d1", "d2", "d3"]
    summary = out.events[-1]
    assert {c.outcome for c in summary.chasers} == {"unfinished"} and summary.chasers[0].reason == "aborted"
    assert script.guidance.cycle(script.now + 1).commands == []


def test_phase_changes_are_reported() -> None:
    script = Script({"d1": tuple(PORT + np.array((0.3, 0, 0)))})
    script.step(2)
    phases = [(e.previous, e.phase) for e in script.events(PhaseChanged)]
    assert phases == [("waiting", "approaching"), ("approaching", "docking"), ("docking", "docked")]


def test_an_observation_that_arrives_after_a_newer_capture_is_dropped_until_that_one_is_stale() -> None:
    guidance = Guidance(GuidanceSettings(), itertools.count(1))
    newer = mockup_observation(seq=8, stamp_ns=2_000_000_000)
    guidance.on_observation(newer, 10.0)
    guidance.on_observation(mockup_observation(seq=7, stamp_ns=1_980_000_000), 10.01)  # its inference ran longer
    assert guidance.observations["cam0"] == (newer, 10.0) and guidance.late_observations == 1
    guidance.on_observation(mockup_observation(camera_id="cam1", seq=1, stamp_ns=5), 10.02)  # another camera
    assert set(guidance.observations) == {"cam0", "cam1"}
    restarted = mockup_observation(seq=0, stamp_ns=1_000)  # the vision service restarted on a new clock
    guidance.on_observation(restarted, 10.0 + guidance.settings.mission.t_stale_s + 0.01)
    assert guidance.observations["cam0"][0] is restarted and guidance.late_observations == 1


def test_a_reply_or_status_naming_a_command_id_never_issued_does_not_end_the_wait() -> None:
    script = Script({"d1": (1.5, 0.0, -0.5)})
    progress = script.guidance.chasers["d1"]
    script.guidance.chasers["d1"].pending_id = pending = script.guidance.last_issued_id
    bogus = CommandReply(header=header(), drone_id="d1", command_id=2**63, outcome="ok")
    script.guidance.on_reply(bogus, script.now)
    assert progress.pending_id == pending
    script.guidance.on_reply(msgspec.structs.replace(bogus, command_id=pending), script.now)
    assert progress.pending_id is None


def test_the_mission_ends_only_once_the_last_docked_chaser_has_flown_out_and_been_told_to_land() -> None:
    script = Script({"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    script.step()
    script.step(reply=False)
    assert script.phase("d1") == "docked" and not script.events(MissionSummary)
    departure = script.all_commands[-1]
    assert isinstance(departure.action, Go) and departure.action.x_cm > 0
    out = script.step(reply=False)
    assert not out.commands and not script.events(MissionSummary), "waits for the move to end"
    script.reply(CycleOutput(commands=[departure]))
    script.positions["d1"] = script.positions["d1"] + np.array([departure.action.x_cm / 100, 0.0, 0.0])
    out = script.step()
    assert [type(c.action) for c in out.commands] == [Land]
    assert [s.chasers[0].outcome for s in script.events(MissionSummary)] == ["docked"]


def test_a_docked_chaser_that_never_reaches_a_clear_spot_lands_after_at_most_three_moves() -> None:
    # The hand-set drone never flies its moves: it stays inside the swept circle.
    script = Script({"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    script.step(8)
    moves = [c.action for c in script.all_commands if c.drone_id == "d1" and isinstance(c.action, Go)]
    assert len(moves) == 3 and isinstance(script.all_commands[-1].action, Land), "not hovering for ever"
    assert script.events(MissionSummary)


def test_without_clear_before_landing_a_docked_chaser_lands_at_once() -> None:
    from services.apf.guard import GuardSettings

    script = Script({"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))}, guard=GuardSettings(clear_before_landing=False))
    out = script.step(2)
    assert [type(c.action) for c in out.commands] == [Land]
    assert script.events(MissionSummary)


def test_two_chasers_docked_in_one_cycle_do_not_pick_landing_spots_side_by_side() -> None:
    # Monte Carlo (faults drawn, seed 0) run 76: d1 flew out to 0.24 m beside the column d3 was told
    # to land in, in the same cycle; neither knew of the other's choice.
    d1 = np.array([0.39, -0.1, 0.0])  # on the +x port, inside the 1.21 m circle the panels sweep
    d3 = np.array([1.3, -0.1, -0.6])  # outside it, 0.6 m higher: free to land where it is, alone
    script = Script({"d1": tuple(d1), "d3": tuple(d3)})
    for progress in script.guidance.chasers.values():
        progress.phase, progress.docked_port = "docked", 0
    out = script.step(reply=False)
    ends = {"d1": d1[:2], "d3": d3[:2]}
    for cid, go in goes(out).items():
        ends[cid] = ends[cid] + np.array([go.x_cm, -go.y_cm]) / 100
    assert isinstance(goes(out).get("d1"), Go), "d1 flies out first"
    assert np.linalg.norm(ends["d1"] - ends["d3"]) >= 0.5, out.commands


def test_one_invalid_mocap_frame_does_not_land_a_docked_chaser_inside_the_swept_circle() -> None:
    script = Script({"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    script.step()
    out = script.step()  # docked: the move out goes, and is confirmed
    assert isinstance(goes(out).get("d1"), Go)
    g = script.guidance
    script.now += 0.25
    g.on_chasers(chaser_states(script.positions, valid=False), script.now)  # still inside the circle
    out = g.cycle(script.now)
    assert not any(isinstance(c.action, Land) for c in out.commands), "landed on a glitch, inside the circle"
    # The mocap does not come back: once its last good fix is t_stale old nobody can steer round it
    # (a foil ghost: it hovered on at the port, and the next chaser flew into it). It lands at once.
    script.step(3, feed=False)  # the last good fix (the docked cycle, 0.5 s) is 1.0 s old: t_stale
    assert not any(isinstance(c.action, Land) for c in script.all_commands)
    script.step(1, feed=False)
    assert isinstance(script.all_commands[-1].action, Land)


def test_a_landed_chaser_s_spot_is_held_while_the_mocap_cannot_see_it() -> None:
    spot = np.array([1.25, 0.0, 1.0])  # d1 came down here, out of the +x port's way
    script = Script({"d1": tuple(spot), "d2": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    d1 = script.guidance.chasers["d1"]
    d1.phase, d1.docked_port, d1.landing_sent, d1.landing_spot = "docked", 0, True, (1.25, 0.0)
    script.flying["d1"] = False
    script.step()
    # d1 on the floor is hidden from Motive from now on: its track goes stale, its spot must not.
    del script.positions["d1"]
    script.now += 2.0
    out = script.step(reply=False)
    assert script.phase("d2") == "docked"
    go = goes(out)["d2"]
    end = (PORT + np.array((0.3, 0.0, 0.0)))[:2] + np.array([go.x_cm, -go.y_cm]) / 100
    assert np.linalg.norm(end - spot[:2]) >= 0.5


def test_a_chaser_whose_drone_lands_itself_while_guided_fails_instead_of_waiting_for_ever() -> None:
    """A Tello lands itself after 15 s without a command (or on a flat battery); its chaser, still
    'approaching', would otherwise wait for a drone that never flies again until the mission's timeout."""
    script = Script({"d1": (1.5, 0.0, -0.5), "d2": (-2.0, 0.5, -0.5)})
    script.step(4)
    assert script.phase("d1") == "approaching"
    script.flying["d1"] = False  # down on the floor, out of guidance's hands
    t_fail_s = script.guidance.settings.mission.t_fail_s
    script.step(int(t_fail_s / 0.25) - 1)
    assert not script.events(Failed)  # a status that blinks is no landing
    script.step(3)
    assert script.events(Failed) == [
        Failed(chaser_id="d1", reason="down on its own: the drone landed while it was guided")
    ]
    assert script.phase("d2") != "failed"
