"""`marvin tracker decode FILE --natnet-version 3.0 --json`: every field of a captured NatNet packet.

FILE is one raw datagram (header + payload) as captured, e.g. saved from Wireshark's "Export
Packet Bytes". A decode error prints the field and offset and exits 1.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from services.tracker_bridge.natnet import NatNetDecodeError, Version, decode, to_json


def register(parser: argparse.ArgumentParser) -> None:
    tools = parser.add_subparsers(dest="tool", metavar="TOOL")
    dec = tools.add_parser("decode", help="decode one captured NatNet packet")
    dec.add_argument("file", type=Path)
    dec.add_argument("--natnet-version", default="4.1", help="the server's NatNet version (default 4.1)")
    dec.add_argument("--json", action="store_true", help="print JSON (the default output is also JSON, indented)")
    dec.set_defaults(func=run_decode)


def run_decode(args: argparse.Namespace) -> int:
    try:
        version = Version.parse(args.natnet_version)
        packet = args.file.read_bytes()
        message_id, message = decode(packet, version)
    except (ValueError, OSError) as exc:
        kind = "decode error" if isinstance(exc, NatNetDecodeError) else "error"
        print(f"marvin tracker decode: {kind}: {exc}", file=sys.stderr)
        return 1
    text = to_json(message_id, message)
    if not args.json:
        import json

        text = json.dumps(json.loads(text), indent=2).encode()
    sys.stdout.write(text.decode() + "\n")
    return 0
