"""The reliability drills' plan, without a lab: every test of a campaign gets the whole plan."""

from __future__ import annotations

import threading
import types

from services.common.clock import ManualClock
from sim.campaign.chaos import Chaos, parse_kills

STEP_S = 0.01


class _Service:
    def __init__(self) -> None:
        self.kills = self.restarts = 0

    def kill(self) -> None:
        self.kills += 1

    def restart(self) -> None:
        self.restarts += 1


class _Lab:
    """What the drills use of SimLab: its time, its steps' hooks, and a session that publishes nowhere."""

    def __init__(self) -> None:
        self.clock, self.lock, self.step_s = ManualClock(), threading.RLock(), STEP_S
        self.step_hooks: list = []
        self.puts = 0
        publisher = types.SimpleNamespace(put=self._put)
        session = types.SimpleNamespace(declare_publisher=lambda _key: publisher)
        self.context = types.SimpleNamespace(session=session, keys=types.SimpleNamespace(prefix="marvin/x"))

    def _put(self, _payload: bytes) -> None:
        self.puts += 1

    @property
    def time_s(self) -> float:
        return self.clock.now_s()

    def step(self) -> None:  # as SimLab._run: the hooks under the lock, then the clock
        with self.lock:
            for hook in list(self.step_hooks):
                hook()
        self.clock.advance(self.step_s)


def test_every_test_of_a_campaign_is_drilled_not_only_the_first() -> None:
    chaos = Chaos(kills=parse_kills("kill:apf@6+3"), flood_hz=200.0)
    for _test in range(3):
        chaos.reset()  # what run_test does as each test starts
        service, lab = _Service(), _Lab()
        run = types.SimpleNamespace(lab=lab, services=types.SimpleNamespace(services={"apf": service}))
        sent_before = chaos.flood_sent
        for _ in range(1200):  # 12 simulated s, the runner's hook every 0.2 s of it
            if round(lab.time_s / STEP_S) % 20 == 0:
                chaos(run)
            lab.step()
        assert (service.kills, service.restarts) == (1, 1)
        # 200 Hz of simulated time from the first call: every payload sent, none lost to a starved thread.
        assert chaos.flood_sent - sent_before == lab.puts == 200 * 12
        chaos.close()  # what run_test does as each test ends
        for _ in range(100):
            lab.step()
        assert lab.puts == 200 * 12 and lab.step_hooks == []
