"""marvin-tracker-bridge settings (TOML, env MARVIN_<FIELD>, or --field-name flags)."""

from __future__ import annotations

from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.frames import WORLD_TO_APF, WORLD_TO_MOTIVE
from services.common.config import ConfigError, RuntimeConfig

# Default: Motive's Y-up frame of the simulated lab (world -> Motive is WORLD_TO_MOTIVE), so the
# simulator works out of the box. A real lab measures its own and sets it.
DEFAULT_MOTIVE_TO_APF = [float(v) for v in (WORLD_TO_APF @ WORLD_TO_MOTIVE.T).reshape(9)]

Port = Annotated[int, Meta(ge=0, le=65535)]
Positive = Annotated[float, Meta(gt=0.0, le=1e6)]


class TrackerConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    """OptiTrack NatNet -> ChaserStates on marvin/<lab>/tracker/chasers."""

    server_address: str = "127.0.0.1"
    """Motive's IP (command channel)."""
    local_address: str = "0.0.0.0"
    """Interface for the command socket and the multicast membership (set it on a multi-NIC board)."""
    command_port: Port = 1510
    data_port: Port = 1511
    multicast: bool = True
    """False: unicast (frames arrive on the command socket; keep-alives are sent)."""
    multicast_group: str = "239.255.42.99"
    accept_any_source: bool = False
    """Take NatNet datagrams from any address; by default only server_address's are (another host on
    the multicast group, or a forged datagram, must not move a chaser). For a Motive that streams from
    another address than it answers commands on."""
    natnet_version: str = ""
    """Force a NatNet version (e.g. '3.0'); empty = the server's from NAT_SERVERINFO (4.1 if a capture has none)."""
    connect_retry_s: Positive = 1.0
    keepalive_period_s: Positive = 1.0
    model_request_interval_s: Positive = 1.0
    """Least time between model-definition requests triggered by unknown rigid body ids."""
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
    v_max_mps: Positive = 3.0
    """Jump gate: a sample farther than v_max * dt + jump_margin_m from the last good one is rejected."""
    jump_margin_m: Annotated[float, Meta(ge=0.0, le=10.0)] = 0.05
    max_jump_m: Annotated[float, Meta(gt=0.0, le=100.0)] = 0.5
    """However long the gap, a live track never moves further than this in one sample (a dropout
    must not open the gate for a ghost at the target's foil)."""
    t_stale_s: Positive = 0.5
    confirm_frames: Annotated[int, Meta(ge=1, le=10000)] = 12
    """A body that reappears beyond the gate is accepted after this many mutually consistent frames."""
    acquire_frames: Annotated[int, Meta(ge=1, le=10000)] = 3
    """A body's first fix needs this many mutually consistent frames (confirm_frames is for reappearing)."""
    velocity_tau_s: Annotated[float, Meta(ge=0.0, le=10.0)] = 0.04
    """Time constant of the exponential filter on finite-difference velocity; 0 = raw difference."""
    max_gap_s: Positive = 0.25
    """A gap in good samples longer than this restarts the velocity estimate."""
    decimation: Annotated[int, Meta(ge=1, le=1000)] = 1
    """Publish every Nth mocap frame."""
    replay: str = ""
    """pcap/pcapng capture of NatNet traffic to replay instead of a live stream."""
    replay_max_speed: bool = False
    """Replay as fast as possible instead of at the recorded pace."""


def motive_to_apf(config: TrackerConfig) -> tuple[np.ndarray, np.ndarray]:
    """The configured (R, t); ConfigError unless R is a proper rotation."""
    rotation = np.asarray(config.motive_to_apf_rotation, dtype=float).reshape(3, 3)
    if not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-6) or np.linalg.det(rotation) < 0:
        raise ConfigError(
            f"setting `motive_to_apf_rotation`: Expected a proper rotation matrix (orthonormal, det +1), "
            f"got {config.motive_to_apf_rotation}"
        )
    return rotation, np.asarray(config.motive_to_apf_translation_m, dtype=float)
