"""NatNet (OptiTrack Motive) wire codec: one message per module, symmetric serialize/deserialize.

`wire`        bounds-checked Reader / Writer, NatNetDecodeError, Version
`packet`      message ids and the 4-byte header
`commands`    CONNECT, KEEPALIVE, REQUEST_MODELDEF, REQUEST / RESPONSE strings
`server_info` NAT_SERVERINFO
`model_def`   NAT_MODELDEF (data descriptions)
`bodies`      rigid bodies, skeletons, assets, markers (parts of a frame)
`frame`       NAT_FRAMEOFDATA for the 3.0, 3.1, 4.0 and 4.1 layouts
`codec`       decode(datagram, version) / encode(...) by message id
"""

from services.tracker_bridge.natnet.bodies import RigidBody
from services.tracker_bridge.natnet.codec import Empty, Message, Response, Text, decode, encode, to_json
from services.tracker_bridge.natnet.commands import Connect
from services.tracker_bridge.natnet.frame import FrameOfData, FrameSuffix
from services.tracker_bridge.natnet.model_def import ModelDefinitions, RigidBodyDescription
from services.tracker_bridge.natnet.packet import MessageId
from services.tracker_bridge.natnet.server_info import ServerInfo
from services.tracker_bridge.natnet.wire import SUPPORTED_VERSIONS, NatNetDecodeError, Version

__all__ = [
    "SUPPORTED_VERSIONS",
    "Connect",
    "Empty",
    "FrameOfData",
    "FrameSuffix",
    "Message",
    "MessageId",
    "ModelDefinitions",
    "NatNetDecodeError",
    "Response",
    "RigidBody",
    "RigidBodyDescription",
    "ServerInfo",
    "Text",
    "Version",
    "decode",
    "encode",
    "to_json",
]
