"""The gateway's pure core, driven with explicit times (no sockets, no bus)."""

from __future__ import annotations

import pytest

from schemas.common import Header
from schemas.tello import DroneCommand, Go, Land, Stop, Takeoff
from services.common.config import ConfigError
from services.tello_gateway.config import GatewayConfig
from services.tello_gateway.core import GatewayCore, SafetySettings
from services.tello_gateway.link import LinkSettings, Report, Send
from services.tello_gateway.sdk import TelloState, format_state

HEADER = Header(stamp_mono_ns=0, stamp_wall_ns=0, seq=0, source="apf/0")
IP = "10.0.0.2"


def cmd(command_id: int, action: object, drone_id: str = "d1") -> DroneCommand:
    return DroneCommand(header=HEADER, drone_id=drone_id, command_id=command_id, action=action)


def ready_core(link_timeout_s: float = 1000.0, **safety: float) -> GatewayCore:
    settings = LinkSettings(link_timeout_s=link_timeout_s)
    core = GatewayCore(
        {"d1": IP, "d2": "10.0.0.3"},
        settings,
        SafetySettings(**{"watchdog_s": 0.0, "command_timeout_s": 0.0, **safety}),
    )
    assert Send("d1", "command") in core.tick(0.0)
    core.on_reply("d1", IP, b"ok", 0.01)
    core.on_reply("d2", "10.0.0.3", b"ok", 0.01)
    return core


def sends(effects: list) -> list[str]:
    return [e.text for e in effects if isinstance(e, Send) and e.drone_id == "d1"]


def stream(core: GatewayCore, start_s: float, end_s: float, **state: int) -> list:
    """The drone's 10 Hz state from start_s to end_s (exclusive), the gateway ticking with it: its effects."""
    effects: list = []
    steps = round((end_s - start_s) / 0.1)
    for k in range(steps):
        t = round(start_s + 0.1 * k, 3)
        core.on_state(IP, format_state(TelloState(bat=80, **state)), t)
        effects += core.tick(t)
    return effects


def test_go_is_never_resent_and_its_late_ok_is_not_taken_for_the_next_command() -> None:
    core = ready_core()
    go = Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)
    assert sends(core.submit(cmd(1, go), 1.0)) == ["go 50 0 0 50"]
    timeout_at = 1.0 + 1.0 + LinkSettings().go_timeout_margin_s
    effects = core.tick(timeout_at + 0.01)
    assert sends(effects) == [] and Report("d1", 1, "timeout", "no reply within 6.0 s", 1) in effects
    # Quarantine: the next command waits for the late `ok` instead of swallowing it.
    assert sends(core.submit(cmd(2, go), timeout_at + 0.1)) == []
    assert sends(core.on_reply("d1", IP, b"ok", timeout_at + 0.2)) == ["go 50 0 0 50"]
    assert core.links["d1"].counters["late_replies"] == 1
    replies = core.on_reply("d1", IP, b"ok", timeout_at + 1.2)
    assert [r.command_id for r in replies if isinstance(r, Report)] == [2]


def test_quarantine_ends_when_the_drone_is_at_rest() -> None:
    core = ready_core()
    core.guidance_liveliness("marvin/x/alive/apf/0", True, 0.0)  # guided: no orphan landing
    core.submit(cmd(1, Takeoff()), 0.0)
    core.tick(25.0)
    stream(core, 25.0, 25.5, h=80)
    assert sends(core.submit(cmd(2, Go(x_cm=20, y_cm=0, z_cm=0, speed_cmps=20)), 26.0)) == []
    assert sends(stream(core, 25.5, 27.2, h=80)) == ["go 20 0 0 20"]


def test_quarantine_waits_while_the_state_stream_has_a_gap() -> None:
    """Missing state packets are no sign of rest: the late move may be flying through the gap."""
    core = ready_core()
    core.guidance_liveliness("marvin/x/alive/apf/0", True, 0.0)  # guided: no orphan landing
    core.submit(cmd(1, Takeoff()), 0.0)
    core.tick(25.0)
    core.on_state(IP, format_state(TelloState(bat=80, h=80)), 25.0)
    core.submit(cmd(2, Go(x_cm=20, y_cm=0, z_cm=0, speed_cmps=20)), 25.1)
    assert sends(core.tick(27.5)) == []  # 2.5 s since the last packet: nothing known
    assert sends(stream(core, 27.5, 27.9, h=80)) == []  # fresh again, but still for under at_rest_s
    assert sends(stream(core, 27.9, 28.2, h=80)) == ["go 20 0 0 20"]


def test_safe_commands_are_retried_a_bounded_number_of_times() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    assert sends(core.submit(cmd(2, Stop()), 4.0)) == ["stop"]
    assert sends(core.tick(5.01)) == ["stop"]
    assert sends(core.tick(6.02)) == ["stop"]
    final = core.tick(7.03)
    assert Report("d1", 2, "timeout", "no reply within 1.0 s", 3) in final


def test_replies_from_other_addresses_and_garbage_are_counted_and_ignored() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    assert core.on_reply("d1", "10.0.0.3", b"ok", 1.0) == []
    assert core.on_reply("d1", IP, b"\xff\x00", 1.0) == []
    core.on_state("10.9.9.9", b"junk", 1.0)
    core.on_state(IP, b"pitch:x;", 1.0)
    assert core.counters["unknown_sources"] == 2
    assert core.links["d1"].counters["bad_replies"] == 1 and core.links["d1"].counters["bad_packets"] == 1
    assert [r.outcome for r in core.on_reply("d1", IP, b"ok", 2.0) if isinstance(r, Report)] == ["ok"]


def test_unknown_drone_and_link_state_rejections() -> None:
    core = ready_core(link_timeout_s=3.0)
    assert core.submit(cmd(1, Takeoff(), drone_id="d9"), 0.0) == []  # another gateway's to answer
    core.tick(10.0)  # nothing heard for 10 s: link lost
    assert not core.links["d1"].link_up
    assert core.submit(cmd(2, Takeoff()), 10.1) == [Report("d1", 2, "rejected", "link lost")]


def test_watchdog_stops_an_idle_flying_drone_once() -> None:
    core = ready_core(watchdog_s=2.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    assert "stop" not in sends(core.tick(4.9))
    assert "stop" in sends(core.tick(5.0))
    core.on_reply("d1", IP, b"ok", 5.01)
    assert "stop" not in sends(core.tick(8.0))
    assert core.counters["watchdog_stops"] == 1


def test_watchdog_hovers_then_lands_a_silent_drone_though_guidance_holds_its_token() -> None:
    """A hung guidance keeps its liveliness token and commands nothing: the token keeps no drone up."""
    core = ready_core(watchdog_s=2.0, command_timeout_s=12.0)
    core.guidance_liveliness("marvin/x/alive/apf/0", True, 0.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    assert "stop" in sends(core.tick(5.0))
    core.on_reply("d1", IP, b"ok", 5.01)
    assert "land" not in sends(stream(core, 5.1, 14.9, h=80))
    assert sends(core.tick(15.0)) == ["land"]
    assert core.counters["watchdog_stops"] == 1 and core.counters["watchdog_landings"] == 1
    assert core.links["d1"].forced_reason.startswith("no command from guidance for 12.0 s")
    assert core.take_notices() == [
        "d1 hovering: no command from guidance for 2.0 s",
        "d1 landing: no command from guidance for 12.0 s",
    ]
    assert core.take_notices() == []


def test_a_command_within_command_timeout_s_keeps_the_drone_up() -> None:
    core = ready_core(watchdog_s=2.0, command_timeout_s=12.0)
    core.guidance_liveliness("marvin/x/alive/apf/0", True, 0.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    stream(core, 3.0, 13.0, h=80)
    core.submit(cmd(2, Stop()), 13.0)  # the APF's keep-alive `stop` to a held chaser
    core.on_reply("d1", IP, b"ok", 13.05)
    stream(core, 13.1, 24.9, h=80)
    assert core.counters["watchdog_landings"] == 0
    core.tick(25.1)
    assert core.counters["watchdog_landings"] == 1 and core.links["d1"].forced_reason


def test_the_watchdog_lands_no_drone_busy_with_a_command() -> None:
    """The silence counts from the end of guidance's last command: a long `go` is not silence."""
    core = ready_core(watchdog_s=0.0, command_timeout_s=12.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.guidance_liveliness("marvin/x/alive/apf/0", True, 3.0)
    core.submit(cmd(2, Go(x_cm=500, y_cm=0, z_cm=0, speed_cmps=10)), 4.0)  # 50 s of flight
    assert "land" not in sends(stream(core, 4.0, 30.0, h=80, vgx=1))
    core.on_reply("d1", IP, b"ok", 30.0)
    stream(core, 30.1, 41.9, h=80)
    assert core.counters["watchdog_landings"] == 0
    core.tick(42.05)
    assert core.counters["watchdog_landings"] == 1


def test_command_timeout_s_zero_keeps_a_silent_guided_drone_hovering() -> None:
    core = ready_core(watchdog_s=2.0, command_timeout_s=0.0)
    core.guidance_liveliness("marvin/x/alive/apf/0", True, 0.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    assert "land" not in sends(stream(core, 3.0, 60.0, h=80))
    assert core.counters["watchdog_landings"] == 0


def test_a_flying_drone_without_guidance_is_landed_after_orphan_land_s() -> None:
    core = ready_core(orphan_land_s=10.0)
    core.submit(cmd(1, Takeoff()), 1.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    assert "land" not in sends(core.tick(10.9))  # 9.9 s since the last command
    core.guidance_liveliness("apf/0", True, 11.0)
    assert "land" not in sends(core.tick(30.0))  # guidance alive but silent: it may hover
    core.guidance_tokens.clear()  # gone without a word (a restarted gateway never saw it)
    core.guidance_seen = False
    sent = sends(core.tick(30.1))
    assert core.counters["guidance_lost_landings"] == 1 and core.links["d1"].forced_reason
    # What was in flight (a keep-alive, re-sent at 30.0) ends; its owed second answer is waited for.
    sent += sends(core.on_reply("d1", IP, b"80", 30.15))
    sent += sends(core.tick(30.7))
    assert sent.count("land") == 1
    assert "land" not in sends(core.tick(30.8)) and core.counters["guidance_lost_landings"] == 1


def test_guidance_gone_hovers_its_drones_and_lands_them_only_after_the_grace() -> None:
    core = ready_core(guidance_grace_s=10.0, orphan_land_s=10.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.guidance_liveliness("apf/0", True, 3.0)
    core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 4.0)
    queued = core.submit(cmd(3, Go(x_cm=0, y_cm=50, z_cm=0, speed_cmps=50)), 4.1)  # waits behind the go
    assert queued == []
    effects = core.guidance_liveliness("apf/0", False, 5.0)
    assert sends(effects) == ["stop"], "the gone guidance's move is stopped, not landed"
    assert Report("d1", 3, "dropped", "guidance gone") in effects
    assert core.counters["guidance_lost_holds"] == 1 and core.counters["guidance_lost_landings"] == 0
    core.on_reply("d1", IP, b"ok", 5.05)  # the stop's
    # No command since 4.1 s: the orphan rule would land at once; guidance was seen, so the grace decides.
    assert "land" not in sends(stream(core, 5.1, 14.9, h=80))
    assert "go 0 50 0 50" not in sends(stream(core, 14.9, 15.0, h=80))
    assert "land" in sends(stream(core, 15.0, 15.2, h=80))
    assert core.counters["guidance_lost_landings"] == 1


def test_guidance_back_within_the_grace_keeps_the_drones_flying() -> None:
    core = ready_core(guidance_grace_s=10.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.guidance_liveliness("apf/0", True, 3.0)
    sends(core.guidance_liveliness("apf/0", False, 5.0))
    core.on_reply("d1", IP, b"ok", 5.05)
    core.guidance_liveliness("apf/0", True, 12.0)  # the restarted APF's token
    assert "land" not in sends(stream(core, 12.0, 40.0, h=80))
    assert not core.links["d1"].forced_reason and core.counters["guidance_lost_landings"] == 0
    assert sends(core.submit(cmd(5, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 40.0)) == ["go 50 0 0 50"]


def test_a_restarted_gateway_says_nothing_of_a_drone_before_hearing_from_it() -> None:
    core = GatewayCore({"d1": IP}, LinkSettings(link_timeout_s=3.0))
    assert sends(core.tick(100.0)) == ["command"]  # SDK mode again: never a takeoff
    assert not core.status_known("d1", 100.5)
    core.on_state(IP, format_state(TelloState(bat=80, h=80)), 100.6)
    assert core.status_known("d1", 100.6) and core.status_fields("d1")["flying"] is True
    silent = GatewayCore({"d1": IP}, LinkSettings(link_timeout_s=3.0))
    silent.tick(100.0)
    assert not silent.status_known("d1", 102.9) and silent.status_known("d1", 103.0)


def test_a_gateway_restarted_under_flying_drones_counts_guidance_silence_from_its_own_start() -> None:
    """The default watchdog: a gateway restarted mid-mission (its container killed and started again) hovers a
    flying drone it has no command for yet, and lands it only after command_timeout_s of its own uptime, not
    at once for a silence that began before it was started."""
    core = GatewayCore({"d1": IP}, LinkSettings(link_timeout_s=3.0))
    assert sends(core.tick(100.0)) == ["command"]
    core.on_reply("d1", IP, b"ok", 100.05)
    core.guidance_liveliness("apf/0", True, 100.05)  # the running APF's token, seen at once
    assert sends(stream(core, 100.1, 102.5, h=80)) == ["stop"]  # hovering after watchdog_s
    core.on_reply("d1", IP, b"ok", 102.5)
    assert "land" not in sends(stream(core, 102.6, 111.9, h=80))
    assert core.counters["watchdog_stops"] == 1 and core.counters["watchdog_landings"] == 0
    assert "land" in sends(stream(core, 111.9, 112.2, h=80))
    assert core.links["d1"].forced_reason.startswith("no command from guidance for 12.0 s")


def test_estop_bypasses_everything_and_drops_the_queue() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 0.1)
    effects = core.estop(True, "test", 0.2)
    assert [(e.drone_id, e.text) for e in effects if isinstance(e, Send)] == [("d1", "emergency"), ("d2", "emergency")]
    assert {(r.command_id, r.outcome) for r in effects if isinstance(r, Report)} == {(1, "dropped"), (2, "dropped")}


def test_the_second_ok_of_a_resent_handshake_is_not_taken_for_the_takeoff() -> None:
    core = GatewayCore({"d1": IP}, LinkSettings(link_timeout_s=1000.0), SafetySettings(watchdog_s=0.0))
    assert sends(core.submit(cmd(1, Takeoff()), 0.0)) == ["command"]
    assert sends(core.tick(1.0)) == ["command"]  # no reply within 1 s: re-sent
    assert sends(core.on_reply("d1", IP, b"ok", 1.05)) == []  # one more `ok` is owed: wait for it
    assert sends(core.on_reply("d1", IP, b"ok", 1.06)) == ["takeoff"]
    assert not core.links["d1"].flying
    replies = core.on_reply("d1", IP, b"ok", 5.0)
    assert [(r.command_id, r.outcome) for r in replies if isinstance(r, Report)] == [(1, "ok")]


def test_an_owed_reply_that_never_comes_holds_the_next_command_only_stray_wait_s() -> None:
    core = GatewayCore({"d1": IP}, LinkSettings(link_timeout_s=1000.0), SafetySettings(watchdog_s=0.0))
    core.submit(cmd(1, Takeoff()), 0.0)
    core.tick(0.0)
    core.tick(1.0)
    assert sends(core.on_reply("d1", IP, b"ok", 1.05)) == []
    assert sends(core.tick(1.5)) == []
    assert sends(core.tick(1.56)) == ["takeoff"]


def test_a_keep_alive_value_is_never_taken_for_a_go() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    assert sends(core.tick(8.0)) == ["battery?"]
    assert sends(core.tick(9.0)) == ["battery?"]  # re-sent: two answers may come
    core.submit(cmd(2, Go(x_cm=100, y_cm=0, z_cm=0, speed_cmps=50)), 9.02)
    core.on_reply("d1", IP, b"85", 9.05)
    sent = core.on_reply("d1", IP, b"85", 9.06)
    assert sends(sent) == ["go 100 0 0 50"] and not [r for r in sent if isinstance(r, Report)]
    assert core.on_reply("d1", IP, b"85", 9.1) == []  # a value, however late, is no go's `ok`
    assert core.links["d1"].in_flight is not None and core.links["d1"].in_flight.verb == "go"
    replies = core.on_reply("d1", IP, b"ok", 11.0)
    assert [(r.command_id, r.outcome) for r in replies if isinstance(r, Report)] == [(2, "ok")]


def test_the_move_a_stop_interrupts_may_still_answer_without_answering_the_next_command() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.submit(cmd(2, Go(x_cm=100, y_cm=0, z_cm=0, speed_cmps=20)), 3.1)
    core.submit(cmd(3, Stop()), 4.0)
    core.submit(cmd(4, Go(x_cm=0, y_cm=50, z_cm=0, speed_cmps=50)), 4.01)
    assert sends(core.on_reply("d1", IP, b"ok", 4.05)) == []  # the stop's, or the interrupted go's
    assert sends(core.on_reply("d1", IP, b"ok", 4.06)) == ["go 0 50 0 50"]
    assert [r.command_id for r in core.on_reply("d1", IP, b"ok", 6.0) if isinstance(r, Report)] == [4]


def _battery_landing(core: GatewayCore, now_s: float) -> None:
    core.on_state(IP, format_state(TelloState(bat=10, h=80)), now_s)
    assert "land" in sends(core.tick(now_s)) and core.links["d1"].forced_reason


def test_a_forced_landing_a_stop_interrupts_is_sent_again() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    _battery_landing(core, 3.5)
    assert sends(core.submit(cmd(2, Stop()), 4.0)) == ["stop"]
    core.on_reply("d1", IP, b"ok", 4.05)
    assert sends(core.tick(4.6)) == ["land"]
    assert core.submit(cmd(3, Land()), 4.7)[0].outcome == "rejected"  # type: ignore[union-attr]


def test_a_forced_landing_whose_land_times_out_is_sent_again_until_the_drone_is_down() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    _battery_landing(core, 3.5)
    settings = LinkSettings()
    sent, now = [], 3.5
    while now < 3.5 + 2 * (settings.max_retries + 1) * settings.land_timeout_s:
        now += 0.25
        core.on_state(IP, format_state(TelloState(bat=10, h=80)), now)
        sent += sends(core.tick(now))
    assert sent.count("land") >= 5 and set(sent) == {"land"}
    core.on_state(IP, format_state(TelloState(bat=10, h=0)), now + 0.1)
    core.on_reply("d1", IP, b"ok", now + 0.2)
    core.tick(now + 1.0)
    assert not core.links["d1"].forced_reason and not core.links["d1"].flying


def test_an_emergency_ends_a_forced_landing() -> None:
    core = ready_core(guidance_grace_s=0.0)
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.guidance_liveliness("apf/0", True, 3.0)
    assert "land" in sends(core.guidance_liveliness("apf/0", False, 4.0))
    core.estop(True, "operator", 4.1)
    core.estop(False, "", 6.0)
    core.guidance_liveliness("apf/0", True, 7.0)
    assert not core.links["d1"].forced_reason
    assert not [r for r in core.submit(cmd(2, Takeoff()), 7.5) if isinstance(r, Report)]  # queued, not refused


def test_two_drones_on_one_ip_are_a_config_error_naming_both() -> None:
    config = GatewayConfig(drones={"d1": "10.0.0.2:9001", "d2": "10.0.0.2:9002"})
    with pytest.raises(ConfigError, match=r"'d1' and 'd2' on 10\.0\.0\.2"):
        config.drone_addresses()
    assert set(GatewayConfig(drones={"d1": "10.0.0.2", "d2": "10.0.0.3"}).drone_addresses()) == {"d1", "d2"}


@pytest.mark.parametrize("drone_id", ["*", "d1\n", "d/1"])
def test_a_drone_id_that_is_no_single_key_chunk_is_a_config_error(drone_id: str) -> None:
    # `*` would make the gateway publish one drone's status as every drone's.
    with pytest.raises(ConfigError, match="drone id"):
        GatewayConfig(drones={drone_id: "10.0.0.2"}).drone_addresses()


def test_a_drone_that_touches_down_while_its_land_is_unanswered_is_down_and_its_landing_over() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    _battery_landing(core, 3.5)  # `land` in flight; its `ok` will be lost
    sent, now = [], 3.5
    while now < 120.0:
        now += 0.1
        core.on_state(IP, format_state(TelloState(bat=10, h=0 if now > 6.0 else 80)), now)
        sent += sends(core.tick(now))
        if now > 18.4 and "land" in sent and not core.links["d1"].forced_reason:
            break
    link = core.links["d1"]
    assert not link.flying and not link.forced_reason
    assert sent.count("land") <= LinkSettings().max_retries and core.counters["battery_landings"] == 1


def test_a_forced_landing_while_a_timed_out_go_is_quarantined_stops_the_move_first() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 3.1)
    core.on_state(IP, format_state(TelloState(bat=80, h=80, vgx=2)), 9.0)
    core.tick(9.2)  # the go timed out: quarantine, and the drone still drifts
    assert core.links["d1"].quarantine_since_s is not None
    core.on_state(IP, format_state(TelloState(bat=10, h=80, vgx=2)), 9.5)
    assert sends(core.tick(9.5)) == ["stop"]


def test_guidance_lost_while_e_stopped_lands_nothing() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    core.guidance_liveliness("apf/0", True, 3.0)
    core.estop(True, "operator", 4.0)  # its `emergency` gets no reply while the drone falls
    core.on_state(IP, format_state(TelloState(bat=80, h=60)), 4.1)  # still in the air: `flying` again
    assert core.guidance_liveliness("apf/0", False, 4.15) == []
    assert not core.links["d1"].forced_reason
    core.on_state(IP, format_state(TelloState(bat=80, h=0)), 4.3)  # down, with the emergency in flight
    assert not core.links["d1"].flying


def test_a_move_reports_how_old_its_inputs_were_when_its_datagram_left() -> None:
    core = ready_core()
    core.submit(cmd(1, Takeoff()), 0.0)
    core.on_reply("d1", IP, b"ok", 3.0)
    first = Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)
    aged = DroneCommand(
        header=HEADER, drone_id="d1", command_id=3, action=first, observation_age_s=0.3, mocap_age_s=0.05
    )
    assert sends(core.submit(cmd(2, first), 4.0)) == ["go 50 0 0 50"]
    assert sends(core.submit(aged, 4.1)) == []  # waits for the move in flight
    effects = core.on_reply("d1", IP, b"ok", 5.1)
    assert sends(effects) == ["go 50 0 0 50"]  # 1.0 s after it arrived
    # A command that carried no ages (or came from a minor-0 APF) reports none, not a made-up zero.
    (unaged,) = [r for r in effects if isinstance(r, Report)]
    assert unaged.command_id == 2 and unaged.observation_age_s is None and unaged.mocap_age_s is None
    (reply,) = [r for r in core.on_reply("d1", IP, b"ok", 6.2) if isinstance(r, Report)]
    assert reply.command_id == 3
    assert reply.observation_age_s == pytest.approx(1.3) and reply.mocap_age_s == pytest.approx(1.05)


def test_a_takeoff_whose_ok_is_lost_ends_when_the_state_shows_it_up_and_at_rest() -> None:
    """Waited out to the 20 s takeoff timeout, a Tello that hears nothing for 15 s lands itself first:
    with 2 % of datagrams lost, one takeoff in fifty would leave its chaser on the floor."""
    core = ready_core()
    stream(core, 0.0, 0.5, h=0)
    assert sends(core.submit(cmd(1, Takeoff()), 0.5)) == ["takeoff"]
    effects = stream(core, 0.5, 1.5, h=0)
    for k, h in enumerate((10, 25, 40, 55, 70, 80)):  # the climb; its `ok` is lost
        effects += stream(core, 1.5 + 0.1 * k, 1.6 + 0.1 * k, h=h, vgz=-3)
    effects += stream(core, 2.1, 2.5, h=80)
    assert not [e for e in effects if isinstance(e, Report)]  # up, but not yet still for 0.5 s
    (report,) = [e for e in stream(core, 2.5, 2.7, h=80) if isinstance(e, Report)]
    assert report.command_id == 1 and report.outcome == "ok" and "state" in report.detail
    # The next move waits while the takeoff's `ok` may still come; a late one is no answer to the move.
    assert sends(core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 2.7)) == []
    effects = core.on_reply("d1", IP, b"ok", 2.8)
    assert not [e for e in effects if isinstance(e, Report)] and sends(effects) == ["go 50 0 0 50"]
    (go_reply,) = [e for e in core.on_reply("d1", IP, b"ok", 4.5) if isinstance(e, Report)]
    assert go_reply.command_id == 2


def test_a_takeoff_lost_in_a_burst_is_sent_again_once_the_drone_is_seen_resting_on_the_floor() -> None:
    # The takeoff and the state packets after it are lost in one burst of the Wi-Fi: a gap hides a `go`,
    # not a takeoff, and a drone still on the floor 3 s after it never heard one.
    core = ready_core()
    stream(core, 0.0, 0.5, h=0)
    assert sends(core.submit(cmd(1, Takeoff()), 0.5)) == ["takeoff"]
    assert sends(stream(core, 1.2, 3.0, h=0)) == []  # 0.7 s of packets lost, then on the floor: too soon
    assert sends(stream(core, 3.0, 3.7, h=0)) == ["takeoff"]
    # Once sent again it is watched as before: a drone that then climbs is not sent it a third time.
    assert sends(stream(core, 3.7, 8.0, h=40, vgz=-3)) == []


def test_a_takeoff_is_not_sent_again_across_a_gap_while_the_drone_is_off_the_floor() -> None:
    core = ready_core()
    stream(core, 0.0, 0.5, h=0)
    core.submit(cmd(1, Takeoff()), 0.5)
    # Lost packets, then the drone seen 40 cm up and still (spun up and climbed, its `ok` lost): never again.
    assert "takeoff" not in sends(stream(core, 1.5, 6.0, h=40))


def test_a_takeoff_is_not_taken_as_done_mid_climb_across_a_gap_in_the_state() -> None:
    core = ready_core()
    stream(core, 0.0, 0.5, h=0)
    core.submit(cmd(1, Takeoff()), 0.5)
    stream(core, 0.5, 1.5, h=0)
    stream(core, 1.5, 1.8, h=40, vgz=-3)
    # Packets lost for a second mid-climb, then one at 65 cm: up, but it may still be climbing.
    core.on_state(IP, format_state(TelloState(bat=80, h=65)), 2.8)
    assert not [e for e in core.tick(3.35) if isinstance(e, Report)]


def test_a_takeoff_is_not_taken_as_done_by_a_drone_that_was_already_up() -> None:
    core = ready_core()
    stream(core, 0.0, 1.0, h=80)  # hovering, at rest, before the takeoff
    core.submit(cmd(1, Takeoff()), 1.0)
    effects = stream(core, 1.0, 1.3, h=80, vgx=1) + stream(core, 1.3, 3.0, h=80)  # it drifts, then rests
    assert not [e for e in effects if isinstance(e, Report)]  # it never left the floor: no takeoff to see


def _hovering(core: GatewayCore) -> None:
    stream(core, 0.0, 0.5, h=0)
    core.submit(cmd(1, Takeoff()), 0.5)
    stream(core, 0.5, 1.5, h=40, vgz=-3)
    core.on_reply("d1", IP, b"ok", 1.5)
    stream(core, 1.5, 4.0, h=80)


def test_a_go_whose_ok_is_lost_is_not_taken_as_done_from_the_state_but_times_out() -> None:
    """The state cannot tell a go's motion from the ringing of the move before: a lost go taken as done
    would leave guidance believing a move never flown (a false IMU drift in the lab world)."""
    core = ready_core()
    _hovering(core)
    assert sends(core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 4.0)) == ["go 50 0 0 50"]
    effects = stream(core, 4.0, 4.3, h=80, vgx=2) + stream(core, 4.3, 12.0, h=80)  # moving, or still ringing
    reports = [e for e in effects if isinstance(e, Report)]
    assert [(r.command_id, r.outcome) for r in reports] == [(2, "timeout")]
    assert "go 50 0 0 50" not in sends(effects)  # it moved: never sent again


def test_a_go_the_drone_never_heard_is_sent_again_and_one_it_is_flying_is_not() -> None:
    core = ready_core()
    _hovering(core)
    assert sends(core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 4.0)) == ["go 50 0 0 50"]
    assert sends(stream(core, 4.0, 5.5, h=80)) == []  # 1.4 s without a sign of it: not yet
    assert sends(stream(core, 5.5, 5.6, h=80)) == ["go 50 0 0 50"]  # lost: the drone, watched, never started
    assert sends(stream(core, 5.6, 7.6, h=80, vgx=5)) == []  # now it flies: never sent a third time
    (reply,) = [e for e in core.on_reply("d1", IP, b"ok", 7.6) if isinstance(e, Report)]
    assert reply.command_id == 2 and reply.outcome == "ok" and reply.sent_attempts == 2


def test_a_go_is_not_sent_again_across_a_gap_in_the_state_nor_when_slow() -> None:
    """Packets lost are no proof the drone stood still: it may have flown the go in the gap."""
    core = ready_core()
    _hovering(core)
    assert sends(core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=100)), 4.0)) == ["go 50 0 0 100"]
    core.on_state(IP, format_state(TelloState(bat=80, h=80)), 5.45)  # nothing heard for 1.45 s
    assert sends(stream(core, 5.5, 8.0, h=80)) == []
    slow = ready_core()
    _hovering(slow)
    slow.submit(cmd(2, Go(x_cm=20, y_cm=0, z_cm=0, speed_cmps=20)), 4.0)  # 2 dm/s: may read 0 in the state
    assert sends(stream(slow, 4.0, 7.0, h=80)) == []


def test_a_go_lost_every_time_is_sent_at_most_max_retries_more_then_times_out() -> None:
    core = ready_core()
    _hovering(core)
    assert sends(core.submit(cmd(2, Go(x_cm=50, y_cm=0, z_cm=0, speed_cmps=50)), 4.0)) == ["go 50 0 0 50"]
    effects = stream(core, 4.0, 20.0, h=80)
    assert sends(effects).count("go 50 0 0 50") == LinkSettings().max_retries
    assert [e.outcome for e in effects if isinstance(e, Report)] == ["timeout"]
