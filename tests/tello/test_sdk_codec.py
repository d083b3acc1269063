"""State and reply parsers: round trips and fuzzing (they must never raise on wire data)."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from services.tello_gateway.sdk import Malformed, Reply, TelloState, format_state, parse_reply, parse_state
from sim.tello.sdk import BadCommand, SdkCommand, parse_command

REAL_STATE = (
    b"mid:-2;x:-200;y:-200;z:-200;mpry:0,0,0;pitch:0;roll:0;yaw:0;vgx:0;vgy:0;vgz:0;templ:55;temph:58;"
    b"tof:10;h:0;bat:87;baro:50.00;time:0;agx:0.00;agy:0.00;agz:-1000.00;\r\n"
)
ints = st.integers(-30000, 30000)
floats = st.floats(-9999.0, 9999.0, allow_nan=False).map(lambda v: round(v, 2))
states = st.builds(
    TelloState,
    pitch=ints, roll=ints, yaw=ints, vgx=ints, vgy=ints, vgz=ints, templ=ints, temph=ints, tof=ints, h=ints,
    bat=st.integers(0, 100), baro=floats, time=st.integers(0, 30000), agx=floats, agy=floats, agz=floats,
    mid=st.none() | st.integers(-2, 8), mx=ints, my=ints, mz=ints, mpry=st.tuples(ints, ints, ints),
)  # fmt: skip


def test_parses_a_real_sdk3_state_string() -> None:
    state = parse_state(REAL_STATE)
    assert isinstance(state, TelloState)
    assert (state.mid, state.bat, state.agz, state.tof) == (-2, 87, -1000.0, 10)
    assert format_state(state) == REAL_STATE


def test_sdk2_state_without_pad_prefix_parses() -> None:
    state = parse_state(REAL_STATE.split(b"mpry:0,0,0;")[1])
    assert isinstance(state, TelloState) and state.mid is None


@given(states)
def test_state_round_trip(state: TelloState) -> None:
    if state.mid is None:
        state = TelloState(**{**state.__dict__, "mx": -100, "my": -100, "mz": -100, "mpry": (0, 0, 0)})
    assert parse_state(format_state(state)) == state


@settings(max_examples=300)
@given(st.binary(max_size=400))
def test_state_parser_never_raises_on_bytes(data: bytes) -> None:
    assert isinstance(parse_state(data), TelloState | Malformed)


@settings(max_examples=300)
@given(st.lists(st.sampled_from(REAL_STATE.split(b";")) | st.binary(max_size=12), max_size=30))
def test_state_parser_never_raises_on_shuffled_fields(chunks: list[bytes]) -> None:
    assert isinstance(parse_state(b";".join(chunks)), TelloState | Malformed)


def test_state_parser_names_the_problem() -> None:
    bad = parse_state(REAL_STATE.replace(b"bat:87", b"bat:nan"))
    assert isinstance(bad, Malformed) and "`bat`" in bad.reason
    assert isinstance(parse_state(REAL_STATE.replace(b"baro:50.00", b"baro:inf")), Malformed)
    assert isinstance(parse_state(REAL_STATE.replace(b"h:0;", b"")), Malformed)
    assert isinstance(parse_state(b"\xff\xfe"), Malformed)


@settings(max_examples=300)
@given(st.binary(max_size=2000))
def test_reply_parser_never_raises(data: bytes) -> None:
    assert isinstance(parse_reply(data), Reply | Malformed)


def test_reply_kinds() -> None:
    assert parse_reply(b"ok\r\n") == Reply("ok", "ok")
    assert parse_reply(b"led ok") == Reply("ok", "led ok")
    for text in (b"error", b"error motor stop", b"out of range", b"unknown command: foo", b"error Not joystick"):
        assert isinstance(reply := parse_reply(text), Reply) and reply.kind == "error"
    assert parse_reply(b"87") == Reply("value", "87")
    assert isinstance(parse_reply(b""), Malformed)
    assert isinstance(parse_reply(REAL_STATE), Malformed)


@settings(max_examples=300)
@given(st.binary(max_size=100))
def test_command_parser_never_raises(data: bytes) -> None:
    assert isinstance(parse_command(data), SdkCommand | BadCommand)


def test_command_parsing() -> None:
    assert parse_command(b"go 20 -30 0 50") == SdkCommand("go", (20, -30, 0, 50), "go 20 -30 0 50")
    assert parse_command(b"go 20 30") == BadCommand("error")
    assert parse_command(b"flip x") == BadCommand("unknown command: flip x")
    assert parse_command(b"battery?").verb == "battery?"  # type: ignore[union-attr]
