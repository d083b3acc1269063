"""The whole swarm against the simulated lab: the four services as processes, real Tello UDP, real
NatNet, rendered RGB-D frames through the shipped detector, Zenoh in between."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from mcap.reader import make_reader

from sim.campaign.report import format_table, write_summary
from sim.campaign.runner import run_test
from sim.campaign.scenarios import scenario_for
from sim.campaign.service_plan import CampaignOptions

pytestmark = pytest.mark.slow


def topics_in(path: Path) -> set[str]:
    with open(path, "rb") as handle:
        return {channel.topic.split("/", 2)[2] for _s, channel, _m in make_reader(handle).iter_messages()}


def test_table2_test1_docks_every_chaser_without_contact(tmp_path: Path) -> None:
    """The README's first result, for one test: in the lab world with faults off guidance docks every
    chaser and none touches a part or another; the truth judges each of those docks in the live lab (the
    lab's world at the Docked event, under its lock) and result.json lists where it disagrees. Faster than
    real time: outcomes are judged, not timing."""
    options = CampaignOptions(out_dir=tmp_path, rate=4.0, timeout_sim_s=240)
    assert options.lab_world.kind == "lab"
    result = run_test(scenario_for(1, faults="none"), options)
    assert not result.error, result.error
    outcomes = {d.id: d.guidance_outcome for d in result.drones}
    assert outcomes == {"d1": "docked", "d2": "docked", "d3": "docked"}, result.to_json()
    assert result.contacts == []
    for drone in result.drones:
        assert drone.min_sep_m is not None and drone.min_sep_m >= 0.25
        assert drone.truth is not None and drone.truth.preset == options.preset
        assert (drone.outcome == "docked") == drone.truth.docked, drone
        assert drone.outcome == "docked" or drone.reason.startswith("truth: ")
        assert (drone.time_to_dock_s is not None and drone.time_to_dock_s > 0) == (drone.outcome == "docked")
    written = json.loads((tmp_path / "test-01" / "result.json").read_text())
    assert [d["drone"] for d in written["disagreements"]] == [d.id for d in result.drones if d.outcome != "docked"]
    test_dir = tmp_path / "test-01"
    assert (test_dir / "test-01.png").stat().st_size > 10_000
    topics = topics_in(test_dir / "bus.mcap")
    for expected in ("tracker/chasers", "vision/cam0/observation", "apf/events", "apf/guidance", "clock"):
        assert expected in topics
    assert any(t.startswith("tello/d1/") for t in topics) and any(t.startswith("apf/cmd/") for t in topics)
    summary = write_summary(tmp_path / "summary.json", [result])
    assert json.loads((tmp_path / "summary.json").read_text()) == summary
    entry = summary["tests"][0]
    assert {"test", "layout", "yaw_dps", "drones"} <= set(entry)
    assert set(entry["drones"][0]) >= {"id", "outcome", "reason", "time_to_dock_s", "min_sep_m", "guidance_outcome"}
    assert summary["truth"]["docked_by_guidance"] == 3
    assert "Scattered" in format_table([result])
