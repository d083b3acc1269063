"""Operator tools over real Zenoh: `marvin mission estop` waits for a gateway, repeats the e-stop until it is
acknowledged and says who acknowledged; it fails loudly when nobody listens or nobody answers. Bad flags
are refused. The gateway here is a stand-in that answers as the real one does (tests/tello has the real one)."""

from __future__ import annotations

import subprocess
import sys
import threading
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from schemas import EStop, MissionControl
from schemas.system import EStopAck, EStopDrone, EStopRelease
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from tests.waiting import wait_until

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]


def marvin(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "services.cli", *args], cwd=ROOT, capture_output=True, text=True, timeout=60
    )


class StandIn:
    """Hears e-stops and releases as `tello_gateway/<instance>` and acks each after ignoring the first
    `ignore` puts (a lost datagram); `answer=False`: alive and subscribed, but never acks. Its drones d1 and
    d2 are confirmed down from the `down_after`-th e-stop put it answers on (None: d2 never is)."""

    def __init__(self, ctx: ServiceContext[RuntimeConfig], ignore: int, answer: bool, down_after: int | None) -> None:
        self.heard: list[EStop | EStopRelease] = []
        self._ignore, self._answer, self._down_after = ignore, answer, down_after
        self._lock = threading.Lock()
        self._ack = ctx.bus.publisher(ctx.keys.estop_ack(ctx.config.instance), EStopAck, block=True)
        ctx.bus.subscribe(ctx.keys.estop(), lambda m, _k: self._on(m, "engaged"), schema=EStop)
        ctx.bus.subscribe(ctx.keys.estop_release(), lambda m, _k: self._on(m, "released"), schema=EStopRelease)

    def _on(self, message: EStop | EStopRelease, action: str) -> None:
        with self._lock:
            self.heard.append(message)
            if not self._answer or len(self.heard) <= self._ignore:
                return
            answered = len(self.heard) - self._ignore
        down = self._down_after is not None and answered >= self._down_after
        self._ack.put(
            EStopAck(
                header=self._ack.header(),
                answers_source=message.header.source,
                answers_seq=message.header.seq,
                action=action,  # type: ignore[arg-type]
                sent_to=["d1", "d2"],
                sent_mono_ns=1,
                sent_wall_ns=2,
                drones=[
                    EStopDrone(drone_id="d1", down="confirmed down", detail="on the floor"),
                    EStopDrone(
                        drone_id="d2",
                        down="confirmed down" if down else "unconfirmed",
                        detail="on the floor" if down else "still airborne after 0.1 s (h 80 cm)",
                    ),
                ]
                if action == "engaged"
                else [],
            )
        )


@contextmanager
def gateway(
    lab: str, instance: str = "gw7", ignore: int = 0, answer: bool = True, down_after: int | None = 1
) -> Iterator[StandIn]:
    with ServiceContext.open("tello_gateway", RuntimeConfig(lab=lab, instance=instance)) as ctx:
        yield StandIn(ctx, ignore, answer, down_after)


def new_lab() -> str:
    return f"t{uuid.uuid4().hex[:8]}"


def test_estop_repeats_until_acknowledged_and_says_who_acknowledged() -> None:
    lab = new_lab()
    with gateway(lab, ignore=2) as standin:
        done = marvin("mission", "estop", "--reason", "drill", "--sender", "alice", "--lab", lab)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "e-stop acknowledged by tello_gateway/gw7" in done.stdout
    assert "emergency sent to d1, d2" in done.stdout
    # Repeated against the two lost puts; the same message each time, so a gateway acts on it once.
    assert len(standin.heard) >= 3 and len({m.header for m in standin.heard}) == 1
    stop = standin.heard[0]
    assert isinstance(stop, EStop) and (stop.engaged, stop.sender, stop.reason) == (True, "alice", "drill")
    assert stop.header.source.startswith("operator/operator-")


def test_release_on_its_own_key_is_acknowledged_too() -> None:
    lab = new_lab()
    with gateway(lab) as standin:
        done = marvin("mission", "release", "--reason", "area clear", "--lab", lab)
        also = marvin("mission", "estop", "--release", "--reason", "area clear", "--lab", lab)
    assert done.returncode == 0 and also.returncode == 0, done.stdout + done.stderr + also.stdout + also.stderr
    assert "release acknowledged by tello_gateway/gw7" in done.stdout
    assert {type(m) for m in standin.heard} == {EStopRelease}


def test_estop_with_no_gateway_fails_loudly() -> None:
    done = marvin("mission", "estop", "--timeout", "1", "--lab", new_lab())
    assert done.returncode == 1
    assert "no gateway subscribes to" in done.stderr and "nothing was stopped" in done.stderr


def test_estop_that_a_live_gateway_never_acknowledges_fails() -> None:
    lab = new_lab()
    with gateway(lab, answer=False) as standin:
        done = marvin("mission", "estop", "--timeout", "1", "--lab", lab)
    assert done.returncode == 1
    assert "gateway tello_gateway/gw7 is alive but did not acknowledge within 1 s" in done.stderr
    assert "no gateway acknowledged the e-stop" in done.stderr
    assert len(standin.heard) > 1  # it kept trying until the timeout


def test_one_silent_gateway_of_two_fails_the_estop() -> None:
    lab = new_lab()
    with gateway(lab, "gw1"), gateway(lab, "gw2", answer=False):
        done = marvin("mission", "estop", "--timeout", "1.5", "--lab", lab)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "acknowledged by tello_gateway/gw1" in done.stdout
    assert "tello_gateway/gw2 is alive but did not acknowledge" in done.stderr


def test_abort_reaches_the_bus_with_the_runtime_flags() -> None:
    lab = new_lab()
    aborts: list[MissionControl] = []
    with ServiceContext.open("listener", RuntimeConfig(lab=lab, instance="l")) as ctx:
        ctx.bus.subscribe(ctx.keys.mission_control(), lambda m, _k: aborts.append(m), schema=MissionControl)
        assert marvin("mission", "abort", "--mission-id", "m7", "--lab", lab).returncode == 0
        assert wait_until(lambda: bool(aborts), 10.0), "the abort never arrived"
    assert aborts and aborts[0].command == "abort" and aborts[0].mission_id == "m7"


def test_unknown_and_bad_flags_are_refused() -> None:
    assert marvin("mission", "estop", "--bogus", "1").returncode == 2
    bad = marvin("mission", "estop", "--zenoh.lease-ms", "5")
    assert bad.returncode == 2 and "$.zenoh.lease_ms" in (bad.stdout + bad.stderr)
    assert marvin("mission", "estop", "--timeout", "0").returncode == 2
    assert marvin("mission", "release", "--reason", "").returncode == 2
    assert marvin("schemas", "export", "--bogus").returncode == 2


def test_estop_waits_until_every_drone_is_confirmed_down() -> None:
    lab = new_lab()
    with gateway(lab, down_after=3) as standin:
        done = marvin("mission", "estop", "--reason", "drill", "--lab", lab)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "every drone of tello_gateway/gw7 confirmed down in" in done.stdout
    assert len(standin.heard) >= 3  # repeated until the third answer confirmed d2


def test_estop_with_a_drone_never_confirmed_down_fails_naming_it_and_why() -> None:
    lab = new_lab()
    with gateway(lab, down_after=None):
        done = marvin("mission", "estop", "--timeout", "1", "--reason", "drill", "--lab", lab)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "tello_gateway/gw7: d2 not confirmed down within 1 s: unconfirmed: still airborne" in done.stderr
    assert "d1 not confirmed" not in done.stderr


def test_an_expected_gateway_that_is_silent_fails_the_estop_and_is_named() -> None:
    """A gateway cut off from the router is invisible: only the lab's list says it should have answered."""
    lab = new_lab()
    expected = '{"gw7": ["d1", "d2"], "gw-far": ["d3"]}'
    with gateway(lab):
        done = marvin("mission", "estop", "--timeout", "1", "--lab", lab, "--gateways", expected)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "every drone of tello_gateway/gw7 confirmed down" in done.stdout
    assert "gateway tello_gateway/gw-far is silent" in done.stderr and "its drones d3 unconfirmed" in done.stderr


def test_an_expected_drone_its_gateway_does_not_report_is_not_confirmed() -> None:
    lab = new_lab()
    with gateway(lab):
        done = marvin("mission", "estop", "--timeout", "1", "--lab", lab, "--gateways", '{"gw7": ["d1", "d2", "d4"]}')
    assert done.returncode == 1, done.stdout + done.stderr
    assert "tello_gateway/gw7: d4 not confirmed down within 1 s: not reported by its gateway" in done.stderr


def test_an_older_gateways_ack_confirms_nothing() -> None:
    """A minor-3 gateway's ack has no `drones`: it may say `emergency sent`, never that a drone is down."""
    lab = new_lab()
    with ServiceContext.open("tello_gateway", RuntimeConfig(lab=lab, instance="old")) as ctx:
        ack = ctx.bus.publisher(ctx.keys.estop_ack("old"), EStopAck, block=True)

        def answer(message: EStop, _key: str) -> None:
            ack.put(
                EStopAck(
                    header=ack.header(),
                    answers_source=message.header.source,
                    answers_seq=message.header.seq,
                    action="engaged",
                    sent_to=["d1"],
                    sent_mono_ns=1,
                    sent_wall_ns=2,
                )
            )

        ctx.bus.subscribe(ctx.keys.estop(), answer, schema=EStop)
        done = marvin("mission", "estop", "--timeout", "1", "--lab", lab)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "emergency sent to d1" in done.stdout and "reports no drone's standing" in done.stderr
