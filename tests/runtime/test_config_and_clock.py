from __future__ import annotations

import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Annotated

import pytest
from msgspec import Meta

from services.common.clock import BusClock, ManualClock
from services.common.config import ConfigError, RuntimeConfig, env_names, load_config


class DemoConfig(RuntimeConfig, kw_only=True, forbid_unknown_fields=True):
    cycle_s: Annotated[float, Meta(ge=0.01, le=10.0)] = 0.25
    drones: dict[str, str] = {}
    gains: list[float] = []


def test_precedence_file_then_env_then_flags(tmp_path: Path) -> None:
    path = tmp_path / "demo.toml"
    path.write_text('lab = "file"\ncycle_s = 0.5\ninstance = "file"\n')
    env = {"MARVIN_LAB": "env", "MARVIN_CYCLE_S": "0.75"}
    config = load_config(DemoConfig, ["--config", str(path), "--cycle-s", "1.5"], env)
    assert (config.lab, config.cycle_s, config.instance) == ("env", 1.5, "file")


def test_container_settings_from_text() -> None:
    env = {"MARVIN_DRONES": "d1=10.0.0.11, d2=10.0.0.12", "MARVIN_ZENOH_CONNECT": "tcp/router:7447"}
    config = load_config(DemoConfig, ["--gains", "[0.1, -0.015]", "--zenoh.multicast-scouting", "false"], env)
    assert config.drones == {"d1": "10.0.0.11", "d2": "10.0.0.12"}
    assert config.zenoh.connect == ["tcp/router:7447"]
    assert config.gains == [0.1, -0.015]
    assert config.zenoh.multicast_scouting is False


@pytest.mark.parametrize(
    ("argv", "env", "needle"),
    [
        (["--cycle-s", "-1"], {}, "$.cycle_s"),
        ([], {"MARVIN_ZENOH_MODE": "bogus"}, "$.zenoh.mode"),
        ([], {"MARVIN_DRONES": "d1"}, "`drones`"),
        (["--zenoh.lease-ms", "ten"], {}, "$.zenoh.lease_ms"),
        (["--lab", "lab\n"], {}, "$.lab"),  # `$` alone would let the newline into every key
        (["--instance", "x" * 65], {}, "$.instance"),  # longer than header.source may carry
        ([], {"MARVIN_GAINS": "[" * 100_000}, "`gains`"),
    ],
)
def test_bad_settings_name_the_setting(argv: list[str], env: dict[str, str], needle: str) -> None:
    with pytest.raises(ConfigError) as err:
        load_config(DemoConfig, argv, env)
    assert needle in str(err.value)


def test_unknown_file_key_and_missing_file_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text("cycle_seconds = 1\n")
    with pytest.raises(ConfigError, match="cycle_seconds"):
        load_config(DemoConfig, ["--config", str(path)], {})
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(DemoConfig, ["--config", str(tmp_path / "none.toml")], {})
    latin1 = tmp_path / "latin1.toml"
    latin1.write_bytes('lab = "caf\xe9"\n'.encode("latin-1"))
    with pytest.raises(ConfigError, match="not UTF-8"):
        load_config(DemoConfig, ["--config", str(latin1)], {})


def test_env_names_cover_every_field() -> None:
    assert "MARVIN_CYCLE_S" in env_names(DemoConfig)
    assert "MARVIN_ZENOH_CONNECT" in env_names(DemoConfig)


def test_service_refuses_bad_setting_with_one_line_and_exit_2() -> None:
    result = subprocess.run(
        [sys.executable, "-c", "import sys; from tests.runtime.test_config_and_clock import run; sys.exit(run())"],
        capture_output=True,
        text=True,
        timeout=60,
        env={"MARVIN_HEALTH_PERIOD_S": "-3", "PATH": "/usr/bin:/bin"},
        cwd=Path(__file__).resolve().parents[2],
    )
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "$.health_period_s" in lines[0] and lines[0].startswith("marvin-demo:")


def run(*argv: str) -> int:
    from services.common.service import run_service

    return run_service("demo", DemoConfig, lambda ctx: None, argv=list(argv))


def test_a_zenoh_setting_zenoh_refuses_is_one_line_and_exit_2() -> None:
    result = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys; from tests.runtime.test_config_and_clock import run; "
            "sys.exit(run('--zenoh.connect', 'not-an-endpoint'))",
        ],
        capture_output=True,
        text=True,
        timeout=60,
        env={"PATH": "/usr/bin:/bin"},
        cwd=Path(__file__).resolve().parents[2],
    )
    assert result.returncode == 2
    lines = [line for line in result.stderr.strip().splitlines() if line.startswith("marvin-demo:")]
    assert len(lines) == 1 and "zenoh" in lines[0] and "Traceback" not in result.stderr


def test_manual_clock_wakes_sleepers_only_when_time_passes() -> None:
    clock = ManualClock()
    woke = threading.Event()

    def sleeper() -> None:
        clock.sleep(1.0)
        woke.set()

    thread = threading.Thread(target=sleeper)
    thread.start()
    clock.advance(0.5)
    assert not woke.wait(0.1)
    clock.advance(0.6)
    assert woke.wait(2.0)
    thread.join()
    with pytest.raises(ValueError, match="never go back"):
        clock.set_ns(0)


def test_manual_clock_settle_waits_for_the_sleepers_that_are_due_and_only_those() -> None:
    clock = ManualClock()
    rounds, reads = 200, 0
    lock = threading.Lock()
    stop = threading.Event()

    def front_end() -> None:  # wakes every simulated 10 ms and reads
        nonlocal reads
        while clock.sleep(0.01, stop):
            with lock:
                reads += 1

    def idle() -> None:  # due only long after the test
        clock.sleep(1000.0, stop)

    threads = [threading.Thread(target=front_end), threading.Thread(target=idle)]
    for thread in threads:
        thread.start()
    while len(clock._deadlines) < len(threads):  # until both are asleep
        time.sleep(0.001)
    settled = 0
    for _ in range(rounds):
        clock.advance(0.01)
        settled += clock.settle(5.0)  # False after 5 s if the idle sleeper held it
    stop.set()
    for thread in threads:
        thread.join(timeout=2.0)
    assert settled == rounds
    # Each advance woke the front-end and settle returned once it had left its sleep, so it read in
    # (200 of 200 rounds here, loaded or not). Advancing without settling, it read in none of them.
    assert reads >= 0.9 * rounds


def test_manual_clock_sleep_returns_false_on_stop() -> None:
    clock = ManualClock()
    stop = threading.Event()
    threading.Timer(0.05, stop.set).start()
    started = time.monotonic()
    assert clock.sleep(100.0, stop) is False
    assert time.monotonic() - started < 5.0


def test_bus_clock_never_goes_back() -> None:
    clock = BusClock()
    clock.update(2_000)
    clock.update(1_000)
    assert clock.now_ns() == 2_000 and clock.ticks == 2 and clock.first_tick_ns == 2_000


def test_bus_clock_ticks_from_two_threads_at_once_never_collide() -> None:
    clock, errors = BusClock(), []
    previous = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # switch threads as often as possible, inside update's compare-and-set

    def feed(times: range) -> None:
        for t in times:
            try:
                clock.update(t)
            except ValueError as exc:
                errors.append(exc)

    try:
        threads = [threading.Thread(target=feed, args=(range(k, 40_000, 2),)) for k in (0, 1)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
    finally:
        sys.setswitchinterval(previous)
    assert errors == [] and clock.ticks == 40_000 and clock.now_ns() == 39_999
