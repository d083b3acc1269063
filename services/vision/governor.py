"""How many inferences may run at once: one per stream, and one more while inference leaves room for it.

A frame that arrives while its stream is still busy with a late inference waits for it; letting it
start beside the late one removes that wait, which pays where inference takes well under a frame period.
But two inferences sharing the cores each take about twice as long, so once that outlasts a frame period
the next frame arrives while both still run and they never part again: every frame pays a doubled
inference. The measurements behind the bar and the hold are in docs/decisions/0004.

So the extra inference is admitted only while the median inference that ran alone is under `share` of
the camera's frame period, as measured from the frames' sequence numbers and the submit clock. A
backstop watches for the locked state itself, `run` inferences in a row that each ran beside another,
and holds the extra one back for `hold` completions, twice as long on each trip up to `max_hold`, reset
after 10 x `hold` calm completions: the median cannot see that state, since nothing runs alone in it.
"""

from __future__ import annotations

import statistics
from collections import deque

SECOND_NS = 1_000_000_000
ROOM_SHARE = 0.6
"""The default `share`: a higher bar flaps between room and lock-in where inference sits near it
(docs/decisions/0004)."""


class JobsGovernor:
    """`limit`: inferences admitted now. Tell it of each `submitted` frame and each `completed` inference."""

    def __init__(
        self,
        streams: int,
        *,
        share: float = ROOM_SHARE,
        samples: int = 32,
        run: int = 8,
        hold: int = 600,
        max_hold: int = 36_000,
    ) -> None:
        if streams < 1:
            raise ValueError(f"Expected streams >= 1, got {streams}")
        if not 0.0 < share <= 1.0 or samples < 1 or run < 1 or hold < 1 or max_hold < hold:
            raise ValueError(
                "Expected 0 < share <= 1, samples >= 1, run >= 1 and 1 <= hold <= max_hold, got "
                f"{share}, {samples}, {run}, {hold}, {max_hold}"
            )
        self.streams = streams
        self._share = share
        self._samples = samples
        self._run = run
        self._hold = hold
        self._max_hold = max_hold
        self._next_hold = hold
        self._periods_ns: deque[float] = deque(maxlen=samples)
        self._alone_ns: deque[int] = deque(maxlen=samples)
        self._last: tuple[int, int] | None = None
        self._beside_in_a_row = 0
        self._held_for = 0
        self._calm = 0
        self.trips = 0

    @property
    def limit(self) -> int:
        period, alone = self.frame_period_ns, self.alone_inference_ns
        room = period is not None and alone is not None and alone < self._share * period
        return self.streams + 1 if room and not self._held_for else self.streams

    @property
    def held_for(self) -> int:
        """Completions left before the backstop lets the extra inference be admitted again."""
        return self._held_for

    @property
    def frame_period_ns(self) -> float | None:
        """Median wall time per camera frame over the last `samples` submits (None: not known yet)."""
        return statistics.median(self._periods_ns) if len(self._periods_ns) >= self._samples // 2 else None

    @property
    def alone_inference_ns(self) -> float | None:
        """Median latency of the last `samples` inferences that ran alone (None: not known yet)."""
        return statistics.median(self._alone_ns) if len(self._alone_ns) >= self._samples // 2 else None

    def submitted(self, seq: int, now_ns: int) -> None:
        """A frame's inference is starting. Frames the caller skipped count through `seq`; a gap over a
        second (a stalled or reopened camera) or a sequence that does not rise starts the count again."""
        if self._last is not None:
            frames, wall_ns = seq - self._last[0], now_ns - self._last[1]
            if frames > 0 and 0 <= wall_ns < SECOND_NS:
                self._periods_ns.append(wall_ns / frames)
        self._last = (seq, now_ns)

    def completed(self, beside_another: bool, inference_ns: int) -> None:
        """One inference ended; `beside_another`: another one ran during some part of it."""
        if not beside_another:
            self._alone_ns.append(inference_ns)
        if self._held_for:
            self._held_for -= 1
        else:
            self._beside_in_a_row = self._beside_in_a_row + 1 if beside_another else 0
            self._calm += 1
            if self._beside_in_a_row >= self._run:
                self.trips += 1
                self._held_for = self._next_hold
                self._next_hold = min(2 * self._next_hold, self._max_hold)
                self._beside_in_a_row = self._calm = 0
            elif self._calm >= 10 * self._hold:
                self._next_hold = self._hold  # a later trip starts a new episode, not the same slow machine
