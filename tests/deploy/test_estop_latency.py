"""The e-stop through a router, each party on its own host (network namespaces): every one of 50 e-stops,
released between, reaches every simulated drone (on the floor) as exactly one `emergency` datagram and is
acknowledged by the gateway naming all three, each confirmed down by its own state. The latency (put ->
datagram on the drone socket, -> every drone confirmed down, and a plain put through the same router as the
baseline) is printed, not asserted: it is the bench's figure (bench/estop.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from bench.estop import DRONE_IPS, GATEWAY_INSTANCE, measure, summary
from tools.netns import unavailable

pytestmark = [pytest.mark.netns, pytest.mark.slow]

ROUNDS = 50


@pytest.mark.skipif(unavailable() is not None, reason=f"{unavailable()}")
def test_every_estop_through_the_router_is_one_emergency_per_drone_and_acknowledged(tmp_path: Path) -> None:
    result = measure(ROUNDS, tmp_path)
    drones = sorted(DRONE_IPS)
    assert len(result.estops) == len(result.releases) == ROUNDS
    for entry in [*result.estops, *result.releases]:
        assert entry["matched"], entry
        assert entry["acks"] == {GATEWAY_INSTANCE: drones} and entry["failed"] == {GATEWAY_INSTANCE: []}, entry
    for entry in result.estops:
        assert entry["unconfirmed"] == {GATEWAY_INSTANCE: {}} and GATEWAY_INSTANCE in entry["confirmed_ns"], entry
    per_estop = result.per_estop()
    assert all({d: len(a) for d, a in arrivals.items()} == dict.fromkeys(drones, 1) for arrivals in per_estop), [
        {d: len(a) for d, a in arrivals.items()} for arrivals in per_estop
    ]
    assert len(result.emergencies) == ROUNDS * len(drones)  # none before the first e-stop, none from a release
    print(f"\n{ROUNDS} e-stops through the router, release between:\n{summary(result)}")
