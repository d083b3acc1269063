"""`marvin health SERVICE`, the command every container's healthcheck runs: against a router and a real
service started as a subprocess, one killed, one never started, a router that is not there; and the
verdict for every state a ServiceHealth can report."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest
import zenoh

from schemas.common import Header
from schemas.keys import Keys
from schemas.system import ServiceHealth
from services.desk.health_check import judge

ROOT = Path(__file__).resolve().parents[2]


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


@pytest.fixture
def bus(tmp_path: Path) -> Iterator[dict[str, str]]:
    """A router on a free port; yields the MARVIN_* environment of a client of it, on a lab of its own."""
    port = _free_port()
    env = {
        **os.environ,
        "MARVIN_LAB": f"hc{uuid.uuid4().hex[:8]}",
        "MARVIN_ZENOH_MODE": "client",
        "MARVIN_ZENOH_MULTICAST_SCOUTING": "false",
        "MARVIN_ZENOH_CONNECT": f"tcp/127.0.0.1:{port}",
        "MARVIN_PLOT_DIR": str(tmp_path / "plots"),
    }
    router = _spawn(["-m", "services.cli", "router", "--listen", f"tcp/127.0.0.1:{port}"], env, tmp_path / "router.log")
    try:
        _wait_listening(port, router)
        yield env
    finally:
        _stop(router)


def _spawn(args: list[str], env: dict[str, str], log: Path) -> subprocess.Popen[bytes]:
    with open(log, "wb") as out:
        return subprocess.Popen([sys.executable, *args], env=env, stdout=out, stderr=subprocess.STDOUT, cwd=ROOT)


def _wait_listening(port: int, process: subprocess.Popen[bytes]) -> None:
    for _ in range(200):
        assert process.poll() is None, "the router exited"
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
            return
        except OSError:
            _wait(process, 0.1)
    raise AssertionError("the router never listened")


def _wait(process: subprocess.Popen[bytes], seconds: float) -> None:
    with contextlib.suppress(subprocess.TimeoutExpired):
        process.wait(timeout=seconds)


def _stop(process: subprocess.Popen[bytes]) -> None:
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def health(env: dict[str, str], *args: str) -> tuple[int, str]:
    result = subprocess.run(
        [sys.executable, "-m", "services.cli", "health", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
        cwd=ROOT,
        check=False,
    )
    return result.returncode, result.stdout.strip()


def _until(env: dict[str, str], want: int, *args: str, tries: int = 30) -> tuple[int, str]:
    """Ask until the answer is `want` (a service takes a while to start, a router to drop a token)."""
    answer = (-1, "")
    for _ in range(tries):
        answer = health(env, *args)
        if answer[0] == want:
            break
    return answer


@pytest.mark.slow
def test_a_running_service_is_up_and_once_killed_is_down(bus: dict[str, str], tmp_path: Path) -> None:
    # In its container the check sees the service's own environment: the instance comes from it.
    own = {**bus, "MARVIN_INSTANCE": "a1"}
    apf = _spawn(["-m", "services.apf"], own, tmp_path / "apf.log")
    try:
        code, line = _until(own, 0, "apf", "--timeout", "3")
        assert code == 0, f"{line}; apf log: {(tmp_path / 'apf.log').read_text()[-2000:]}"
        assert line.startswith("apf/a1: running")
        assert health(bus, "apf", "--timeout", "2") == (1, "apf/0: down (no liveliness token)")
        apf.kill()
        apf.wait(timeout=15)
        code, line = _until(bus, 1, "apf", "--instance", "a1", "--timeout", "3")
        assert (code, line) == (1, "apf/a1: down (no liveliness token)")
    finally:
        _stop(apf)


def test_a_service_never_started_is_down(bus: dict[str, str]) -> None:
    assert health(bus, "tello-gateway", "--instance", "7", "--timeout", "2") == (
        1,
        "tello_gateway/7: down (no liveliness token)",
    )


def test_a_token_without_health_messages_is_down(bus: dict[str, str]) -> None:
    config = zenoh.Config()
    config.insert_json5("mode", '"client"')
    config.insert_json5("connect/endpoints", f'["{bus["MARVIN_ZENOH_CONNECT"]}"]')
    config.insert_json5("scouting/multicast/enabled", "false")
    with zenoh.open(config) as session:
        token = session.liveliness().declare_token(Keys(bus["MARVIN_LAB"]).alive("vision", "cam9"))
        try:
            code, line = health(bus, "vision", "--instance", "cam9", "--timeout", "2")
        finally:
            token.undeclare()
    assert (code, line) == (1, "vision/cam9: alive, but no ServiceHealth within 2 s")


def test_an_unreachable_router_is_down_within_the_timeout(bus: dict[str, str]) -> None:
    env = {**bus, "MARVIN_ZENOH_CONNECT": f"tcp/127.0.0.1:{_free_port()}"}
    code, line = health(env, "apf", "--timeout", "1")
    assert code == 1
    assert line.startswith("apf/0: down (cannot reach the bus: Unable to connect")


def test_a_bad_service_name_is_a_usage_error() -> None:
    assert health(dict(os.environ), "apf/0", "--timeout", "1")[0] == 2


def _health(state: str, detail: str = "") -> ServiceHealth:
    header = Header(stamp_mono_ns=1, stamp_wall_ns=1, seq=0, source="apf/0")
    return ServiceHealth(header=header, service="apf", instance="0", state=state, uptime_s=12.4, detail=detail)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("state", "strict", "up"),
    [
        ("running", False, True),
        ("degraded", False, True),
        ("degraded", True, False),
        ("running", True, True),
        ("starting", False, False),
        ("stopping", False, False),
    ],
)
def test_the_verdict_for_each_state(state: str, strict: bool, up: bool) -> None:
    verdict = judge("apf/0", True, _health(state, "no mocap frames"), waited_s=5, strict=strict)
    assert verdict.up is up
    assert verdict.line == f"apf/0: {state}: no mocap frames (up 12 s)"


def test_no_token_is_down_whatever_the_last_health_said() -> None:
    assert not judge("apf/0", False, _health("running"), waited_s=5).up
    assert not judge("apf/0", True, None, waited_s=5).up
