"""The e-stop end to end: only a well-formed engaging EStop on its key makes the gateway send `emergency`,
to every drone until its state shows it down, and the gateway acknowledges it naming those drones. A repeat
of the same message acts on no drone. `emergency` datagrams are counted where the simulated drones receive
them."""

from __future__ import annotations

import subprocess
import sys
import threading
from collections import Counter
from pathlib import Path

import msgspec
import numpy as np
import pytest

from schemas import Header, encode
from schemas.system import EStop, EStopAck, EStopRelease
from schemas.tello import Takeoff
from tests.tello.conftest import DRONES, Lab
from tests.tello.test_gateway_udp import send, take_off_all
from tests.waiting import wait_until

ROOT = Path(__file__).resolve().parents[2]
HEADER = Header(stamp_mono_ns=1, stamp_wall_ns=2, seq=0, source="someone/0")


class Emergencies:
    """Counts `emergency` datagrams per drone as the simulated drones' sockets receive them."""

    def __init__(self, lab: Lab) -> None:
        self.counts: Counter[str] = Counter()
        self._lock = threading.Lock()
        received = lab.sim._on_datagram

        def spy(drone_id: str, data: bytes, sender: tuple[str, int]) -> None:
            if data.strip() == b"emergency":
                with self._lock:
                    self.counts[drone_id] += 1
            received(drone_id, data, sender)

        lab.sim._on_datagram = spy  # type: ignore[method-assign]

    def total(self) -> int:
        with self._lock:
            return sum(self.counts.values())


def acks_of(lab: Lab) -> list[EStopAck]:
    acks: list[EStopAck] = []
    lab.ctx.bus.subscribe(lab.ctx.keys.estop_ack("*"), lambda m, _k: acks.append(m), schema=EStopAck)
    return acks


def _not_estops(header: dict) -> list[bytes]:
    def packed(**fields: object) -> bytes:
        return msgspec.msgpack.encode({"header": header, **fields})

    rng = np.random.default_rng(7)
    return [
        b"",
        b"\xc1 not msgpack",
        msgspec.msgpack.encode({"header": {"major": 1}}),
        packed(),
        packed(engaged=True),  # the minor-1 form: no sender, no reason
        packed(engaged=True, reason="operator"),
        packed(engaged=True, sender="alice"),
        packed(engaged=True, sender="alice", reason=""),
        packed(engaged=False, sender="alice", reason="release via the e-stop key"),
        packed(engaged=1, sender="alice", reason="an int is not true"),
        packed(sender="alice", reason="a release message on the e-stop key"),
        *(rng.bytes(int(n)) for n in rng.integers(1, 200, size=200)),
    ]


def test_malformed_empty_and_false_payloads_on_the_estop_key_send_no_emergency(lab: Lab) -> None:
    take_off_all(lab)
    emergencies = Emergencies(lab)
    payloads = _not_estops(msgspec.to_builtins(HEADER))
    bad_before = lab.ctx.health.count(f"bad:{lab.ctx.keys.estop()}")
    for payload in payloads:
        lab.ctx.session.put(lab.ctx.keys.estop(), payload)
    # Every one was heard, and dropped and counted as malformed by the bus.
    assert wait_until(lambda: lab.ctx.health.count(f"bad:{lab.ctx.keys.estop()}") - bad_before == len(payloads))
    assert emergencies.total() == 0
    assert lab.gateway.core.counters["estops"] == 0
    assert all(lab.sim.drones[d].flying for d in DRONES)
    assert lab.wait_reply(send(lab, "d2", Takeoff())).detail != "e-stop engaged"


def test_a_real_estop_sends_emergency_until_confirmed_down_and_a_repeat_acts_on_no_drone(lab: Lab) -> None:
    take_off_all(lab)
    emergencies = Emergencies(lab)
    acks = acks_of(lab)
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.estop(), EStop, block=True)
    estop = EStop(header=publisher.header(), engaged=True, sender="alice@desk", reason="drill")
    publisher.put(estop)
    down = lambda: any(a.drones and all(d.down == "confirmed down" for d in a.drones) for a in acks)  # noqa: E731
    assert wait_until(down), [a.drones for a in acks[-1:]]
    assert all(lab.sim.drones[d].mode == "landed" for d in DRONES)
    # Re-sent while each fell (its state still airborne), and to each at least once.
    sent = dict(emergencies.counts)
    assert set(sent) == set(DRONES) and all(n >= 1 for n in sent.values()), sent
    heard = len(acks)
    for _ in range(3):  # the operator's repeats against loss: the same message each time
        publisher.put(estop)
    assert wait_until(lambda: len(acks) >= heard + 3), f"{len(acks)} acks"
    assert dict(emergencies.counts) == sent  # a repeat acts on no drone, and a drone down gets nothing more
    for ack in acks:
        assert (ack.answers_source, ack.answers_seq) == (estop.header.source, estop.header.seq)
        assert (ack.action, sorted(ack.sent_to), ack.failed) == ("engaged", list(DRONES), [])
        assert ack.header.source == "tello_gateway/0"
    assert lab.ctx.health.count("estop_repeats") == 3
    assert lab.wait_reply(send(lab, "d2", Takeoff())).detail == "e-stop engaged"

    # A new e-stop (a new header) is acted on again, once per drone already down; a release on the release
    # key lets commands through.
    publisher.put(EStop(header=publisher.header(), engaged=True, sender="alice@desk", reason="again"))
    assert wait_until(lambda: emergencies.total() == sum(sent.values()) + len(DRONES))
    releaser = lab.ctx.bus.publisher(lab.ctx.keys.estop_release(), EStopRelease, block=True)
    release = EStopRelease(header=releaser.header(), sender="alice@desk", reason="area clear")
    releaser.put(release)
    assert wait_until(lambda: any(a.action == "released" for a in acks))
    released = next(a for a in acks if a.action == "released")
    assert (released.answers_seq, sorted(released.sent_to)) == (release.header.seq, list(DRONES))
    assert lab.wait_reply(send(lab, "d2", Takeoff())).outcome == "ok"
    assert emergencies.total() == sum(sent.values()) + len(DRONES)


def test_a_drone_that_cannot_be_sent_to_is_named_in_the_ack(lab: Lab) -> None:
    emergencies = Emergencies(lab)
    acks = acks_of(lab)
    # A broadcast address without SO_BROADCAST: sendto fails at once with EACCES, as a dead interface would.
    lab.gateway.addresses["d3"] = ("255.255.255.255", 8889)
    lab.ctx.session.put(
        lab.ctx.keys.estop(),
        encode(EStop(header=HEADER, engaged=True, sender="bob", reason="test")),
    )
    assert wait_until(lambda: bool(acks))
    assert sorted(acks[0].sent_to) == ["d1", "d2"]
    assert [f.drone_id for f in acks[0].failed] == ["d3"] and "Permission denied" in acks[0].failed[0].detail
    assert wait_until(lambda: emergencies.total() == 2) and "d3" not in emergencies.counts


def marvin(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "services.cli", *args], cwd=ROOT, capture_output=True, text=True, timeout=60
    )


@pytest.mark.slow
def test_mission_estop_and_release_against_the_gateway(lab: Lab) -> None:
    take_off_all(lab)
    emergencies = Emergencies(lab)
    stopped = marvin("mission", "estop", "--lab", lab.ctx.config.lab, "--reason", "drill", "--sender", "carol")
    assert stopped.returncode == 0, stopped.stdout + stopped.stderr
    assert "e-stop acknowledged by tello_gateway/0" in stopped.stdout
    assert "emergency sent to d1, d2, d3" in stopped.stdout
    assert "every drone of tello_gateway/0 confirmed down in" in stopped.stdout
    assert all(lab.sim.drones[d].mode == "landed" for d in DRONES)
    sent = emergencies.total()
    assert set(emergencies.counts) == set(DRONES)
    assert lab.wait_reply(send(lab, "d1", Takeoff())).detail == "e-stop engaged"
    released = marvin("mission", "release", "--lab", lab.ctx.config.lab, "--reason", "clear")
    assert released.returncode == 0, released.stdout + released.stderr
    assert "release acknowledged by tello_gateway/0" in released.stdout
    assert lab.wait_reply(send(lab, "d1", Takeoff())).outcome == "ok"
    assert emergencies.total() == sent
