"""The recorder: bus channels exactly as the campaign's recordings always had them (key, json, jsonschema),
log_time = receive time, publish_time = the message's wall stamp (its mono stamp where that is 0), drops
counted, rotation by size and by duration, the scene beside; and over real Zenoh, `marvin record`."""

from __future__ import annotations

import subprocess
import sys
import time
import uuid
from pathlib import Path

import msgspec
from mcap.reader import make_reader

from schemas import ChaserStates, DroneStatus, Header
from schemas.examples import EXAMPLES
from schemas.registry import encode
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from services.recording.record import McapRecorder, Recording, part_path, publish_time_ns
from services.recording.replay import read_recording

ROOT = Path(__file__).resolve().parents[2]
LAB = "marvin/lab"


def _read(path: Path) -> list[tuple[str, str, str, str, int, int, bytes]]:
    with open(path, "rb") as handle:
        return [
            (c.topic, c.message_encoding, s.name, s.encoding, m.log_time, m.publish_time, m.data)
            for s, c, m in make_reader(handle).iter_messages()
        ]


def _status(seq: int, wall_ns: int, mono_ns: int = 5) -> DroneStatus:
    header = Header(stamp_mono_ns=mono_ns, stamp_wall_ns=wall_ns, seq=seq, source="tello_gateway/0")
    return DroneStatus(header=header, drone_id="d1", link_up=True)


def test_bus_channels_times_and_drops(tmp_path: Path) -> None:
    recording = Recording(tmp_path / "bus.mcap", scene=False)
    chasers = EXAMPLES[ChaserStates]
    recording.add_payload(f"{LAB}/tracker/chasers", encode(chasers), 1_000)
    recording.add(f"{LAB}/tello/d1/status", _status(0, wall_ns=0, mono_ns=77), 2_000)
    recording.add_payload(f"{LAB}/tello/d1/status", b"\x01not msgpack", 3_000)
    recording.add_payload(f"{LAB}/no/such/key", encode(chasers), 4_000)
    summary = recording.close()
    rows = _read(tmp_path / "bus.mcap")
    assert [(r[0], r[1], r[2], r[3]) for r in rows] == [
        (f"{LAB}/tracker/chasers", "json", "ChaserStates", "jsonschema"),
        (f"{LAB}/tello/d1/status", "json", "DroneStatus", "jsonschema"),
    ]
    assert [(r[4], r[5]) for r in rows] == [(1_000, chasers.header.stamp_wall_ns), (2_000, 77)]
    assert msgspec.json.decode(rows[0][6], type=ChaserStates) == chasers
    assert summary.drops["decode"] == 2 and summary.messages[f"{LAB}/tracker/chasers"] == 1
    assert "drops: decode 2, write 0, scene 0" in summary.line()
    assert publish_time_ns(chasers) == chasers.header.stamp_wall_ns


def test_rotation_by_duration_and_size(tmp_path: Path) -> None:
    by_time = Recording(tmp_path / "t.mcap", max_duration_s=1.0, scene=False)
    for k in range(5):  # 0, 0.6, 1.2, 1.8, 2.4 s: parts start at 0, 1.2 and 2.4
        by_time.add(f"{LAB}/tello/d1/status", _status(k, wall_ns=k + 1), k * 600_000_000)
    summary = by_time.close()
    assert summary.files == [part_path(tmp_path / "t.mcap", n) for n in (1, 2, 3)]
    assert [len(_read(p)) for p in summary.files] == [2, 2, 1]
    assert not (tmp_path / "t.mcap").exists()
    # Replay reads the series back as one recording, in order.
    assert [r.message.header.seq for r in read_recording(tmp_path / "t.mcap")] == [0, 1, 2, 3, 4]

    by_size = Recording(tmp_path / "s.mcap", max_bytes=64 * 1024, scene=False)
    for k in range(3000):
        by_size.add(f"{LAB}/tello/d1/status", _status(k, wall_ns=k + 1), k)
    summary = by_size.close()
    assert len(summary.files) >= 2
    assert sum(len(_read(p)) for p in summary.files) == 3000
    # A part ends at the first chunk past the limit: chunks are a quarter of it.
    assert all(p.stat().st_size < 64 * 1024 * 1.25 + 8192 for p in summary.files)


def test_scene_channels_beside_the_bus_channels(tmp_path: Path) -> None:
    recording = Recording(tmp_path / "bus.mcap")
    recording.add(f"{LAB}/tracker/chasers", EXAMPLES[ChaserStates], 10)
    recording.close()
    channels = {(r[0], r[1], r[3]) for r in _read(tmp_path / "bus.mcap")}
    assert (f"{LAB}/tracker/chasers", "json", "jsonschema") in channels
    assert ("/marvin/scene", "protobuf", "protobuf") in channels
    assert ("/marvin/tf", "protobuf", "protobuf") in channels


def test_marvin_record_over_zenoh(tmp_path: Path) -> None:
    """The CLI records a live bus for --duration and prints the per-topic summary."""
    lab = f"rec{uuid.uuid4().hex[:8]}"
    out = tmp_path / "live.mcap"
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "services.cli",
            "record",
            "--out",
            str(out),
            "--duration",
            "4",
            "--lab",
            lab,
            "--topics",
            "tello/*/status",
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    config = RuntimeConfig(lab=lab, instance="test")
    sent = 0
    with ServiceContext.open("tester", config) as ctx:
        publisher = ctx.bus.publisher(ctx.keys.status("d1"), DroneStatus)
        started = time.monotonic()
        while process.poll() is None and time.monotonic() - started < 30:
            publisher.put(DroneStatus(header=publisher.header(), drone_id="d1", link_up=True))
            sent += 1
            time.sleep(0.05)
    stdout, stderr = process.communicate(timeout=30)
    assert process.returncode == 0, stderr
    rows = _read(out)
    topics = {r[0] for r in rows}
    assert f"marvin/{lab}/tello/d1/status" in topics
    assert not any("/health/" in t for t in topics)  # --topics left the recorder's own health out
    count = sum(1 for r in rows if r[0] == f"marvin/{lab}/tello/d1/status")
    assert 0 < count <= sent
    assert f"marvin/{lab}/tello/d1/status {count}" in stdout
    before = [r[4] for r in rows if r[0].endswith("/status")]
    assert before == sorted(before) and all(abs(t - time.time_ns()) < 120e9 for t in before)  # epoch receive times


def test_campaign_recorder_is_the_lab_recorder() -> None:
    from sim.campaign import recorder

    assert recorder.McapRecorder is McapRecorder
