"""The simulated lab in one process: one World, its lock, the master clock, and the device front-ends.

The stepping thread advances the world by `step_s` of simulated time, then the ManualClock that
every front-end sleeps on, and publishes ClockTick so services started with `clock=bus` follow it.
Pacing holds simulated time to `rate` x real time; a machine that cannot keep up runs slower
(simulated time stays consistent, nothing is skipped). It never sprints to win back lost time, and
when the stepping falls behind it lowers its own pace (`effective_rate`, x0.8 each time) and then
creeps back (+5 % of `rate` per quarter second on time): the services share the machine and their
work grows with simulated time, so a lab that runs flat out starves them: catch-up bursts age the APF's
mocap fixes past whole moves (read as IMU drift) and starve the drones' status (read as a lost link).
`hold_checks` go further: while one says a service the lab waits for is behind (the campaign watches
the gateway's drone status), simulated time stands still, for at most MAX_HOLD_S of real time per
stretch, so a service that is really down is still seen to be down.

At `rate` <= 1 the lab is real time, as the real lab is: it never slows, never holds, and a stepper that
fell behind steps back to back until simulated time has caught up with the wall clock (the real world does
not wait for late software). `max_lag_s` says how far behind it ever was; figures worth reporting are
measured this way.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from typing import Protocol

from schemas.system import ClockTick
from services.common.clock import ManualClock
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from sim.world import World

log = logging.getLogger("marvin.sim.lab")


class Frontend(Protocol):
    """A simulated device speaking a real wire protocol (Tello UDP, NatNet, RGB-D frames)."""

    def start(self) -> None: ...

    def close(self) -> None: ...


MAX_PACING_DEBT_S = 0.05
"""Real seconds the stepping may fall behind its pace before it slows down instead of catching up."""
PACE_DOWN = 0.8
PACE_UP_PERIOD_S = 0.25
PACE_UP_FRACTION = 0.05
MIN_PACE_FRACTION = 0.05
"""The slowest pace, as a fraction of `rate`."""
SETTLE_S = 0.01
"""Real seconds a stepper that is behind waits, at most, for the front-ends its last step woke."""
LAG_EPISODE_S = 0.1
"""Real seconds behind its pace that count a stretch as a lag episode (`lag_episodes`)."""
MAX_HOLD_S = 1.5
"""Real seconds simulated time may stand still for one stretch of a hold check saying "behind"."""


def real_time_at(rate: float) -> bool:
    """Whether a lab paced to `rate` runs at real time: no slowing, no holds, lost time won back."""
    return rate <= 1.0


class SimLab:
    """Owns the world and the clock; front-ends are added before `start` and closed with the lab."""

    def __init__(
        self,
        world: World,
        config: RuntimeConfig,
        *,
        rate: float = 1.0,
        step_s: float = 0.01,
        tick_period_s: float = 0.01,
    ) -> None:
        if not 0.01 <= rate <= 1000.0:
            raise ValueError(f"Expected rate in [0.01, 1000], got {rate}")
        if step_s <= 0 or tick_period_s < step_s:
            raise ValueError(f"Expected 0 < step_s <= tick_period_s, got {step_s} and {tick_period_s}")
        self.world = world
        self.lock = threading.RLock()
        self.clock = ManualClock()
        self.rate = rate
        self.effective_rate = rate
        """The pace the stepping holds now: `rate`, or less while the machine cannot keep up."""
        self.slowdowns = 0
        self.real_time = real_time_at(rate)
        """Real time: no slowing, no holds, lost time won back (see the module docstring)."""
        self.max_lag_s = 0.0
        """The most real seconds simulated time was ever behind its pace (real time: the machine's lag)."""
        self.lag_episodes = 0
        """Times simulated time fell more than LAG_EPISODE_S behind its pace (counted once per stretch)."""
        self._lagging = False
        self.step_s = step_s
        self.tick_every = max(1, round(tick_period_s / step_s))
        self.context: ServiceContext[RuntimeConfig] = ServiceContext("sim", config, clock=self.clock)
        self.frontends: list[Frontend] = []
        self.step_hooks: list[Callable[[], None]] = []
        """Callables run under the lock after every step (the campaign's truth recorder)."""
        self.hold_checks: list[Callable[[], bool]] = []
        """Asked before every step: True while a service the lab waits for is behind simulated time."""
        self.holds = 0
        self._running = threading.Event()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._entered = False

    def add(self, frontend: Frontend) -> Frontend:
        self.frontends.append(frontend)
        return frontend

    def open(self) -> SimLab:
        """Opens the bus (front-ends that publish need it) without starting time."""
        if not self._entered:
            self.context.__enter__()
            self._entered = True
            self._tick_pub = self.context.bus.publisher(self.context.keys.clock(), ClockTick, express=True)
        return self

    def start(self) -> None:
        self.open()
        for frontend in self.frontends:
            frontend.start()
        self._thread = threading.Thread(target=self._run, name="sim-step", daemon=True)
        self._thread.start()

    def resume(self) -> None:
        self._running.set()

    def pause(self) -> None:
        self._running.clear()

    @property
    def time_s(self) -> float:
        return self.clock.now_s()

    def _publish_tick(self) -> None:
        tick = ClockTick(header=self._tick_pub.header(), sim_time_ns=self.clock.now_ns(), rate=self.effective_rate)
        self._tick_pub.put(tick)

    def _run(self) -> None:
        steps = 0
        anchor_real = time.monotonic()
        anchor_sim = self.clock.now_s()
        hold_since: float | None = None
        hold_spent = False  # this stretch already stood still for MAX_HOLD_S: let time go on
        while not self._stop.is_set():
            behind = not self.real_time and any(check() for check in self.hold_checks)
            if behind and not hold_spent:
                now_real = time.monotonic()
                if hold_since is None:
                    hold_since = now_real
                    self.holds += 1
                    self._lower_pace()
                if now_real - hold_since < MAX_HOLD_S:
                    time.sleep(0.002)
                    continue
                hold_spent = True
                # The held time is no debt to win back: counted as one, it would also lower the pace.
                anchor_real, anchor_sim = time.monotonic(), self.clock.now_s()
                log.warning("a service is still behind after %.1f s of held time; time goes on", MAX_HOLD_S)
            if not behind and (hold_since is not None or hold_spent):
                hold_since, hold_spent = None, False
                anchor_real, anchor_sim = time.monotonic(), self.clock.now_s()
            if not self._running.is_set():
                self._publish_tick()  # paused services still see time (standing still)
                self._running.wait(0.1)
                anchor_real, anchor_sim = time.monotonic(), self.clock.now_s()
                continue
            with self.lock:
                self.world.step(self.step_s)
                for hook in self.step_hooks:
                    hook()
            self.clock.advance(self.step_s)
            steps += 1
            if steps % self.tick_every == 0:
                self._publish_tick()
            now_real = time.monotonic()
            ahead_s = (self.clock.now_s() - anchor_sim) / self.effective_rate - (now_real - anchor_real)
            if ahead_s > -LAG_EPISODE_S:
                self._lagging = False
            elif not self._lagging:
                self._lagging = True
                self.lag_episodes += 1
            if ahead_s > 0:
                time.sleep(ahead_s)
                if self.effective_rate < self.rate and now_real - anchor_real > PACE_UP_PERIOD_S:
                    self.effective_rate = min(self.rate, self.effective_rate + PACE_UP_FRACTION * self.rate)
                    anchor_real, anchor_sim = time.monotonic(), self.clock.now_s()
            else:
                # Behind: step again, but first let the front-ends this step woke leave their sleep and
                # take the world lock. The lock is not fair: without waiting, this thread takes it
                # straight back, and the drones' state and the mocap frames can stall for a second.
                self.clock.settle(SETTLE_S)
                self.max_lag_s = max(self.max_lag_s, -ahead_s)
                if ahead_s < -MAX_PACING_DEBT_S and not self.real_time:
                    self._lower_pace()
                    self.slowdowns += 1
                    anchor_real, anchor_sim = time.monotonic(), self.clock.now_s()

    def _lower_pace(self) -> None:
        self.effective_rate = max(MIN_PACE_FRACTION * self.rate, self.effective_rate * PACE_DOWN)

    def close(self) -> None:
        self._stop.set()
        self._running.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        for frontend in reversed(self.frontends):
            try:
                frontend.close()
            except Exception:
                log.exception("front-end close failed")
        if self._entered:
            self.context.__exit__(None, None, None)
            self._entered = False

    def __enter__(self) -> SimLab:
        self.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()


def run_world(
    world: World, lock: threading.RLock, clock: ManualClock, dt_s: float, rate: float, stop: threading.Event
) -> None:
    """Step the world at `dt_s` simulated seconds, paced to `rate` x real time, until `stop`
    (the stepper of a single device run on its own; SimLab is the whole lab's)."""
    period = dt_s / rate
    next_wall = time.monotonic()
    while not stop.is_set():
        with lock:
            world.step(dt_s)
        clock.advance(dt_s)
        next_wall += period
        pause = next_wall - time.monotonic()
        if pause > 0:
            stop.wait(pause)
        else:
            clock.settle(SETTLE_S)  # let the front-ends take the world lock (see SimLab._run)
            if pause < -MAX_PACING_DEBT_S:
                next_wall = time.monotonic()


def serve(
    world: World, lock: threading.RLock, clock: ManualClock, *, dt_s: float, rate: float, duration_s: float
) -> None:
    """Step the world until `duration_s` real seconds have passed (0: until Ctrl-C); the caller has
    started its front-end and closes it afterwards."""
    stop = threading.Event()
    stepper = threading.Thread(target=run_world, args=(world, lock, clock, dt_s, rate, stop), daemon=True)
    stepper.start()
    try:
        if duration_s > 0:
            stop.wait(duration_s)
        else:
            while not stop.wait(0.5):
                pass
    except KeyboardInterrupt:
        pass
    finally:
        stop.set()
        stepper.join(timeout=2.0)
