"""Operator tools over real Zenoh: `marvin mission estop` reaches a subscriber; bad flags are refused."""

from __future__ import annotations

import subprocess
import sys
import threading
import uuid
from pathlib import Path

import pytest

from schemas import EStop, MissionControl
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from tests.waiting import wait_until

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]


def marvin(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "services.cli", *args], cwd=ROOT, capture_output=True, text=True, timeout=60
    )


def test_estop_and_abort_reach_the_bus_with_the_runtime_flags() -> None:
    lab = f"t{uuid.uuid4().hex[:8]}"
    stops: list[EStop] = []
    aborts: list[MissionControl] = []
    heard = threading.Event()
    with ServiceContext.open("listener", RuntimeConfig(lab=lab, instance="l")) as ctx:
        ctx.bus.subscribe(ctx.keys.estop(), lambda m, _k: (stops.append(m), heard.set()), schema=EStop)
        ctx.bus.subscribe(ctx.keys.mission_control(), lambda m, _k: aborts.append(m), schema=MissionControl)
        assert marvin("mission", "estop", "--reason", "drill", "--lab", lab).returncode == 0
        assert heard.wait(10), "the e-stop never arrived"
        assert marvin("mission", "abort", "--mission-id", "m7", "--lab", lab).returncode == 0
        assert wait_until(lambda: bool(aborts), 10.0), "the abort never arrived"
    assert stops[0].engaged and stops[0].reason == "drill"
    assert aborts and aborts[0].command == "abort" and aborts[0].mission_id == "m7"


def test_unknown_and_bad_flags_are_refused() -> None:
    assert marvin("mission", "estop", "--bogus", "1").returncode == 2
    bad = marvin("mission", "estop", "--zenoh-lease-ms", "5")
    assert bad.returncode == 2 and "$.zenoh_lease_ms" in (bad.stdout + bad.stderr)
    assert marvin("schemas", "export", "--bogus").returncode == 2
