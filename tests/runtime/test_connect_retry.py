"""A service started before its router waits for it (Zenoh's own connect retry), says so once, and joins
the bus when the router comes up; a command-line tool's session still fails at once."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest
import zenoh

from schemas.keys import Keys
from services.common.bus import CONNECT_RETRY, connect_endpoints, retry_connect, zenoh_config
from services.common.config import ConfigError, RuntimeConfig, load_config
from services.common.service import ServiceContext
from tests.waiting import wait_until

ROOT = Path(__file__).resolve().parents[2]
WAITING_LINE = "not reachable yet; retrying (zenoh connect retry"


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _client_env(port: int, tmp_path: Path) -> dict[str, str]:
    return {
        **os.environ,
        "MARVIN_LAB": f"cr{uuid.uuid4().hex[:8]}",
        "MARVIN_ZENOH_MODE": "client",
        "MARVIN_ZENOH_MULTICAST_SCOUTING": "false",
        "MARVIN_ZENOH_CONNECT": f"tcp/127.0.0.1:{port}",
        "MARVIN_PLOT_DIR": str(tmp_path / "plots"),
        "MARVIN_CHECKPOINT_DIR": str(tmp_path / "state"),
    }


@contextlib.contextmanager
def _process(args: list[str], env: dict[str, str], log: Path) -> Iterator[subprocess.Popen[bytes]]:
    with open(log, "wb") as out:
        process = subprocess.Popen([sys.executable, *args], env=env, stdout=out, stderr=subprocess.STDOUT, cwd=ROOT)
    try:
        yield process
    finally:
        if process.poll() is None:
            process.send_signal(signal.SIGTERM)
            try:
                process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


@contextlib.contextmanager
def _watch_alive(endpoint: str, key: str) -> Iterator[threading.Event]:
    """An event set once a client of `endpoint` sees the liveliness token `key`."""
    seen = threading.Event()
    conf = zenoh.Config()
    conf.insert_json5("mode", '"client"')
    conf.insert_json5("connect/endpoints", json.dumps([endpoint]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    with zenoh.open(conf) as session:
        subscriber = session.liveliness().declare_subscriber(
            key, lambda sample: seen.set() if sample.kind == zenoh.SampleKind.PUT else None, history=True
        )
        try:
            yield seen
        finally:
            subscriber.undeclare()


@pytest.mark.slow
def test_a_service_started_before_its_router_waits_and_joins_when_it_comes(tmp_path: Path) -> None:
    port = _free_port()
    env = _client_env(port, tmp_path)
    log = tmp_path / "apf.log"
    with _process(["-m", "services.apf"], env, log) as apf:
        assert wait_until(lambda: WAITING_LINE in log.read_text(), 30), log.read_text()[-2000:]
        assert apf.poll() is None, f"the service exited ({apf.returncode}): {log.read_text()[-2000:]}"
        assert log.read_text().count(WAITING_LINE) == 1, "said more than once"
        assert f"router tcp/127.0.0.1:{port} not reachable yet" in log.read_text()
        endpoint = f"tcp/127.0.0.1:{port}"
        with _process(["-m", "services.cli", "router", "--listen", endpoint], env, tmp_path / "router.log") as router:
            assert wait_until(lambda: _listening(port), 30), (tmp_path / "router.log").read_text()
            with _watch_alive(endpoint, Keys(env["MARVIN_LAB"]).alive("apf", "0")) as seen:
                assert seen.wait(30), f"no liveliness token from the apf: {log.read_text()[-2000:]}"
            assert apf.poll() is None
            assert router.poll() is None


@pytest.mark.slow
def test_a_service_waiting_for_its_router_stops_on_a_signal(tmp_path: Path) -> None:
    env = _client_env(_free_port(), tmp_path)
    log = tmp_path / "tracker.log"
    with _process(["-m", "services.tracker_bridge"], env, log) as tracker:
        assert wait_until(lambda: WAITING_LINE in log.read_text(), 30), log.read_text()[-2000:]
        tracker.send_signal(signal.SIGTERM)
        assert tracker.wait(timeout=15) == 0, log.read_text()[-2000:]


def _listening(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
    except OSError:
        return False
    return True


def test_a_service_session_dials_for_ever_with_zenohs_retry() -> None:
    config = load_config(RuntimeConfig, [], {"MARVIN_ZENOH_MODE": "client", "MARVIN_ZENOH_CONNECT": "tcp/h:7447"})
    conf = retry_connect(zenoh_config(config))
    assert json.loads(conf.get_json("connect/timeout_ms")) == -1
    assert json.loads(conf.get_json("connect/exit_on_failure")) is False
    assert json.loads(conf.get_json("connect/retry")) == CONNECT_RETRY
    assert connect_endpoints(conf) == ["tcp/h:7447"]


def test_a_config_files_own_connect_settings_win(tmp_path: Path) -> None:
    path = tmp_path / "client.json5"
    path.write_text(
        '{mode: "client", connect: {endpoints: {client: ["tcp/r:7447"]}, timeout_ms: 5000, retry: {period_max_ms: 9}}}'
    )
    conf = retry_connect(zenoh_config(load_config(RuntimeConfig, [], {"MARVIN_ZENOH_CONFIG": str(path)})))
    assert json.loads(conf.get_json("connect/timeout_ms")) == 5000
    assert json.loads(conf.get_json("connect/retry"))["period_max_ms"] == 9
    assert json.loads(conf.get_json("connect/exit_on_failure")) is False
    assert connect_endpoints(conf) == ["tcp/r:7447"]


def test_a_tools_session_still_fails_at_once_on_an_unreachable_router() -> None:
    config = RuntimeConfig(lab=f"cr{uuid.uuid4().hex[:8]}")
    config = load_config(
        RuntimeConfig,
        [],
        {
            "MARVIN_ZENOH_MODE": "client",
            "MARVIN_ZENOH_CONNECT": f"tcp/127.0.0.1:{_free_port()}",
            "MARVIN_ZENOH_MULTICAST_SCOUTING": "false",
            "MARVIN_LAB": config.lab,
        },
    )
    with pytest.raises(ConfigError, match="Unable to connect"), ServiceContext.open("operator", config):
        pass
