"""The one shape of every service: config -> ServiceContext (session, bus, clock, health) -> body.

The context owns the Zenoh session and closes it on every exit path: a callback subscriber that is
never undeclared would otherwise keep the process alive (zenoh-python 1.x).
"""

from __future__ import annotations

import json
import logging
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from types import FrameType, TracebackType
from typing import Generic, TypeVar

import zenoh

from schemas.keys import Keys
from schemas.system import ClockTick, ServiceHealth
from services.common.bus import CONNECT_RETRY, Bus, connect_endpoints, retry_connect, zenoh_config
from services.common.clock import BusClock, Clock, WallClock
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.health import Health
from services.common.logs import setup_logging

C = TypeVar("C", bound=RuntimeConfig)

EXIT_BAD_CONFIG = 2

UNREACHABLE_AFTER_S = 2.0
"""A session still dialling after this long says so in the log: a reachable router answers in well under a
second, even over TLS on a Pi."""


class StoppedWhileConnectingError(Exception):
    """Shutdown was asked for before the router could be reached."""


class ServiceContext(Generic[C]):
    """Everything a service body needs; use as a context manager (`ServiceContext.open`)."""

    def __init__(
        self,
        name: str,
        config: C,
        clock: Clock | None = None,
        *,
        wait_for_router: bool = False,
        announce_on_open: bool = True,
    ) -> None:
        """`wait_for_router`: a service's context, which waits for an unreachable router instead of failing
        to open (bus.retry_connect); a command-line tool's fails at once, as it must answer in time.
        `announce_on_open` False: the liveliness token waits for `announce()`, which a service's body calls
        once its subscriptions are declared, so whoever waits for the token (the campaign, an operator)
        cannot put a message the service is not yet listening for."""
        self.name = name
        self._announce_on_open = announce_on_open
        self._announced = False
        self.wait_for_router = wait_for_router
        self.config = config
        self.keys = Keys(config.lab)
        self.source = f"{name}/{config.instance}"
        self.stop = threading.Event()
        self.health = Health()
        self.log = logging.getLogger(f"marvin.{name}")
        if clock is not None:
            self.clock: Clock = clock
        elif config.clock == "bus":
            self.clock = BusClock()
        else:
            self.clock = WallClock()
        self._session: zenoh.Session | None = None
        self._bus: Bus | None = None
        self._health_thread: threading.Thread | None = None
        self._started_ns = 0

    @classmethod
    def open(
        cls, name: str, config: C, clock: Clock | None = None, *, wait_for_router: bool = False
    ) -> ServiceContext[C]:
        return cls(name, config, clock, wait_for_router=wait_for_router)

    @property
    def bus(self) -> Bus:
        if self._bus is None:
            raise RuntimeError("ServiceContext is not open: use it in a `with` block")
        return self._bus

    @property
    def session(self) -> zenoh.Session:
        if self._session is None:
            raise RuntimeError("ServiceContext is not open: use it in a `with` block")
        return self._session

    def __enter__(self) -> ServiceContext[C]:
        self._session = self._open_session()
        try:
            self._bus = Bus(self._session, self.source, self.clock, self.health)
            if isinstance(self.clock, BusClock):
                bus_clock = self.clock
                self._bus.subscribe(
                    self.keys.clock(), lambda tick, _key: bus_clock.update(tick.sim_time_ns), schema=ClockTick
                )
            if self._announce_on_open:
                self.announce()
            self._health_pub = self._bus.publisher(self.keys.health(self.name, self.config.instance), ServiceHealth)
            self._started_ns = self.clock.now_ns()
            self._health_thread = threading.Thread(target=self._health_loop, name="health", daemon=True)
            self._health_thread.start()
            self.health.set_state("running")
        except BaseException:
            self._close()
            raise
        return self

    def announce(self) -> None:
        """Declare this process's liveliness token `alive/<service>/<instance>` (once)."""
        if not self._announced:
            self.bus.liveliness_token(self.keys.alive(self.name, self.config.instance))
            self._announced = True

    def _open_session(self) -> zenoh.Session:
        """Open the Zenoh session; ConfigError for a config Zenoh refuses. Waiting for the router, a client
        whose router is not up yet waits in `zenoh.open`, Zenoh itself re-dialling (bus.CONNECT_RETRY), so
        the open runs on a thread of its own: the service says once that it waits, and a stop signal still
        ends it (StoppedWhileConnectingError)."""
        try:
            conf = zenoh_config(self.config)
            if not self.wait_for_router:
                return zenoh.open(conf)
            retry_connect(conf)
        except zenoh.ZError as exc:
            raise ConfigError(f"setting `zenoh.*`: Zenoh cannot open a session with it: {exc}") from None
        endpoints = connect_endpoints(conf)
        opened: dict[str, object] = {}
        done, lock = threading.Event(), threading.Lock()

        def open_it() -> None:
            try:
                session = zenoh.open(conf)
                with lock:
                    if "abandoned" in opened:  # stopped while it dialled: nobody else will close it
                        session.close()
                    opened["session"] = session
            except zenoh.ZError as exc:
                opened["error"] = exc
            finally:
                done.set()

        threading.Thread(target=open_it, name="zenoh-open", daemon=True).start()
        waited = not done.wait(UNREACHABLE_AFTER_S)
        if waited:
            retry = json.loads(conf.get_json("connect/retry")) or {}
            first, most = (retry.get(k, CONNECT_RETRY[k]) for k in ("period_init_ms", "period_max_ms"))
            period = f"{first / 1e3:g}-{most / 1e3:g} s" if isinstance(first, int | float) else "its retry settings"
            self.log.warning(
                "router %s not reachable yet; retrying (zenoh connect retry, every %s)",
                ", ".join(endpoints) or "(scouted)",
                period,
            )
        while not done.wait(0.1):
            if self.stop.is_set():
                with lock:
                    opened["abandoned"] = True
                    late = opened.get("session")
                if isinstance(late, zenoh.Session):
                    late.close()
                raise StoppedWhileConnectingError(f"stopped before reaching {', '.join(endpoints) or 'a router'}")
        if "error" in opened:
            raise ConfigError(f"setting `zenoh.*`: Zenoh cannot open a session with it: {opened['error']}") from None
        if waited:
            self.log.info("router reached: session open")
        session = opened["session"]
        assert isinstance(session, zenoh.Session)
        return session

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self._close()

    def _close(self) -> None:
        self.stop.set()
        if self.health.state != "stopping":
            self.health.set_state("stopping", self.health.detail)
        if self._health_thread is not None:
            self._health_thread.join(timeout=2.0)
        if self._bus is not None:
            try:
                self.publish_health()
            except Exception:
                self.log.debug("final health not sent", exc_info=True)
            self._bus.close()
        if self._session is not None:
            self._session.close()
        self._bus = None
        self._session = None

    def publish_health(self) -> None:
        state, detail, counters, gauges = self.health.snapshot()
        started_ns = self._started_ns
        if isinstance(self.clock, BusClock):
            # Its time stood at 0 until the lab's first tick: a service started at lab time 500 s is new.
            started_ns = self.clock.now_ns() if self.clock.first_tick_ns is None else self.clock.first_tick_ns
        uptime_s = max(0.0, (self.clock.now_ns() - started_ns) * 1e-9)
        self._health_pub.put(
            ServiceHealth(
                header=self._health_pub.header(),
                service=self.name,
                instance=self.config.instance,
                state=state,
                uptime_s=uptime_s,
                counters=counters,
                gauges=gauges,
                detail=detail[:1024],
            )
        )

    def _health_loop(self) -> None:
        # Health runs on wall time: a stalled simulated clock must not silence the service.
        wall = WallClock()
        while wall.sleep(self.config.health_period_s, self.stop):
            try:
                self.publish_health()
            except Exception:
                self.log.exception("health publish failed")

    def wait(self, timeout_s: float | None = None) -> None:
        """Block until shutdown is requested (signal, or ctx.stop set by the body), or for at most
        `timeout_s` seconds when given (a command's `--duration`; 0 or None: no limit)."""
        deadline = time.monotonic() + timeout_s if timeout_s else None
        while not self.stop.is_set():
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                return
            self.stop.wait(0.5 if left is None else min(0.5, left))


Body = Callable[[ServiceContext[C]], None]


def install_signal_handlers(stop: threading.Event) -> None:
    if threading.current_thread() is not threading.main_thread():
        return

    def on_signal(signum: int, _frame: FrameType | None) -> None:
        logging.getLogger("marvin").info("signal %s: shutting down", signal.Signals(signum).name)
        stop.set()

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)


def run_service(name: str, config_cls: type[C], body: Body[C], argv: Sequence[str] | None = None) -> int:
    """Entry point shape shared by every service; returns the process exit code."""
    prog = f"marvin-{name.replace('_', '-')}"
    try:
        config = load_config(config_cls, sys.argv[1:] if argv is None else argv, prog=prog)
    except ConfigError as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return EXIT_BAD_CONFIG
    setup_logging(config.log.level, config.log.format)
    # The body announces the service (its liveliness token) once it listens: see ServiceContext.announce.
    context = ServiceContext(name, config, wait_for_router=True, announce_on_open=False)
    install_signal_handlers(context.stop)
    try:
        with context:
            context.log.info("started", extra={"fields": {"lab": config.lab, "instance": config.instance}})
            body(context)
    except ConfigError as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return EXIT_BAD_CONFIG
    except (KeyboardInterrupt, StoppedWhileConnectingError):
        pass
    context.log.info("stopped")
    return 0
