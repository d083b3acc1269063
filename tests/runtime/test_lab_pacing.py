"""The simulated lab's pacing: a stall costs simulated time, never a sprint the services cannot follow."""

from __future__ import annotations

import time

from services.common.config import RuntimeConfig
from sim.lab import MAX_HOLD_S, SimLab
from sim.world import World


def test_after_a_stall_the_lab_does_not_sprint_to_catch_up() -> None:
    rate, stall_steps = 2.0, 20
    lab = SimLab(World(), RuntimeConfig(lab="pacing"), rate=rate, step_s=0.01)
    steps = 0
    stall_end: list[tuple[float, float]] = []

    def loaded_machine() -> None:
        nonlocal steps
        steps += 1
        if steps <= stall_steps:
            time.sleep(0.02)  # 4x the 5 ms of real time a step may take at this rate
            if steps == stall_steps:
                stall_end.append((lab.time_s, time.monotonic()))

    lab.step_hooks.append(loaded_machine)
    with lab:
        lab.resume()
        time.sleep(0.4 + stall_steps * 0.02)
        sim_now, real_now = lab.time_s, time.monotonic()
    ((sim0, real0),) = stall_end
    # The stall left 0.3 s of real-time debt: winning it back would put 0.6 simulated s into an instant.
    assert (sim_now - sim0) / (real_now - real0) < rate * 1.25


def test_a_lab_that_cannot_keep_up_lowers_its_pace_then_regains_it() -> None:
    rate = 4.0
    lab = SimLab(World(), RuntimeConfig(lab="pacing"), rate=rate, step_s=0.01)
    slow = True

    def machine() -> None:
        if slow:
            time.sleep(0.01)  # 4x the 2.5 ms of real time a step may take at this rate

    lab.step_hooks.append(machine)
    with lab:
        lab.resume()
        time.sleep(1.5)
        slowed = lab.effective_rate
        slow = False
        deadline = time.monotonic() + 10.0
        while lab.effective_rate < rate and time.monotonic() < deadline:
            time.sleep(0.05)
        regained = lab.effective_rate
    assert slowed < rate / 2 and lab.slowdowns > 0
    assert regained == rate


def test_time_stands_still_while_a_service_is_behind_then_goes_on() -> None:
    behind = True
    lab = SimLab(World(), RuntimeConfig(lab="pacing"), rate=4.0, step_s=0.01)
    lab.hold_checks.append(lambda: behind)
    with lab:
        lab.resume()
        time.sleep(0.3)
        held_at = lab.time_s
        time.sleep(0.3)
        still_held = lab.time_s
        behind = False
        time.sleep(0.3)
        released = lab.time_s
    assert held_at == still_held == 0.0 and lab.holds == 1
    assert released > 0.2


def test_a_service_that_stays_behind_holds_time_only_for_a_while() -> None:
    lab = SimLab(World(), RuntimeConfig(lab="pacing"), rate=4.0, step_s=0.01)
    lab.hold_checks.append(lambda: True)  # a service that is down, not slow
    with lab:
        lab.resume()
        time.sleep(MAX_HOLD_S * 0.5)
        during = lab.time_s
        time.sleep(MAX_HOLD_S * 0.5 + 0.5)
        after = lab.time_s
    assert during == 0.0 and after > 0.0 and lab.holds == 1
