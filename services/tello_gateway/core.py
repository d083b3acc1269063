"""The gateway's pure core: every drone's link plus the safety supervisor, on the caller's clock.

Safety, on top of each `DroneLink`'s command rules:
- watchdog: a flying drone that has had nothing to do and no command from guidance for `watchdog_s`
  is told `stop` (hover), once per silence, and is landed once that silence reaches `command_timeout_s`,
  whether a guidance token is alive or not (a hung guidance holds its token and commands nothing);
- guidance gone: once a guidance liveliness token has been seen, the last one vanishing stops every
  flying drone where it is (`stop`, its queued command dropped) and lands it if no guidance token is back
  within `guidance_grace_s` (a restarted APF resumes its mission within that time);
- no guidance at all: a drone found flying with no guidance token present and no command from the bus
  for `orphan_land_s` is landed (the gateway restarted mid-flight while guidance was down too);
- e-stop: `emergency` to every drone at once, bypassing every queue, repeated every `estop_repeat_s` to
  each drone until its own state shows it on the floor, and nothing else sent to it (no keep-alive: a
  drone out of reach lands itself); commands are refused until the e-stop is released;
- battery below `battery_land_pct`: the drone is landed and further moves refused, and its status says why.

Datagrams from addresses that are not a configured drone are counted (`unknown_sources`) and ignored.
"""

from __future__ import annotations

import msgspec

from schemas.tello import DroneCommand
from services.tello_gateway.link import DroneLink, Effect, LinkSettings, OptionalSeconds, Seconds

_TEXT_MAX = 1024


class SafetySettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """What the gateway does on its own when guidance goes quiet or away."""

    watchdog_s: OptionalSeconds = 2.0
    """No command from guidance for this long with nothing to do -> `stop` (hover); 0: off."""
    command_timeout_s: OptionalSeconds = 12.0
    """No command from guidance for this long with nothing to do -> land, guidance token or not; 0: off.
    Above the APF's longest deliberate silence to a flying chaser (10 s: `HELD_KEEPALIVE_S`, the `stop`
    it sends a held chaser, and `mission.pending_timeout_s`, after which a docked one lands) plus one
    cycle and the bus, so guidance at its normal cadence never trips it; below the 15 s after which a
    Tello lands itself, which the gateway's keep-alive prevents: a hung guidance lands the drones no
    later than a Tello alone would."""
    orphan_land_s: OptionalSeconds = 10.0
    """Flying, no guidance liveliness token and no command for this long -> land; 0: off (hover for ever)."""
    guidance_grace_s: OptionalSeconds = 10.0
    """Guidance's last liveliness token gone: every flying drone hovers (`stop`) this long for guidance to
    come back, then is landed; 0: landed at once. A supervisor restarts a crashed APF within a few
    seconds and it resumes its mission from its checkpoint (`checkpoint.resume_s`, the same 10 s): the
    drones must still be in the air. The gateway's keep-alive stops a hovering Tello landing itself
    (15 s without a command), so the limit is how long a drone may hover unguided: 10 s, as long as the
    APF waits out a silent gateway (`mission.t_outage_s`)."""
    estop_repeat_s: Seconds = 0.1
    """E-stopped, a drone whose state does not show it on the floor gets `emergency` again this often. A fall
    from hover (80 cm) and the state packet that shows it take about 0.5 s, leaving 1.5 s of the 2 s an
    e-stop may take: 15 tries, so with half the datagrams lost one chance in 30 000 that none arrived (at
    0.2 s, one in 250). A Tello takes a datagram every 0.1 s easily: its state streams at that rate."""


class GatewayCore:
    """Not thread-safe: the shell serialises calls (one lock)."""

    def __init__(
        self,
        drone_ips: dict[str, str],
        link_settings: LinkSettings | None = None,
        safety: SafetySettings | None = None,
    ) -> None:
        settings = link_settings or LinkSettings()
        self.safety = safety or SafetySettings()
        self.links = {drone_id: DroneLink(drone_id, settings) for drone_id in drone_ips}
        self.ip_of = dict(drone_ips)
        self.drone_at: dict[str, str] = {}
        for drone_id, ip in drone_ips.items():
            if ip in self.drone_at:
                raise ValueError(f"Expected one drone per IP, got {self.drone_at[ip]!r} and {drone_id!r} on {ip}")
            self.drone_at[ip] = drone_id
        self.last_guidance_s = dict.fromkeys(drone_ips, 0.0)
        self.watchdog_fired = dict.fromkeys(drone_ips, False)
        self.guidance_tokens: set[str] = set()
        self.guidance_seen = False
        self.guidance_lost_s: float | None = None
        """When the last guidance token went (None while one is held, or before any was seen)."""
        self._started_s: float | None = None
        self.notices: list[str] = []
        """What the watchdog did on its own since the shell last took them (`take_notices`), for its log."""
        self.counters: dict[str, int] = {
            "unknown_sources": 0,
            "unknown_drones": 0,
            "watchdog_stops": 0,
            "watchdog_landings": 0,
            "battery_landings": 0,
            "guidance_lost_landings": 0,
            "guidance_lost_holds": 0,
            "estops": 0,
        }

    # --- bus inputs -------------------------------------------------------------------------------
    def submit(self, command: DroneCommand, now_s: float) -> list[Effect]:
        link = self.links.get(command.drone_id)
        if link is None:
            # Another gateway's drone, maybe: its own gateway answers it, and two answers on one reply key
            # would contradict each other.
            self.counters["unknown_drones"] += 1
            return []
        self.last_guidance_s[command.drone_id] = now_s
        self.watchdog_fired[command.drone_id] = False
        return link.submit(command, now_s)

    def estop(self, engaged: bool, reason: str, now_s: float) -> list[Effect]:
        effects: list[Effect] = []
        for link in self.links.values():
            if engaged:
                effects += link.engage_estop(now_s, reason or "e-stop")
            else:
                link.release_estop(now_s)
        if engaged:
            self.counters["estops"] += 1
        return effects

    @property
    def estopped(self) -> bool:
        return any(link.estopped for link in self.links.values())

    def estop_standing(self, now_s: float) -> dict[str, tuple[str, str]]:
        """Drone -> (`confirmed down` | `unconfirmed`, why), while e-stopped."""
        return {drone_id: link.estop_standing(now_s) for drone_id, link in self.links.items()}

    def guidance_liveliness(self, key: str, alive: bool, now_s: float) -> list[Effect]:
        if alive:
            self.guidance_tokens.add(key)
            self.guidance_seen = True
            self.guidance_lost_s = None
            return []
        self.guidance_tokens.discard(key)
        if not self.guidance_seen or self.guidance_tokens or self.guidance_lost_s is not None:
            return []
        self.guidance_lost_s = now_s
        effects: list[Effect] = []
        for link in self.links.values():
            # An e-stopped drone's motors are off, and one landing already is on its way down.
            if not link.flying or link.estopped or link.forced_reason:
                continue
            if self.safety.guidance_grace_s <= 0:
                self.counters["guidance_lost_landings"] += 1
                effects += link.force_land(now_s, "guidance gone")
            else:
                # What the gone guidance decided is no longer watched by anyone: stop it, fly nothing queued.
                self.counters["guidance_lost_holds"] += 1
                effects += link.drop_pending("guidance gone")
                effects += link.hover(now_s, "guidance gone: hovering until it is back")
        return effects

    def take_notices(self) -> list[str]:
        notices, self.notices = self.notices, []
        return notices

    # --- UDP inputs -------------------------------------------------------------------------------
    def on_reply(self, drone_id: str, sender_ip: str, data: bytes, now_s: float) -> list[Effect]:
        """A datagram on drone `drone_id`'s socket; one from any other address is not its reply."""
        if self.ip_of.get(drone_id) != sender_ip:
            self.counters["unknown_sources"] += 1
            return []
        return self.links[drone_id].on_reply(data, now_s)

    def on_state(self, sender_ip: str, data: bytes, now_s: float) -> None:
        drone_id = self.drone_at.get(sender_ip)
        if drone_id is None:
            self.counters["unknown_sources"] += 1
            return
        self.links[drone_id].on_state(data, now_s)

    # --- timers -----------------------------------------------------------------------------------
    def tick(self, now_s: float) -> list[Effect]:
        if self._started_s is None:
            self._started_s = now_s
        effects: list[Effect] = []
        for drone_id, link in self.links.items():
            effects += link.tick(now_s)
            effects += link.estop_tick(now_s, self.safety.estop_repeat_s)
            effects += self._battery(link, now_s)
            effects += self._watchdog(drone_id, link, now_s)
            effects += self._orphaned(drone_id, link, now_s, self._started_s)
            effects += self._guidance_gone(link, now_s)
        return effects

    def _battery(self, link: DroneLink, now_s: float) -> list[Effect]:
        if link.battery_low and link.flying and not link.forced_reason and not link.estopped:
            self.counters["battery_landings"] += 1
            return link.force_land(now_s, f"battery {link.battery_pct} % below {link.settings.battery_land_pct} %")
        return []

    def _watchdog(self, drone_id: str, link: DroneLink, now_s: float) -> list[Effect]:
        """`stop` after `watchdog_s` of silence, then land at `command_timeout_s` of the same silence."""
        if not link.flying or link.forced_reason or link.estopped:
            return []
        busy = link.pending is not None or (link.in_flight is not None and link.in_flight.command_id is not None)
        # Silence counts from this gateway's own start at the earliest: a gateway restarted under flying drones
        # learns they fly from their state and has heard no guidance yet, which is no silence of guidance's.
        started_s = self._started_s if self._started_s is not None else now_s
        quiet_s = now_s - max(self.last_guidance_s[drone_id], link.idle_since_s, started_s)
        if busy:
            return []
        land_after = self.safety.command_timeout_s
        if 0 < land_after <= quiet_s:
            self.counters["watchdog_landings"] += 1
            self.notices.append(f"{drone_id} landing: no command from guidance for {quiet_s:.1f} s")
            return link.force_land(now_s, f"no command from guidance for {quiet_s:.1f} s")
        hover_after = self.safety.watchdog_s
        if hover_after <= 0 or self.watchdog_fired[drone_id] or quiet_s < hover_after:
            return []
        self.watchdog_fired[drone_id] = True
        self.counters["watchdog_stops"] += 1
        self.notices.append(f"{drone_id} hovering: no command from guidance for {quiet_s:.1f} s")
        return link.hover(now_s, f"no command from guidance for {quiet_s:.1f} s")

    def _orphaned(self, drone_id: str, link: DroneLink, now_s: float, started_s: float) -> list[Effect]:
        limit = self.safety.orphan_land_s
        if limit <= 0 or self.guidance_seen or not link.flying or link.forced_reason or link.estopped:
            return []  # guidance seen here, then gone: `_guidance_gone` decides
        quiet_s = now_s - max(self.last_guidance_s[drone_id], started_s)
        if quiet_s < limit:
            return []
        self.counters["guidance_lost_landings"] += 1
        return link.force_land(now_s, f"no guidance: no token and no command for {quiet_s:.1f} s")

    def _guidance_gone(self, link: DroneLink, now_s: float) -> list[Effect]:
        lost_s, limit = self.guidance_lost_s, self.safety.guidance_grace_s
        if lost_s is None or limit <= 0 or not link.flying or link.forced_reason or link.estopped:
            return []
        if now_s - lost_s < limit:
            return []
        self.counters["guidance_lost_landings"] += 1
        return link.force_land(now_s, f"guidance gone for {now_s - lost_s:.1f} s")

    # --- status -----------------------------------------------------------------------------------
    def status_known(self, drone_id: str, now_s: float) -> bool:
        """Whether the gateway knows enough to publish a drone's status: it has heard from the drone, or the
        drone has had `link_timeout_s` to answer (its link is then down). A gateway restarted under flying
        drones learns they fly from their state stream: a status before it would say `flying: false`."""
        link = self.links[drone_id]
        if link.last_rx_s is not None:
            return True
        return self._started_s is not None and now_s - self._started_s >= link.settings.link_timeout_s

    def status_fields(self, drone_id: str) -> dict[str, object]:
        """DroneStatus fields (no header), clamped into the schema's ranges."""
        link = self.links[drone_id]
        state = link.state
        busy = link.in_flight is not None or link.pending is not None or link.quarantine_since_s is not None
        return {
            "drone_id": drone_id,
            "link_up": link.link_up,
            "sdk_mode": link.sdk_mode,
            "flying": link.flying,
            "busy": busy,
            "battery_pct": _clamp(state.bat, 0, 100) if state else 0,
            "height_cm": _clamp(state.h, -10000, 10000) if state else 0,
            "tof_cm": _clamp(state.tof, -10000, 100000) if state else 0,
            "flight_time_s": max(0, state.time) if state else 0,
            "last_command_id": link.last_command_id,
            "last_response": link.last_response[:_TEXT_MAX],
            "last_error": link.last_error[:_TEXT_MAX],
            "state_packets": link.counters["state_packets"],
            "bad_packets": link.counters["bad_packets"],
        }


def _clamp(value: int, low: int, high: int) -> int:
    return max(low, min(high, value))
