"""A drone flown into the mock-up over real UDP: it crashes in the world, and the gateway hears a struck Tello."""

from __future__ import annotations

import pytest

from schemas.tello import Go, Takeoff
from tests.tello.conftest import Lab
from tests.tello.test_gateway_udp import send
from tests.waiting import wait_until

pytestmark = pytest.mark.integration


def test_a_drone_flown_into_the_body_crashes_and_answers_as_a_struck_tello(lab: Lab) -> None:
    assert lab.wait_reply(send(lab, "d1", Takeoff())).outcome == "ok"
    # From 2 m before the target's -x face, 20 cm under its centre (off the docking fixture): into the body.
    into_the_body = send(lab, "d1", Go(x_cm=200, y_cm=0, z_cm=0, speed_cmps=50))
    assert lab.wait_reply(into_the_body, 30.0).outcome != "ok"
    with lab.lock:
        crashes = [(c.drone_id, c.what) for c in lab.world.crashes]
    assert crashes == [("d1", "body")]
    assert wait_until(lambda: not lab.statuses["d1"].flying and lab.statuses["d1"].height_cm == 0, 10.0)
    assert lab.statuses["d1"].link_up  # its Wi-Fi still streams state
    refused = lab.wait_reply(send(lab, "d1", Takeoff()))
    assert (refused.outcome, refused.detail) == ("error", "error motor stop")
    with lab.lock:
        assert not lab.sim.drones["d1"].flying and lab.sim.drones["d2"].crashed_on is None
