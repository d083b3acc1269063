"""Contract tests, run for every registered schema: round trip, golden bytes, JSON Schema export,
evolution rules, and malformed input that must fail with an error naming the field."""

from __future__ import annotations

import json
import math

import msgspec
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from schemas import SCHEMAS, EStop, SchemaError, SchemaVersionError, decode, decode_checked, encode
from schemas.__main__ import DEFAULT_DIR, export_schemas
from schemas.examples import EXAMPLES
from schemas.keys import Keys, concrete_chunk
from schemas.registry import TOPICS, decode_for_key
from tests.contract.examples import golden_path
from tests.contract.strategies import messages

# RgbdFrame's byte lengths must match its intrinsics, which random generation almost never hits;
# its round trip is covered by the golden example and the dedicated test below.
GENERATED = [s for s in SCHEMAS if s.__name__ != "RgbdFrame"]
ids = [s.__name__ for s in SCHEMAS]


def as_builtins(schema: type) -> dict:
    return msgspec.msgpack.decode(encode(EXAMPLES[schema]))


def test_every_schema_has_an_example_and_golden_file() -> None:
    assert set(EXAMPLES) == set(SCHEMAS)
    for schema in SCHEMAS:
        assert golden_path(schema).is_file(), f"missing golden file for {schema.__name__}"


@pytest.mark.parametrize("schema", GENERATED, ids=[s.__name__ for s in GENERATED])
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(data=st.data())
def test_round_trip(schema: type, data: st.DataObject) -> None:
    message = data.draw(messages(schema))
    assert decode(encode(message), schema) == message


def test_rgbd_frame_round_trip_and_size_rule() -> None:
    frame = EXAMPLES[next(s for s in SCHEMAS if s.__name__ == "RgbdFrame")]
    schema = type(frame)
    assert decode(encode(frame), schema) == frame
    raw = as_builtins(schema)
    raw["color_bgr8"] = raw["color_bgr8"][:-1]
    with pytest.raises(SchemaError, match=r"Expected 24 colour bytes, got 23 - at `\$.color_bgr8`"):
        decode(msgspec.msgpack.encode(raw), schema)


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
def test_golden_bytes(schema: type) -> None:
    golden = golden_path(schema).read_bytes()
    assert encode(EXAMPLES[schema]) == golden, "wire format changed: bump the schema major and rewrite goldens"
    assert decode_checked(golden, schema) == EXAMPLES[schema]


def test_committed_json_schema_export_is_current() -> None:
    exported = export_schemas()
    on_disk = {p.name: p.read_text() for p in DEFAULT_DIR.glob("*.json")}
    assert on_disk == exported, "run `python -m schemas export` and commit schemas/json/"
    for text in exported.values():
        assert json.loads(text)["x-marvin-key"].startswith("marvin/<lab>/")


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
def test_newer_producer_with_extra_optional_fields_is_read(schema: type) -> None:
    raw = as_builtins(schema)
    raw["field_from_the_future"] = {"nested": [1, 2, 3]}
    raw["header"]["minor"] = 7
    raw["header"]["another_future_field"] = "x"
    decoded = decode_checked(msgspec.msgpack.encode(raw), schema)
    assert decoded.header.minor == 7
    assert msgspec.structs.replace(decoded, header=EXAMPLES[schema].header) == EXAMPLES[schema]


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
def test_older_producer_without_optional_fields_is_read(schema: type) -> None:
    info = msgspec.inspect.type_info(schema)
    raw = as_builtins(schema)
    for field in info.fields:
        if not field.required:
            raw.pop(field.encode_name, None)
    decoded = decode_checked(msgspec.msgpack.encode(raw), schema)
    for field in info.fields:
        if not field.required:
            assert getattr(decoded, field.name) == _default_of(field)


def _default_of(field: msgspec.inspect.Field) -> object:
    if field.default is not msgspec.NODEFAULT:
        return field.default
    if field.default_factory is not msgspec.NODEFAULT:
        return field.default_factory()
    return msgspec.UNSET  # an UnsetType field: left off the wire when unset (MissionControl.preset)


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
def test_unknown_major_version_is_rejected_clearly(schema: type) -> None:
    raw = as_builtins(schema)
    raw["header"]["major"] = 2
    with pytest.raises(SchemaVersionError, match=r"Expected schema major 1, got 2 - at `\$.header.major`"):
        decode_checked(msgspec.msgpack.encode(raw), schema)


def test_unknown_major_wins_over_field_errors() -> None:
    # A v2 producer may have changed fields too; the consumer must say "version", not "field".
    schema = SCHEMAS[0]
    raw = as_builtins(schema)
    raw["header"]["major"] = 3
    raw.pop("camera_id", None)
    with pytest.raises(SchemaVersionError):
        decode_checked(msgspec.msgpack.encode(raw), schema)


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
@settings(max_examples=150, deadline=None)
@given(payload=st.binary(max_size=256))
def test_random_bytes_raise_schema_error_only(schema: type, payload: bytes) -> None:
    try:
        message = decode_checked(payload, schema)
    except SchemaError:
        return
    assert isinstance(message, schema)


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
def test_every_truncation_is_rejected(schema: type) -> None:
    golden = golden_path(schema).read_bytes()
    for cut in range(len(golden)):
        with pytest.raises(SchemaError):
            decode_checked(golden[:cut], schema)


def _first_float_path(value: object, path: str = "$") -> str | None:
    if isinstance(value, float):
        return path
    if isinstance(value, dict):
        for key, item in value.items():
            if key != "header" and (found := _first_float_path(item, f"{path}.{key}")):
                return found
    if isinstance(value, list):
        for index, item in enumerate(value):
            if found := _first_float_path(item, f"{path}[{index}]"):
                return found
    return None


def _set_path(raw: dict, path: str, value: object) -> None:
    target: object = raw
    parts = path[2:].replace("[", ".[").split(".")
    for part in parts[:-1]:
        target = target[int(part[1:-1])] if part.startswith("[") else target[part]  # type: ignore[index]
    last = parts[-1]
    if last.startswith("["):
        target[int(last[1:-1])] = value  # type: ignore[index]
    else:
        target[last] = value  # type: ignore[index]


FLOAT_SCHEMAS = [s for s in SCHEMAS if _first_float_path(as_builtins(s))]


@pytest.mark.parametrize("schema", FLOAT_SCHEMAS, ids=[s.__name__ for s in FLOAT_SCHEMAS])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_numbers_are_rejected_naming_the_field(schema: type, bad: float) -> None:
    raw = as_builtins(schema)
    path = _first_float_path(raw)
    assert path is not None
    _set_path(raw, path, bad)
    with pytest.raises(SchemaError) as err:
        decode_checked(msgspec.msgpack.encode(raw), schema)
    assert f"`{path}`" in str(err.value)


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
def test_wrong_type_names_the_field(schema: type) -> None:
    raw = as_builtins(schema)
    raw["header"]["seq"] = "forty-two"
    with pytest.raises(SchemaError, match=r"Expected `int`, got `str` - at `\$.header.seq`"):
        decode_checked(msgspec.msgpack.encode(raw), schema)


def test_empty_ids_and_out_of_range_values_are_rejected() -> None:
    from schemas import DroneCommand, DroneStatus

    raw = as_builtins(DroneCommand)
    raw["drone_id"] = ""
    with pytest.raises(SchemaError, match=r"\$.drone_id"):
        decode_checked(msgspec.msgpack.encode(raw), DroneCommand)
    raw = as_builtins(DroneCommand)
    raw["action"]["x_cm"] = 501
    with pytest.raises(SchemaError, match=r"<= 500 - at `\$.action.x_cm`"):
        decode_checked(msgspec.msgpack.encode(raw), DroneCommand)
    raw["action"].update(x_cm=19, y_cm=-19, z_cm=0)
    with pytest.raises(SchemaError, match=r"at least one axis.*`\$.action`"):
        decode_checked(msgspec.msgpack.encode(raw), DroneCommand)
    raw = as_builtins(DroneStatus)
    raw["battery_pct"] = 101
    with pytest.raises(SchemaError, match=r"\$.battery_pct"):
        decode_checked(msgspec.msgpack.encode(raw), DroneStatus)


def test_registry_dispatches_by_key_and_refuses_unknown_keys() -> None:
    for topic in TOPICS:
        key = "marvin/lab1/" + "/".join("x1" if c == "*" else c for c in topic.pattern)
        assert type(decode_for_key(key, encode(EXAMPLES[topic.schema]))) is topic.schema
    with pytest.raises(SchemaError, match="No schema registered"):
        decode_for_key("marvin/lab1/nowhere", b"")
    with pytest.raises(SchemaError, match="Expected a key under"):
        decode_for_key("other/lab1/estop", b"")


@pytest.mark.parametrize("schema", SCHEMAS, ids=ids)
def test_nesting_too_deep_to_read_is_a_schema_error(schema: type) -> None:
    # msgspec recurses into an unknown field's value to skip it; 2000 levels raise RecursionError.
    fields = msgspec.msgpack.encode(as_builtins(schema))
    if fields[0] & 0xF0 == 0x80:  # a fixmap of up to 15 fields
        count, body = fields[0] & 0x0F, fields[1:]
    else:  # map16
        assert fields[0] == 0xDE
        count, body = int.from_bytes(fields[1:3], "big"), fields[3:]
    deep = msgspec.msgpack.encode("zz") + b"\x91" * 2000 + b"\xc0"  # one more field, 2000 lists deep
    payload = b"\xde" + (count + 1).to_bytes(2, "big") + body + deep
    with pytest.raises(SchemaError, match="nested too deep"):
        decode(payload, schema)


def test_keys_refuse_a_trailing_newline_and_publishers_refuse_wildcards() -> None:
    keys = Keys("lab1")
    assert keys.status("d1") == "marvin/lab1/tello/d1/status" and keys.status() == "marvin/lab1/tello/*/status"
    with pytest.raises(ValueError, match="drone id"):
        keys.status("d1\n")
    with pytest.raises(ValueError, match="drone id"):
        concrete_chunk("*", "drone id")


MINOR_1_FIELDS = {
    "DroneCommand": ("observation_age_s", "mocap_age_s"),
    "CommandReply": ("observation_age_s", "mocap_age_s"),
    "TargetObservation": ("camera_position_m",),
}


@pytest.mark.parametrize("name", sorted(MINOR_1_FIELDS))
def test_a_minor_0_producer_is_still_understood_with_the_minor_1_fields_unknown(name: str) -> None:
    """Minor 1 added the input ages and the camera's position; a service of minor 0 sends none of them,
    and its bytes still decode, with them None (not a made-up value)."""
    schema = next(s for s in SCHEMAS if s.__name__ == name)
    old = decode_checked((golden_path(schema).parent / "minor0" / f"{name}.msgpack").read_bytes(), schema)
    assert old.header.minor == 0
    for field in MINOR_1_FIELDS[name]:
        assert getattr(old, field) is None and getattr(EXAMPLES[schema], field) is not None
    assert old.header.seq == EXAMPLES[schema].header.seq


_VALID_HEADER = msgspec.to_builtins(EXAMPLES[EStop].header)


@pytest.mark.parametrize(
    ("payload", "field"),
    [
        ({"header": {"major": 1}}, "$.header"),
        ({"header": _VALID_HEADER}, "engaged"),
        ({"header": _VALID_HEADER, "engaged": True, "reason": "operator"}, "sender"),
        ({"header": _VALID_HEADER, "sender": "alice", "reason": "operator"}, "engaged"),
        ({"header": _VALID_HEADER, "engaged": True, "sender": "alice"}, "reason"),
        ({"header": _VALID_HEADER, "engaged": True, "sender": "alice", "reason": ""}, "$.reason"),
        ({"header": _VALID_HEADER, "engaged": True, "sender": "", "reason": "operator"}, "$.sender"),
        ({"header": _VALID_HEADER, "engaged": False, "sender": "alice", "reason": "operator"}, "$.engaged"),
        ({"header": _VALID_HEADER, "engaged": 1, "sender": "alice", "reason": "operator"}, "$.engaged"),
    ],
    ids=[
        "header-only",
        "valid-header-only",
        "no-sender",
        "no-engaged",
        "no-reason",
        "empty-reason",
        "empty-sender",
        "engaged-false",
        "engaged-one",
    ],
)
def test_only_an_explicit_engaging_estop_decodes_on_the_estop_key(payload: dict, field: str) -> None:
    """Nothing on the e-stop key engages by default: each of these is malformed, naming what is missing."""
    with pytest.raises(SchemaError) as err:
        decode_for_key(Keys("lab1").estop(), msgspec.msgpack.encode(payload))
    assert field in str(err.value)


def test_a_minor_1_estop_is_refused_and_a_minor_2_one_still_engages_a_minor_1_gateway() -> None:
    """Minor 2 made EStop stricter: the old form (engaged and reason defaulted, no sender) is malformed now,
    while what a minor-2 operator sends still reads as an engaging e-stop to a gateway of minor 1."""
    old = (golden_path(EStop).parent / "minor1" / "EStop.msgpack").read_bytes()
    assert msgspec.msgpack.decode(old)["header"]["minor"] == 1
    with pytest.raises(SchemaError, match="sender"):
        decode_checked(old, EStop)

    class Minor1EStop(msgspec.Struct, kw_only=True):
        header: dict
        engaged: bool = True
        reason: str = ""

    seen_by_old = msgspec.msgpack.decode(golden_path(EStop).read_bytes(), type=Minor1EStop)
    assert seen_by_old.engaged is True and seen_by_old.reason == "operator"


def test_release_and_acks_have_keys_of_their_own() -> None:
    from schemas.system import EStopAck, EStopRelease

    keys = Keys("lab1")
    assert (keys.estop(), keys.estop_release(), keys.estop_ack("gw0")) == (
        "marvin/lab1/estop",
        "marvin/lab1/estop/release",
        "marvin/lab1/estop/ack/gw0",
    )
    assert type(decode_for_key(keys.estop_release(), encode(EXAMPLES[EStopRelease]))) is EStopRelease
    assert type(decode_for_key(keys.estop_ack("gw0"), encode(EXAMPLES[EStopAck]))) is EStopAck
    # A release is not an e-stop, and an e-stop put on the release key releases nothing.
    with pytest.raises(SchemaError):
        decode_for_key(keys.estop(), encode(EXAMPLES[EStopRelease]))
    with pytest.raises(SchemaError):
        decode_for_key(keys.estop_release(), msgspec.msgpack.encode({"header": _VALID_HEADER, "engaged": False}))
    with pytest.raises(ValueError, match="gateway instance"):
        keys.estop_ack("gw/0")


def test_a_minor_3_ack_is_still_understood_and_confirms_no_drone() -> None:
    """Minor 4 added each drone's `confirmed down` to EStopAck: an older gateway's ack still decodes, with no
    drone in it, so an operator can never read it as every drone confirmed down."""
    from schemas.system import EStopAck

    old = decode_checked((golden_path(EStopAck).parent / "minor3" / "EStopAck.msgpack").read_bytes(), EStopAck)
    assert old.header.minor == 3
    assert old.drones == [] and old.answers_wall_ns == 0 and EXAMPLES[EStopAck].drones
    assert old.sent_to == EXAMPLES[EStopAck].sent_to
