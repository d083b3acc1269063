"""The campaign's live display: a table of every test's state and each chaser's phase (rich), redrawn
while a test runs. `--quiet` turns it off; the tests then print one line each instead."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

from sim.campaign.runner import TestRun
from sim.campaign.scenarios import DRONE_IDS

if TYPE_CHECKING:
    from rich.table import Table

REFRESH_S = 0.5
"""How often the table is redrawn from the tests' progress while one runs."""


def progress_table(runs: list[TestRun], started: float) -> Table:
    from rich.table import Table

    table = Table(title=f"MARVIN-Z campaign, {time.monotonic() - started:.0f} s")
    tumbling = any(run.scenario.tumbling for run in runs)
    for column in ("Test", "Layout", "Yaw/pitch/roll" if tumbling else "Yaw", "State", "Sim t", *DRONE_IDS):
        table.add_column(column)
    for run in runs:
        s = run.scenario
        table.add_row(
            str(s.test),
            s.layout,
            s.rates_label() if tumbling else f"{s.yaw_dps:g}",
            run.state,
            f"{run.sim_time_s:.0f} s" if run.state != "pending" else "",
            *(run.phases[d] for d in DRONE_IDS),
        )
    return table


class LiveProgress:
    """The table over `runs` (the campaign began at `started`, time.monotonic), shown from entry to
    exit; a no-op when disabled."""

    def __init__(self, runs: list[TestRun], started: float, *, enabled: bool) -> None:
        self._runs, self._started = runs, started
        self._live = None
        if enabled:
            from rich.live import Live

            self._live = Live(self._table(), refresh_per_second=2, transient=False)

    def _table(self) -> Table:
        return progress_table(self._runs, self._started)

    def update(self) -> None:
        if self._live is not None:
            self._live.update(self._table())

    def __enter__(self) -> LiveProgress:
        if self._live is not None:
            self._live.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        if self._live is not None:
            self._live.update(self._table())
            self._live.stop()
            print()

    @contextmanager
    def refreshing(self) -> Iterator[None]:
        """Redraw every REFRESH_S while the body (one test) runs: the test updates its TestRun from
        another thread's callbacks, and nothing else would redraw the table meanwhile."""
        self.update()
        if self._live is None:
            yield
            return
        done = threading.Event()

        def refresh() -> None:
            while not done.wait(REFRESH_S):
                self.update()

        refresher = threading.Thread(target=refresh, daemon=True)
        refresher.start()
        try:
            yield
        finally:
            done.set()
            refresher.join()


__all__ = ["LiveProgress", "progress_table"]
