"""One drone's link: handshake, one command in flight, latest-wins pending slot, timeouts, retries.

Pure: no sockets, no clock. Every method takes `now_s` and returns effects (`Send` a datagram,
`Report` what became of a bus command) for the shell to carry out.

Rules (the Tello's own behaviour dictates them):
- The drone ignores commands that arrive while it moves, so only one command is ever in flight; a
  bus command that arrives meanwhile waits in the pending slot, and a newer one replaces it
  (the replaced one is reported `superseded`).
- A reply is matched to the one command in flight, never to a later one: after a `go` or `takeoff`
  times out its `ok` may still come, so the link waits (`quarantine`) until that late `ok` arrives
  or the state stream shows the drone at rest, before sending anything else.
- A reply must be of the kind the command in flight gets: a value for a query (`battery?`), `ok` or
  an error for anything else. A command sent more than once, or interrupted by `stop` / `emergency`,
  may still be answered after its first reply; those strays are waited for (`stray_wait_s`) before
  the next command goes out, so none of them is taken for its reply.
- Only commands whose repetition cannot move the drone twice are re-sent on timeout (`command`,
  queries, `stop`, `land`, `emergency`). A `go` or `takeoff` is re-sent only when the state stream
  shows no sign of it NOT_STARTED_S after it was sent, the drone at rest (its datagram was lost), at
  most `max_retries` times; a takeoff the state shows done (up and at rest) whose `ok` never came is
  reported `ok`, saying so, and its `ok` is owed as a stray.
- `stop` and `emergency` act mid-move: they are sent at once, and the command they interrupt is
  reported `dropped`.
- E-stopped (`engage_estop`), the drone gets nothing but `emergency`, repeated (`estop_tick`) until a state
  packet heard since shows it on the floor: no handshake, no keep-alive, so a drone out of reach lands
  itself after the Tello's 15 s without a command. Only `release_estop` ends it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

import msgspec
from msgspec import Meta

from schemas.common import Header
from schemas.tello import Action, CommandReply, DroneCommand, Emergency, Go, Stop, Takeoff, go_refusal
from services.tello_gateway.sdk import Malformed, Reply, TelloState, action_text, parse_reply, parse_state

REPEAT_SAFE_VERBS = frozenset({"command", "stop", "land", "emergency", "battery?"})
PREEMPTING_VERBS = frozenset({"stop", "emergency"})
MOTION_VERBS = frozenset({"takeoff", "go"})


Seconds = Annotated[float, Meta(gt=0.0, le=3600.0)]
OptionalSeconds = Annotated[float, Meta(ge=0.0, le=3600.0)]

AT_REST_S = 0.5
"""The state stream must show a drone still (fresh and without a gap) this long before it counts as at rest:
five of the Tello's 10 Hz state packets, a property of the drone, not of a lab."""


class LinkSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """One drone's SDK link: timeouts, re-sends, keep-alive and quarantine."""

    command_timeout_s: Seconds = 1.0
    """A command other than takeoff, land or go with no reply for this long has timed out."""
    takeoff_timeout_s: Seconds = 20.0
    """How long a takeoff may take before it has timed out."""
    land_timeout_s: Seconds = 15.0
    """How long a land may take before it has timed out."""
    go_timeout_margin_s: Seconds = 5.0
    """A `go` may take distance / speed plus this long before it times out."""
    max_retries: Annotated[int, Meta(ge=0, le=10)] = 2
    """Re-sends of a command that is safe to repeat (never a `go` or `takeoff`)."""
    handshake_retry_s: Seconds = 1.0
    """The SDK handshake (`command`) is sent again this often until the drone answers."""
    keepalive_s: OptionalSeconds = 5.0
    """Idle drones get `battery?` this often so they never land themselves (the Tello does after 15 s); 0: off."""
    link_timeout_s: Seconds = 3.0
    """No datagram from a drone for this long: its link is down."""
    quarantine_s: Seconds = 2.0
    """After a motion command timed out, wait at least this long (and for the drone to be at rest)."""
    battery_land_pct: Annotated[int, Meta(ge=0, le=100)] = 15
    """Below this the drone is landed and takeoff / go are refused."""
    stray_wait_s: OptionalSeconds = 0.5
    """After a re-sent or interrupted command, wait this long for the replies it may still get before the next
    command goes out, so none is taken for that one's reply."""


ON_FLOOR_CM = 30
"""Below this height a drone counts as on the floor when its takeoff is sent."""
TAKEOFF_DONE_CM = 60
"""A Tello's takeoff climbs to about 80 cm: one at rest (with a fresh state stream) at or above this
height has finished taking off."""
NOT_STARTED_S = {"takeoff": 3.0, "go": 1.5}
"""A motion the state shows no sign of this long after it was sent was never heard: a Tello's motors
spin up within about a second of `takeoff`, and a `go` moves within a few hundred milliseconds."""
RESEND_MIN_SPEED_CMPS = 30
"""A slower `go` is never sent again: its speed may read 0 in the state's whole dm/s."""
STATE_GAP_S = 0.3
"""The Tello streams its state at 10 Hz: a longer gap is lost packets, in which it may have done anything.
The state only shows the drone at rest, or a motion never started, over a stretch without such a gap."""


@dataclass(frozen=True)
class Send:
    drone_id: str
    text: str


@dataclass(frozen=True)
class Report:
    """The fate of a bus command (`CommandReply` fields without the header)."""

    drone_id: str
    command_id: int
    outcome: str
    detail: str = ""
    sent_attempts: int = 0
    round_trip_s: float = 0.0
    observation_age_s: float | None = None
    mocap_age_s: float | None = None

    def reply(self, header: Header) -> CommandReply:
        """The CommandReply that says it on the bus."""
        return CommandReply(
            header=header,
            drone_id=self.drone_id,
            command_id=self.command_id,
            outcome=self.outcome,  # type: ignore[arg-type]
            detail=self.detail[:1024],
            sent_attempts=self.sent_attempts,
            round_trip_s=self.round_trip_s,
            observation_age_s=self.observation_age_s,
            mocap_age_s=self.mocap_age_s,
        )


Effect = Send | Report


@dataclass
class InFlight:
    text: str
    verb: str
    command_id: int | None
    """None for the gateway's own commands (handshake, keep-alive, safety)."""
    first_sent_s: float
    last_sent_s: float
    timeout_s: float
    attempts: int = 1
    h_at_send_cm: int | None = None
    """The state's height when it was last sent (None: no state yet)."""
    observation_age_s: float | None = None
    """How old the observation behind the move was when its first datagram left (DroneCommand's age plus
    the command's wait here)."""
    mocap_age_s: float | None = None

    @property
    def repeat_safe(self) -> bool:
        return self.verb in REPEAT_SAFE_VERBS

    def answered_by(self, reply: Reply) -> bool:
        """Whether `reply` is of the kind this command gets (a query's value is no `go`'s `ok`)."""
        if reply.kind == "error":
            return True
        return (reply.kind == "value") == self.verb.endswith("?")


def go_timeout(go: Go, margin_s: float) -> float:
    distance_cm = (go.x_cm**2 + go.y_cm**2 + go.z_cm**2) ** 0.5
    return distance_cm / go.speed_cmps + margin_s


@dataclass
class DroneLink:
    drone_id: str
    settings: LinkSettings = field(default_factory=LinkSettings)

    def __post_init__(self) -> None:
        self.sdk_mode = False
        self.link_up = False
        self.ever_up = False
        self.flying = False
        self.in_flight: InFlight | None = None
        self.pending: DroneCommand | None = None
        self.pending_since_s = 0.0
        """When the pending command arrived: its wait here adds to the age of what decided it."""
        self.internal_next: str | None = None
        """A safety command (`land`) to send as soon as nothing is in flight, ahead of the pending slot."""
        self.forced_reason = ""
        """Set while the gateway lands the drone on its own (battery, guidance gone): bus moves are refused."""
        self.estopped = False
        self.estop_since_s: float | None = None
        """When the e-stop engaged (None: not e-stopped)."""
        self.down_seen_s: float | None = None
        """E-stopped: when a state packet first showed the drone on the floor since (None: not seen down)."""
        self.down_unsure_until_s = -1e18
        """E-stopped: a state on the floor before this confirms nothing (a takeoff in flight may still lift)."""
        self.last_emergency_s = -1e18
        self.emergencies_sent = 0
        """`emergency` datagrams sent since the e-stop engaged."""
        self.quarantine_since_s: float | None = None
        self.strays_owed = 0
        """Replies still owed by commands already answered, re-sent or interrupted (see `stray_wait_s`)."""
        self.strays_until_s = -1e18
        """Until when nothing new is sent while `strays_owed` is above zero."""
        self.state: TelloState | None = None
        self.last_rx_s: float | None = None
        self.last_state_s: float | None = None
        self.last_motion_s = -1e18
        self.still_since_s: float | None = None
        """From this state packet on, every packet has shown the drone still, with no gap (None: moving)."""
        self.state_gap_at_s = -1e18
        """When the state stream last came back after a gap longer than STATE_GAP_S."""
        self.last_sent_s = -1e18
        self.last_handshake_s = -1e18
        self.last_command_id = -1
        self.idle_since_s = 0.0
        """When the last bus command finished (answered or timed out): the watchdog counts from here."""
        self.last_response = ""
        self.last_error = ""
        self.counters: dict[str, int] = {
            "state_packets": 0,
            "bad_packets": 0,
            "bad_replies": 0,
            "late_replies": 0,
            "oks_seen_in_state": 0,
            "motions_resent": 0,
        }

    # --- from the bus ------------------------------------------------------------------------------
    def submit(self, command: DroneCommand, now_s: float) -> list[Effect]:
        refusal = self.refusal(command.action)
        if refusal is not None:
            return [Report(self.drone_id, command.command_id, "rejected", refusal)]
        verb = action_text(command.action).split()[0]
        if verb in PREEMPTING_VERBS:
            return self._preempt(action_text(command.action), command.command_id, now_s)
        effects: list[Effect] = []
        if self.pending is not None:
            effects.append(Report(self.drone_id, self.pending.command_id, "superseded", "a newer command arrived"))
        self.pending, self.pending_since_s = command, now_s
        return effects + self._send_next(now_s)

    def refusal(self, action: Action) -> str | None:
        """Why the gateway will not send this action (the limit or state), or None."""
        if isinstance(action, Go):
            limit = go_refusal(action.x_cm, action.y_cm, action.z_cm, action.speed_cmps)
            if limit is not None:
                return limit
        if isinstance(action, Emergency):
            return None
        if self.estopped:
            return "e-stop engaged"
        if self.ever_up and not self.link_up:
            return "link lost"
        if self.forced_reason and not isinstance(action, Stop):
            return f"gateway is landing the drone: {self.forced_reason}"
        if isinstance(action, Takeoff | Go) and self.battery_low:
            return f"battery {self.battery_pct} % below {self.settings.battery_land_pct} %"
        return None

    @property
    def battery_pct(self) -> int:
        return self.state.bat if self.state is not None else 0

    @property
    def battery_low(self) -> bool:
        return self.state is not None and self.state.bat < self.settings.battery_land_pct

    # --- from the drone ---------------------------------------------------------------------------
    def on_reply(self, data: bytes, now_s: float) -> list[Effect]:
        reply = parse_reply(data)
        if isinstance(reply, Malformed):
            self.counters["bad_replies"] += 1
            return []
        self._heard(now_s)
        flight = self.in_flight
        if flight is None or not flight.answered_by(reply):
            return self._stray(now_s)
        self.in_flight = None
        if flight.command_id is not None:
            self.idle_since_s = now_s
        self.last_response = reply.text
        ok = reply.kind != "error"
        self._after_reply(flight.verb, ok, reply.text)
        effects: list[Effect] = []
        if flight.command_id is not None:
            outcome = "ok" if ok else "error"
            rtt = max(0.0, now_s - flight.last_sent_s)
            effects.append(self._report(flight, outcome, reply.text, rtt))
        self._owe_strays(flight.attempts - 1, now_s)
        return effects + self._send_next(now_s)

    def _stray(self, now_s: float) -> list[Effect]:
        """A reply to no command in flight: one a re-sent or interrupted command still owed, or the late
        `ok` a quarantine waits for; either way it answers nothing sent since."""
        self.counters["late_replies"] += 1
        if self.strays_owed > 0:
            self.strays_owed -= 1
        elif self.quarantine_since_s is not None:
            self.quarantine_since_s = None  # the late `ok` we waited for: the drone is free
        else:
            return []
        return self._send_next(now_s)

    def _owe_strays(self, count: int, now_s: float) -> None:
        if count > 0:
            self.strays_owed += count
        if self.strays_owed > 0:
            self.strays_until_s = now_s + self.settings.stray_wait_s

    def _waiting_for_strays(self, now_s: float) -> bool:
        return self.strays_owed > 0 and now_s < self.strays_until_s

    def _after_reply(self, verb: str, ok: bool, text: str) -> None:
        if verb == "land":
            self.forced_reason = ""  # landed, or it was not flying: either way the forced landing is over
        if not ok:
            self.last_error = f"{verb}: {text}"
            return
        if verb == "command":
            self.sdk_mode = True
        elif verb == "takeoff":
            self.flying = True
        elif verb == "land":
            self.flying = False

    def on_state(self, data: bytes, now_s: float) -> bool:
        """Take one state datagram; False when it was malformed (counted)."""
        state = parse_state(data)
        if isinstance(state, Malformed):
            self.counters["bad_packets"] += 1
            return False
        self.counters["state_packets"] += 1
        previous = self.state
        gap = self.last_state_s is None or now_s - self.last_state_s > STATE_GAP_S
        if gap:
            self.state_gap_at_s = now_s
        moving = state.vgx != 0 or state.vgy != 0 or state.vgz != 0
        if moving or (previous is not None and abs(state.h - previous.h) > 2):
            self.last_motion_s = now_s
            self.still_since_s = None
        elif self.still_since_s is None or gap:
            self.still_since_s = now_s
        if self.estop_since_s is not None:
            # Only the drone's own state confirms it down: an `emergency` lost on the way leaves it flying.
            if state.h > 0:
                self.down_seen_s = None
            elif self.down_seen_s is None and now_s >= self.down_unsure_until_s:
                self.down_seen_s = now_s
        if state.h > 0:
            self.flying = True
        elif previous is not None and previous.h > 0 and (self.in_flight is None or self.in_flight.verb != "takeoff"):
            # Down (auto-land, a land whose `ok` is lost, an emergency that got no reply): whatever is in
            # flight but a takeoff, which starts from the floor. Missed, the gateway would land it for ever.
            self.flying = False
        self.state = state
        self.last_state_s = now_s
        self._heard(now_s)
        return True

    def _heard(self, now_s: float) -> None:
        self.last_rx_s = now_s
        if not self.link_up:
            self.link_up = True
            self.ever_up = True

    # --- timers -----------------------------------------------------------------------------------
    def tick(self, now_s: float) -> list[Effect]:
        effects = self._check_link(now_s)
        if self.estopped:
            return effects  # nothing but `emergency` (`estop_tick`) goes to an e-stopped drone
        flight = self.in_flight
        if flight is not None and self._finished_unheard(flight, now_s):
            effects += self._finished(flight, now_s)
        elif flight is not None and self._never_started(flight, now_s):
            effects += self._resend(flight, now_s)
        elif flight is not None and now_s - flight.last_sent_s >= flight.timeout_s:
            effects += self._timed_out(flight, now_s)
        if self.in_flight is None and self._quarantine_over(now_s):
            self.quarantine_since_s = None
        if self.in_flight is None and self.strays_owed and not self._waiting_for_strays(now_s):
            self.strays_owed = 0  # never came (lost, or the firmware does not answer them)
        self._keep_landing()
        if self.in_flight is None and self.quarantine_since_s is None and not self._waiting_for_strays(now_s):
            effects += self._send_next(now_s)
            if self.in_flight is None and self._keepalive_due(now_s):
                effects += self._send("battery?", None, now_s)
        return effects

    def _at_rest(self, now_s: float) -> bool:
        """The state stream, fresh and without a gap, has shown the drone still for `at_rest_s`."""
        fresh = self.last_state_s is not None and now_s - self.last_state_s <= STATE_GAP_S
        still = self.still_since_s is not None and now_s - self.still_since_s >= AT_REST_S
        return fresh and still

    def _finished_unheard(self, flight: InFlight, now_s: float) -> bool:
        """A takeoff whose `ok` was lost (or is late) while the state shows it done: seen climbing since it was
        sent, up TAKEOFF_DONE_CM or more and at rest since. Waited out to its timeout, it would outlast the 15 s
        after which a Tello that hears nothing lands itself. A `go` is not read this way: the state cannot
        tell its motion from the ringing of the move before, and a `go` wrongly taken as done leaves guidance
        believing a move that was never flown (a false IMU drift in the lab world's test 12)."""
        state = self.state
        from_floor = flight.h_at_send_cm is not None and flight.h_at_send_cm < ON_FLOOR_CM
        if flight.verb != "takeoff" or state is None or not from_floor or self.last_motion_s <= flight.last_sent_s:
            return False
        return state.h >= TAKEOFF_DONE_CM and self._at_rest(now_s)

    def _never_started(self, flight: InFlight, now_s: float) -> bool:
        """A takeoff or `go` the state shows no sign of, NOT_STARTED_S after it was sent, the drone at rest:
        its datagram was lost, and sending it again cannot make it fly twice."""
        if flight.verb not in MOTION_VERBS or self.state is None or flight.attempts > self.settings.max_retries:
            return False
        if flight.verb == "go" and int(flight.text.split()[-1]) < RESEND_MIN_SPEED_CMPS:
            return False
        # Every state packet since it was sent showed the drone still, and none went missing on the way.
        watched = self.state_gap_at_s <= flight.last_sent_s and self.link_up
        if flight.verb == "takeoff" and not watched:
            # A gap (a burst of lost packets) may hide a `go`, not a takeoff: NOT_STARTED_S after a takeoff it
            # heard, a Tello is well off the floor. One still resting on it since the gap never heard it.
            watched = self.link_up and self.state.h < ON_FLOOR_CM and self._at_rest(now_s)
        fresh = self.last_state_s is not None and now_s - self.last_state_s <= STATE_GAP_S
        never_moved = self.last_motion_s <= flight.last_sent_s
        return watched and fresh and never_moved and now_s - flight.last_sent_s >= NOT_STARTED_S[flight.verb]

    def _finished(self, flight: InFlight, now_s: float) -> list[Effect]:
        self.in_flight = None
        self.idle_since_s = now_s
        self._after_reply(flight.verb, True, "ok")
        self.counters["oks_seen_in_state"] += 1
        effects: list[Effect] = []
        if flight.command_id is not None:
            effects.append(self._report(flight, "ok", "no ok heard: the state shows it done"))
        # Its `ok` may only be late: owed, it cannot be taken for the next command's.
        self._owe_strays(flight.attempts, now_s)
        return effects + self._send_next(now_s)

    def _resend(self, flight: InFlight, now_s: float) -> list[Effect]:
        flight.attempts += 1
        flight.last_sent_s = now_s
        flight.h_at_send_cm = self.state.h if self.state is not None else None
        self.last_sent_s = now_s
        self.counters["motions_resent"] += 1
        return [Send(self.drone_id, flight.text)]

    def _keep_landing(self) -> None:
        """A forced landing lasts until the drone is down: a `land` that timed out or that a `stop`
        interrupted is queued again, and one on the ground ends it."""
        if not self.forced_reason or self.in_flight is not None or self.internal_next is not None:
            return
        if self.flying:
            self.internal_next = "land"
        else:
            self.forced_reason = ""

    def _keepalive_due(self, now_s: float) -> bool:
        period = self.settings.keepalive_s
        return not self.estopped and self.sdk_mode and period > 0 and now_s - self.last_sent_s >= period

    def _check_link(self, now_s: float) -> list[Effect]:
        silent_since = self.last_rx_s
        if self.link_up and silent_since is not None and now_s - silent_since >= self.settings.link_timeout_s:
            self.link_up = False
            self.sdk_mode = False
            self.last_error = f"link lost: no state and no reply for {now_s - silent_since:.1f} s"
            self.strays_owed = 0
            effects: list[Effect] = []
            if self.pending is not None:
                effects.append(Report(self.drone_id, self.pending.command_id, "dropped", "link lost"))
                self.pending = None
            return effects
        return []

    def _timed_out(self, flight: InFlight, now_s: float) -> list[Effect]:
        if flight.repeat_safe and flight.attempts <= self.settings.max_retries:
            flight.attempts += 1
            flight.last_sent_s = now_s
            self.last_sent_s = now_s
            return [Send(self.drone_id, flight.text)]
        self.in_flight = None
        if flight.command_id is not None:
            self.idle_since_s = now_s
        self.last_error = f"{flight.verb}: no reply after {flight.attempts} attempt(s)"
        if flight.verb in MOTION_VERBS:
            self.quarantine_since_s = now_s  # its `ok` may still come: send nothing until it is clear
        else:
            self._owe_strays(flight.attempts, now_s)  # every attempt may still be answered
        if flight.command_id is None:
            return []
        return [self._report(flight, "timeout", f"no reply within {flight.timeout_s:.1f} s")]

    def _report(self, flight: InFlight, outcome: str, detail: str, round_trip_s: float = 0.0) -> Report:
        assert flight.command_id is not None
        return Report(
            self.drone_id,
            flight.command_id,
            outcome,
            detail,
            flight.attempts,
            round_trip_s,
            flight.observation_age_s,
            flight.mocap_age_s,
        )

    def _quarantine_over(self, now_s: float) -> bool:
        since = self.quarantine_since_s
        if since is None:
            return False
        return now_s - since >= self.settings.quarantine_s and self._at_rest(now_s)

    # --- sending ----------------------------------------------------------------------------------
    def _send_next(self, now_s: float) -> list[Effect]:
        if self.estopped:
            return []  # a handshake would reset the auto-land that backs the e-stop up
        if self.in_flight is not None or self.quarantine_since_s is not None or self._waiting_for_strays(now_s):
            return []
        if not self.sdk_mode:
            if now_s - self.last_handshake_s >= self.settings.handshake_retry_s:
                self.last_handshake_s = now_s
                return self._send("command", None, now_s)
            return []
        if self.internal_next is not None:
            text, self.internal_next = self.internal_next, None
            return self._send(text, None, now_s)
        if self.pending is not None:
            command, self.pending = self.pending, None
            effects = self._send(action_text(command.action), command.command_id, now_s, command.action)
            if self.in_flight is not None:
                waited_s = now_s - self.pending_since_s
                ages = (command.observation_age_s, command.mocap_age_s)
                self.in_flight.observation_age_s, self.in_flight.mocap_age_s = (
                    None if age is None else age + waited_s for age in ages
                )
            return effects
        return []

    def _send(self, text: str, command_id: int | None, now_s: float, action: Action | None = None) -> list[Effect]:
        verb = text.split()[0]
        self.in_flight = InFlight(text, verb, command_id, now_s, now_s, self._timeout_for(verb, action))
        self.in_flight.h_at_send_cm = self.state.h if self.state is not None else None
        self.last_sent_s = now_s
        if command_id is not None:
            self.last_command_id = command_id
        return [Send(self.drone_id, text)]

    def _timeout_for(self, verb: str, action: Action | None) -> float:
        if isinstance(action, Go):
            return go_timeout(action, self.settings.go_timeout_margin_s)
        if verb == "takeoff" or isinstance(action, Takeoff):
            return self.settings.takeoff_timeout_s
        if verb == "land":
            return self.settings.land_timeout_s
        return self.settings.command_timeout_s

    def _preempt(self, text: str, command_id: int | None, now_s: float, reason: str = "") -> list[Effect]:
        """Send `stop` / `emergency` now, whatever is in flight (the drone acts on them mid-move)."""
        effects: list[Effect] = []
        verb = text.split()[0]
        interrupted = self.in_flight
        if interrupted is not None and interrupted.command_id is not None:
            detail = f"interrupted by {verb}" + (f" ({reason})" if reason else "")
            effects.append(Report(self.drone_id, interrupted.command_id, "dropped", detail, interrupted.attempts))
        # What it interrupts may still answer, and so may a timed-out move the quarantine waited for.
        self.strays_owed += (interrupted.attempts if interrupted is not None else 0) + (
            self.quarantine_since_s is not None
        )
        self.in_flight = None
        self.quarantine_since_s = None
        if verb == "emergency":
            if self.pending is not None:
                effects.append(Report(self.drone_id, self.pending.command_id, "dropped", "emergency"))
            self.pending = None
            self.internal_next = None
            self.forced_reason = ""  # the motors are off: there is no landing left to finish
            self.flying = False
        return effects + self._send(text, command_id, now_s)

    # --- safety actions (the gateway's own) -------------------------------------------------------
    def emergency(self, now_s: float, reason: str) -> list[Effect]:
        self.last_error = f"emergency: {reason}"
        return self._preempt("emergency", None, now_s, reason)

    def engage_estop(self, now_s: float, reason: str) -> list[Effect]:
        """`emergency` now; from here on the drone gets nothing else until `release_estop`. A second e-stop
        while engaged sends it again and keeps what the state has confirmed."""
        if not self.estopped:
            self.estopped = True
            self.estop_since_s = now_s
            self.down_seen_s = None
            self.emergencies_sent = 0
            flight = self.in_flight
            # A takeoff that reached the drone while this `emergency` is lost lifts it off a floor its state
            # still shows: its motors spin up within NOT_STARTED_S of the datagram.
            takeoff = flight is not None and flight.verb == "takeoff"
            self.down_unsure_until_s = flight.last_sent_s + NOT_STARTED_S["takeoff"] if takeoff else -1e18
        self.last_emergency_s = now_s
        self.emergencies_sent += 1
        return self.emergency(now_s, reason)

    def estop_tick(self, now_s: float, repeat_s: float) -> list[Effect]:
        """E-stopped and not yet seen on the floor: `emergency` again every `repeat_s`, whether or not the
        last one was answered (its datagram or its reply may be the one lost)."""
        if not self.estopped or self.down_seen_s is not None or now_s - self.last_emergency_s < repeat_s:
            return []
        self.last_emergency_s = now_s
        self.last_sent_s = now_s
        self.emergencies_sent += 1
        self.strays_owed += 1  # its `ok` answers nothing in flight
        return [Send(self.drone_id, "emergency")]

    def release_estop(self, now_s: float) -> None:
        """Commands are taken again; replies the e-stop's datagrams still owe are waited out first."""
        if not self.estopped:
            return
        self.estopped = False
        self.estop_since_s = None
        self.down_seen_s = None
        if self.in_flight is not None:
            self.strays_owed += self.in_flight.attempts
            self.in_flight = None
        self._owe_strays(0, now_s)

    def estop_standing(self, now_s: float) -> tuple[str, str]:
        """(`confirmed down` | `unconfirmed`, why) under the e-stop, as EStopAck says it."""
        since = self.estop_since_s if self.estop_since_s is not None else now_s
        if self.down_seen_s is not None:
            return (
                "confirmed down",
                f"state shows it on the floor {max(0.0, self.down_seen_s - since):.1f} s after the e-stop",
            )
        sent = f"emergency sent {self.emergencies_sent} time(s)"
        if not self.link_up:
            heard = "never heard from" if self.last_rx_s is None else f"no state for {now_s - self.last_rx_s:.1f} s"
            return "unconfirmed", f"link down: {heard}; {sent}, no keep-alive, so its own auto-land is the backup"
        if self.last_state_s is None or self.last_state_s < since or self.state is None:
            return "unconfirmed", f"no state since the e-stop {now_s - since:.1f} s ago; {sent}"
        return "unconfirmed", f"still airborne after {now_s - since:.1f} s (h {self.state.h} cm); {sent}"

    def drop_pending(self, reason: str) -> list[Effect]:
        """Forget the queued bus command (its sender is gone), reported `dropped`."""
        if self.pending is None:
            return []
        command, self.pending = self.pending, None
        return [Report(self.drone_id, command.command_id, "dropped", reason)]

    def hover(self, now_s: float, reason: str) -> list[Effect]:
        return self._preempt("stop", None, now_s, reason)

    def force_land(self, now_s: float, reason: str) -> list[Effect]:
        """Land on the gateway's own authority: stop a running move first, then land; refuse bus moves."""
        if self.forced_reason:
            return []
        self.forced_reason = reason
        self.last_error = f"landing: {reason}"
        effects: list[Effect] = []
        if self.pending is not None:
            effects.append(Report(self.drone_id, self.pending.command_id, "dropped", f"landing: {reason}"))
            self.pending = None
        self.internal_next = "land"
        moving = self.in_flight is not None and self.in_flight.verb in MOTION_VERBS
        if moving or self.quarantine_since_s is not None:  # a timed-out move may still be flying: stop it
            return effects + self._preempt("stop", None, now_s, reason)
        return effects + self._send_next(now_s)
