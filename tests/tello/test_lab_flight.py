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
