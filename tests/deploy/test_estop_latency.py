"""The e-stop through a router, each party on its own host (network namespaces): every one of 50 e-stops,
released between, reaches every simulated drone (on the floor) as `emergency`, none after the gateway's
acknowledgement that its own state shows it on the floor, and the ack names all three, each confirmed
down. The latency (put -> datagram on the drone socket, -> every drone confirmed down, and a plain put
through the same router as the baseline) is printed, not asserted: it is the bench's figure
(bench/estop.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from bench.estop import DRONE_IPS, GATEWAY_INSTANCE, measure, summary
from tools.netns import unavailable

pytestmark = [pytest.mark.netns, pytest.mark.slow]

ROUNDS = 50


@pytest.mark.skipif(unavailable() is not None, reason=f"{unavailable()}")
def test_every_estop_through_the_router_reaches_every_drone_and_is_confirmed_down(tmp_path: Path) -> None:
    result = measure(ROUNDS, tmp_path)
    drones = sorted(DRONE_IPS)
    assert len(result.estops) == len(result.releases) == ROUNDS
    for entry in [*result.estops, *result.releases]:
        assert entry["matched"], entry
        assert entry["acks"] == {GATEWAY_INSTANCE: drones} and entry["failed"] == {GATEWAY_INSTANCE: []}, entry
    for entry in result.estops:
        assert entry["unconfirmed"] == {GATEWAY_INSTANCE: {}} and GATEWAY_INSTANCE in entry["confirmed_ns"], entry
    per_estop = result.per_estop()
    # Every drone got `emergency`, re-sent until its own state showed it on the floor and never after; the
    # release between sends none. The floor drones' first state after an e-stop takes up to one state period,
    # so some get a repeat at 0.1 s: what is exact is that none comes after the confirmation.
    for entry, arrivals in zip(result.estops, per_estop, strict=True):
        assert sorted(arrivals) == drones, arrivals
        confirmed_ns = entry["confirmed_ns"][GATEWAY_INSTANCE]
        assert all(at <= confirmed_ns for times in arrivals.values() for at in times), (entry, arrivals)
    assert result.emergencies[0][1] >= result.estops[0]["first_put_ns"]  # none before the first e-stop
    repeats = len(result.emergencies) - ROUNDS * len(drones)
    print(f"\n{repeats} repeated emergencies over {ROUNDS} e-stops of {len(drones)} drones on the floor")
    print(f"\n{ROUNDS} e-stops through the router, release between:\n{summary(result)}")
