"""marvin-tracker-bridge settings: the NatNet client's leaves and the `[track]` section (env
`MARVIN_TRACK_V_MAX_MPS`, flag `--track.v-max-mps`)."""

from __future__ import annotations

from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.frames import WORLD_TO_APF, WORLD_TO_MOTIVE
from services.common.config import ConfigError, Port, RuntimeConfig
from services.tracker_bridge.core import CoreSettings, TrackSettings

# Default: Motive's Y-up frame of the simulated lab (world -> Motive is WORLD_TO_MOTIVE), so the
# simulator works out of the box. A real lab measures its own and sets it.
DEFAULT_MOTIVE_TO_APF = [float(v) for v in (WORLD_TO_APF @ WORLD_TO_MOTIVE.T).reshape(9)]

MODEL_REQUEST_INTERVAL_S = 1.0
"""Least time between model-definition requests triggered by unknown rigid body ids: one a second keeps a
renamed body from flooding Motive and is found within a second; NatNet pacing, not a lab's choice. (The
client's CONNECT retry and unicast keep-alive, once a second each, are its defaults for the same reason.)"""


class TrackerConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    """OptiTrack NatNet -> ChaserStates on marvin/<lab>/tracker/chasers."""

    server_address: str = "127.0.0.1"
    """Motive's IP (command channel)."""
    local_address: str = "0.0.0.0"
    """Interface for the command socket and the multicast membership (set it on a multi-NIC board)."""
    command_port: Port = 1510
    """Motive's NatNet command port."""
    data_port: Port = 1511
    """The NatNet data (frame) port."""
    multicast: bool = True
    """False: unicast (frames arrive on the command socket; keep-alives are sent)."""
    multicast_group: str = "239.255.42.99"
    """Motive's multicast address (its default)."""
    accept_any_source: bool = False
    """Take NatNet datagrams from any address; by default only server_address's are (another host on
    the multicast group, or a forged datagram, must not move a chaser). For a Motive that streams from
    another address than it answers commands on."""
    natnet_version: str = ""
    """Force a NatNet version (e.g. '3.0'); empty = the server's from NAT_SERVERINFO (4.1 if a capture has none)."""
    bodies: dict[str, str] = msgspec.field(default_factory=lambda: {"d1": "d1", "d2": "d2", "d3": "d3"})
    """Motive rigid body name -> chaser id."""
    target_body: str = ""
    """Motive rigid body name published as the target; empty = none."""
    motive_to_apf_rotation: Annotated[list[float], Meta(min_length=9, max_length=9)] = msgspec.field(
        default_factory=lambda: list(DEFAULT_MOTIVE_TO_APF)
    )
    """Row-major 3x3 rotation, p_apf = R @ p_motive + t."""
    motive_to_apf_translation_m: Annotated[list[float], Meta(min_length=3, max_length=3)] = msgspec.field(
        default_factory=lambda: [0.0, 0.0, 0.0]
    )
    """The translation t of p_apf = R @ p_motive + t."""
    decimation: Annotated[int, Meta(ge=1, le=1000)] = 1
    """Publish every Nth mocap frame."""
    replay: str = ""
    """pcap/pcapng capture of NatNet traffic to replay instead of a live stream."""
    replay_max_speed: bool = False
    """Replay as fast as possible instead of at the recorded pace."""
    track: TrackSettings = TrackSettings()


def core_settings(config: TrackerConfig) -> CoreSettings:
    """The core's settings: the bodies, the checked Motive -> APF transform and the track section as it is."""
    rotation, translation = motive_to_apf(config)
    return CoreSettings(
        bodies=dict(config.bodies),
        target_body=config.target_body,
        rotation=tuple(float(v) for v in rotation.reshape(9)),
        translation=(float(translation[0]), float(translation[1]), float(translation[2])),
        track=config.track,
    )


def motive_to_apf(config: TrackerConfig) -> tuple[np.ndarray, np.ndarray]:
    """The configured (R, t); ConfigError unless R is a proper rotation."""
    rotation = np.asarray(config.motive_to_apf_rotation, dtype=float).reshape(3, 3)
    if not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-6) or np.linalg.det(rotation) < 0:
        raise ConfigError(
            f"setting `motive_to_apf_rotation`: Expected a proper rotation matrix (orthonormal, det +1), "
            f"got {config.motive_to_apf_rotation}"
        )
    return rotation, np.asarray(config.motive_to_apf_translation_m, dtype=float)
