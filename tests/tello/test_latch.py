"""What a starting gateway takes from its kept e-stop and its peers' (services/tello_gateway/latch.py)."""

from __future__ import annotations

from pathlib import Path

import msgspec
import pytest

from schemas.examples import EXAMPLES
from schemas.system import EStopAck
from services.tello_gateway.latch import latch_path, newest, read_latch, write_latch

ACK: EStopAck = EXAMPLES[EStopAck]  # type: ignore[assignment]


def record(action: str, wall_ns: int) -> EStopAck:
    return msgspec.structs.replace(ACK, action=action, answers_wall_ns=wall_ns)  # type: ignore[arg-type]


def test_the_newest_record_decides_and_an_estop_wins_a_tie() -> None:
    assert newest([]) is None
    assert newest([record("engaged", 5), record("released", 9)]).action == "released"  # type: ignore[union-attr]
    assert newest([record("released", 5), record("engaged", 9)]).action == "engaged"  # type: ignore[union-attr]
    assert newest([record("released", 7), record("engaged", 7)]).action == "engaged"  # type: ignore[union-attr]
    assert newest([record("engaged", 7), record("released", 7)]).action == "engaged"  # type: ignore[union-attr]


def test_a_record_round_trips_and_a_damaged_one_is_an_error_not_a_release(tmp_path: Path) -> None:
    path = latch_path(str(tmp_path), "orion", "gw-a")
    assert path is not None and path.name == "estop-orion-gw-a.latch"
    assert latch_path("", "orion", "gw-a") is None
    assert read_latch(path) is None  # nothing kept yet
    write_latch(path, ACK)
    assert read_latch(path) == ACK
    path.write_bytes(path.read_bytes()[:-7])
    with pytest.raises(ValueError, match="not a latched e-stop record"):
        read_latch(path)
