"""BridgeSession: asking Motive for model definitions when frames name bodies it has not described."""

from __future__ import annotations

from services.tracker_bridge.bridge import BridgeSession
from services.tracker_bridge.core import CoreSettings, TrackerCore
from services.tracker_bridge.natnet import SUPPORTED_VERSIONS
from tests.tracker.test_codec import hand_built_frame

V41 = SUPPORTED_VERSIONS[-1]
SECOND_NS = 1_000_000_000


def test_an_unsent_model_request_is_retried_on_the_next_frame() -> None:
    # At start-up the first reply can arrive before the command socket is attached; that request
    # never left, so it must not start the one-second wait before the next one.
    sent: list[int] = []
    attached = [False, True, True, True]

    def request() -> bool:
        ok = attached[len(sent)]
        sent.append(ok)
        return ok

    session = BridgeSession(
        TrackerCore(CoreSettings(bodies={"d1": "d1"})),
        forced_version=V41,
        request_model_definitions=request,
        model_request_interval_ns=SECOND_NS,
    )
    frame = hand_built_frame(V41)  # body ids 7 and 8: unknown without model definitions
    for arrival_ns in (0, 10, 20):
        session.handle(frame, arrival_ns)
    assert sent == [False, True]  # retried at once, then rate-limited
    assert session.stats["model_requests"] == 1
    session.handle(frame, 10 + SECOND_NS)
    assert sent == [False, True, True] and session.stats["model_requests"] == 2
