"""Bus costs: msgspec msgpack vs stdlib json per schema (same run), and Zenoh loopback latency
between two processes for an observation-sized message (ping-pong; one-way = round trip / 2).

    .venv/bin/python bench/bus.py [--round-trips 2000]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import statistics
import sys
import threading
import time
import timeit
import uuid
from pathlib import Path
from typing import Any

import msgspec

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from schemas import decode, encode
from schemas.examples import EXAMPLES
from services.common.config import RuntimeConfig


def _time_us(func: object, number: int = 20000) -> float:
    return min(timeit.repeat(func, number=number, repeat=3)) / number * 1e6  # type: ignore[arg-type]


def codec_table() -> list[tuple[str, float, float, float, float]]:
    """Per schema: msgspec typed round trip, the same typed round trip through stdlib json, and the
    raw dict-only stdlib json round trip (no typed object on either end) for reference."""
    rows = []
    for schema, message in EXAMPLES.items():
        payload = encode(message)
        builtins = msgspec.to_builtins(message)
        text = json.dumps(builtins)

        def fast(payload: bytes = payload, message: msgspec.Struct = message, schema: type = schema) -> None:
            encode(message)
            decode(payload, schema)

        def typed_json(message: msgspec.Struct = message, text: str = text, schema: type = schema) -> None:
            json.dumps(msgspec.to_builtins(message)).encode()
            msgspec.convert(json.loads(text), schema)

        def dict_json(builtins: object = builtins, text: str = text) -> None:
            json.dumps(builtins)
            json.loads(text)

        fast_us, typed_us, dict_us = _time_us(fast), _time_us(typed_json), _time_us(dict_json)
        rows.append((schema.__name__, fast_us, typed_us, typed_us / fast_us, dict_us))
    return rows


def _ponger(lab: str, ready: Any, done: Any) -> None:
    import zenoh

    from services.common.bus import zenoh_config

    with zenoh.open(zenoh_config(RuntimeConfig(lab=lab))) as session:
        pong = session.declare_publisher(f"marvin/{lab}/bench/pong", express=True)
        session.declare_subscriber(f"marvin/{lab}/bench/ping", lambda s: pong.put(s.payload))
        ready.set()
        done.wait(120)


def latency(round_trips: int) -> tuple[float, float, int]:
    import zenoh

    from services.common.bus import zenoh_config

    lab = f"bench{uuid.uuid4().hex[:6]}"
    spawn = mp.get_context("spawn")  # the child opens its own Zenoh session: never fork one
    ready, done = spawn.Event(), spawn.Event()
    child = spawn.Process(target=_ponger, args=(lab, ready, done))
    child.start()
    payload = encode(EXAMPLES[next(s for s in EXAMPLES if s.__name__ == "TargetObservation")])
    samples: list[float] = []
    got = threading.Event()
    try:
        with zenoh.open(zenoh_config(RuntimeConfig(lab=lab))) as session:
            session.declare_subscriber(f"marvin/{lab}/bench/pong", lambda _s: got.set())
            ping = session.declare_publisher(f"marvin/{lab}/bench/ping", express=True)
            ready.wait(30)
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline:  # wait until the two peers have found each other
                got.clear()
                ping.put(payload)
                if got.wait(0.2):
                    break
            for index in range(round_trips + 200):
                got.clear()
                start = time.perf_counter_ns()
                ping.put(payload)
                if not got.wait(1.0):
                    continue
                if index >= 200:  # warm-up
                    samples.append((time.perf_counter_ns() - start) / 2 / 1000)
    finally:
        done.set()
        child.join(10)
    samples.sort()
    return statistics.median(samples), samples[int(0.99 * (len(samples) - 1))], len(payload)


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--round-trips", type=int, default=2000)
    args = parser.parse_args()
    print("typed encode+decode per message (us): msgspec msgpack vs stdlib json (baseline, same run);")
    print("`json`: Struct -> dict -> json.dumps, json.loads -> validated Struct; `dict json`: dicts only")
    print(f"{'schema':<20}{'msgspec':>10}{'json':>10}{'speed-up':>10}{'dict json':>11}")
    worst = float("inf")
    for name, fast_us, slow_us, ratio, dict_us in codec_table():
        worst = min(worst, ratio)
        print(f"{name:<20}{fast_us:>10.2f}{slow_us:>10.2f}{ratio:>9.1f}x{dict_us:>11.2f}")
    print(f"lowest speed-up: {worst:.1f}x (goal >= 10x)")
    p50, p99, size = latency(args.round_trips)
    print(f"zenoh loopback one-way latency, {size}-byte TargetObservation, 2 processes:", end=" ")
    print(f"p50 {p50:.0f} us, p99 {p99:.0f} us")
    print("goal: p50 < 150 us")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
