"""Malformed puts on the bus, from one role's session: the secure profile's fuzz goal
(tests/deploy/test_secure_fuzz.py), and a check a lab can run against its own router.

    MARVIN_ZENOH_CONFIG=deploy/zenoh/apf.json5 MARVIN_ZENOH_CONNECT=tls/10.0.0.10:7447 \\
        python -m tools.bus_fuzz --puts 100000 marvin/orion/apf/cmd/d1 marvin/orion/estop

Each key gets `--puts` payloads, all of them refused by the key's schema (schemas.registry.decode_checked
raises on every one before it is sent), so none is a valid command by chance: random bytes, msgpack of the
wrong shape, the schema's own field names with values of the wrong type, truncations of those, and nesting
deeper than any message. They go out on a declared publisher that blocks rather than drops, so every put
reaches the router. Prints one JSON line: {"puts": N, "keys": K, "seconds": S}.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import sys
import time
import zlib
from collections.abc import Callable, Sequence
from typing import Any

import msgspec

from schemas.registry import decode_checked, schema_for_key

POOL_SIZE = 512
"""Distinct malformed payloads made per key; the puts cycle through them."""
_encode = msgspec.msgpack.Encoder().encode


def _scalar(rng: random.Random) -> Any:
    return rng.choice(
        [
            lambda: rng.randint(-(2**63), 2**64 - 1),
            lambda: rng.choice([float("nan"), float("inf"), -float("inf"), 1e308, -0.0]),
            lambda: "".join(chr(rng.randint(0, 0x2FF)) for _ in range(rng.randint(0, 24))),
            lambda: rng.randbytes(rng.randint(0, 24)),
            lambda: rng.choice([True, False, None]),
        ]
    )()


def _value(rng: random.Random, depth: int = 0) -> Any:
    """Any msgpack value, nested a little."""
    if depth > 2 or rng.random() < 0.5:
        return _scalar(rng)
    if rng.random() < 0.5:
        return [_value(rng, depth + 1) for _ in range(rng.randint(0, 4))]
    return {str(_scalar(rng))[:12]: _value(rng, depth + 1) for _ in range(rng.randint(0, 4))}


def _fields(schema: type) -> list[str]:
    return [f.encode_name for f in msgspec.structs.fields(schema)]


def _candidates(schema: type, rng: random.Random) -> Callable[[], bytes]:
    def random_bytes() -> bytes:
        return rng.randbytes(rng.randint(0, 64))

    def wrong_shape() -> bytes:
        return _encode(_value(rng))

    def wrong_types() -> bytes:
        # The schema's own fields (all, or some), each with a value of some other type.
        names = [n for n in _fields(schema) if rng.random() < 0.8]
        return _encode({name: _value(rng) for name in names})

    def truncated() -> bytes:
        whole = wrong_types()
        return whole[: rng.randint(0, max(0, len(whole) - 1))]

    def too_deep() -> bytes:
        depth = rng.randint(200, 3000)
        return b"\x91" * depth + b"\xc0"  # [[[...[nil]...]]]

    kinds = [random_bytes, wrong_shape, wrong_types, wrong_types, truncated, too_deep]
    return lambda: rng.choice(kinds)()


def malformed_payloads(key: str, count: int = POOL_SIZE, seed: int = 0) -> list[bytes]:
    """`count` distinct payloads that the key's schema refuses, the same for the same key and seed."""
    schema = schema_for_key(key)
    rng = random.Random(seed ^ zlib.crc32(key.encode()))
    make = _candidates(schema, rng)
    found: dict[bytes, None] = {}
    while len(found) < count:
        payload = make()
        try:
            decode_checked(payload, schema)
        except Exception:  # refused, however it is refused: a malformed payload
            found.setdefault(payload)
        # a payload the schema takes (possible for a message with defaults everywhere) is not sent
    return list(found)


DRAIN_S = 3.0
"""How long the fuzzer keeps its session open after its last put, for its transmit queue to empty."""


def fuzz(session: Any, keys: Sequence[str], puts_per_key: int, seed: int = 0) -> int:
    """Put `puts_per_key` malformed payloads on each key, round robin; returns how many were put."""
    import zenoh

    pools = {key: malformed_payloads(key, seed=seed) for key in keys}
    publishers = {key: session.declare_publisher(key, congestion_control=zenoh.CongestionControl.BLOCK) for key in keys}
    sent = 0
    for index in range(puts_per_key):
        for key, publisher in publishers.items():
            pool = pools[key]
            publisher.put(pool[index % len(pool)])
            sent += 1
    # Closing a session drops what its transmit queue still holds, so the last few thousand puts of a flood
    # would never leave: give the queue time to drain first (BLOCK keeps it bounded, so it drains quickly).
    time.sleep(DRAIN_S)
    for publisher in publishers.values():
        publisher.undeclare()
    return sent


def main(argv: Sequence[str] | None = None) -> int:
    import zenoh

    from services.common.bus import zenoh_config
    from services.common.config import RuntimeConfig, load_config

    parser = argparse.ArgumentParser(prog="python -m tools.bus_fuzz", description=__doc__.split("\n\n")[0])
    parser.add_argument("keys", nargs="+", help="concrete keys, marvin/<lab>/...")
    parser.add_argument("--puts", type=int, default=100_000, help="malformed puts on each key")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    config = load_config(RuntimeConfig, [], os.environ, prog="bus_fuzz")
    session = zenoh.open(zenoh_config(config))
    try:
        started = time.perf_counter()
        sent = fuzz(session, args.keys, args.puts, args.seed)
        elapsed = time.perf_counter() - started
    finally:
        session.close()
    print(json.dumps({"puts": sent, "keys": len(args.keys), "seconds": round(elapsed, 2)}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
