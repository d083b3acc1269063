"""`marvin replay FILE.mcap`: puts a recording (services.recording.record) back onto a bus, paced as it was received.

Each recorded bus message (a JSON channel whose key has a schema in the registry: not the `.../color`
images nor the scene) is published again, unchanged (its header, stamps and source as recorded), on its
key under this bus's lab (`--lab`), in log-time order, `--rate` times as fast as it was received.

The clock: services started with `MARVIN_CLOCK=bus` follow ClockTick on `marvin/<lab>/clock`. With
`--clock` the replay drives it: a simulated lab's recording carries the lab's own ticks, and they are
replayed (their `rate` times `--rate`), so the replayed stamps and the clock agree as they did; a real
lab's recording has none, and the replay makes one every `--tick` seconds of recording time whose
`sim_time_ns` is the recording's receive time (the recorder's wall clock). Without `--clock` no tick is
put: the bus clock, if any, is someone else's.

By default what acts on drones (`apf/cmd/*`, `estop`, `estop/**`) is not replayed: a replay onto a bus
with gateways would fly them again. Naming such keys in `--topics` replays them.
"""

from __future__ import annotations

import argparse
import os
import threading
import time
from collections import Counter
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import msgspec
import zenoh
from mcap.reader import make_reader

from schemas.common import Header, Message
from schemas.keys import Keys
from schemas.registry import encode, schema_for_key
from schemas.system import ClockTick
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.service import ServiceContext, install_signal_handlers

ACTING_TOPICS = ("apf/cmd/*", "estop", "estop/**", "mission/control")
"""Keys (under the lab) left out unless `--topics` names them: replayed onto a live lab they act on drones
(a recorded mission start would take a live APF's drones off)."""


@dataclass(frozen=True)
class Recorded:
    log_time_ns: int
    key: str
    """As recorded: `marvin/<recorded lab>/...`."""
    message: Message

    @property
    def rest(self) -> str:
        """The key below `marvin/<lab>/`."""
        return self.key.split("/", 2)[2]


def recording_parts(path: Path) -> list[Path]:
    """FILE.mcap itself, or the series FILE-0001.mcap, FILE-0002.mcap, ... the recorder rotated it into."""
    path = Path(path)
    if path.is_file():
        return [path]
    parts = sorted(path.parent.glob(f"{path.stem}-[0-9][0-9][0-9][0-9]{path.suffix or '.mcap'}"))
    if not parts:
        raise ConfigError(f"{path}: no such recording (nor {path.stem}-0001{path.suffix or '.mcap'})")
    return parts


def _matcher(topics: Sequence[str]) -> Callable[[str], bool]:
    """Whether a key's part below `marvin/<lab>/` matches one of the key expressions (zenoh syntax)."""
    exprs = [zenoh.KeyExpr(f"marvin/_/{t.strip('/')}") for t in topics]
    return lambda rest: any(e.intersects(zenoh.KeyExpr(f"marvin/_/{rest}")) for e in exprs)


def read_recording(path: Path, topics: Sequence[str] = ()) -> Iterator[Recorded]:
    """The recorded bus messages, decoded and checked against their Struct, in log-time order (part after
    part). `topics`: key expressions below `marvin/<lab>/`; empty: every bus message."""
    wanted = _matcher(topics) if topics else None
    for part in recording_parts(path):
        with open(part, "rb") as handle:
            decoders: dict[int, msgspec.json.Decoder | None] = {}
            for schema, channel, mcap_message in make_reader(handle).iter_messages(log_time_order=True):
                decoder = decoders.get(channel.id, ...)
                if decoder is ...:
                    decoder = decoders[channel.id] = _decoder(channel.topic, channel.message_encoding, schema)
                if decoder is None:
                    continue
                rest = channel.topic.split("/", 2)[2]
                if wanted is not None and not wanted(rest):
                    continue
                yield Recorded(mcap_message.log_time, channel.topic, decoder.decode(mcap_message.data))


def _decoder(topic: str, message_encoding: str, schema: object) -> msgspec.json.Decoder | None:
    """A decoder for a bus channel; None for the rest (images, the scene, another tool's channels)."""
    if message_encoding != "json" or getattr(schema, "encoding", None) != "jsonschema":
        return None
    try:
        struct = schema_for_key(topic)
    except KeyError:
        return None
    return msgspec.json.Decoder(struct) if getattr(schema, "name", None) == struct.__name__ else None


def has_clock(path: Path) -> bool:
    """Whether the recording carries a lab's ClockTicks (a simulated lab's does)."""
    for part in recording_parts(path):
        with open(part, "rb") as handle:
            summary = make_reader(handle).get_summary()
        if summary is not None and any(c.topic.endswith("/clock") for c in summary.channels.values()):
            return True
    return False


def with_clock(records: Iterable[Recorded], *, recorded_ticks: bool, tick_s: float, source: str) -> Iterator[Recorded]:
    """The records with the clock the replay puts: the recorded ticks (`recorded_ticks`), or, dropping any,
    a tick every `tick_s` of recording time whose time is the receive time."""
    if recorded_ticks:
        yield from records
        return
    tick_ns = round(tick_s * 1e9)
    if tick_ns <= 0:
        raise ValueError(f"Expected tick_s > 0, got {tick_s}")
    next_ns: int | None = None
    seq = 0
    for record in records:
        if isinstance(record.message, ClockTick):
            continue
        if next_ns is None:
            next_ns = record.log_time_ns
        while next_ns <= record.log_time_ns:
            header = Header(stamp_mono_ns=next_ns, stamp_wall_ns=next_ns, seq=seq, source=source)
            prefix = "/".join(record.key.split("/")[:2])
            yield Recorded(next_ns, f"{prefix}/clock", ClockTick(header=header, sim_time_ns=next_ns))
            seq += 1
            next_ns += tick_ns
        yield record


def without_clock(records: Iterable[Recorded]) -> Iterator[Recorded]:
    return (r for r in records if not isinstance(r.message, ClockTick))


@dataclass
class ReplaySummary:
    messages: Counter[str] = field(default_factory=Counter)
    recording_s: float = 0.0
    wall_s: float = 0.0

    def line(self) -> str:
        per_topic = ", ".join(f"{topic} {n}" for topic, n in sorted(self.messages.items()))
        return (
            f"replayed {sum(self.messages.values())} messages, {self.recording_s:.1f} s of recording in "
            f"{self.wall_s:.1f} s; per topic: {per_topic or 'none'}"
        )


class Replayer:
    """Publishes records at their recorded pace over `rate`, under `keys`' lab. `publish(key, message)` and
    the clock (`now_s`, `sleep(seconds, stop)`) are injected: no sockets here."""

    def __init__(
        self,
        publish: Callable[[str, Message], None],
        keys: Keys,
        *,
        rate: float = 1.0,
        now_s: Callable[[], float] = time.monotonic,
        sleep: Callable[[float, threading.Event], bool] | None = None,
        stop: threading.Event | None = None,
    ) -> None:
        if not rate > 0:
            raise ValueError(f"Expected rate > 0, got {rate}")
        self._publish = publish
        self._keys = keys
        self.rate = rate
        self._now_s = now_s
        self._stop = stop or threading.Event()
        self._sleep = sleep or (lambda seconds, stop: not stop.wait(max(0.0, seconds)))

    def run(self, records: Iterable[Recorded]) -> ReplaySummary:
        summary = ReplaySummary()
        first_ns: int | None = None
        started_s = self._now_s()
        for record in records:
            if first_ns is None:
                first_ns = record.log_time_ns
            due_s = started_s + (record.log_time_ns - first_ns) / 1e9 / self.rate
            wait_s = due_s - self._now_s()
            if wait_s > 0 and not self._sleep(wait_s, self._stop):
                break
            if self._stop.is_set():
                break
            message = record.message
            if isinstance(message, ClockTick):
                message = msgspec.structs.replace(message, rate=min(10000.0, message.rate * self.rate))
            key = f"{self._keys.prefix}/{record.rest}"
            self._publish(key, message)
            summary.messages[key] += 1
            summary.recording_s = (record.log_time_ns - first_ns) / 1e9
        summary.wall_s = self._now_s() - started_s
        return summary


# ---- `marvin replay` --------------------------------------------------------------------------------


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("recording", type=Path, metavar="FILE.mcap", help="a recording, or the first name of a series")
    parser.add_argument("--rate", type=float, default=1.0, metavar="R", help="R times as fast as recorded (default 1)")
    parser.add_argument(
        "--topics",
        nargs="+",
        default=[],
        metavar="KEY",
        help="key expressions under marvin/<lab>/ to replay (default: all but " + ", ".join(ACTING_TOPICS) + ")",
    )
    parser.add_argument("--clock", action="store_true", help="drive the bus clock (see `marvin replay` in the docs)")
    parser.add_argument("--tick", type=float, default=0.01, metavar="S", help="--clock on a real lab's recording")
    parser.set_defaults(func=_run, runtime_flags=True)


def _run(args: argparse.Namespace) -> int:
    if not args.rate > 0 or not args.tick > 0:
        raise ConfigError("Expected --rate > 0 and --tick > 0")
    config = load_config(RuntimeConfig, getattr(args, "settings", []), os.environ, prog="marvin replay")
    # The recorded ticks are the clock --clock replays, whatever --topics selects.
    topics = [*args.topics, "clock"] if args.clock and args.topics else args.topics
    records: Iterable[Recorded] = read_recording(args.recording, topics)
    if not args.topics:
        acting = _matcher(ACTING_TOPICS)
        records = (r for r in records if not acting(r.rest))
    if args.clock:
        records = with_clock(
            records, recorded_ticks=has_clock(args.recording), tick_s=args.tick, source=f"replay/{config.instance}"
        )
    else:
        records = without_clock(records)
    with ServiceContext.open("replay", config) as ctx:
        install_signal_handlers(ctx.stop)
        publishers: dict[str, zenoh.Publisher] = {}

        def publish(key: str, message: Message) -> None:
            publisher = publishers.get(key)
            if publisher is None:
                publisher = publishers[key] = ctx.session.declare_publisher(key)
            publisher.put(encode(message))

        time.sleep(1.0)  # a fresh session needs a moment to learn the routes before its first put reaches anyone
        print(f"replaying {args.recording} onto {ctx.keys.prefix} at {args.rate:g}x", flush=True)
        summary = Replayer(publish, ctx.keys, rate=args.rate, stop=ctx.stop).run(records)
        for publisher in publishers.values():
            publisher.undeclare()
    print(summary.line(), flush=True)
    return 0
