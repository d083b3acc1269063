"""JobsGovernor: one inference per stream, one more while inference leaves room, and the backstop."""

from __future__ import annotations

import pytest

from services.vision.governor import JobsGovernor

MS = 1_000_000


def _camera(governor: JobsGovernor, frames: int, period_ms: float = 16.7, step: int = 1, start: int = 0) -> None:
    for i in range(frames):
        governor.submitted(start + i * step, int((start + i * step) * period_ms * MS))


def _complete(governor: JobsGovernor, beside: bool, times: int, inference_ms: float = 8.0) -> list[int]:
    limits = []
    for _ in range(times):
        governor.completed(beside, int(inference_ms * MS))
        limits.append(governor.limit)
    return limits


def _with_room(streams: int = 1, **kwargs: int) -> JobsGovernor:
    governor = JobsGovernor(streams, **kwargs)
    _camera(governor, 40)
    _complete(governor, False, 40)
    assert governor.limit == streams + 1
    return governor


def test_one_per_stream_until_the_frame_period_and_the_inference_are_known() -> None:
    governor = JobsGovernor(2)
    assert governor.limit == 2
    _camera(governor, 40)
    assert governor.limit == 2 and governor.frame_period_ns == pytest.approx(16.7 * MS)
    _complete(governor, False, 15)
    assert governor.limit == 2 and governor.alone_inference_ns is None
    _complete(governor, False, 1)
    assert governor.limit == 3


@pytest.mark.parametrize(("inference_ms", "limit"), [(8.0, 2), (9.9, 2), (10.1, 1), (16.0, 1), (25.0, 1)])
def test_the_extra_inference_needs_the_alone_inference_under_0_6_of_the_period(inference_ms: float, limit: int) -> None:
    governor = JobsGovernor(1)
    _camera(governor, 40)
    _complete(governor, False, 40, inference_ms)
    assert governor.limit == limit


def test_frames_the_caller_skipped_count_through_their_sequence_numbers() -> None:
    governor = JobsGovernor(1)
    _camera(governor, 40, period_ms=16.7, step=2)  # one frame in two taken: 33 ms apart, two periods
    assert governor.frame_period_ns == pytest.approx(16.7 * MS)


def test_a_stall_or_a_restarted_sequence_is_not_a_frame_period() -> None:
    governor = JobsGovernor(1, samples=2)  # one step between submits is enough to know the period
    governor.submitted(7, 0)
    governor.submitted(8, 2_000 * MS)  # 2 s later: a stalled camera
    assert governor.frame_period_ns is None
    governor.submitted(0, 2_017 * MS)  # reopened: its count starts again
    assert governor.frame_period_ns is None
    governor.submitted(1, 2_034 * MS)
    assert governor.frame_period_ns == pytest.approx(17 * MS)


def test_inferences_beside_another_do_not_count_as_alone() -> None:
    governor = _with_room()
    _complete(governor, True, 7, inference_ms=30.0)  # doubled while they share the cores; short of the run
    assert governor.alone_inference_ns == pytest.approx(8.0 * MS) and governor.limit == 2


def test_a_run_of_inferences_side_by_side_holds_the_extra_one_back() -> None:
    governor = _with_room(streams=2, run=4, hold=10)
    assert _complete(governor, True, 3) == [3, 3, 3]
    assert _complete(governor, True, 1) == [2]
    assert governor.trips == 1 and governor.held_for == 10
    assert _complete(governor, False, 10) == [2] * 9 + [3]


def test_a_solo_inference_breaks_the_run() -> None:
    governor = _with_room(run=4, hold=10)
    for _ in range(50):
        _complete(governor, True, 3)
        _complete(governor, False, 1)
    assert governor.limit == 2 and governor.trips == 0


def test_each_trip_holds_twice_as_long_up_to_the_most() -> None:
    governor = _with_room(run=2, hold=5, max_hold=12)
    held = []
    for _ in range(4):
        _complete(governor, True, 2)
        held.append(governor.held_for)
        assert _complete(governor, True, governor.held_for)[-1] == 2  # what completes while held does not count
    assert held == [5, 10, 12, 12]


def test_a_long_calm_resets_the_hold() -> None:
    governor = _with_room(run=2, hold=5, max_hold=100)
    _complete(governor, True, 2 + 5)
    _complete(governor, True, 2)
    assert governor.held_for == 10
    _complete(governor, False, 10 + 48)  # the hold, then 48 calm: with the next run's first, one short of 50
    _complete(governor, True, 2)
    assert governor.held_for == 20
    _complete(governor, False, 20 + 50)
    _complete(governor, True, 2)
    assert governor.held_for == 5


@pytest.mark.parametrize(
    "kwargs",
    [
        {"streams": 0},
        {"streams": 1, "share": 0.0},
        {"streams": 1, "samples": 0},
        {"streams": 1, "run": 0},
        {"streams": 1, "hold": 0},
        {"streams": 1, "hold": 10, "max_hold": 9},
    ],
)
def test_bad_settings_are_refused(kwargs: dict[str, float]) -> None:
    with pytest.raises(ValueError, match="Expected"):
        JobsGovernor(**kwargs)  # type: ignore[arg-type]
