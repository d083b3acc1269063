"""Zenoh key expressions: the only place where topic strings are built.

marvin/<lab>/vision/<camera>/observation   TargetObservation
marvin/<lab>/sim/camera/<camera>/frame     RgbdFrame
marvin/<lab>/tracker/chasers               ChaserStates
marvin/<lab>/apf/cmd/<drone>               DroneCommand
marvin/<lab>/apf/events                    MissionEvent
marvin/<lab>/apf/guidance                  GuidanceRecord
marvin/<lab>/apf/target_motion             TargetMotion
marvin/<lab>/mission/control               MissionControl
marvin/<lab>/tello/<drone>/status          DroneStatus
marvin/<lab>/tello/<drone>/reply           CommandReply
marvin/<lab>/estop                         EStop (engages only)
marvin/<lab>/estop/release                 EStopRelease (operator only)
marvin/<lab>/estop/ack/<gateway instance>  EStopAck
marvin/<lab>/health/<service>/<instance>   ServiceHealth
marvin/<lab>/clock                         ClockTick
marvin/<lab>/alive/<service>/<instance>    liveliness tokens (no payload)
"""

from __future__ import annotations

import re
from dataclasses import dataclass

ROOT = "marvin"
CHUNK_PATTERN = r"^[A-Za-z0-9_.\-]+\Z"
r"""One key chunk (a lab, camera, drone, service or instance name); settings use it as their pattern.
`\Z`, not `$`, which would also let a trailing newline through into a key nobody subscribes to."""
_CHUNK = re.compile(CHUNK_PATTERN)


def concrete_chunk(value: str, what: str) -> str:
    """`value` if it names one thing (no wildcard): what a publisher's key, or an id from a message, needs."""
    if not _CHUNK.match(value):
        raise ValueError(f"Expected {what} made of letters, digits, '_', '.', '-', got {value!r}")
    return value


def _chunk(value: str, what: str) -> str:
    return value if value == "*" else concrete_chunk(value, what)


@dataclass(frozen=True)
class Keys:
    """Key builders for one lab. `*` is accepted wherever a subscriber wants every instance."""

    lab: str = "lab"

    def __post_init__(self) -> None:
        _chunk(self.lab, "lab")

    @property
    def prefix(self) -> str:
        return f"{ROOT}/{self.lab}"

    def observation(self, camera: str = "*") -> str:
        return f"{self.prefix}/vision/{_chunk(camera, 'camera id')}/observation"

    def camera_frame(self, camera: str = "*") -> str:
        return f"{self.prefix}/sim/camera/{_chunk(camera, 'camera id')}/frame"

    def chasers(self) -> str:
        return f"{self.prefix}/tracker/chasers"

    def command(self, drone: str = "*") -> str:
        return f"{self.prefix}/apf/cmd/{_chunk(drone, 'drone id')}"

    def events(self) -> str:
        return f"{self.prefix}/apf/events"

    def guidance(self) -> str:
        return f"{self.prefix}/apf/guidance"

    def target_motion(self) -> str:
        return f"{self.prefix}/apf/target_motion"

    def mission_control(self) -> str:
        return f"{self.prefix}/mission/control"

    def status(self, drone: str = "*") -> str:
        return f"{self.prefix}/tello/{_chunk(drone, 'drone id')}/status"

    def reply(self, drone: str = "*") -> str:
        return f"{self.prefix}/tello/{_chunk(drone, 'drone id')}/reply"

    def estop(self) -> str:
        return f"{self.prefix}/estop"

    def estop_release(self) -> str:
        return f"{self.prefix}/estop/release"

    def estop_ack(self, gateway: str = "*") -> str:
        """`gateway` is the gateway's instance: one ack key per gateway, so each one's answer is told apart."""
        return f"{self.prefix}/estop/ack/{_chunk(gateway, 'gateway instance')}"

    def health(self, service: str = "*", instance: str = "*") -> str:
        return f"{self.prefix}/health/{_chunk(service, 'service')}/{_chunk(instance, 'instance')}"

    def clock(self) -> str:
        return f"{self.prefix}/clock"

    def alive(self, service: str = "*", instance: str = "*") -> str:
        return f"{self.prefix}/alive/{_chunk(service, 'service')}/{_chunk(instance, 'instance')}"

    def everything(self) -> str:
        return f"{self.prefix}/**"
