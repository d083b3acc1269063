"""RIHS01 type hashes against hashes ROS 2 itself published: rmw_zenoh's design document (std_msgs String)
and keys captured from Jazzy nodes on rmw_zenoh; and against rosbags' own implementation for every type."""

from __future__ import annotations

import pytest

from services.ros2.rihs import rihs01, type_description
from services.ros2.typestore import typestore

PUBLISHED = {
    # ros2/rmw_zenoh docs/design.md, the `chatter` example key.
    "std_msgs/msg/String": "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18",
    # Keys seen on a Jazzy rmw_zenoh graph (/tf, /joint_states, /imu).
    "tf2_msgs/msg/TFMessage": "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087",
    "sensor_msgs/msg/JointState": "RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e",
    "sensor_msgs/msg/Imu": "RIHS01_7d9a00ff131080897a5ec7e26e315954b8eae3353c3f995c55faf71574000b5b",
}


@pytest.mark.parametrize("msgtype", sorted(PUBLISHED))
def test_hash_equals_the_published_one(msgtype: str) -> None:
    assert rihs01(typestore(), msgtype) == PUBLISHED[msgtype]


def test_pose_stamped_hash_starts_as_published() -> None:
    # Only the first 16 hex digits were published (a `0/kuka/pose/...PoseStamped_/RIHS01_10f3786d7d40fd2b…` key).
    assert rihs01(typestore(), "geometry_msgs/msg/PoseStamped").startswith("RIHS01_10f3786d7d40fd2b")


def test_every_type_agrees_with_rosbags() -> None:
    store = typestore()
    assert all(rihs01(store, name) == store.hash_rihs01(name) for name in store.fielddefs)


def test_description_lists_each_referenced_type_once_sorted() -> None:
    description = type_description(typestore(), "vision_msgs/msg/Detection3DArray")
    names = [t["type_name"] for t in description["referenced_type_descriptions"]]
    assert names == sorted(set(names))
    assert "vision_msgs/msg/ObjectHypothesis" in names and "builtin_interfaces/msg/Time" in names
    results = next(
        f
        for t in description["referenced_type_descriptions"]
        if t["type_name"] == "vision_msgs/msg/Detection3D"
        for f in t["fields"]
        if f["name"] == "results"
    )
    # An unbounded sequence (144) of a nested type (1).
    assert results["type"] == {
        "type_id": 145,
        "capacity": 0,
        "string_capacity": 0,
        "nested_type_name": "vision_msgs/msg/ObjectHypothesisWithPose",
    }
