"""The ROS 2 message definitions the converter uses: Jazzy's standard types (rosbags' typestore) plus
vision_msgs, which is not among them and is registered from its published .msg text."""

from __future__ import annotations

from functools import cache

from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

DISTRO = Stores.ROS2_JAZZY
"""The ROS 2 release whose definitions (and so type hashes) the bag and the bridge speak: the first LTS
release with type hashes and rmw_zenoh."""

# vision_msgs 4.1.1 (ros-perception/vision_msgs, branch ros2, Apache-2.0), comments left out: they do
# not enter the type hash. Field order and types are the package's, or the hash would not match.
VISION_MSGS = {
    "vision_msgs/msg/ObjectHypothesis": "string class_id\nfloat64 score\n",
    "vision_msgs/msg/ObjectHypothesisWithPose": (
        "vision_msgs/ObjectHypothesis hypothesis\ngeometry_msgs/PoseWithCovariance pose\n"
    ),
    "vision_msgs/msg/BoundingBox3D": "geometry_msgs/Pose center\ngeometry_msgs/Vector3 size\n",
    "vision_msgs/msg/Detection3D": (
        "std_msgs/Header header\nvision_msgs/ObjectHypothesisWithPose[] results\n"
        "vision_msgs/BoundingBox3D bbox\nstring id\n"
    ),
    "vision_msgs/msg/Detection3DArray": "std_msgs/Header header\nvision_msgs/Detection3D[] detections\n",
}


@cache
def typestore() -> Typestore:
    """One shared typestore (building one parses every definition, which takes a while)."""
    store = get_typestore(DISTRO)
    types: dict = {}
    for name, text in VISION_MSGS.items():
        types.update(get_types_from_msg(text, name))
    store.register(types)
    return store
