"""rmw_zenoh's key expressions, liveliness tokens and attachment, against the examples of its design
document (ros2/rmw_zenoh docs/design.md) and zenoh's own serializer."""

from __future__ import annotations

import pytest
from zenoh.ext import Int64, z_serialize

from services.ros2.rmw_zenoh import (
    BEST_EFFORT,
    TRANSIENT_LOCAL,
    NodeName,
    Qos,
    attachment,
    dds_type_name,
    parse_attachment,
    qos_keyexpr,
    topic_keyexpr,
)

STRING_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"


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
    assert talker.publisher_token(10, "/chatter", "std_msgs/msg/String", STRING_HASH, Qos(depth=7)) == (
        "@ros2_lv/2/8b20917502ee955ac4476e0266340d5c/0/10/MP/%/%/talker/%chatter/"
        f"std_msgs::msg::dds_::String_/{STRING_HASH}/::,7:,:,:,,"
    )


@pytest.mark.parametrize(
    ("qos", "text"),
    [
        (Qos(depth=10), "::,10:,:,:,,"),  # the design document's listener
        (Qos(), "::,:,:,:,,"),  # every value rmw_zenoh's default
        (Qos(durability=TRANSIENT_LOCAL, depth=1), ":1:,1:,:,:,,"),  # a Jazzy /tf_static publisher
        (Qos(reliability=BEST_EFFORT, depth=5), "2::,5:,:,:,,"),  # a Jazzy sensor-data publisher
    ],
)
def test_qos_is_written_as_rmw_zenoh_writes_it(qos: Qos, text: str) -> None:
    assert qos_keyexpr(qos) == text


def test_attachment_is_what_zenohs_serializer_writes() -> None:
    gid = bytes(range(16))
    data = attachment(3, 1_797_000_000_123_456_789, gid)
    # zenoh-cpp's Serializer: two int64s, then the array as a sequence (LEB128 length, then bytes).
    assert data == z_serialize((Int64(3), Int64(1_797_000_000_123_456_789), gid))
    assert parse_attachment(data) == (3, 1_797_000_000_123_456_789, gid)
    assert len(data) == 33
    with pytest.raises(ValueError, match="16-byte GID"):
        attachment(1, 1, b"short")
