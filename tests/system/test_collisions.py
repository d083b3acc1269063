"""The world's collision model: the guarded Tello as a box, what each touch does, and how a crashed drone behaves."""

from __future__ import annotations

import math

import numpy as np
import pytest

from schemas.common import Header
from schemas.tello import DroneCommand, Takeoff
from sim.campaign.radio import Radio
from sim.campaign.truth import TruthRecorder
from sim.collision import (
    TELLO_FRAME_SIZE_M,
    Box,
    LabBounds,
    box_distance_m,
    boxes_touch,
    drone_box,
    platform_post,
)
from sim.drone import CRASHED_TAKEOFF_REPLY, DroneParams, TelloDrone
from sim.tello.sdk import answer, drone_state, parse_command
from sim.world import MockupGeometry, Target, World

DT = 0.01
HALF_HEIGHT_M = TELLO_FRAME_SIZE_M[2] / 2
HALF_WIDTH_M = TELLO_FRAME_SIZE_M[0] / 2


def _rot(axis: str, degrees: float) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "x":
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    if axis == "y":
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# --- geometry ---------------------------------------------------------------------------------------------


def test_box_distance_of_known_cases() -> None:
    cube = Box.of((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    # Face to face, corner to corner.
    assert box_distance_m(cube, Box.of((3.0, 0.0, 0.0), (1.0, 1.0, 1.0))) == pytest.approx(1.0)
    assert box_distance_m(cube, Box.of((3.0, 3.0, 3.0), (1.0, 1.0, 1.0))) == pytest.approx(math.sqrt(3.0))
    # A cube turned 45 deg about z shows a vertical edge to a face: 3 - 1 - sqrt(2).
    turned = Box.of((3.0, 0.0, 0.0), (1.0, 1.0, 1.0), _rot("z", 45.0))
    assert box_distance_m(cube, turned) == pytest.approx(2.0 - math.sqrt(2.0))
    # Edge across edge: one cube's top edge along x under the other's bottom edge along y.
    low = Box.of((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), _rot("x", 45.0))
    high = Box.of((0.0, 0.0, 3.0), (1.0, 1.0, 1.0), _rot("y", 45.0))
    assert box_distance_m(low, high) == pytest.approx(3.0 - 2.0 * math.sqrt(2.0))
    # Touching faces touch; a micrometre apart they do not; overlapping is 0 apart.
    assert boxes_touch(cube, Box.of((2.0, 0.0, 0.0), (1.0, 1.0, 1.0)))
    assert not boxes_touch(cube, Box.of((2.0 + 1e-6, 0.0, 0.0), (1.0, 1.0, 1.0)))
    assert box_distance_m(cube, Box.of((1.5, 0.5, 0.0), (1.0, 1.0, 1.0))) == 0.0
    # The separating axis is a cross of edges: the face normals alone would call these two touching.
    assert not boxes_touch(low, Box.of((0.0, 0.0, 2.0 * math.sqrt(2.0) + 0.01), (1.0, 1.0, 1.0), _rot("y", 45.0)))


def test_box_distance_agrees_with_sampled_surfaces() -> None:
    rng = np.random.default_rng(7)
    for _ in range(5):
        a = Box.of(rng.uniform(-0.2, 0.2, 3), rng.uniform(0.05, 0.3, 3), _rot("z", rng.uniform(0, 90)) @ _rot("x", 30))
        b = Box.of(rng.uniform(0.8, 1.2, 3), rng.uniform(0.05, 0.3, 3), _rot("y", rng.uniform(0, 90)))
        exact = box_distance_m(a, b)
        grid = np.linspace(-1.0, 1.0, 9)
        points = np.array([[x, y, z] for x in grid for y in grid for z in grid])
        pa = a.center_m + (points * a.half_extents_m) @ a.rotation.T
        pb = b.center_m + (points * b.half_extents_m) @ b.rotation.T
        sampled = min(np.min(np.linalg.norm(pb - p, axis=1)) for p in pa)
        assert exact <= sampled + 1e-12 and sampled - exact < 0.1


def test_the_drone_box_turns_with_its_yaw() -> None:
    straight = drone_box((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
    turned = drone_box((0.0, 0.0, 0.0), (0.0, 0.0, math.sin(math.pi / 8), math.cos(math.pi / 8)))  # 45 deg
    np.testing.assert_allclose(straight.extent_m(), [0.09, 0.09, 0.045])
    np.testing.assert_allclose(turned.extent_m(), [0.09 * math.sqrt(2.0)] * 2 + [0.045])
    wall = Box.of((0.2, 0.0, 0.0), (0.1, 1.0, 1.0))  # face at x = 0.1
    assert not boxes_touch(straight, wall) and boxes_touch(turned, wall)


# --- what each touch does ------------------------------------------------------------------------------------


def _hovering(world: World, drone_id: str, where: np.ndarray | tuple[float, ...], **params: float) -> TelloDrone:
    """A drone placed in the air, holding its position (as after a takeoff and a move)."""
    floor = -world.floor_depth_m
    drone = TelloDrone(drone_id, tuple(map(float, where)), np.random.default_rng(0), floor, DroneParams(**params))  # type: ignore[arg-type]
    drone.mode = "hovering"
    world.drones[drone_id] = drone
    return drone


def _part(world: World, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    part, center, rotation = next(p for p in world.target.parts_world() if p[0].part == name)
    return center, rotation, np.asarray(part.half_extents_m)


def _crash_of(world: World, drone_id: str = "d1") -> str | None:
    world.step(DT)
    found = [c.what for c in world.crashes if c.drone_id == drone_id]
    return found[0] if found else None


@pytest.mark.parametrize(
    ("part", "offset"),
    [
        # Just over the panel's face: the 9 cm tall drone's guard reaches 4.5 cm down.
        ("solar_panel", (0.0, 0.0, 0.01 + HALF_HEIGHT_M - 0.005)),
        ("antenna", (0.0, 0.02 + HALF_WIDTH_M - 0.005, 0.0)),
        ("thruster", (0.05 + HALF_WIDTH_M - 0.005, 0.0, -0.02)),  # low enough to clear the body
    ],
)
def test_a_drone_touching_a_part_crashes_on_it(part: str, offset: tuple[float, float, float]) -> None:
    world = World()
    center, _rotation, _half = _part(world, part)
    drone = _hovering(world, "d1", center + np.array(offset))
    assert _crash_of(world) == part
    assert drone.mode == "falling" and drone.crashed_on == part
    # 1 cm further out nothing is touched: the box, not a 9 cm sphere.
    clear = World()
    _hovering(clear, "d1", center + np.array(offset) + np.sign(offset) * 0.015)
    assert _crash_of(clear) is None


def test_a_tello_beside_a_panel_tip_touches_it_within_9_cm_but_above_it_only_within_4_5() -> None:
    world = World()
    center, _rotation, half = _part(world, "solar_panel")
    tip = center + np.array([0.0, half[1], 0.0])
    for where, touched in [
        (tip + np.array([0.0, 0.08, 0.0]), True),
        (tip + np.array([0.0, 0.10, 0.0]), False),
        (center + np.array([0.0, 0.0, half[2] + 0.04]), True),
        (center + np.array([0.0, 0.0, half[2] + 0.05]), False),
    ]:
        one = World()
        _hovering(one, "d1", where)
        assert (_crash_of(one) == "solar_panel") is touched, where


def test_the_body_away_from_a_port_is_a_crash_wherever_it_is_touched() -> None:
    # Beside the +x face's centre but off its fixture, on the +y face, on the top: all crashes, however slow.
    for where in [(0.25 + HALF_WIDTH_M - 0.005, 0.15, 0.0), (0.0, 0.2 + HALF_WIDTH_M - 0.005, 0.1), (0.1, 0.1, 0.24)]:
        world = World(target=Target(geometry=_no_extras()))
        _hovering(world, "d1", where)
        assert _crash_of(world) == "body", where


def _no_extras() -> MockupGeometry:
    return MockupGeometry(with_antenna=False, with_thruster=False)


def _approach_port(speed_cmps: int, lateral_m: float = 0.0, move_cm: int = 100) -> World:
    """A drone 1 m in front of the +x port flown straight at it with a `go`, until it settles."""
    world = World()
    start = 0.25 + HALF_WIDTH_M + 1.0
    _hovering(world, "d1", (start, lateral_m, 0.0))
    world.drones["d1"].go(-move_cm, 0, 0, speed_cmps)  # type: ignore[attr-defined]
    for _ in range(round(20.0 / DT)):
        world.step(DT)
    return world


def test_a_slow_touch_at_the_port_is_a_docking_touch_and_a_fast_one_a_crash() -> None:
    slow = _approach_port(10)
    assert slow.crashes == [] and len(slow.docking_touches) == 1
    touch = slow.docking_touches[0]
    assert touch.port == "+x" and touch.offset_m < 1e-9 and 0.05 < touch.approach_speed_mps < 0.11
    assert slow.drones["d1"].flying  # type: ignore[attr-defined]
    truth = TruthRecorder(slow)
    truth.sample()
    assert truth.found == []
    fast = _approach_port(100, move_cm=150)
    assert [(c.what, round(c.speed_mps, 1)) for c in fast.crashes] == [("body", 1.0)]
    assert fast.docking_touches == []
    # As slow but 15 cm off the face centre: the body, not the fixture.
    assert [c.what for c in _approach_port(10, lateral_m=0.15).crashes] == ["body"]


def test_a_drone_pushing_on_through_the_port_crashes_on_the_body() -> None:
    world = _approach_port(10, move_cm=120)  # its goal lies 11 cm inside the face
    assert len(world.docking_touches) == 1
    assert [c.what for c in world.crashes] == ["body"]


def test_the_platform_post_walls_and_ceiling_crash_a_drone() -> None:
    world = World()
    post = platform_post(world.target, -world.floor_depth_m, LabBounds())
    assert post is not None and post.center_m[2] + post.half_extents_m[2] == pytest.approx(-0.28)  # thruster's foot
    _hovering(world, "d1", (0.03 + HALF_WIDTH_M - 0.005, 0.0, -0.6))
    assert _crash_of(world) == "platform"
    room_x, room_y, height = LabBounds().room_size_m
    for where, what in [
        ((room_x / 2 - HALF_WIDTH_M + 0.005, 0.0, 0.0), "wall"),
        ((0.0, -room_y / 2 + HALF_WIDTH_M - 0.005, 0.0), "wall"),
        ((1.0, 1.0, height - 1.0 - HALF_HEIGHT_M + 0.005), "ceiling"),
        ((1.0, 1.0, height - 1.0 - HALF_HEIGHT_M - 0.01), None),
    ]:
        one = World()
        _hovering(one, "d1", where)
        assert _crash_of(one) == what, where


def test_two_chasers_that_touch_both_crash_and_make_one_contact() -> None:
    world = World()
    _hovering(world, "d1", (1.5, 0.0, 0.0))
    _hovering(world, "d2", (1.5, 0.17, 0.05))
    _hovering(world, "d3", (1.5, 0.6, 0.0))
    world.step(DT)
    assert sorted((c.drone_id, c.what) for c in world.crashes) == [("d1", "chaser:d2"), ("d2", "chaser:d1")]
    truth = TruthRecorder(world)
    truth.sample()
    assert [(c.drones, c.what) for c in truth.found] == [(("d1", "d2"), "chaser")]
    assert world.drones["d3"].flying  # type: ignore[attr-defined]


def _flown(world: World) -> TelloDrone:
    drone = TelloDrone("d1", (1.5, 0.0, -world.floor_depth_m), np.random.default_rng(0), -world.floor_depth_m)
    world.drones["d1"] = drone
    drone.takeoff()
    while drone.busy:
        world.step(DT)
    return drone


def test_a_takeoff_and_a_landing_touch_the_floor_without_crashing() -> None:
    world = World()
    drone = _flown(world)
    assert drone.mode == "hovering" and world.crashes == []
    drone.land()
    while drone.busy:
        world.step(DT)
    assert drone.mode == "landed" and world.crashes == [] and drone.crashed_on is None
    drone.takeoff()  # and it may fly again
    while drone.busy:
        world.step(DT)
    assert drone.mode == "hovering"


def test_a_drone_flown_into_the_floor_crashes_on_it() -> None:
    world = World()
    drone = _flown(world)
    drone.go(0, 0, -100, 50)  # 80 cm up: the move ends 20 cm under the floor
    for _ in range(round(5.0 / DT)):
        world.step(DT)
    assert [c.what for c in world.crashes] == ["floor"]
    assert world.crashes[0].speed_mps == pytest.approx(0.5, abs=0.05)
    assert drone.mode == "landed" and drone.height_m == pytest.approx(0.0)


# --- the crashed drone --------------------------------------------------------------------------------------


def _crashed_on_a_panel() -> tuple[World, TelloDrone]:
    world = World()
    center, _rotation, _half = _part(world, "solar_panel")
    drone = _hovering(world, "d1", center + np.array([0.0, 0.0, 0.04]))
    drone.sdk_mode = True
    for _ in range(round(2.0 / DT)):
        world.step(DT)
    return world, drone


def test_a_crashed_drone_falls_and_stays_down_answering_as_a_struck_tello() -> None:
    world, drone = _crashed_on_a_panel()
    assert [c.what for c in world.crashes] == ["solar_panel"]
    assert drone.mode == "landed" and drone.height_m == pytest.approx(0.0) and not drone.flying
    ask = lambda text: answer(drone, parse_command(text.encode()))  # noqa: E731
    assert ask("takeoff") == CRASHED_TAKEOFF_REPLY == "error motor stop"
    assert ask("go 50 0 0 50") == "error motor stop"
    assert ask("land") == "error"
    assert ask("battery?") == str(drone.battery_pct) and ask("height?") == "0dm"
    state = drone_state(drone)
    assert (state.h, state.tof, state.vgx, state.vgy, state.vgz) == (0, 10, 0, 0, 0)
    for _ in range(100):
        world.step(DT)
    assert not drone.flying and len(world.crashes) == 1  # still down, crashed once


def test_the_monte_carlo_radio_reports_the_crashed_drone_down_and_its_refusal() -> None:
    world, drone = _crashed_on_a_panel()
    radio = Radio({"d1": drone})
    now = world.time_s
    for _ in range(50):
        world.step(DT)
        now += DT
        radio.step(now)
    header = Header(stamp_mono_ns=int(now * 1e9), stamp_wall_ns=0, seq=0, frame_id="drone", source="test")
    radio.submit(DroneCommand(header=header, drone_id="d1", command_id=7, action=Takeoff()), now)
    replies = []
    for _ in range(round(5.0 / DT)):
        world.step(DT)
        now += DT
        radio.step(now)
        replies += radio.take_replies()
    takeoff = next(r for r in replies if r.command_id == 7)
    assert (takeoff.outcome, takeoff.detail) == ("error", "error motor stop")
    status = radio.take_statuses()[-1]
    assert status.link_up and not status.flying and status.height_cm == 0


def test_a_drone_landing_onto_one_on_the_floor_crashes_and_the_one_below_does_not() -> None:
    world = World()
    below = TelloDrone("d2", (1.5, 0.0, -world.floor_depth_m), np.random.default_rng(1), -world.floor_depth_m)
    world.drones["d2"] = below
    above = _hovering(world, "d1", (1.55, 0.05, -0.5))
    above.land()
    for _ in range(round(3.0 / DT)):
        world.step(DT)
    assert [(c.drone_id, c.what) for c in world.crashes] == [("d1", "chaser:d2")]
    assert below.crashed_on is None and below.mode == "landed"
    truth = TruthRecorder(world)
    truth.sample()
    assert [(c.drones, c.what) for c in truth.found] == [(("d1", "d2"), "chaser")]
