"""Reliability checks during a campaign run: kill -9 a service and restart it, flood every topic
with malformed payloads. Scheduled on simulated time. Kills are driven by the runner's hook, every 0.2 s
of real time; the flood is sent by the lab's stepper after each step, `flood_hz` per simulated second, so
its size follows simulated time however loaded the machine is (a thread of its own starved on a busy one).

    kill:<service>@<t>[+<down>]   kill -9 at simulated second t, restart `down` s later (default 3)
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sim.campaign.processes import SERVICE_MODULES

log = logging.getLogger("marvin.chaos")


@dataclass
class Kill:
    service: str
    at_s: float
    down_s: float = 3.0
    killed_at_s: float | None = None
    restarted_at_s: float | None = None


def parse_kills(text: str) -> list[Kill]:
    kills = []
    for item in filter(None, (p.strip() for p in text.split(","))):
        kind, _, rest = item.partition(":")
        service, _, when = rest.partition("@")
        at, _, down = when.partition("+")
        if kind != "kill" or service not in SERVICE_MODULES or not at:
            raise ValueError(f"Expected kill:<{'|'.join(SERVICE_MODULES)}>@<t>[+<down>], got {item!r}")
        kills.append(Kill(service, float(at), float(down) if down else 3.0))
    return kills


@dataclass
class Chaos:
    """The runner's `chaos` hook. Simulated time is read from the lab; actions happen in real time."""

    kills: list[Kill] = field(default_factory=list)
    flood_hz: float = 0.0
    seed: int = 0
    flood_sent: int = 0
    _flood_lab: Any = None
    _flood_step: Callable[[], None] | None = None

    def __call__(self, run) -> None:
        now = run.lab.time_s if run.lab is not None else 0.0
        for kill in self.kills:
            service = run.services.services.get(kill.service) if run.services else None
            if service is None:
                continue
            if kill.killed_at_s is None and now >= kill.at_s:
                service.kill()
                kill.killed_at_s = now
                log.warning("chaos: kill -9 %s at t=%.1f s", kill.service, now)
            elif kill.restarted_at_s is None and kill.killed_at_s is not None and now >= kill.killed_at_s + kill.down_s:
                service.restart()
                kill.restarted_at_s = now
                log.warning("chaos: restarted %s at t=%.1f s", kill.service, now)
        if self.flood_hz > 0 and self._flood_step is None and run.lab is not None:
            self._start_flood(run.lab)

    def _start_flood(self, lab) -> None:
        from schemas.registry import TOPICS

        rng = np.random.default_rng(self.seed)
        session, prefix = lab.context.session, lab.context.keys.prefix
        keys = [
            prefix
            + "/"
            + "/".join(("d1" if c == "*" and i < 2 else "cam0" if c == "*" else c) for i, c in enumerate(t.pattern))
            for t in TOPICS
        ]
        publishers = [session.declare_publisher(k) for k in keys]
        period_ns = round(1e9 / self.flood_hz)
        due_ns = lab.clock.now_ns() + period_ns

        def flood_step() -> None:  # on the stepper, after each step: every payload due by the step's end
            nonlocal due_ns
            end_ns = lab.clock.now_ns() + round(lab.step_s * 1e9)
            while due_ns <= end_ns:
                payload = rng.bytes(int(rng.integers(0, 300)))
                if rng.random() < 0.3:  # valid msgpack of the wrong shape, not only noise
                    payload = b"\x82\xa6header\xc0\xa3seq\xa3bad"
                try:
                    publishers[int(rng.integers(len(publishers)))].put(payload)
                except Exception:
                    log.warning("chaos: the flood could not publish; it stops", exc_info=True)
                    due_ns = 2**63  # never due again (removing the hook here would skip the next one)
                    return
                self.flood_sent += 1
                due_ns += period_ns

        with lab.lock:
            lab.step_hooks.append(flood_step)
        self._flood_lab, self._flood_step = lab, flood_step

    def reset(self) -> None:
        """Arm every drill again for the next test (the runner calls it as each test starts)."""
        self.close()
        for kill in self.kills:
            kill.killed_at_s = kill.restarted_at_s = None
        self._flood_step = None

    def close(self) -> None:
        """Stop the flood (its hook leaves the lab's steps)."""
        lab, step = self._flood_lab, self._flood_step
        if lab is not None and step is not None:
            with lab.lock:
                if step in lab.step_hooks:
                    lab.step_hooks.remove(step)
        self._flood_lab = None
