"""The secure profile's two routers (docs/decisions/0016-router-failover.md) across network namespaces:
both run deploy/zenoh/router.json5 (`marvin router --secure`), the second dialling the first with the
router certificate, which names both hosts. What must hold: messages a role may send cross from one
router's clients to the other's, what it may not is still dropped (the access control is the same on
both: the router a client is on checks it), and with the first router killed, clients listing both
routers reach each other through the second: the operator's e-stop reaches the gateway. With the first
router frozen instead (its links stay open, silent), that takes the 2 s lease the secure files now run
with, not Zenoh's 10 s.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("cryptography", reason="the secure profile's certificates need the `certs` extra")

from tests.deploy.test_secure_netns import DEPLOY, Peer, client_env, client_file, make_certs, stop
from tests.deploy.test_secure_netns import start_router as start_secure_router
from tools.netns import NetLab, unavailable

pytestmark = [pytest.mark.netns, pytest.mark.skipif(unavailable() is not None, reason=f"{unavailable()}")]

NET = "10.77.53"
HOSTS = {"router": [f"{NET}.10"], "second-router": [f"{NET}.11"], "gateway": [f"{NET}.34"], "desk": [f"{NET}.40"]}
FIRST, SECOND = f"tls/{NET}.10:7447", f"tls/{NET}.11:7447"
FAILOVER_WITHIN_S = 6.0
"""A lost router noticed within the 2 s lease, then the 1 s open timeout on it and the second's handshake,
with room for a loaded machine; well under Zenoh's 10 s lease alone."""
LAB = "marvin/orion"


def start_router(net: NetLab, host: str, certs: Path, listen: str, log: Path, *extra: str) -> subprocess.Popen[bytes]:
    """`marvin router --secure` with the lab's router.json5 on `host`, returned once it says it listens."""
    return start_secure_router(net.exec_prefix(host), certs, listen, log, DEPLOY / "router.json5", *extra)


class Lab:
    def __init__(self, net: NetLab, root: Path) -> None:
        self.net, self.root = net, root
        self.certs = make_certs(root / "certs", [f"{NET}.10", f"{NET}.11"])
        self.peers: list[Peer] = []
        self.first = start_router(net, "router", self.certs, FIRST, root / "router.log")
        self.second = start_router(net, "second-router", self.certs, SECOND, root / "second.log", "--connect", FIRST)

    def peer(self, host: str, role: str, endpoints: str, plan: dict) -> Peer:
        config = client_file(role, self.certs, self.root / "zenoh")
        peer = Peer(
            self.net.exec_prefix(host), client_env(config, endpoints), plan, self.root / f"{role}-{len(self.peers)}.log"
        )
        self.peers.append(peer)
        assert peer.wait_for(lambda e: "open" in e)["open"] == "ok", peer.events
        peer.wait_for(lambda e: "ready" in e)
        return peer


@pytest.fixture
def lab(tmp_path: Path) -> Iterator[Lab]:
    with NetLab(HOSTS) as net:
        made = None
        try:
            made = Lab(net, tmp_path)
            yield made
        finally:
            if made is not None:
                for peer in made.peers:
                    peer.close()
                stop(made.second)
                stop(made.first)


def test_each_routers_clients_reach_the_others_within_the_same_access_control(lab: Lab) -> None:
    watching = {"subscribe": [f"{LAB}/estop", f"{LAB}/apf/cmd/*"], "watch": [f"{LAB}/alive/apf/*"]}
    gateway = lab.peer("gateway", "gateway", FIRST, watching)
    everything = lab.peer("gateway", "recorder", FIRST, {"subscribe": [f"{LAB}/**"]})
    lab.peer("desk", "apf", SECOND, {"tokens": [f"{LAB}/alive/apf/0"], "puts": [(f"{LAB}/apf/cmd/d1", "apf-cmd")]})
    gateway.wait_for(lambda e: e.get("alive") == f"{LAB}/alive/apf/0" and e["put"])
    gateway.wait_for(lambda e: e.get("payload") == "apf-cmd")
    lab.peer("desk", "operator", SECOND, {"puts": [(f"{LAB}/estop", "operator-estop")]})
    gateway.wait_for(lambda e: e.get("payload") == "operator-estop")
    forbidden = [(f"{LAB}/estop", "vision-estop"), (f"{LAB}/apf/cmd/d1", "vision-cmd")]
    lab.peer("desk", "vision", SECOND, {"puts": [*forbidden, (f"{LAB}/vision/cam0/observation", "vision-own")]})
    everything.wait_for(lambda e: e.get("payload") == "vision-own")  # its own key, put after the forbidden ones
    assert not {"vision-estop", "vision-cmd"} & set(gateway.payloads() + everything.payloads())


@pytest.mark.parametrize("how", ["killed", "frozen"])
def test_with_the_first_router_lost_the_estop_reaches_the_gateway_through_the_second(lab: Lab, how: str) -> None:
    gateway = lab.peer("gateway", "gateway", f"{FIRST},{SECOND}", {"subscribe": [f"{LAB}/estop"]})
    lost_at = time.monotonic()
    if how == "killed":
        lab.first.kill()
    else:
        os.kill(lab.first.pid, signal.SIGSTOP)
    try:
        # The operator's desk on the second router (its start-up counts in the time: an upper bound).
        lab.peer("desk", "operator", SECOND, {"puts": [(f"{LAB}/estop", "estop-after-the-loss")], "every_s": 0.2})
        gateway.wait_for(lambda e: e.get("payload") == "estop-after-the-loss", timeout_s=FAILOVER_WITHIN_S + 10.0)
        took_s = time.monotonic() - lost_at
        print(f"\nsecure, first router {how}: the e-stop at the gateway {took_s:.2f} s after")
        assert took_s <= FAILOVER_WITHIN_S
    finally:
        if lab.first.poll() is None:
            os.kill(lab.first.pid, signal.SIGCONT)
