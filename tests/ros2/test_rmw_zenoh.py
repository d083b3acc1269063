"""rmw_zenoh's key expressions, liveliness tokens, QoS strings, publisher ids and attachment, against the
examples of its design document (ros2/rmw_zenoh docs/design.md), its sources (rmw_zenoh_cpp/src/detail/:
`qos_to_keyexpr` / `keyexpr_to_qos`, `Entity`'s GID, `AttachmentData`), xxHash's own sanity vectors and
zenoh's serializer."""

from __future__ import annotations

import dataclasses

import pytest
import xxhash
from zenoh.ext import Int64, z_serialize

from services.ros2.rmw_zenoh import (
    BEST_EFFORT,
    DURATION_INFINITE,
    KEEP_ALL,
    RMW_ZENOH_DEFAULT_QOS,
    TRANSIENT_LOCAL,
    NodeName,
    Qos,
    attachment,
    dds_type_name,
    gid,
    parse_attachment,
    parse_qos_keyexpr,
    qos_keyexpr,
    topic_keyexpr,
)

STRING_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
INFINITE = "9223372036,854775807"
DEFAULTS_UP_TO_0_2_2 = dataclasses.replace(RMW_ZENOH_DEFAULT_QOS, durability=TRANSIENT_LOCAL)
"""What Jazzy's rmw_zenoh 0.2.0-0.2.2 read for an empty QoS field (its default durability was transient-local)."""


def test_topic_keys_match_the_design_examples() -> None:
    assert topic_keyexpr(0, "/chatter", "std_msgs/msg/String", STRING_HASH) == (
        f"0/chatter/std_msgs::msg::dds_::String_/{STRING_HASH}"
    )
    assert topic_keyexpr(0, "/robot1/chatter", "std_msgs/msg/String", STRING_HASH) == (
        f"0/robot1/chatter/std_msgs::msg::dds_::String_/{STRING_HASH}"
    )
    assert dds_type_name("example_interfaces/srv/AddTwoInts") == "example_interfaces::srv::dds_::AddTwoInts_"


def test_tokens_match_the_design_examples() -> None:
    listener = NodeName(domain_id=2, zid="aac3178e146ba6f1fc6e6a4085e77f21", name="listener")
    assert listener.node_token() == "@ros2_lv/2/aac3178e146ba6f1fc6e6a4085e77f21/0/0/NN/%/%/listener"
    talker = NodeName(domain_id=2, zid="8b20917502ee955ac4476e0266340d5c", name="talker")
    design_talker = (
        "@ros2_lv/2/8b20917502ee955ac4476e0266340d5c/0/10/MP/%/%/talker/%chatter/"
        f"std_msgs::msg::dds_::String_/{STRING_HASH}/::,7:,:,:,,"
    )
    prefix, design_qos = design_talker.rsplit("/", 1)
    token = talker.publisher_token(10, "/chatter", "std_msgs/msg/String", STRING_HASH, Qos(depth=7))
    # The same token with the QoS written out: the profile rmw_zenoh reads from it is the design's talker's.
    assert token == f"{prefix}/1:2:1,7:{INFINITE}:{INFINITE}:1,{INFINITE}"
    assert parse_qos_keyexpr(token.rsplit("/", 1)[1]) == parse_qos_keyexpr(design_qos) == Qos(depth=7)


@pytest.mark.parametrize(
    ("qos", "text"),
    [
        (Qos(), f"1:2:1,10:{INFINITE}:{INFINITE}:1,{INFINITE}"),  # rclcpp's default publisher
        (Qos(depth=100), f"1:2:1,100:{INFINITE}:{INFINITE}:1,{INFINITE}"),  # tf2's broadcaster
        (Qos(durability=TRANSIENT_LOCAL, depth=1), f"1:1:1,1:{INFINITE}:{INFINITE}:1,{INFINITE}"),  # /tf_static
        (Qos(reliability=BEST_EFFORT, depth=5), f"2:2:1,5:{INFINITE}:{INFINITE}:1,{INFINITE}"),  # sensor data
        (Qos(history=KEEP_ALL, depth=1000), f"1:2:2,1000:{INFINITE}:{INFINITE}:1,{INFINITE}"),
        (Qos(deadline=(0, 100_000_000), lifespan=(2, 0)), f"1:2:1,10:0,100000000:2,0:1,{INFINITE}"),
    ],
)
def test_qos_is_written_with_every_field(qos: Qos, text: str) -> None:
    assert qos_keyexpr(qos) == text
    assert "::" not in text and ":," not in text and ",:" not in text and not text.endswith(",")
    # Every field is given, so rmw_zenoh reads the profile whatever its version's defaults are.
    assert parse_qos_keyexpr(text) == parse_qos_keyexpr(text, DEFAULTS_UP_TO_0_2_2) == qos


def test_an_empty_field_reads_as_each_versions_own_default() -> None:
    # Why nothing is left to defaults: the design document's listener, read by two Jazzy releases.
    assert parse_qos_keyexpr("::,10:,:,:,,").durability == RMW_ZENOH_DEFAULT_QOS.durability == 2  # volatile
    assert parse_qos_keyexpr("::,10:,:,:,,", DEFAULTS_UP_TO_0_2_2).durability == TRANSIENT_LOCAL
    assert parse_qos_keyexpr("::,:,:,:,,").depth == 42  # rmw_zenoh's own default depth
    assert parse_qos_keyexpr("::,:,:,:,,").deadline == DURATION_INFINITE


@pytest.mark.parametrize(
    "text", ["", "1:2:1,10", "1:2:1:10:0,0:0,0:1,0,0", "1:2:1,x:0,0:0,0:1,0,0", "1:2:1,10:0,0:0,0:1,0"]
)
def test_a_malformed_qos_is_refused(text: str) -> None:
    with pytest.raises(ValueError):
        parse_qos_keyexpr(text)


def _xxhash_sanity_buffer(length: int) -> bytes:
    """xxHash's test buffer (xsum_sanity_check.c): byteGen starts at PRIME32, each byte is its top 8 bits,
    then byteGen *= PRIME64."""
    prime32, prime64 = 2654435761, 11400714785074694797
    out, generator = bytearray(), prime32
    for _ in range(length):
        out.append(generator >> 56)
        generator = (generator * prime64) % (1 << 64)
    return bytes(out)


@pytest.mark.parametrize(
    ("length", "low64", "high64"),
    [  # xxHash's XXH128 sanity vectors at seed 0, one per input-length path
        (0, 0x6001C324468D497F, 0x99AA06D3014798D8),
        (1, 0xC44BDFF4074EECDB, 0xA6CD5E9392000F6A),
        (6, 0x3E7039BDDA43CFC6, 0x082AFE0B8162D12A),
        (24, 0x1E7044D28B1B901D, 0x0CE966E4678D3761),
        (48, 0xF942219AED80F67B, 0xA002AC4E5478227E),
        (81, 0x5E8BAFB9F95FB803, 0x4952F58181AB0042),
        (222, 0xF1AEBD597CEC6B3A, 0x337E09641B948717),
        (403, 0xCDEB804D65C6DEA4, 0x1B6DE21E332DD73D),
    ],
)
def test_xxh3_128_matches_xxhashs_sanity_vectors(length: int, low64: int, high64: int) -> None:
    assert xxhash.xxh3_128_intdigest(_xxhash_sanity_buffer(length)) == (high64 << 64) | low64


def test_gid_is_xxh3_128_of_the_token_low_half_first_each_little_endian() -> None:
    # XXH3-128("") = {low64 0x6001C324468D497F, high64 0x99AA06D3014798D8}; rmw_zenoh memcpy's low64 then
    # high64 into the GID on a little-endian host.
    assert gid("") == bytes.fromhex("7f498d4624c30160d8984701d306aa99")
    talker = NodeName(domain_id=2, zid="8b20917502ee955ac4476e0266340d5c", name="talker")
    token = talker.publisher_token(10, "/chatter", "std_msgs/msg/String", STRING_HASH, Qos(depth=7))
    assert len(token) > 240  # XXH3's long-input path, as the 403-byte sanity vector's
    assert int.from_bytes(gid(token), "little") == xxhash.xxh3_128_intdigest(token.encode())
    assert len({gid(token), gid(token.replace("/10/MP/", "/11/MP/")), gid(talker.node_token())}) == 3


def test_attachment_is_what_zenohs_serializer_writes() -> None:
    source_gid = bytes(range(16))
    data = attachment(3, 1_797_000_000_123_456_789, source_gid)
    # zenoh-cpp's Serializer: two int64s, then the std::array as a sequence (LEB128 length, then bytes).
    assert data == z_serialize((Int64(3), Int64(1_797_000_000_123_456_789), source_gid))
    # ... which is the design document's layout: 8 + 8 bytes little-endian, one length byte (16), the GID.
    assert data[:8] == (3).to_bytes(8, "little")
    assert data[8:16] == (1_797_000_000_123_456_789).to_bytes(8, "little")
    assert data[16] == 16 and data[17:] == source_gid
    assert parse_attachment(data) == (3, 1_797_000_000_123_456_789, source_gid)
    assert len(data) == 33
    with pytest.raises(ValueError, match="16-byte GID"):
        attachment(1, 1, b"short")
