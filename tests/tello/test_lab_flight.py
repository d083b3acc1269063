"""The lab world's flight model: each effect where the ideal drone's answer would be wrong (simulated time, seeded)."""

from __future__ import annotations

import itertools
import math
import socket
import threading
from dataclasses import replace

import numpy as np
import pytest

from services.common.clock import ManualClock
from sim.drone import Downwash, DroneParams, LinkParams, TelloDrone, lab_drone_params, lab_link_params
from sim.tello.sdk import drone_state
from sim.tello.simulator import TelloSimulator, loss_rate
from sim.world import World
from tests.waiting import wait_until

DT = 0.01
FLOOR = -1.0


def make(params: DroneParams, seed: int = 1, where: tuple[float, float] = (0.0, 0.0)) -> TelloDrone:
    return TelloDrone("d1", (where[0], where[1], FLOOR), np.random.default_rng(seed), floor_z_m=FLOOR, params=params)


def take_off(drone: TelloDrone) -> None:
    drone.takeoff()
    while drone.busy:
        drone.step(DT)
    assert drone.take_replies() == ["ok"]


def ringing_params() -> DroneParams:
    return DroneParams(
        overshoot_fraction=0.2,
        overshoot_max_m=0.15,
        settle_natural_hz=0.8,
        settle_damping=0.2,
        cross_axis_fraction=0.4,
        arrive_tolerance_m=0.03,
    )


def test_lab_drones_differ_from_each_other_and_repeat_per_seed() -> None:
    rng = np.random.default_rng(7)
    a, b = lab_drone_params(rng), lab_drone_params(rng)
    assert a.overshoot_fraction != b.overshoot_fraction and a.settle_natural_hz != b.settle_natural_hz
    assert a.initial_yaw_deg != b.initial_yaw_deg and a.yaw_drift_dps != b.yaw_drift_dps
    again = lab_drone_params(np.random.default_rng(7), takeoff_height_m=1.2)
    assert again == replace(a, takeoff_height_m=1.2)
    assert a.link == lab_link_params() and a.link.loss_rate > 0


def test_overshoot_rings_about_the_goal_and_the_ok_comes_before_it_has_died_out() -> None:
    drone = make(ringing_params(), seed=4)
    take_off(drone)
    start = drone.position_m
    drone.go(100, 0, 0, 50)
    along, across, ok_at = [], [], None
    for k in range(1000):
        drone.step(DT)
        if drone.take_replies():
            ok_at = k
        along.append(drone.position_m[0] - start[0] - 1.0)
        across.append(drone.position_m[1] - start[1])
    error = np.array(along)
    assert error.max() > 0.12  # the ideal drone overshoots at most 5 cm
    passed = int(np.argmax(error > 0))
    signs = np.sign(error[passed:][np.abs(error[passed:]) > 1e-3])
    crossings = int(np.count_nonzero(np.diff(signs)))
    assert crossings >= 3, f"crossed the goal {crossings} times"
    peaks = [
        abs(error[i])
        for i in range(passed + 1, len(error) - 1)
        if abs(error[i]) >= abs(error[i - 1]) and abs(error[i]) >= abs(error[i + 1]) and abs(error[i]) > 1e-3
    ]
    assert all(later < earlier for earlier, later in itertools.pairwise(peaks)), peaks  # damped
    assert abs(error[-1]) < 1e-3 and abs(across[-1]) < 1e-3  # and settled onto the goal in the end
    assert max(abs(a) for a in across) > 0.01  # a cross-axis wobble
    assert ok_at is not None
    assert 0.01 < np.abs(error[ok_at:]).max() <= 0.03 * 1.05  # still swinging, within the tolerance, after `ok`


def test_the_next_go_starts_from_where_the_swing_has_the_drone() -> None:
    drone = make(ringing_params(), seed=4)
    take_off(drone)
    start = drone.position_m
    drone.go(100, 0, 0, 50)
    while not drone.take_replies():
        drone.step(DT)
    goal = start + np.array([1.0, 0.0, 0.0])
    for _ in range(100):  # the next guidance cycle, within a second, finds it mid-swing
        if abs(drone.position_m[0] - goal[0]) >= 0.015:
            break
        drone.step(DT)
    assert abs(drone.position_m[0] - goal[0]) >= 0.015 and drone.mode == "hovering"
    swing = drone.position_m - goal
    drone.go(0, 0, 30, 50)
    for _ in range(1500):
        drone.step(DT)
    # The vertical move rings about its own goal, which carries the along-x swing left at the `ok`.
    np.testing.assert_allclose(drone.position_m - start, np.array([1.0, 0.0, 0.3]) + swing * [1, 1, 0], atol=2e-3)


def test_a_yawed_drone_flies_go_along_its_own_nose_and_the_mocap_sees_its_heading() -> None:
    drone = make(DroneParams(initial_yaw_deg=30.0))
    take_off(drone)
    start = drone.position_m
    drone.go(100, 0, 0, 100)
    for _ in range(50):
        drone.step(DT)
    assert drone_state(drone).vgx > 0 and drone_state(drone).vgy == 0  # it reports its speed along its own nose
    while drone.busy:
        drone.step(DT)
    np.testing.assert_allclose(drone.position_m - start, [math.cos(math.radians(30)), 0.5, 0.0], atol=1e-9)
    half = math.radians(15.0)
    np.testing.assert_allclose(drone.orientation_xyzw, (0.0, 0.0, math.sin(half), math.cos(half)), atol=1e-12)
    assert drone_state(drone).yaw == 0  # the drone itself believes it still faces where it took off


def test_yaw_drifts_only_while_flying() -> None:
    drone = make(DroneParams(initial_yaw_deg=-2.0, yaw_drift_dps=0.1))
    for _ in range(1000):  # 10 s on the floor
        drone.step(DT)
    assert math.degrees(drone.yaw_rad) == pytest.approx(-2.0)
    take_off(drone)
    flown = drone.flight_time_s
    for _ in range(1000):
        drone.step(DT)
        drone.heard_command()
    assert math.degrees(drone.yaw_rad) == pytest.approx(-2.0 + 0.1 * (flown + 10.0), abs=1e-6)
    start, heading = drone.position_m, drone.yaw_rad
    drone.go(0, 50, 0, 100)  # body left, turned by the drifted heading the drone has when told
    while drone.busy:
        drone.step(DT)
    moved = drone.position_m - start
    assert math.atan2(moved[1], moved[0]) == pytest.approx(heading + math.pi / 2, abs=1e-9)


STACK_X_M = 1.5
"""Where the stack of drones flies: clear of the mock-up and its post at the origin."""


def hover_world(downwash: bool, with_top: bool, top_xy: tuple[float, float] = (0.05, 0.0)) -> World:
    """The low drone takes off; the top one already hovers 1.3 m up (two 18 cm frames 5 cm apart cannot both
    stand on the floor: their guards would touch as they lift off)."""
    world = World(downwash=Downwash(np.random.default_rng(3)) if downwash else None)
    low = TelloDrone(
        "low",
        (STACK_X_M, 0.0, FLOOR),
        np.random.default_rng(1),
        floor_z_m=FLOOR,
        params=DroneParams(takeoff_height_m=0.8),
    )
    world.drones["low"] = low
    if with_top:
        top = TelloDrone(
            "top", (STACK_X_M + top_xy[0], top_xy[1], FLOOR + 1.3), np.random.default_rng(2), floor_z_m=FLOOR
        )
        top.mode = "hovering"
        world.drones["top"] = top
    low.takeoff()
    return world


def fly(world: World, seconds: float) -> list[np.ndarray]:
    track = []
    for _ in range(round(seconds / DT)):
        world.step(DT)
        for drone in world.drones.values():
            drone.heard_command()  # type: ignore[attr-defined]
        track.append(world.drones["low"].position_m.copy())
    return track


def test_a_drone_under_another_is_pushed_down_and_jostled() -> None:
    alone = np.array(fly(hover_world(downwash=True, with_top=False), 10.0))
    under = np.array(fly(hover_world(downwash=True, with_top=True), 10.0))
    settled = slice(-300, None)  # the last 3 s, both up and hovering
    sink = alone[settled, 2].mean() - under[settled, 2].mean()
    assert sink > 0.02, f"sank {sink * 100:.1f} cm"
    sideways = np.linalg.norm(under[settled, :2] - alone[settled, :2], axis=1)
    assert sideways.max() > 0.005 and np.std(under[settled, 0]) > 0.001
    # Without the interaction, or with the other drone far to the side, it flies exactly as if alone.
    np.testing.assert_array_equal(np.array(fly(hover_world(downwash=False, with_top=True), 10.0)), alone)
    np.testing.assert_array_equal(np.array(fly(hover_world(True, True, top_xy=(1.0, 0.0)), 10.0)), alone)
    # And the same rng gives the same jostle.
    np.testing.assert_array_equal(np.array(fly(hover_world(downwash=True, with_top=True), 10.0)), under)


def test_the_push_grows_as_the_drone_above_comes_closer() -> None:
    wake = Downwash(np.random.default_rng(0))
    below = np.zeros(3)
    pushes = [wake.accel_below(np.array([0.0, 0.0, dz]), below) for dz in (1.5, 1.0, 0.6, 0.3)]
    assert all(a < b for a, b in itertools.pairwise(pushes)) and pushes[0] > 0
    assert wake.accel_below(np.array([0.1, 0.0, 0.3]), below) < pushes[-1]
    assert wake.accel_below(np.array([0.0, 0.0, -0.3]), below) == 0.0  # nothing from a drone below


def test_link_delays_are_tens_to_a_couple_of_hundred_ms() -> None:
    link, rng = lab_link_params(), np.random.default_rng(0)
    delays = np.array([link.reply_delay_s(rng) for _ in range(5000)])
    assert delays.min() >= 0.02 and delays.max() <= 0.25
    assert 0.04 < np.median(delays) < 0.07 and np.percentile(delays, 99) > 0.15
    assert LinkParams().reply_delay_s(rng) == 0.0


def test_the_link_loss_adds_to_the_fault_loss() -> None:
    drone = make(DroneParams(link=LinkParams(loss_rate=0.02)))
    assert loss_rate(drone) == pytest.approx(0.02)
    drone.faults.packet_loss_rate = 0.5
    assert loss_rate(drone) == pytest.approx(1 - 0.5 * 0.98)
    assert loss_rate(make(DroneParams())) == 0.0


def test_replies_over_udp_are_late_and_some_are_lost_both_ways() -> None:
    world, lock, clock = World(), threading.RLock(), ManualClock()
    world.drones["d1"] = make(DroneParams(), seed=5)
    # A state datagram every tick shows each tick of the front-end has run.
    sim = TelloSimulator(world, lock, clock, {"d1": ("127.0.0.1", 0)}, state_port=9, state_rate_hz=1000.0)
    client = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    client.bind(("127.0.0.1", 0))
    client.settimeout(0.0)
    received: list[bytes] = []

    def drain() -> int:
        while True:
            try:
                received.append(client.recv(2048))
            except BlockingIOError:
                return len(received)

    def tick(seconds: float) -> None:
        before = sim.counters["state_tx"] + sim.counters["state_dropped"]
        clock.advance(seconds)  # one tick per advance: each is longer than the 10 ms tick
        assert wait_until(lambda: sim.counters["state_tx"] + sim.counters["state_dropped"] > before)

    rounds, per_round = 10, 100
    held_at_120_ms = 0
    with sim:
        address = sim.bound_address("d1")
        client.sendto(b"command", address)
        assert wait_until(lambda: drain() == 1)
        with lock:
            world.drones["d1"].params.link = lab_link_params()
        for batch in range(rounds):  # in rounds: one burst of 1000 would overflow the sockets' buffers
            for _ in range(per_round):
                client.sendto(b"battery?", address)
            assert wait_until(lambda: sim.counters["rx"] == 1 + (batch + 1) * per_round)  # noqa: B023
            answered = sim.counters["rx"] - 1 - sim.counters["rx_dropped"]
            sent_before = sim.counters["tx"] + sim.counters["tx_dropped"]
            tick(0.019)  # the link's shortest delay is 20 ms: nothing leaves yet
            assert sim.counters["tx"] + sim.counters["tx_dropped"] == sent_before
            tick(0.1)
            held_at_120_ms += answered + 1 - sim.counters["tx"] - sim.counters["tx_dropped"]
            tick(0.15)  # past the longest delay, 250 ms: every reply has left
            assert sim.counters["tx"] + sim.counters["tx_dropped"] == answered + 1
            assert wait_until(lambda: drain() == sim.counters["tx"])
    client.close()
    n = rounds * per_round
    # 2 % each way of 1000: the binomial's 99.9 % range is about 7 to 35.
    assert 7 <= sim.counters["rx_dropped"] <= 35 and 7 <= sim.counters["tx_dropped"] <= 35
    assert len(received) - 1 == n - sim.counters["rx_dropped"] - sim.counters["tx_dropped"]
    # One reply in 12 is itself later than 120 ms, and the ones queued behind it wait for it (no overtaking):
    # a fixed delay of 20 ms would have let every reply out by then.
    assert held_at_120_ms >= 80, held_at_120_ms


def test_a_drained_battery_flies_slower_and_sinks_in_hover() -> None:
    params = DroneParams(speed_sag_at_empty=0.3, hover_sag_at_empty_m=0.12)

    def fly_move(battery_pct: float) -> tuple[float, float, float]:
        drone = make(params)
        drone.battery_pct = battery_pct
        take_off(drone)
        for _ in range(300):
            drone.step(DT)
        hover = drone.height_m
        drone.go(200, 0, 0, 100)
        peak, t = 0.0, 0.0
        while drone.busy:
            drone.step(DT)
            t += DT
            peak = max(peak, float(np.linalg.norm(drone.velocity_mps[:2])))
        return peak, t, hover

    full_speed, full_time, full_hover = fly_move(100.0)
    low_speed, low_time, low_hover = fly_move(20.0)
    assert full_speed > 0.995  # 6 s of flight have used about 1.5 % of the pack
    assert low_speed == pytest.approx(1.0 - 0.3 * 0.8**2, abs=0.01) and low_time > full_time + 0.3
    assert full_hover - low_hover == pytest.approx(0.12 * 0.8**2, abs=0.01)


def test_the_drain_is_faster_under_load_and_modest_over_a_five_minute_test() -> None:
    def after(seconds: float, moving: bool) -> tuple[float, float]:
        drone = make(lab_drone_params(np.random.default_rng(11)))
        take_off(drone)
        start = drone.battery_pct_exact
        for k in range(round(seconds / 0.25)):
            if moving and not drone.busy:
                drone.go(20 if k % 2 else -20, 0, 0, 100)
            drone.heard_command()
            for _ in range(25):
                drone.step(DT)
        return start - drone.battery_pct_exact, 1.0 - drone.params.speed_sag_at_empty * drone.depletion**2

    hover_used, _ = after(300.0, moving=False)
    moving_used, speed_share = after(300.0, moving=True)
    assert moving_used > hover_used * 1.1
    # Real but modest: about half a pack in 5 min of stop-and-go, and still above 90 % of the commanded speed.
    assert 30 < moving_used < 60 and 0.9 < speed_share < 0.98


def hover_for(drone: TelloDrone, seconds: float) -> list[np.ndarray]:
    """Positions at every step of a hover of `seconds`, the auto-land timer kept off by commands."""
    positions = []
    for k in range(round(seconds / DT)):
        if k % 500 == 0:
            drone.heard_command()
        drone.step(DT)
        positions.append(drone.position_m)
    return positions


def test_a_lab_tello_wanders_in_hover_where_the_ideal_one_stays_put() -> None:
    wandering = DroneParams(hover_wander_horizontal_m=0.15, hover_wander_vertical_m=0.05)
    spreads = {}
    for name, params in (("ideal", DroneParams()), ("lab", wandering)):
        drone = make(params, seed=21)
        take_off(drone)
        start = drone.position_m
        offsets = np.array(hover_for(drone, 300.0)) - start
        spreads[name] = offsets.std(axis=0)
        believed_still = drone.reported_velocity_mps
        assert np.allclose(believed_still, 0.0)  # the drone does not see its wander
    assert np.allclose(spreads["ideal"], 0.0)
    # 300 s is 60 correlation times: the spread is near its stationary size (a little under the goal's
    # 0.15 / 0.05 m through the 1 s lag), and slow: not a jitter.
    assert 0.08 < spreads["lab"][0] < 0.2 and 0.08 < spreads["lab"][1] < 0.2
    assert 0.025 < spreads["lab"][2] < 0.07


def test_the_wander_is_slow_and_its_velocity_is_what_moves_the_drone() -> None:
    drone = make(DroneParams(hover_wander_horizontal_m=0.15, hover_wander_vertical_m=0.05), seed=22)
    take_off(drone)
    hover_for(drone, 20.0)
    before = drone.position_m
    drone.step(DT)
    assert np.allclose((drone.position_m - before) / DT, drone.velocity_mps, atol=1e-9)
    assert float(np.linalg.norm(drone.velocity_mps)) < 0.5  # smooth: a real drone's drift, not a jump


def test_a_lab_go_lands_off_by_its_scale_error_and_the_ideal_one_exactly() -> None:
    landed = {}
    for name, params in (("ideal", DroneParams()), ("lab", DroneParams(move_scale_error=0.03))):
        misses = []
        for seed in range(40):
            drone = make(params, seed=seed)
            take_off(drone)
            start = drone.position_m
            drone.go(100, 0, 0, 50)
            while drone.busy:
                drone.step(DT)
            misses.append(float(drone.position_m[0] - start[0]) - 1.0)
        landed[name] = np.array(misses)
    assert np.abs(landed["ideal"]).max() < 1e-9
    # 3 % of 1 m: misses of a few cm either way, spread as the scale error is.
    assert 0.015 < landed["lab"].std() < 0.045 and landed["lab"].min() < -0.01 < 0.01 < landed["lab"].max()


def test_a_lab_go_starts_late_by_the_drones_own_processing() -> None:
    def started_after(params: DroneParams, seed: int) -> float:
        drone = make(params, seed=seed)
        take_off(drone)
        start, t = drone.position_m, 0.0
        drone.go(50, 0, 0, 50)
        assert drone.busy  # it is moving as far as the SDK is concerned: other commands are ignored
        while float(np.linalg.norm(drone.position_m - start)) < 1e-6:
            drone.step(DT)
            t += DT
        return t

    assert started_after(DroneParams(), 1) == pytest.approx(DT)
    late = [started_after(DroneParams(command_latency_min_s=0.03, command_latency_max_s=0.1), s) for s in range(20)]
    assert min(late) >= 0.03 and max(late) <= 0.1 + 2 * DT and max(late) - min(late) > 0.03


def test_a_stop_during_the_latency_cancels_the_move() -> None:
    drone = make(DroneParams(command_latency_min_s=0.1, command_latency_max_s=0.1))
    take_off(drone)
    start = drone.position_m
    drone.go(50, 0, 0, 50)
    drone.step(0.05)
    drone.stop()
    for _ in range(200):
        drone.step(DT)
    assert np.allclose(drone.position_m, start) and drone.take_replies() == []


def loss_runs(params: LinkParams, seconds: float, seed: int) -> tuple[np.ndarray, float]:
    """Lengths of the runs of consecutive lost datagrams, one datagram every 0.1 s (the state rate), and
    the share lost."""
    drone = make(DroneParams(link=params), seed=seed)
    lost = []
    for _ in range(round(seconds / 0.1)):
        drone.time_s += 0.1
        lost.append(bool(drone.rng.random() < loss_rate(drone)))
    runs, current = [], 0
    for gone in lost:
        if gone:
            current += 1
        elif current:
            runs.append(current)
            current = 0
    return np.array(runs), float(np.mean(lost))


def test_lab_losses_come_in_bursts_where_independent_losses_do_not() -> None:
    bursty, bursty_share = loss_runs(lab_link_params(), 20_000.0, seed=31)
    flat, flat_share = loss_runs(LinkParams(loss_rate=bursty_share), 20_000.0, seed=31)
    # The same share lost (about 3.4 %), arranged differently: runs of 3 or more are a matter of chance
    # (p^2 ~ 0.1 %) when each datagram is lost on its own, and common in a 0.3 s burst at 50 % loss.
    assert flat_share == pytest.approx(bursty_share, rel=0.1)
    assert 0.025 < bursty_share < 0.045
    assert (flat >= 3).mean() < 0.005 and flat.max() <= 4
    assert (bursty >= 3).mean() > 0.02 and (bursty >= 2).mean() > 2.5 * (flat >= 2).mean() and bursty.max() >= 8


def test_bursts_are_later_and_the_channel_does_not_depend_on_how_often_it_is_asked() -> None:
    link = lab_link_params()
    rng = np.random.default_rng(0)
    good = np.array([link.reply_delay_s(rng) for _ in range(5000)])
    burst = np.array([link.reply_delay_s(rng, bursting=True) for _ in range(5000)])
    assert good.max() <= 0.25 < burst.max() <= 1.0 and np.median(burst) > 2 * np.median(good)

    def bursting_share(every_s: float) -> float:
        drone = make(DroneParams(link=link), seed=32)
        states = []
        for _ in range(round(40_000.0 / every_s)):
            drone.time_s += every_s
            drone.link_loss_rate()
            states.append(drone.link_channel.bursting)
        return float(np.mean(states))

    expected = link.burst_mean_s / (link.burst_mean_s + link.between_bursts_mean_s)
    assert bursting_share(0.05) == pytest.approx(expected, rel=0.2)
    assert bursting_share(1.0) == pytest.approx(expected, rel=0.2)


def test_more_tellos_on_one_access_point_lose_more_and_wait_longer() -> None:
    one, three, five = lab_link_params(1), lab_link_params(3), lab_link_params(5)
    assert one.loss_rate < three.loss_rate < five.loss_rate
    assert one.delay_mean_extra_s < three.delay_mean_extra_s < five.delay_mean_extra_s
    assert one.between_bursts_mean_s > three.between_bursts_mean_s > five.between_bursts_mean_s
    assert three == lab_link_params()
    _, alone = loss_runs(one, 20_000.0, seed=33)
    _, crowded = loss_runs(five, 20_000.0, seed=33)
    assert crowded > 2 * alone
    with pytest.raises(ValueError, match="at least one Tello"):
        lab_link_params(0)
