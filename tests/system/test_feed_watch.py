"""The campaign's FeedWatch over a real bus: every drone must report before a start, and a feed that goes
quiet in simulated time makes the lab hold."""

from __future__ import annotations

import uuid

import msgspec

from schemas.examples import EXAMPLES
from schemas.tello import DroneStatus
from schemas.tracker import ChaserStates
from services.common.config import RuntimeConfig
from sim.campaign.runner import FEED_LAG_S, FeedWatch
from sim.lab import SimLab
from sim.world import World
from tests.waiting import wait_until


def test_all_reported_waits_for_every_drone_and_behind_follows_each_feed() -> None:
    lab = SimLab(World(), RuntimeConfig(lab=f"t{uuid.uuid4().hex[:8]}"))
    lab.open()
    try:
        bus, keys = lab.context.bus, lab.context.keys
        status_pubs = {d: bus.publisher(keys.status(d), DroneStatus) for d in ("d1", "d2", "d9")}
        chasers_pub = bus.publisher(keys.chasers(), ChaserStates)
        feeds = FeedWatch(lab, ("d1", "d2"))

        def status(drone_id: str) -> None:
            status_pubs[drone_id].put(msgspec.structs.replace(EXAMPLES[DroneStatus], drone_id=drone_id))

        status("d1")
        status("d9")  # not in this mission: neither counts nor lags
        assert wait_until(lambda: "d1" not in feeds.silent_drones(), 5.0)
        assert feeds.silent_drones() == ["d2"] and not feeds.all_reported.is_set()
        status("d2")
        assert feeds.all_reported.wait(5.0)

        feeds.arm()
        assert not feeds.behind()
        lab.clock.advance(FEED_LAG_S * 0.8)
        status("d1")
        status("d2")
        chasers_pub.put(EXAMPLES[ChaserStates])
        now = lab.clock.now_s()
        assert wait_until(lambda: all(seen == now for seen in feeds._last.values()), 5.0)  # all three delivered
        lab.clock.advance(FEED_LAG_S * 0.8)
        assert not feeds.behind()  # each feed is 0.8 lag old
        status("d1")
        chasers_pub.put(EXAMPLES[ChaserStates])
        now = lab.clock.now_s()
        assert wait_until(lambda: feeds._last["status:d1"] == feeds._last["tracker"] == now, 5.0)
        lab.clock.advance(FEED_LAG_S * 0.4)
        assert feeds.behind()  # d2's status is now 1.2 lag old
        status("d2")
        assert wait_until(lambda: not feeds.behind(), 5.0)
        feeds.close()
    finally:
        lab.close()
