"""The latched e-stop (docs/decisions/0015-latched-estop.md): what a gateway keeps of its last e-stop or
release, on its state volume and in the answer its queryable gives on its own ack key, and how a gateway
that starts decides from what it kept and what its peers latched.

The record is the gateway's latest EStopAck: it names the message answered (source, seq, wall stamp,
sender, reason) and whether it engaged or released. Newest wins, by the operator's wall stamp of the
message; between an e-stop and a release stamped alike, the e-stop.
"""

from __future__ import annotations

import os
from pathlib import Path

from schemas.registry import SchemaError, decode_checked, encode
from schemas.system import EStopAck


def latch_path(directory: str, lab: str, instance: str) -> Path | None:
    """The gateway's latch file in `directory` (None: `directory` empty, nothing kept)."""
    return Path(directory) / f"estop-{lab}-{instance}.latch" if directory else None


def read_latch(path: Path) -> EStopAck | None:
    """The kept record; None when there is none. A file that cannot be read as one raises ValueError: the
    caller must not take a damaged record for a release."""
    try:
        payload = path.read_bytes()
    except FileNotFoundError:
        return None
    try:
        return decode_checked(payload, EStopAck)
    except SchemaError as exc:
        raise ValueError(f"{path}: not a latched e-stop record: {exc}") from None


def write_latch(path: Path, ack: EStopAck) -> None:
    """Write, then rename over: a restart never finds half a record. OSError is the caller's to report."""
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    with open(partial, "wb") as handle:
        handle.write(encode(ack))
        handle.flush()
        os.fsync(handle.fileno())  # on the disk before the ack says it is kept, power cut or not
    os.replace(partial, path)
    directory = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(directory)  # and the rename with it
    finally:
        os.close(directory)


def newest(records: list[EStopAck]) -> EStopAck | None:
    """The record that decides: the newest message answered; an e-stop over a release stamped alike."""
    if not records:
        return None
    return max(records, key=lambda ack: (ack.answers_wall_ns, ack.action == "engaged"))
