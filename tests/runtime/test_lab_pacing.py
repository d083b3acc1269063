"""The simulated lab's pacing: a stall costs simulated time, never a sprint the services cannot follow.

The stepper's real time (`sim.lab`'s `time.monotonic` and `time.sleep`) is a `StepperTime` here: it moves
only when the stepper sleeps to hold its pace and when a test's step hook says the step took long (a
loaded machine). The pacing is then a function of the steps alone and the figures below are exact,
however loaded the machine that runs the test is.
"""

from __future__ import annotations

import math
import threading
import time
import uuid
from collections.abc import Iterator

import pytest

import sim.lab
from services.common.config import RuntimeConfig
from sim.lab import MAX_HOLD_S, PACE_DOWN, PACE_UP_FRACTION, PACE_UP_PERIOD_S, SimLab
from sim.world import World

pytestmark = pytest.mark.integration

STEP_S = 0.01


class StepperTime:
    """`time` as sim.lab's stepper sees it: `monotonic` reads `now`, `sleep` moves it on at once."""

    def __init__(self) -> None:
        self.now = 0.0
        self.reads = 0

    def monotonic(self) -> float:
        self.reads += 1
        return self.now

    def sleep(self, seconds: float) -> None:
        self.now += max(0.0, seconds)

    def spend(self, seconds: float) -> None:
        """The step being run took this much real time."""
        self.now += seconds


@pytest.fixture
def stepper_time(monkeypatch: pytest.MonkeyPatch) -> Iterator[StepperTime]:
    clock = StepperTime()
    monkeypatch.setattr(sim.lab, "time", clock)
    yield clock
    assert clock.reads > 0, "the stepper did not read StepperTime: sim.lab no longer paces on `time`"


def new_lab(rate: float) -> SimLab:
    return SimLab(World(), RuntimeConfig(lab=f"t{uuid.uuid4().hex[:8]}"), rate=rate, step_s=STEP_S)


def run_until(lab: SimLab, done: threading.Event, timeout_s: float = 60.0) -> None:
    """Run the lab until a hook sets `done`. Resumed before the stepper starts, so its first step is at
    StepperTime 0 and every run of a test takes the same steps."""
    lab.resume()
    lab.start()
    try:
        assert done.wait(timeout_s), f"the lab did not get there within {timeout_s} s of real time"
    finally:
        lab.close()


def test_after_a_stall_the_lab_does_not_sprint_to_catch_up(stepper_time: StepperTime) -> None:
    rate, stall_steps, window_s = 2.0, 20, 0.4
    lab = new_lab(rate)
    steps = 0
    marks: list[tuple[float, float]] = []  # (simulated, real) at the stall's end and window_s later
    done = threading.Event()

    def loaded_machine() -> None:
        nonlocal steps
        steps += 1
        if steps <= stall_steps:
            stepper_time.spend(0.02)  # 4x the 5 ms of real time a step may take at this rate
            if steps == stall_steps:
                marks.append((lab.time_s, stepper_time.now))
        elif not done.is_set() and stepper_time.now >= marks[0][1] + window_s:
            marks.append((lab.time_s, stepper_time.now))
            done.set()

    lab.step_hooks.append(loaded_machine)
    run_until(lab, done)
    (sim0, real0), (sim1, real1) = marks
    # The stall left 0.3 s of real-time debt: winning it back would put 0.6 simulated s into an instant
    # (3.5x over the window). Paced, the lab runs at `rate` at the most, to one step.
    assert (sim1 - sim0) / (real1 - real0) <= rate + STEP_S / window_s
    assert lab.slowdowns > 0


def test_a_lab_that_cannot_keep_up_lowers_its_pace_then_regains_it(stepper_time: StepperTime) -> None:
    rate, slow_until_s = 4.0, 1.5
    lab = new_lab(rate)
    seen: dict[str, float] = {}
    done = threading.Event()

    def machine() -> None:
        if stepper_time.now < slow_until_s:
            stepper_time.spend(0.01)  # 4x the 2.5 ms of real time a step may take at this rate
            return
        seen.setdefault("slowed", lab.effective_rate)
        if lab.effective_rate == rate and not done.is_set():
            seen["regained_after_s"] = stepper_time.now - slow_until_s
            done.set()

    lab.step_hooks.append(machine)
    run_until(lab, done)
    assert seen["slowed"] < rate / 2 and lab.slowdowns > 0
    # It creeps back by PACE_UP_FRACTION of `rate` each PACE_UP_PERIOD_S on time (each period ends on a step).
    creeps = math.ceil((rate - seen["slowed"]) / (PACE_UP_FRACTION * rate) - 1e-9)
    assert seen["regained_after_s"] <= creeps * (PACE_UP_PERIOD_S + STEP_S / seen["slowed"])


def test_time_stands_still_while_a_service_is_behind_then_goes_on(stepper_time: StepperTime) -> None:
    rate, behind_until_s, then_s = 4.0, 0.6, 0.3
    lab = new_lab(rate)
    while_behind: list[float] = []
    released: list[float] = []
    done = threading.Event()

    def service_behind() -> bool:
        behind = stepper_time.now < behind_until_s
        if behind:
            while_behind.append(lab.time_s)
        return behind

    def after() -> None:
        if stepper_time.now >= behind_until_s + then_s and not done.is_set():
            released.append(lab.time_s)
            done.set()

    lab.hold_checks.append(service_behind)
    lab.step_hooks.append(after)
    run_until(lab, done)
    assert len(while_behind) > 100 and set(while_behind) == {0.0} and lab.holds == 1
    # Then it goes on at the pace the hold lowered, or a little above as it creeps back up.
    assert PACE_DOWN * rate * then_s - STEP_S <= released[0] <= rate * then_s + STEP_S


def test_a_service_that_stays_behind_holds_time_only_for_a_while(stepper_time: StepperTime) -> None:
    rate, then_s = 4.0, 0.5
    lab = new_lab(rate)
    seen: list[tuple[float, float]] = []  # (real, simulated) at every hold check
    after: list[float] = []
    done = threading.Event()

    def service_down() -> bool:  # a service that is down, not slow
        seen.append((stepper_time.now, lab.time_s))
        return True

    def later() -> None:
        if stepper_time.now >= MAX_HOLD_S + then_s and not done.is_set():
            after.append(lab.time_s)
            done.set()

    lab.hold_checks.append(service_down)
    lab.step_hooks.append(later)
    run_until(lab, done)
    held = [sim_s for real_s, sim_s in seen if real_s < MAX_HOLD_S]
    assert len(held) > 100 and set(held) == {0.0} and lab.holds == 1
    moved_at = min(real_s for real_s, sim_s in seen if sim_s > 0.0)
    assert MAX_HOLD_S <= moved_at <= MAX_HOLD_S + 2 * STEP_S / (PACE_DOWN * rate)  # at its first step or two
    assert after[0] >= PACE_DOWN * rate * then_s - STEP_S
    assert lab.slowdowns == 0  # the held time is no debt: it must not also lower the pace


def test_a_lab_that_steps_back_to_back_waits_for_the_front_ends_it_woke(
    stepper_time: StepperTime, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The Tello and NatNet front-ends read the world under the lab's lock between steps. A stepper that
    is behind steps again at once, and an unfair lock let it take the lock straight back: one campaign's
    drone status and mocap frames both went quiet for 1.1 s while the clock ran on. So a stepper that is
    behind first waits until every sleeper its last step woke has left its sleep."""
    # SETTLE_S bounds that wait so that a front-end the OS has descheduled cannot stop the world; lifted,
    # the wait itself is under test, and a busy machine can only make the test slower.
    monkeypatch.setattr(sim.lab, "SETTLE_S", 30.0)
    lab = new_lab(400.0)
    period_s, wanted_reads = 0.02, 100
    read_at: list[float] = []  # simulated time of every read
    woken_but_asleep: list[float] = []  # simulated time of every step taken while a woken sleeper slept on
    stop, done = threading.Event(), threading.Event()

    def behind() -> None:
        stepper_time.spend(0.002)  # 80x the 25 us a step may take at this rate: always behind
        # Under the clock's lock: a sleeper that enters `sleep` already due leaves it inside the same hold.
        with lab.clock._cond:
            if any(due <= lab.clock.now_ns() for due in lab.clock._deadlines):
                woken_but_asleep.append(lab.time_s)
        if lab.time_s > 3 * wanted_reads * period_s:  # a starved reader: give up, the assertions say why
            done.set()

    def front_end() -> None:  # the Tello simulator's tick loop: sleep in simulated time, then read
        while lab.clock.sleep(period_s, stop):
            with lab.lock:
                read_at.append(lab.time_s)
            if len(read_at) >= wanted_reads:
                done.set()

    def renderer() -> None:  # the synthetic camera: Python work that wants the GIL, not the lock
        while not stop.is_set():
            until = time.perf_counter() + 0.002
            while time.perf_counter() < until:
                pass

    lab.step_hooks.append(behind)
    threads = [threading.Thread(target=f, daemon=True) for f in (front_end, renderer)]
    for thread in threads:
        thread.start()
    try:
        run_until(lab, done)
    finally:
        stop.set()
        for thread in threads:
            thread.join(timeout=5.0)
    # Without the wait the stepper steps on while the front-end it woke still waits for the GIL: thousands
    # of such steps, and the front-end reads a few times in all.
    assert woken_but_asleep == [], f"{len(woken_but_asleep)} steps taken while a woken front-end slept on"
    assert len(read_at) >= wanted_reads


def test_a_real_time_lab_never_holds_nor_slows_and_wins_lost_time_back(stepper_time: StepperTime) -> None:
    """At rate 1 the lab is the real lab: late software does not stop the world's time."""
    lab = new_lab(1.0)
    lab.hold_checks.append(lambda: True)  # a paced lab would stand still for MAX_HOLD_S here
    stalls = 0
    caught_up: list[float] = []
    done = threading.Event()

    def stall_then_watch() -> None:
        nonlocal stalls
        if stalls < 5:
            stalls += 1
            stepper_time.spend(0.1)  # 0.5 s of real time for 0.05 simulated s
        elif lab.time_s >= 1.0 and not done.is_set():
            caught_up.append(stepper_time.now)
            done.set()

    lab.step_hooks.append(stall_then_watch)
    run_until(lab, done)
    assert lab.holds == 0 and lab.slowdowns == 0 and lab.effective_rate == 1.0
    assert lab.max_lag_s >= 0.45  # the stall was seen as lag, not hidden by slowing the clock
    # Simulated time catches the wall clock up at once after the stall: 1 simulated s at 1 s of real time.
    # A paced lab holds for MAX_HOLD_S and then runs at a lowered pace: 2.5 s at the least.
    assert caught_up[0] <= 1.0 + STEP_S, f"1 simulated s took {caught_up[0]:.2f} s of real time"
