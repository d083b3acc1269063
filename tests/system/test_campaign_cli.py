"""`marvin campaign` and `marvin sim lab` as a user runs them: bad flags, SIGTERM, a lab that starts."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from services.cli import main
from tests.waiting import wait_until

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("flags", "needle"),
    [
        (["--tests", ","], "no test"),
        (["--rate", "0"], "--rate"),
        (["--drone-base", "notanip"], "--drone-base"),
        (["--drone-base", "255.255.255.254"], "room for 3 drones"),
        (["--monte-carlo", "-1"], "--monte-carlo"),
        (["--monte-carlo", "2", "--faults", "imu:d3"], "--faults"),
        (["--faults", "ghost:d1,ghost:d3"], "at most one ghost"),
    ],
)
def test_a_bad_campaign_flag_is_one_line_and_exit_2_before_any_output_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], flags: list[str], needle: str
) -> None:
    out = tmp_path / "out"
    assert main(["campaign", *flags, "--quiet", "--out", str(out)]) == 2
    assert needle in capsys.readouterr().out and not out.exists()


def test_marvin_with_no_command_prints_help_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2 and "COMMAND" in capsys.readouterr().err


def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.slow
def test_sigterm_stops_the_campaign_and_its_service_processes(tmp_path: Path) -> None:
    campaign = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "services.cli",
            "campaign",
            "--tests",
            "1",
            "--quiet",
            "--no-record",
            "--out",
            str(tmp_path),
            "--drone-base",
            "127.0.6.2",
            "--natnet-address",
            "127.0.6.1",
        ],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    services: list[int] = []
    try:
        assert wait_until(lambda: len(_children(campaign.pid)) >= 4, 60.0), "the four services never started"
        services = _children(campaign.pid)
        campaign.send_signal(signal.SIGTERM)
        campaign.wait(timeout=60)
        assert wait_until(lambda: not any(_alive(pid) for pid in services), 20.0), "services left running"
    finally:
        if campaign.poll() is None:
            campaign.kill()
        for pid in services:
            if _alive(pid):
                os.kill(pid, signal.SIGKILL)


@pytest.mark.slow
def test_marvin_sim_lab_runs_a_table_2_layout_until_ctrl_c() -> None:
    lab = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "services.cli",
            "sim",
            "lab",
            "--lab",
            f"t{os.getpid()}",
            "--test",
            "5",
            "--drone-base",
            "127.0.5.2",
            "--natnet-address",
            "127.0.5.1",
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert lab.stdout is not None
        assert "simulated lab running table2 test 5" in lab.stdout.readline()
        time.sleep(0.5)
        lab.send_signal(signal.SIGINT)
        assert lab.wait(timeout=30) == 0
    finally:
        if lab.poll() is None:
            lab.kill()
