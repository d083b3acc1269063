"""Heading: every Go is turned into the drone's body frame by the yaw its mocap track reports.

The drones here fly `go` in their own body frame, turned by their yaw in the lab's world
(scene.flown_apf_m), and report that yaw through the same chain as the lab: the sim's quaternion,
Motive's axes, the tracker bridge's transform (scene.mocap_orientation). A guidance that assumed every
drone faced APF +x would send each of them the wrong way.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from schemas.frames import apf_from_body, body_from_apf, yaw_from_quaternion
from schemas.mission import Failed
from schemas.tello import Go, go_refusal
from services.apf.departures import WayOut, landing_move
from services.apf.drift import DriftSettings
from services.apf.guard import RETREAT, GuardSettings, guard_commands, minimum_moves
from services.apf.guidance import Guidance
from services.apf.integrate import CommandSettings, apf_move_m, go_axes_cm, go_commands
from services.apf.mission import MissionSettings
from services.apf.settings import GuidanceSettings
from tests.apf.scene import PointMassLab, chaser_states, flown_apf_m, mocap_orientation, mockup_observation, status
from tests.apf.test_mission import PORT, Script, goes

PROPORTIONAL = CommandSettings(mode="proportional")
VELOCITY = np.array([-2.0, -2.0, 1.5])
"""With the field, a move of 1.6, 0.5 and 0.3 m (APF) this cycle: every axis past the 20 cm minimum."""


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, 90.0, -135.0, 179.0])
@pytest.mark.parametrize(("pitch_deg", "roll_deg"), [(0.0, 0.0), (8.0, -5.0)])
def test_the_convention_is_the_lab_s(yaw_deg: float, pitch_deg: float, roll_deg: float) -> None:
    """The heading read from the mocap, and the two helpers, agree with how the lab's drone flies."""
    yaw = yaw_from_quaternion(mocap_orientation(yaw_deg, pitch_deg, roll_deg))
    # APF z points down: a drone turned anticlockwise in the world has a negative APF heading. Tilt is ignored.
    assert math.remainder(yaw + math.radians(yaw_deg), 2 * math.pi) == pytest.approx(0.0, abs=1e-9)
    go = Go(x_cm=30, y_cm=-20, z_cm=40, speed_cmps=50)
    flown = flown_apf_m(yaw_deg, go)
    np.testing.assert_allclose(apf_move_m(yaw, [30, -20, 40]), flown, atol=1e-12)
    np.testing.assert_allclose(body_from_apf(yaw, flown), [0.3, -0.2, 0.4], atol=1e-12)
    np.testing.assert_allclose(apf_from_body(yaw, body_from_apf(yaw, flown)), flown, atol=1e-12)


def _one_cycle(yaw_deg: float, velocity: np.ndarray, command: CommandSettings) -> tuple[Go, np.ndarray]:
    """One chaser 7 m off the target, moving, yawed: (its Go, the APF displacement guidance planned)."""
    guidance = Guidance(GuidanceSettings(command=command), itertools.count(1))
    position = np.array([6.0, 3.0, -2.0])
    guidance.start("m", ["d1"], 0.0)
    now = 1.0
    guidance.on_status(status("d1", flying=True, last_command_id=guidance.last_issued_id), now)
    guidance.on_observation(mockup_observation(), now)
    orientation = {"d1": mocap_orientation(yaw_deg)}
    guidance.on_chasers(chaser_states({"d1": position}, orientations=orientation, velocities={"d1": velocity}), now)
    out = guidance.cycle(now)
    record = out.chasers[0]
    # The plan: d = v dt + a dt^2 / 2 in the APF frame, from the cycle's own record.
    planned = velocity * record.dt_s + 0.5 * np.array(record.acceleration_mps2) * record.dt_s**2
    return goes(out)["d1"], planned


@pytest.mark.parametrize("yaw_deg", [90.0, 30.0])
def test_a_yawed_chaser_s_go_flies_the_planned_apf_move(yaw_deg: float) -> None:
    go, planned = _one_cycle(yaw_deg, VELOCITY, PROPORTIONAL)
    assert min(abs(go.x_cm), abs(go.y_cm), abs(go.z_cm)) > 22
    # Rounding each body axis to a whole cm leaves at most 0.5 cm on each.
    np.testing.assert_allclose(flown_apf_m(yaw_deg, go), planned, atol=0.0071)
    unturned, _ = _one_cycle(0.0, VELOCITY, PROPORTIONAL)
    assert np.linalg.norm(flown_apf_m(yaw_deg, unturned) - planned) > 0.2, "the identity answer must be wrong here"


def test_paper_mode_minimum_moves_are_the_drone_s_axes() -> None:
    # Turned by 90 deg, APF x and y swap on the drone: the +-20 cm moves are still exact.
    go, planned = _one_cycle(90.0, VELOCITY, CommandSettings())
    assert np.array_equal(np.sign(flown_apf_m(90.0, go)), np.sign(planned))
    assert {abs(go.x_cm), abs(go.y_cm), abs(go.z_cm)} == {20}


def test_a_move_that_turns_into_less_than_the_minimum_is_scaled_up_along_its_direction() -> None:
    yaw = math.radians(45.0)
    move = np.array([0.25, 0.0, 0.0])
    naive = [round(float(v) * 100) for v in body_from_apf(yaw, move)]
    assert go_refusal(*naive, 100) is not None, "rounded as is, the Tello refuses (17.7, 17.7) cm"
    axes = go_axes_cm(yaw, move)
    assert axes == (20, 20, 0) and go_refusal(*axes, 100) is None
    flown = apf_move_m(yaw, axes)
    np.testing.assert_allclose(flown / np.linalg.norm(flown), [1.0, 0.0, 0.0], atol=1e-12)
    assert np.linalg.norm(flown) == pytest.approx(0.2 * math.sqrt(2))
    assert go_axes_cm(0.0, move) == (25, 0, 0)
    assert go_axes_cm(yaw, np.array([9.0, 0.0, 0.0])) == (500, 500, 0), "past the axis limit: scaled down"


@settings(max_examples=300, deadline=None)
@given(
    yaw=st.floats(-10.0, 10.0),
    move=arrays(np.float64, (3,), elements=st.floats(-8.0, 8.0)).filter(lambda m: np.abs(m).max() > 1e-3),
)
def test_every_turned_move_is_one_the_tello_accepts(yaw: float, move: np.ndarray) -> None:
    axes = go_axes_cm(yaw, move)
    assert go_refusal(*axes, 100) is None
    flown = apf_move_m(yaw, axes)
    # Direction kept (to the rounding of whole centimetres on a move of at least 20 cm).
    assert float(flown @ move) / (np.linalg.norm(flown) * np.linalg.norm(move)) > 0.97


@settings(max_examples=200, deadline=None)
@given(
    d=arrays(np.float64, (4, 3), elements=st.floats(-20.0, 20.0)),
    yaw=arrays(np.float64, (4,), elements=st.floats(-7.0, 7.0) | st.just(np.nan)),
    mode=st.sampled_from(["paper", "proportional"]),
)
def test_every_field_command_of_a_yawed_drone_is_one_the_tello_accepts(d, yaw, mode) -> None:
    commands, has = go_commands(d, np.full(4, 0.25), CommandSettings(mode=mode), yaw)
    for row, ok, heading in zip(commands, has, yaw, strict=True):
        if ok:
            assert go_refusal(*(int(v) for v in row)) is None
        else:
            assert (row == 0).all()
        if not np.isfinite(heading):
            assert not ok, "no heading, no way to know which way to fly"


def test_the_guard_s_moves_are_the_yawed_drone_s_minimum_moves() -> None:
    """Retreating from a point dead ahead in APF x: each candidate is a body-frame minimum move, so the
    Go is exactly +-20 cm per axis and flies exactly the move the guard checked."""
    yaw = math.radians(-30.0)
    keepout = np.array([[0.0, 0.0, 0.0]])
    position = np.array([[0.2, 0.0, 0.0]])
    verdict, instead = guard_commands(position, np.zeros((1, 3)), keepout, GuardSettings(), yaw_rad=np.array([yaw]))
    assert verdict.tolist() == [RETREAT]
    axes = go_axes_cm(yaw, instead[0])
    assert {abs(v) for v in axes} <= {0, 20}
    # (The candidates of a drone facing APF +x turn into (27, 7, 20) cm here: 4.5 mm off the move checked.)
    np.testing.assert_allclose(apf_move_m(yaw, axes), instead[0], atol=1e-12)
    body = body_from_apf(math.radians(45.0), minimum_moves(math.radians(45.0)))
    np.testing.assert_allclose(np.abs(body), np.abs(body).round(), atol=1e-12)
    assert minimum_moves(0.0).tolist() == minimum_moves(-0.0).tolist()


def test_the_way_out_to_land_is_at_least_the_minimum_on_the_drone_s_axes() -> None:
    centroid = np.zeros(3)
    keepout = np.array([[0.5, 0.0, 0.0]])
    radius = 0.5 + 0.35
    position = np.array([radius - 0.01, 0.0, -0.5])  # 1 cm inside: the way out is the minimum move
    yaw = math.radians(45.0)
    plan = landing_move(position, centroid, keepout, 0.35, yaw_rad=yaw)
    assert isinstance(plan, WayOut)
    move = plan.move_m
    assert float(np.abs(body_from_apf(yaw, move)).max()) == pytest.approx(0.2)
    assert move[0] == pytest.approx(0.2 * math.sqrt(2)) and abs(move[1]) < 1e-12
    straight = landing_move(position, centroid, keepout, 0.35)
    assert isinstance(straight, WayOut) and straight.move_m[0] == pytest.approx(0.2)


@pytest.mark.parametrize("yaw_deg", [90.0, 30.0])
def test_the_departure_go_is_turned_too(yaw_deg: float) -> None:
    script = Script({"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    unturned = Script({"d1": tuple(PORT + np.array((0.3, 0.0, 0.0)))})
    orientation = {"d1": mocap_orientation(yaw_deg)}
    for step in range(2):
        script.now += 0.25
        g = script.guidance
        g.on_observation(mockup_observation(), script.now)
        g.on_chasers(chaser_states(script.positions, orientations=orientation), script.now)
        g.on_status(status("d1", flying=True), script.now)
        out = g.cycle(script.now)
        script.reply(out)
        if step == 0:
            assert script.phase("d1") == "docking"
    assert script.phase("d1") == "docked"
    departure = goes(out)["d1"]
    expected = goes(unturned.step(2))["d1"]  # straight out along APF +x, as for a drone facing it
    planned = flown_apf_m(0.0, expected)
    assert planned[0] > 0.2 and not planned[1:].any()
    np.testing.assert_allclose(flown_apf_m(yaw_deg, departure), planned, atol=0.0071)
    assert np.linalg.norm(flown_apf_m(yaw_deg, expected) - planned) > 0.1, "the identity answer must be wrong here"
    # Where it is told to land from is where that move ends.
    spot = np.array(script.guidance.chasers["d1"].landing_spot)
    np.testing.assert_allclose(spot, (script.positions["d1"] + planned)[:2], atol=0.0071)


@pytest.mark.parametrize("layout", ["scattered", "v_bar"])
def test_yawed_drones_that_fly_their_turned_commands_dock_and_the_drift_monitor_stays_quiet(layout: str) -> None:
    """The drift monitor dead-reckons with each confirmed Go turned back into the APF frame by the
    heading it was built with: a drone yawed 30, 90 or -135 deg that flies it exactly is never flagged."""
    from tests.apf.test_closed_loop import LAYOUTS

    settings = GuidanceSettings(drift=DriftSettings(limit_m=0.5, window_s=8.0), mission=MissionSettings())
    yaws = {"d1": 30.0, "d2": 90.0, "d3": -135.0}
    lab = PointMassLab(LAYOUTS[layout], settings=settings, yaw_deg=yaws)
    lab.run(max_s=120.0)
    assert lab.guidance.summary is not None
    assert not [e for e in lab.events if isinstance(e, Failed)], [e for e in lab.events if isinstance(e, Failed)]
    assert {c.outcome for c in lab.guidance.summary.chasers} == {"docked"}
    assert lab.commands > 10
