"""Typed Zenoh publishers and subscribers over the schema registry.

Bad payloads never raise into Zenoh's callback thread: they are dropped, counted in Health
(`bad_messages` and `bad:<key>`), and logged at most once per key every few seconds.
"""

from __future__ import annotations

import collections
import json
import logging
import threading
from collections.abc import Callable
from typing import Any, Generic, TypeVar

import zenoh

from schemas.common import Header, Message
from schemas.registry import SchemaError, decode_checked, encode, schema_for_key
from services.common.clock import Clock
from services.common.config import RuntimeConfig, ZenohSettings, explicit_settings
from services.common.health import Health
from services.common.logs import RateLimitedLog

M = TypeVar("M", bound=Message)
Handler = Callable[[Any, str], None]

log = logging.getLogger("marvin.bus")

CONNECT_TIMEOUT_MS = -1
"""Zenoh's `connect/timeout_ms`: -1 dials the `connect` endpoints until one answers. Zenoh's default for a
client (0: one try, then the session fails to open) would make a service started before its router exit;
a supervisor would restart it in a loop instead of it waiting."""
CONNECT_RETRY = {"period_init_ms": 500, "period_max_ms": 2000, "period_increase_factor": 2}
"""Zenoh's `connect/retry`: the first re-dial after 0.5 s, doubling to every 2 s, so a router that comes up
(or back) is reached within about 2 s: inside the 5 s a supervisor's restart takes."""


LEASE_KEEP_ALIVES = 4
"""Zenoh's `transport/link/tx/keep_alive`: keep-alives sent per lease, so a link that is merely quiet is
never taken for a dead one, while a frozen or unplugged peer is noticed within one lease."""

OPEN_TIMEOUT_MS = 1000
"""Zenoh's `transport/unicast/open_timeout`: how long one endpoint's link may take to open before the next
is tried. Zenoh's 10 s would keep a client dialling a router that is cut off (a pulled cable answers no
SYN, a frozen router no handshake) for 10 s before it tries the second router; a lab LAN opens a TLS link
in well under 100 ms, even to a Pi."""


def zenoh_config(config: RuntimeConfig) -> zenoh.Config:
    """The session's Zenoh config. Without a file: the zenoh settings. With `zenoh.config`: the file, and on
    top of it only the settings given explicitly (TOML, env, flag) or changed in code, so a TLS client file
    saying `mode: "client"` stays a client whatever the defaults say. The lease and the open timeout are
    the exceptions: always `zenoh.lease_ms` and OPEN_TIMEOUT_MS, file or not, since how soon a lost router
    or board is noticed, and the second router reached, is a safety figure (docs/decisions/
    0016-router-failover.md), not a detail a TLS file should change by leaving it out."""
    settings = config.zenoh
    if settings.insecure_reason:
        log.warning(
            "plain bus, not the secure profile: any host on the lab network can command the drones (opted out: %s)",
            settings.insecure_reason,
        )
    if not settings.config or settings.insecure_reason:
        conf = zenoh.Config()
        chosen = {"mode", "connect", "listen", "multicast_scouting"}
    else:
        conf = zenoh.Config.from_file(settings.config)
        explicit, default = explicit_settings(config), ZenohSettings()
        chosen = {
            name
            for name in ("mode", "connect", "listen", "multicast_scouting")
            if f"zenoh.{name}" in explicit or getattr(settings, name) != getattr(default, name)
        }
    if "mode" in chosen:
        conf.insert_json5("mode", json.dumps(settings.mode))
    if "connect" in chosen and settings.connect:
        conf.insert_json5("connect/endpoints", json.dumps(settings.connect))
    if "listen" in chosen and settings.listen:
        conf.insert_json5("listen/endpoints", json.dumps(settings.listen))
    if "multicast_scouting" in chosen:
        conf.insert_json5("scouting/multicast/enabled", json.dumps(settings.multicast_scouting))
    conf.insert_json5("transport/link/tx/lease", str(settings.lease_ms))
    conf.insert_json5("transport/link/tx/keep_alive", str(LEASE_KEEP_ALIVES))
    conf.insert_json5("transport/unicast/open_timeout", str(OPEN_TIMEOUT_MS))
    return conf


def retry_connect(conf: zenoh.Config) -> zenoh.Config:
    """A long-running service's session: dial for ever and never fail on an unreachable endpoint, with
    Zenoh's own connect settings, wherever a config file does not set them. Not for a command-line tool,
    which must answer within its timeout (an e-stop, a health check)."""
    for key, value in (
        ("connect/timeout_ms", CONNECT_TIMEOUT_MS),
        ("connect/exit_on_failure", False),
        ("connect/retry", CONNECT_RETRY),
    ):
        if json.loads(conf.get_json(key)) is None:
            conf.insert_json5(key, json.dumps(value))
    return conf


def connect_endpoints(conf: zenoh.Config) -> list[str]:
    """The endpoints a session with `conf` dials, whatever the mode (a config file may give them per mode)."""
    endpoints = json.loads(conf.get_json("connect/endpoints"))
    if isinstance(endpoints, dict):
        mode = json.loads(conf.get_json("mode")) or "peer"
        endpoints = endpoints.get(mode, [])
    return [str(e) for e in endpoints or []]


class TypedPublisher(Generic[M]):
    """Publishes one schema on one key; owns that publisher's sequence numbers."""

    def __init__(self, publisher: zenoh.Publisher, schema: type[M], source: str, clock: Clock, health: Health) -> None:
        self._publisher = publisher
        self.schema = schema
        self._source = source
        self._clock = clock
        self._health = health
        self._seq = 0
        self._lock = threading.Lock()

    def header(self, frame_id: str = "") -> Header:
        with self._lock:
            seq = self._seq
            self._seq += 1
        return Header(
            stamp_mono_ns=self._clock.now_ns(),
            stamp_wall_ns=self._clock.wall_ns(),
            seq=seq,
            frame_id=frame_id,
            source=self._source,
        )

    @property
    def zenoh_publisher(self) -> zenoh.Publisher:
        """The Zenoh publisher underneath, for what this wrapper does not cover (its matching status)."""
        return self._publisher

    def put(self, message: M) -> None:
        if not isinstance(message, self.schema):
            raise TypeError(f"Expected {self.schema.__name__}, got {type(message).__name__}")
        self._publisher.put(encode(message))
        self._health.incr("published")

    def undeclare(self) -> None:
        self._publisher.undeclare()


class _Worker:
    """Bounded drop-oldest queue drained by one thread, so slow handlers never block Zenoh.

    Not `zenoh.handlers.RingChannel`, which is the same ring but drops without a trace: the
    `queue_dropped` and `received` counters need a Python hook on every arrival and every eviction
    (docs/decisions/0001-bus-queue.md).
    """

    def __init__(self, name: str, capacity: int, deliver: Callable[[bytes, str], None], health: Health) -> None:
        self._queue: collections.deque[tuple[bytes, str]] = collections.deque()
        self._capacity = capacity
        self._cond = threading.Condition()
        self._deliver = deliver
        self._health = health
        self._closed = False
        self._thread = threading.Thread(target=self._run, name=f"bus-{name}", daemon=True)
        self._thread.start()

    def push(self, payload: bytes, key: str) -> None:
        with self._cond:
            if len(self._queue) >= self._capacity:
                self._queue.popleft()
                self._health.incr("queue_dropped")
            self._queue.append((payload, key))
            self._cond.notify()

    def _run(self) -> None:
        while True:
            with self._cond:
                while not self._queue and not self._closed:
                    self._cond.wait()
                if self._closed:
                    return
                payload, key = self._queue.popleft()
            try:
                self._deliver(payload, key)
            except Exception:  # the worker must outlive any one message, or the subscription goes deaf
                self._health.incr("handler_errors")
                log.exception("bus: delivering a message on %s failed", key)

    def close(self) -> None:
        with self._cond:
            self._closed = True
            self._cond.notify_all()
        self._thread.join(timeout=2.0)


class Subscription:
    def __init__(self, subscriber: Any, worker: _Worker | None) -> None:
        self._subscriber = subscriber
        self._worker = worker

    def undeclare(self) -> None:
        self._subscriber.undeclare()
        if self._worker is not None:
            self._worker.close()


class Bus:
    """The service's view of Zenoh: typed publish/subscribe and liveliness, closed with the session."""

    def __init__(self, session: zenoh.Session, source: str, clock: Clock, health: Health) -> None:
        self.session = session
        self.source = source
        self.clock = clock
        self.health = health
        self._bad_log = RateLimitedLog(log)
        self._declared: list[Any] = []

    def publisher(self, key: str, schema: type[M], *, express: bool = False, block: bool = False) -> TypedPublisher[M]:
        """`block=True` for commands that must not be dropped under congestion (e-stop, drone commands).
        ValueError for a wildcard key: a publisher on `tello/*/status` would speak for every drone."""
        if "*" in key or "$" in key:
            raise ValueError(f"Expected a concrete key to publish on, got the key expression {key!r}")
        congestion = zenoh.CongestionControl.BLOCK if block else zenoh.CongestionControl.DROP
        priority = zenoh.Priority.INTERACTIVE_HIGH if block else zenoh.Priority.DATA
        raw = self.session.declare_publisher(key, congestion_control=congestion, priority=priority, express=express)
        typed = TypedPublisher(raw, schema, self.source, self.clock, self.health)
        self._declared.append(typed)
        return typed

    def subscribe(
        self,
        key_expr: str,
        handler: Handler,
        *,
        schema: type[Message] | None = None,
        queue: int | None = None,
    ) -> Subscription:
        """handler(message, key). Schema None: looked up per key in the registry."""

        def deliver(payload: bytes, key: str) -> None:
            try:
                message = decode_checked(payload, schema or schema_for_key(key))
            except (SchemaError, KeyError) as exc:
                self.health.incr("bad_messages")
                self.health.incr(f"bad:{key}")
                self._bad_log.warning(f"bad:{key}", "dropped malformed message", key=key, error=str(exc))
                return
            try:
                handler(message, key)
            except Exception:
                self.health.incr("handler_errors")
                log.exception("handler failed for %s", key)

        worker = _Worker(key_expr, queue, deliver, self.health) if queue else None

        def on_sample(sample: zenoh.Sample) -> None:
            key = str(sample.key_expr)
            payload = sample.payload.to_bytes()
            self.health.incr("received")
            if worker is not None:
                worker.push(payload, key)
            else:
                deliver(payload, key)

        subscription = Subscription(self.session.declare_subscriber(key_expr, on_sample), worker)
        self._declared.append(subscription)
        return subscription

    def liveliness_token(self, key: str) -> zenoh.LivelinessToken:
        token = self.session.liveliness().declare_token(key)
        self._declared.append(token)
        return token

    def watch_liveliness(self, key_expr: str, on_change: Callable[[str, bool], None]) -> Any:
        """on_change(key, alive) for every token matching key_expr, including those already alive."""

        def on_sample(sample: zenoh.Sample) -> None:
            try:
                on_change(str(sample.key_expr), sample.kind == zenoh.SampleKind.PUT)
            except Exception:
                log.exception("liveliness handler failed")

        subscriber = self.session.liveliness().declare_subscriber(key_expr, on_sample, history=True)
        self._declared.append(subscriber)
        return subscriber

    def close(self) -> None:
        for item in reversed(self._declared):
            try:
                item.undeclare()
            except Exception:  # an already-closed session undeclares everything itself
                log.debug("undeclare failed", exc_info=True)
        self._declared.clear()
