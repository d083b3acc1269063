"""Child process for the two-process bus test: publishes N EStop messages, then one raw garbage payload."""

from __future__ import annotations

import sys
import time

from schemas import EStop
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext


def main(lab: str, count: int) -> None:
    with ServiceContext.open("publisher", RuntimeConfig(lab=lab, instance="p")) as ctx:
        ready = ctx.keys.prefix + "/test/ready"
        got_ready = []
        ctx.session.declare_subscriber(ready, lambda _s: got_ready.append(1))
        deadline = time.monotonic() + 20
        while not got_ready and time.monotonic() < deadline:
            time.sleep(0.05)
        pub = ctx.bus.publisher(ctx.keys.estop(), EStop, block=True)
        for index in range(count):
            pub.put(EStop(header=pub.header(), engaged=True, sender="test", reason=f"m{index}"))
        ctx.session.put(ctx.keys.estop(), b"\xc1 not msgpack")
        pub.put(EStop(header=pub.header(), engaged=True, sender="test", reason="last"))
        time.sleep(0.5)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
