"""Settings of `marvin-tello-gateway`: a few leaves and the sections `[link]` (each drone's SDK link) and
`[safety]` (what the gateway does alone), e.g. env `MARVIN_LINK_MAX_RETRIES`, flag `--link.max-retries`."""

from __future__ import annotations

import ipaddress
from typing import Annotated

from msgspec import Meta

from schemas.keys import concrete_chunk
from services.common.config import ChunkId, ConfigError, Port, RuntimeConfig
from services.tello_gateway.core import SafetySettings
from services.tello_gateway.link import LinkSettings

TICK_S = 0.01
"""The gateway's timer loop runs this often (timeouts, keep-alives, the watchdog): far finer than any
timeout it checks, so nothing a lab would tune."""


class GatewayConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    """Tello gateway: bus drone commands <-> Tello SDK over UDP, one socket per drone."""

    drones: dict[str, str] = {}
    """Drone id -> "ip" or "ip:port" (port defaults to `command_port`), e.g. `d1=127.0.0.2,d2=127.0.0.3`."""
    command_port: Port = 8889
    """The drones' SDK command port."""
    state_port: Port = 8890
    """Local port the drones' state strings arrive on (one socket for all, demultiplexed by source IP)."""
    listen_host: str = "0.0.0.0"
    """Local address of the command sockets and the state socket."""
    status_rate_hz: Annotated[float, Meta(ge=5.0, le=100.0)] = 10.0
    """DroneStatus messages per second per drone."""
    guidance_service: ChunkId = "apf"
    """The guidance service whose liveliness token the gateway watches (with `guidance_instance`)."""
    guidance_instance: ChunkId = "0"
    """The one guidance instance the gateway answers to: its token `marvin/<lab>/alive/<guidance_service>/
    <guidance_instance>` seen, then gone -> hover, then land (`safety.guidance_grace_s`). Any other token,
    a second APF's or a stranger's, keeps no drone up."""
    state_dir: str = "runs/gateway/state"
    """Where the latched e-stop is kept (`estop-<lab>-<instance>.latch`), so a restarted gateway is still
    e-stopped; empty: kept in memory only (and by the peers it asks at start). In a container, a volume."""
    latch_query_s: Annotated[float, Meta(gt=0.0, le=30.0)] = 1.0
    """At start, how long to wait for the other gateways' latched e-stop (their answer on their ack key)."""
    link: LinkSettings = LinkSettings()
    safety: SafetySettings = SafetySettings()

    def drone_addresses(self) -> dict[str, tuple[str, int]]:
        """Parsed `drones`; ConfigError naming the entry when one is not `ip[:port]`."""
        if not self.drones:
            raise ConfigError("setting `drones`: Expected at least one `id=ip[:port]`, got none")
        addresses: dict[str, tuple[str, int]] = {}
        for drone_id, text in self.drones.items():
            try:
                concrete_chunk(drone_id, "drone id")  # it names the drone's status and reply keys
            except ValueError as exc:
                raise ConfigError(f"setting `drones`: {exc}") from None
            host, sep, port_text = text.strip().rpartition(":")
            if not sep:
                host, port_text = text.strip(), str(self.command_port)
            try:
                ipaddress.IPv4Address(host)
                port = int(port_text)
                if not 1 <= port <= 65535:
                    raise ValueError
            except ValueError:
                raise ConfigError(f"setting `drones`: Expected `ip[:port]`, got {text!r} - at `{drone_id}`") from None
            owner = next((other for other, (other_host, _) in addresses.items() if other_host == host), None)
            if owner is not None:
                # State datagrams carry no drone id: the source address is all that tells drones apart.
                raise ConfigError(
                    f"setting `drones`: Expected one drone per IP, got {owner!r} and {drone_id!r} on {host}"
                )
            addresses[drone_id] = (host, port)
        return addresses
