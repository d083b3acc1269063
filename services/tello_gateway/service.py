"""The gateway's shell: UDP sockets, bus subscriptions and publishers, two threads, around `GatewayCore`.

Threads: one selector thread receives on every drone's command socket and on the shared state
socket; one timer thread (on `ctx.clock`) ticks the core and publishes each drone's DroneStatus.
Bus callbacks (commands, e-stop, guidance liveliness) act inline, so a command or an e-stop reaches
the drones' sockets without waiting for either thread. One lock serialises the core; UDP sends never
block, so one slow drone never holds up another.

The gateway listens to its own drones' command keys only, and answers on their reply keys only. The
e-stop is latched (services/tello_gateway/latch.py): each e-stop or release is kept in `state_dir` and
answered to a query on this gateway's ack key; at start the gateway takes the newest of what it kept and
what the other gateways answer, so a gateway restarted while e-stopped comes up e-stopped. While engaged,
the ack is published again whenever a drone's `confirmed down` changes.
"""

from __future__ import annotations

import collections
import contextlib
import logging
import selectors
import socket
import threading
from typing import Any, Literal

import msgspec
import zenoh

from schemas.keys import Keys
from schemas.registry import SchemaError, decode_checked, encode
from schemas.system import EStop, EStopAck, EStopDrone, EStopFailure, EStopRelease
from schemas.tello import CommandReply, DroneCommand, DroneStatus
from services.common.bus import Bus, TypedPublisher
from services.common.clock import Clock
from services.common.config import ConfigError
from services.common.health import Health
from services.tello_gateway.config import TICK_S, GatewayConfig
from services.tello_gateway.core import GatewayCore
from services.tello_gateway.latch import latch_path, newest, read_latch, write_latch
from services.tello_gateway.link import Effect, Report, Send

log = logging.getLogger("marvin.tello_gateway")

_RECV_BYTES = 2048
_STATE_KEY = "__state__"
EStopAction = Literal["engaged", "released"]
_ACKS_KEPT = 64
"""E-stops (and releases) remembered with their ack, so a repeat of one is answered without acting twice."""
Answered = tuple[EStopAction, str, int, int]
"""What an ack answers: the action and the message's `header.source` and `header.seq`."""


class TelloGateway:
    def __init__(self, config: GatewayConfig, clock: Clock, bus: Bus, keys: Keys, health: Health) -> None:
        self.config = config
        self.clock = clock
        self.bus = bus
        self.keys = keys
        self.health = health
        self.addresses = config.drone_addresses()
        ips = {drone_id: host for drone_id, (host, _port) in self.addresses.items()}
        self.core = GatewayCore(ips, config.link, config.safety)
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._sockets: dict[str, socket.socket] = {}
        self._state_socket: socket.socket | None = None
        self._selector = selectors.DefaultSelector()
        self._threads: list[threading.Thread] = []
        self._reply_pubs: dict[str, TypedPublisher[CommandReply]] = {}
        self._status_pubs: dict[str, TypedPublisher[DroneStatus]] = {}
        self._reported: dict[str, int] = {}
        self._estop_acks: collections.OrderedDict[Answered, EStopAck] = collections.OrderedDict()
        self._latest_ack: EStopAck | None = None
        """The latest e-stop or release acted on: what is latched, answered to a query on the ack key."""
        self._ack_standing: tuple[tuple[str, str], ...] = ()
        """Each drone's `down` in the last ack published: a change publishes it again."""
        self._ack_pub: TypedPublisher[EStopAck] | None = None
        self._queryable: zenoh.Queryable | None = None
        self.latch_path = latch_path(config.state_dir, config.lab, config.instance)
        self._closed = False

    # --- lifecycle ------------------------------------------------------------------------------
    def start(self) -> None:
        try:
            self._open_sockets()
        except OSError as exc:
            self.close()
            raise ConfigError(f"setting `listen_host`/`state_port`: cannot bind: {exc.strerror}") from None
        for drone_id in self.addresses:
            self._reply_pubs[drone_id] = self.bus.publisher(self.keys.reply(drone_id), CommandReply, block=True)
            self._status_pubs[drone_id] = self.bus.publisher(self.keys.status(drone_id), DroneStatus)
        ack_key = self.keys.estop_ack(self.config.instance)
        self._ack_pub = self.bus.publisher(ack_key, EStopAck, block=True, express=True)
        # Answering before asking: gateways that start together (a lab powered up) hear each other's latch.
        self._queryable = self.bus.session.declare_queryable(ack_key, self._on_latch_query)
        self._restore_latch()
        # Only then the commands: a gateway restarted while e-stopped takes none before its latch is back.
        for drone_id in self.addresses:
            self.bus.subscribe(self.keys.command(drone_id), self._on_command, schema=DroneCommand)
        self.bus.subscribe(self.keys.estop(), self._on_estop, schema=EStop)
        self.bus.subscribe(self.keys.estop_release(), self._on_estop_release, schema=EStopRelease)
        guidance = self.keys.alive(self.config.guidance_service, self.config.guidance_instance)
        self.bus.watch_liveliness(guidance, self._on_guidance)
        for name, target in (("gateway-rx", self._receive_loop), ("gateway-timer", self._timer_loop)):
            thread = threading.Thread(target=target, name=name, daemon=True)
            thread.start()
            self._threads.append(thread)

    def _open_sockets(self) -> None:
        state = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._state_socket = state
        state.bind((self.config.listen_host, self.config.state_port))
        state.setblocking(False)
        self._selector.register(state, selectors.EVENT_READ, _STATE_KEY)
        for drone_id in self.addresses:
            sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self._sockets[drone_id] = sock
            sock.bind((self.config.listen_host, 0))
            sock.setblocking(False)
            self._selector.register(sock, selectors.EVENT_READ, drone_id)

    @property
    def state_address(self) -> tuple[str, int]:
        """Where the state socket is bound (its port, when `state_port` is 0)."""
        if self._state_socket is None:
            raise RuntimeError("TelloGateway is not started")
        host, port = self._state_socket.getsockname()[:2]
        return host, port

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._stop.set()
        if self._queryable is not None:
            with contextlib.suppress(zenoh.ZError):  # the session may be closing with it
                self._queryable.undeclare()
        for thread in self._threads:
            thread.join(timeout=2.0)
        for sock in [*self._sockets.values(), self._state_socket]:
            if sock is not None:
                sock.close()
        self._selector.close()

    # --- bus callbacks --------------------------------------------------------------------------
    def _on_command(self, command: DroneCommand, key: str) -> None:
        if key.rsplit("/", 1)[-1] != command.drone_id:
            self.health.incr("command_key_mismatch")
            return
        self.health.incr("commands_in")
        with self._lock:
            effects = self._decided(self.core.submit(command, self.clock.now_s()))
        self._publish_reports(effects)

    def _on_estop(self, estop: EStop, _key: str) -> None:
        # Only a well-formed engaging EStop reaches here: anything else on the key failed to decode and was
        # dropped and counted by the bus (`bad_messages`, `bad:<key>`).
        self._answer_estop(estop, "engaged")

    def _on_estop_release(self, release: EStopRelease, _key: str) -> None:
        self._answer_estop(release, "released")

    def _answer_estop(self, message: EStop | EStopRelease, action: EStopAction) -> None:
        """Act on every drone, then say so on this gateway's ack key. The sender repeats the same message
        against loss until it hears every drone confirmed down: a repeat (the same source and seq) acts on no
        drone twice and is answered with the drones as they stand now, while a new e-stop (a new header)
        sends `emergency` again."""
        # The sender's wall stamp too: a sender restarted under the same source counts its seq from 0 again.
        answered: Answered = (action, message.header.source, message.header.seq, message.header.stamp_wall_ns)
        effects: list[Effect] = []
        with self._lock:
            ack = self._estop_acks.get(answered)
            latched = self._latest_ack
            if (
                ack is None
                and action == "released"
                and latched is not None
                and latched.action == "engaged"
                and message.header.stamp_wall_ns < latched.answers_wall_ns
            ):
                # A release stamped before the e-stop in force (another desk still repeating an old one)
                # answers that old e-stop, not this one: the latch stays.
                self.health.incr("stale_releases")
                log.warning("release from %s older than the e-stop in force: ignored", message.header.source)
                return
            if ack is None:
                ack, effects = self._act_on_estop(message, action)
                self._remember(answered, ack)
                self._keep_latch(ack)
            else:
                self.health.incr("estop_repeats")
            ack = self._standing_now(ack)
        self._put_ack(ack)
        self._publish_reports(effects)

    def _remember(self, answered: Answered, ack: EStopAck) -> None:
        self._estop_acks[answered] = ack
        while len(self._estop_acks) > _ACKS_KEPT:
            self._estop_acks.popitem(last=False)
        self._latest_ack = ack

    def _standing_now(self, ack: EStopAck) -> EStopAck:
        """Under the lock: `ack` with each drone's standing as it is now (engaged), remembered as published."""
        if ack.action != "engaged":
            self._ack_standing = ()
            return ack
        standing = self.core.estop_standing(self.clock.now_s())
        drones = [EStopDrone(drone_id=d, down=down, detail=why[:1024]) for d, (down, why) in standing.items()]
        self._ack_standing = tuple((d, down) for d, (down, _why) in standing.items())
        return msgspec.structs.replace(ack, drones=drones)  # type: ignore[arg-type]

    def _put_ack(self, ack: EStopAck) -> None:
        if self._ack_pub is not None:
            self._ack_pub.put(msgspec.structs.replace(ack, header=self._ack_pub.header()))

    def _republish_if_changed(self) -> None:
        """Engaged: a drone newly confirmed down (or up again) is told at once, not only at the next repeat."""
        with self._lock:
            ack = self._latest_ack
            if ack is None or ack.action != "engaged":
                return
            standing = tuple((d, down) for d, (down, _why) in self.core.estop_standing(self.clock.now_s()).items())
            if standing == self._ack_standing:
                return
            ack = self._standing_now(ack)
        self._put_ack(ack)

    # --- the latch ------------------------------------------------------------------------------
    def _keep_latch(self, ack: EStopAck) -> None:
        """Under the lock: the e-stop or release on the state volume, before it is acknowledged."""
        if self.latch_path is None:
            return
        try:
            write_latch(self.latch_path, ack)
        except OSError as exc:
            self.health.incr("latch_errors")
            log.error("the e-stop is not kept across a restart: cannot write %s: %s", self.latch_path, exc)

    def _restore_latch(self) -> None:
        """At start: the newest of what this gateway kept and what the other gateways latched; engaged, the
        e-stop is on again before any bus command is taken."""
        records: list[EStopAck] = []
        kept: EStopAck | None = None
        if self.latch_path is not None:
            try:
                kept = read_latch(self.latch_path)
            except (OSError, ValueError) as exc:
                # A record that cannot be read may be an e-stop: only an operator's release may clear it.
                log.error("latched e-stop unreadable, taken as engaged until released: %s", exc)
                kept = self._unreadable_latch(str(exc))
            if kept is not None:
                records.append(kept)
        records += self._peer_latches()
        decided = newest(records)
        if decided is None:
            return
        self._latest_ack = decided
        key = (decided.action, decided.answers_source, decided.answers_seq, decided.answers_wall_ns)
        self._estop_acks[key] = decided
        if decided is not kept:
            with self._lock:
                self._keep_latch(decided)  # learnt from another gateway: kept here too, for the next restart
        if decided.action != "engaged":
            return
        with self._lock:
            effects = self._decided(self.core.estop(True, f"latched: {decided.reason}", self.clock.now_s()))
        self.health.incr("estops_latched")
        log.warning(
            "e-stop latched (by %s from %s: %s): emergency to every drone until an operator releases it",
            decided.sender or "?",
            decided.answers_source,
            decided.reason or "?",
        )
        self._publish_reports(effects)

    def _unreadable_latch(self, why: str) -> EStopAck:
        assert self._ack_pub is not None, "the ack publisher is declared before the latch is read"
        now_ns, wall_ns = self.clock.now_ns(), self.clock.wall_ns()
        return EStopAck(
            header=self._ack_pub.header(),
            answers_source=f"tello_gateway/{self.config.instance}"[:128],
            answers_seq=0,
            action="engaged",
            sent_to=[],
            sent_mono_ns=now_ns,
            sent_wall_ns=wall_ns,
            answers_wall_ns=wall_ns,
            sender="tello_gateway",
            reason=f"latch file unreadable: {why}"[:1024],
        )

    def _peer_latches(self) -> list[EStopAck]:
        """What the other gateways latched: their answers on their ack keys within `latch_query_s`."""
        own = self.keys.estop_ack(self.config.instance)
        found: list[EStopAck] = []
        try:
            replies = self.bus.session.get(self.keys.estop_ack("*"), timeout=self.config.latch_query_s)
            for reply in replies:
                if reply.ok is None or str(reply.ok.key_expr) == own:
                    continue
                try:
                    found.append(decode_checked(reply.ok.payload.to_bytes(), EStopAck))
                except SchemaError:
                    self.health.incr("bad_latch_replies")
        except zenoh.ZError as exc:
            log.warning("could not ask the other gateways for a latched e-stop: %s", exc)
        return found

    def _on_latch_query(self, query: zenoh.Query) -> None:
        with self._lock:
            ack = self._latest_ack
            if ack is not None:
                ack = self._standing_now(ack) if ack.action == "engaged" else ack
        if ack is None:
            return
        try:
            header = self._ack_pub.header() if self._ack_pub is not None else ack.header
            query.reply(self.keys.estop_ack(self.config.instance), encode(msgspec.structs.replace(ack, header=header)))
        except zenoh.ZError:
            self.health.incr("latch_reply_errors")

    def _act_on_estop(self, message: EStop | EStopRelease, action: EStopAction) -> tuple[EStopAck, list[Effect]]:
        """Under the lock: the core's e-stop (or release), its datagrams sent at once, the ack that says so."""
        engaged = action == "engaged"
        effects = self.core.estop(engaged, message.reason, self.clock.now_s())
        failed: dict[str, str] = {}
        sent: list[str] = []
        for effect in effects:
            if isinstance(effect, Send):
                error = self._send(effect)
                if error is None:
                    sent.append(effect.drone_id)
                else:
                    failed[effect.drone_id] = error
        sent_mono_ns, sent_wall_ns = self.clock.now_ns(), self.clock.wall_ns()
        if engaged:
            log.warning(
                "e-stop from %s (%s, %s): emergency sent to %s%s",
                message.sender,
                message.header.source,
                message.reason,
                ", ".join(sent) or "no drone",
                "".join(f"; not to {d}: {why}" for d, why in failed.items()),
            )
        else:
            sent = list(self.addresses)
            log.warning("e-stop released by %s (%s, %s)", message.sender, message.header.source, message.reason)
        ack = EStopAck(
            header=message.header,  # replaced by the ack publisher's own each time it is sent
            answers_source=message.header.source,
            answers_seq=message.header.seq,
            action=action,
            sent_to=sent,
            failed=[EStopFailure(drone_id=d, detail=why[:1024]) for d, why in failed.items()],
            sent_mono_ns=sent_mono_ns,
            sent_wall_ns=sent_wall_ns,
            answers_wall_ns=message.header.stamp_wall_ns,
            sender=message.sender,
            reason=message.reason,
        )
        return ack, effects

    def _on_guidance(self, key: str, alive: bool) -> None:
        with self._lock:
            effects = self._decided(self.core.guidance_liveliness(key, alive, self.clock.now_s()))
        if effects and self.config.safety.guidance_grace_s > 0:
            log.warning(
                "guidance %s gone: every flying drone hovers, landed unless guidance is back within %g s",
                key,
                self.config.safety.guidance_grace_s,
            )
        elif effects:
            log.warning("guidance %s gone: landing every flying drone", key)
        self._publish_reports(effects)

    # --- effects --------------------------------------------------------------------------------
    def _decided(self, effects: list[Effect]) -> list[Effect]:
        """Send the core's datagrams now, under the lock the core decided them under, so two threads'
        decisions (a `go`, then a `stop`) reach the drone in the order the core made them; reports
        wait for the caller to publish them after the lock (a report never delays a command)."""
        for effect in effects:
            if isinstance(effect, Send):
                self._send(effect)
        return effects

    def _publish_reports(self, effects: list[Effect]) -> None:
        for effect in effects:
            if isinstance(effect, Report):
                self._publish_reply(effect)

    def _send(self, effect: Send) -> str | None:
        """None once the datagram is handed to the socket, else the socket's error (an e-stop's ack names it)."""
        try:
            self._sockets[effect.drone_id].sendto(effect.text.encode("ascii"), self.addresses[effect.drone_id])
            self.health.incr("udp_tx")
        except OSError as exc:
            self.health.incr("udp_tx_errors")
            log.warning("send to %s failed: %s", effect.drone_id, exc)
            return str(exc)
        return None

    def _publish_reply(self, report: Report) -> None:
        publisher = self._reply_pubs.get(report.drone_id)
        if publisher is None:  # never: the core reports on its own drones only
            return
        publisher.put(report.reply(publisher.header(frame_id="drone")))
        self.health.incr(f"replies_{report.outcome}")

    # --- threads --------------------------------------------------------------------------------
    def _receive_loop(self) -> None:
        while not self._stop.is_set():
            try:
                events = self._selector.select(timeout=0.1)
            except (OSError, ValueError):
                return
            for key, _mask in events:
                self._drain(key.data, key.fileobj)

    def _drain(self, which: str, sock: Any) -> None:
        while True:
            try:
                data, sender = sock.recvfrom(_RECV_BYTES)
            except (BlockingIOError, InterruptedError):
                return
            except OSError:
                self.health.incr("udp_rx_errors")
                return
            try:
                with self._lock:
                    now = self.clock.now_s()
                    if which == _STATE_KEY:
                        self.core.on_state(sender[0], data, now)
                        effects: list[Effect] = []
                    else:
                        effects = self._decided(self.core.on_reply(which, sender[0], data, now))
                self._publish_reports(effects)
            except Exception:  # the receiver must outlive any one datagram
                self.health.incr("handler_errors")
                log.exception("gateway: failed on a datagram")

    def _timer_loop(self) -> None:
        period = 1.0 / self.config.status_rate_hz
        next_status = self.clock.now_s()
        while self.clock.sleep(TICK_S, self._stop):
            try:
                now = self.clock.now_s()
                with self._lock:
                    effects = self._decided(self.core.tick(now))
                    notices = self.core.take_notices()
                for notice in notices:
                    log.warning("watchdog: %s", notice)
                self._publish_reports(effects)
                self._republish_if_changed()
                if now >= next_status:
                    next_status = max(next_status + period, now)
                    self.publish_status()
            except Exception:
                self.health.incr("handler_errors")
                log.exception("gateway: timer step failed")

    def publish_status(self) -> None:
        now = self.clock.now_s()
        with self._lock:
            fields = {d: self.core.status_fields(d) for d in self.addresses if self.core.status_known(d, now)}
            counters = self._counter_totals()
        for drone_id, values in fields.items():
            publisher = self._status_pubs[drone_id]
            publisher.put(DroneStatus(header=publisher.header(frame_id="drone"), **values))  # type: ignore[arg-type]
        for name, total in counters.items():
            delta = total - self._reported.get(name, 0)
            if delta > 0:
                self.health.incr(name, delta)
                self._reported[name] = total

    def _counter_totals(self) -> dict[str, int]:
        totals = dict(self.core.counters)
        for link in self.core.links.values():
            for name, value in link.counters.items():
                totals[name] = totals.get(name, 0) + value
        return totals
