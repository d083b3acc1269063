"""A feed that goes silent while its service restarts: the gateway (no drone status), the tracker bridge
(no mocap frame at all). Guidance holds, sends nothing on stale data, fails nobody within a supervisor's
restart, and carries on when the feed is back; it fails the chasers only after mission.t_outage_s."""

from __future__ import annotations

import msgspec
import numpy as np

from schemas.mission import Failed
from services.apf.mission import MissionSettings
from tests.apf.scene import chaser_states, mockup_observation, status
from tests.apf.test_mission import FAR, Script, goes

OUTAGE_S = 5.0
"""Longer than any supervisor's restart the drill makes (3 s down, about 1 s to start)."""


def silent(script: Script, seconds: float, *, statuses: bool, mocap: bool) -> list:
    """Cycles with the vision feed on and the named feeds off; the commands they sent, each with how long
    into the silence."""
    g, sent, began = script.guidance, [], script.now
    for _ in range(round(seconds / 0.25)):
        script.now += 0.25
        g.on_observation(mockup_observation(), script.now)
        if mocap:
            g.on_chasers(chaser_states(script.positions), script.now)
        if statuses:
            for cid in script.positions:
                g.on_status(status(cid), script.now)
        out = g.cycle(script.now)
        script.outputs.append(out)
        script.reply(out)
        sent += [(script.now - began, c) for c in out.commands]
    return sent


def test_a_gateway_restart_is_held_through_and_guidance_carries_on() -> None:
    script = Script(FAR)
    script.step(3)
    assert goes(script.outputs[-1]), "guided before the outage"
    sent = silent(script, OUTAGE_S, statuses=False, mocap=True)
    # Commands may still go out on the last status for t_stale; none after it.
    late = [c for after_s, c in sent if after_s > script.guidance.settings.mission.t_stale_s]
    assert late == [], f"commands sent to a silent gateway: {late}"
    assert not script.events(Failed)
    script.step(2)
    assert set(goes(script.outputs[-1])) | set(goes(script.outputs[-2])) == set(FAR), "guided again"


def test_a_gateway_silent_past_t_outage_fails_its_chasers() -> None:
    script = Script(FAR)
    script.step(2)
    t_outage_s = script.guidance.settings.mission.t_outage_s
    silent(script, t_outage_s - 0.5, statuses=False, mocap=True)
    assert not script.events(Failed)
    silent(script, 1.0, statuses=False, mocap=True)
    assert {e.chaser_id for e in script.events(Failed)} == set(FAR)
    assert {e.reason for e in script.events(Failed)} == {"no drone status"}


def test_a_tracker_restart_is_held_through_without_a_move() -> None:
    script = Script(FAR)
    script.step(3)
    sent = silent(script, OUTAGE_S, statuses=True, mocap=False)
    t_stale_s = script.guidance.settings.mission.t_stale_s
    assert not [c for after_s, c in sent if after_s > t_stale_s], "moves flown on stale mocap"
    assert not script.events(Failed), "a 5 s tracker outage is no lost tracking"
    script.step(2)
    assert goes(script.outputs[-1]) or goes(script.outputs[-2])


def test_a_tracker_silent_past_t_outage_fails_lost_tracking() -> None:
    script = Script(FAR)
    script.step(2)
    silent(script, script.guidance.settings.mission.t_outage_s + 0.5, statuses=True, mocap=False)
    assert {(e.chaser_id, e.reason) for e in script.events(Failed)} == {(c, "lost tracking") for c in FAR}


def test_frames_without_the_chaser_still_fail_it_after_t_fail() -> None:
    # The tracker is up and sends frames: the chaser itself is lost (occluded, out of the volume).
    script = Script(FAR, mission=MissionSettings(t_fail_s=3.0))
    script.step(2)
    g = script.guidance
    for _ in range(14):
        script.now += 0.25
        g.on_observation(mockup_observation(), script.now)
        g.on_chasers(chaser_states({"d1": script.positions["d1"]}, valid=False), script.now)
        g.on_chasers(chaser_states({k: v for k, v in script.positions.items() if k != "d1"}), script.now)
        for cid in script.positions:
            g.on_status(status(cid), script.now)
        out = g.cycle(script.now)
        script.outputs.append(out)
        script.reply(out)
    assert [e.chaser_id for e in script.events(Failed)] == ["d1"]


def test_a_restarted_gateway_ends_the_wait_for_the_command_it_lost() -> None:
    script = Script({"d1": FAR["d1"]})
    script.step(2)
    out = script.step(reply=False)  # a Go the gateway takes with it when it dies
    go = [c for c in out.commands if c.drone_id == "d1"]
    assert go and script.guidance.chasers["d1"].pending_id == go[0].command_id
    g = script.guidance
    # The old gateway had sent it (last_command_id = its id); the new one has sent nothing (-1).
    g.on_status(msgspec.structs.replace(status("d1"), last_command_id=go[0].command_id, busy=True), script.now)
    script.now += 4.0
    g.on_status(msgspec.structs.replace(status("d1"), last_command_id=-1), script.now)
    assert g.chasers["d1"].pending_id is None
    script.step()
    assert "d1" in goes(script.outputs[-1]), "guided at once, not after pending_timeout_s"
    assert np.isfinite(script.guidance.chasers["d1"].pending_since_s)
