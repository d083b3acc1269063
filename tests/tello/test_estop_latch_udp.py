"""The e-stop over real UDP and Zenoh: acknowledged per drone `confirmed down` once the drones' own state shows
them on the floor; latched across a gateway restart (its file) and for a gateway that starts beside one
e-stopped (its peers' answer on their ack keys); only a release clears it. A gateway answers nothing for a
drone it does not own."""

from __future__ import annotations

from pathlib import Path

import msgspec

from schemas.system import EStop, EStopAck, EStopRelease
from schemas.tello import CommandReply, DroneCommand, Takeoff
from services.common.service import ServiceContext
from services.tello_gateway.config import GatewayConfig
from services.tello_gateway.service import TelloGateway
from tests.tello.conftest import DRONES, Lab
from tests.tello.test_gateway_udp import send, take_off_all
from tests.waiting import wait_until


def _acks(lab: Lab) -> list[EStopAck]:
    acks: list[EStopAck] = []
    lab.ctx.bus.subscribe(lab.ctx.keys.estop_ack("*"), lambda m, _k: acks.append(m), schema=EStopAck)
    return acks


def _estop(lab: Lab) -> EStop:
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.estop(), EStop, block=True)
    estop = EStop(header=publisher.header(), engaged=True, sender="alice@desk", reason="drill")
    publisher.put(estop)
    return estop


def _release(lab: Lab) -> None:
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.estop_release(), EStopRelease, block=True)
    publisher.put(EStopRelease(header=publisher.header(), sender="alice@desk", reason="area clear"))


def _all_down(ack: EStopAck) -> bool:
    return len(ack.drones) == len(DRONES) and all(d.down == "confirmed down" for d in ack.drones)


def _restarted(lab: Lab, config: GatewayConfig | None = None) -> TelloGateway:
    lab.gateway.close()
    gateway = TelloGateway(config or lab.gateway.config, lab.clock, lab.ctx.bus, lab.ctx.keys, lab.ctx.health)
    gateway.start()
    lab.sim.state_port = gateway.state_address[1]
    lab.gateway = gateway
    return gateway


def _second_gateway(lab: Lab, state_dir: str) -> GatewayConfig:
    """Another gateway board of the same lab, owning a drone of its own (d9), its latch in `state_dir`."""
    return GatewayConfig(
        lab=lab.ctx.config.lab,
        instance="gw-b",
        drones={"d9": "127.0.0.9:9"},
        listen_host="127.0.0.1",
        state_port=0,
        state_dir=state_dir,
    )


def test_the_ack_says_confirmed_down_only_once_each_drone_is_seen_on_the_floor(lab: Lab) -> None:
    take_off_all(lab)
    acks = _acks(lab)
    estop = _estop(lab)
    assert wait_until(lambda: any(_all_down(a) for a in acks)), [a.drones for a in acks[-1:]]
    first = acks[0]
    assert (first.answers_source, first.answers_seq, first.sender, first.reason) == (
        estop.header.source,
        estop.header.seq,
        "alice@desk",
        "drill",
    )
    # Not before the drones' own state showed them down: the first ack came while they were still falling.
    assert not _all_down(first)
    assert all(d.mode == "landed" for d in lab.sim.drones.values())
    done = next(a for a in acks if _all_down(a))
    assert all("on the floor" in d.detail for d in done.drones)


def test_a_gateway_restarted_while_estopped_is_still_estopped_until_released(lab: Lab) -> None:
    take_off_all(lab)
    acks = _acks(lab)
    _estop(lab)
    assert wait_until(lambda: any(_all_down(a) for a in acks))
    assert lab.gateway.latch_path is not None and lab.gateway.latch_path.is_file()
    gateway = _restarted(lab)
    try:
        assert gateway.core.estopped
        assert lab.wait_reply(send(lab, "d1", Takeoff())).detail == "e-stop engaged"
        assert all(d.mode == "landed" for d in lab.sim.drones.values())
        _release(lab)
        assert wait_until(lambda: not gateway.core.estopped)
        again = _restarted(lab)
        assert not again.core.estopped
        assert lab.wait_reply(send(lab, "d1", Takeoff())).outcome == "ok"
    finally:
        lab.gateway.close()


def test_a_gateway_that_starts_beside_an_estopped_one_takes_the_estop_from_it(lab: Lab) -> None:
    acks = _acks(lab)
    _estop(lab)
    assert wait_until(lambda: bool(acks))
    # Another board, with nothing kept of its own (a fresh state volume): its peer's answer latches it.
    config = _second_gateway(lab, "")
    with ServiceContext.open("tello_gateway", config, clock=lab.clock) as ctx:
        other = TelloGateway(config, lab.clock, ctx.bus, ctx.keys, ctx.health)
        other.start()
        try:
            assert other.core.estopped
            standing, why = other.core.estop_standing(lab.clock.now_s())["d9"]
            assert standing == "unconfirmed" and why.startswith("link down: never heard from"), why
        finally:
            other.close()


def test_a_command_for_a_drone_of_another_gateway_gets_no_answer(lab: Lab) -> None:
    answers: list[CommandReply] = []
    lab.ctx.bus.subscribe(lab.ctx.keys.reply("d9"), lambda m, _k: answers.append(m), schema=CommandReply)
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.command("d9"), DroneCommand)
    publisher.put(DroneCommand(header=publisher.header(), drone_id="d9", command_id=1, action=Takeoff()))
    marker = send(lab, "d1", Takeoff())  # sent after it: once this one is answered, d9's would have been
    assert lab.wait_reply(marker).outcome == "ok"
    assert answers == [] and lab.gateway.core.counters["unknown_drones"] == 0


def test_a_latch_file_that_cannot_be_read_comes_up_estopped(lab: Lab) -> None:
    """A damaged record may have been an e-stop: only an operator's release clears it."""
    path = lab.gateway.latch_path
    assert path is not None
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"\x00 not a record")
    gateway = _restarted(lab)
    try:
        assert gateway.core.estopped
        assert lab.wait_reply(send(lab, "d1", Takeoff())).detail == "e-stop engaged"
        _release(lab)
        assert wait_until(lambda: not gateway.core.estopped)
    finally:
        lab.gateway.close()


def test_a_release_older_than_the_estop_in_force_leaves_it_latched(lab: Lab) -> None:
    """Another desk still repeating a release it gave before this e-stop does not clear it."""
    estop = _estop(lab)
    assert wait_until(lambda: lab.gateway.core.estopped)
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.estop_release(), EStopRelease, block=True)
    old = msgspec.structs.replace(publisher.header(), stamp_wall_ns=estop.header.stamp_wall_ns - 5_000_000_000)
    publisher.put(EStopRelease(header=old, sender="bob@other-desk", reason="stale"))
    assert wait_until(lambda: lab.gateway.health.count("stale_releases") == 1)
    assert lab.gateway.core.estopped
    _release(lab)
    assert wait_until(lambda: not lab.gateway.core.estopped)


def test_a_sender_restarted_under_the_same_source_and_seq_estops_again(lab: Lab) -> None:
    """The same source and seq with a new wall stamp is a new e-stop (its sender restarted), not a repeat."""
    estop = _estop(lab)
    assert wait_until(lambda: lab.gateway.core.estopped)
    _release(lab)
    assert wait_until(lambda: not lab.gateway.core.estopped)
    publisher = lab.ctx.bus.publisher(lab.ctx.keys.estop(), EStop, block=True)
    later = msgspec.structs.replace(
        estop.header, stamp_wall_ns=estop.header.stamp_wall_ns + 60_000_000_000, stamp_mono_ns=1
    )
    publisher.put(EStop(header=later, engaged=True, sender="alice@desk", reason="again"))
    assert wait_until(lambda: lab.gateway.core.estopped)


def test_an_estop_learnt_from_another_gateway_is_kept_in_its_own_file(lab: Lab, tmp_path: Path) -> None:
    acks = _acks(lab)
    _estop(lab)
    assert wait_until(lambda: bool(acks))
    config = _second_gateway(lab, str(tmp_path / "gw-b-state"))
    with ServiceContext.open("tello_gateway", config, clock=lab.clock) as ctx:
        other = TelloGateway(config, lab.clock, ctx.bus, ctx.keys, ctx.health)
        other.start()
        try:
            assert other.core.estopped
            assert other.latch_path is not None and other.latch_path.is_file()
        finally:
            other.close()
