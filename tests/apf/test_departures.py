"""Departures: where a docked chaser may land (landing_move) and what it is told each cycle (next_step)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from schemas.tello import GO_SPEED_MAX_CMPS, Go, Land, go_refusal
from services.apf.departures import (
    LANDING_RADIUS_LIMIT_M,
    MAX_DEPARTURES,
    AwaitFix,
    ClearBelow,
    Hover,
    LandHere,
    NoWayOut,
    WayOut,
    landing_move,
    next_step,
    take_step,
)
from services.apf.mission import ChaserProgress
from services.apf.state import Track


def way_out(*args: object) -> np.ndarray:
    plan = landing_move(*args)  # type: ignore[arg-type]
    assert isinstance(plan, WayOut), f"expected a way out, got {plan}"
    return plan.move_m


def test_landing_move_leaves_the_swept_circle_radially() -> None:
    centroid = np.array([0.1, -0.2, 0.0])
    panel_tip = centroid + np.array([0.0, 0.85, 0.0])
    keepout = np.array([centroid, panel_tip])
    radius = 0.85 + 0.35
    # Already outside the circle (at any height): land where it is.
    assert landing_move(centroid + np.array([1.25, 0.0, -0.6]), centroid, keepout, 0.35) == ClearBelow()
    # Inside: out along its own bearing from the axis, to the circle and a centimetre beyond (a Go's
    # resolution, so that rounding never leaves it inside), level.
    bearing = np.array([0.6, 0.8, 0.0])
    position = centroid + 0.5 * bearing + np.array([0.0, 0.0, -0.4])
    move = way_out(position, centroid, keepout, 0.35)
    assert move[2] == 0.0
    assert np.allclose(move[:2] / np.linalg.norm(move[:2]), bearing[:2])
    assert np.linalg.norm((position + move - centroid)[:2]) == pytest.approx(radius + 0.01)
    # Just inside: still a move the Tello accepts (its larger axis at least 20 cm).
    move = way_out(centroid + np.array([radius - 0.01, 0.0, 0.0]), centroid, keepout, 0.35)
    assert go_refusal(*(round(v) for v in move * 100), 100) is None
    # Per-point clearances: the circle is the farthest point plus its own clearance.
    wide = way_out(position, centroid, keepout, np.array([0.35, 0.6]))
    assert np.linalg.norm((position + wide - centroid)[:2]) == pytest.approx(0.85 + 0.6 + 0.01)
    # Over the axis any way is out; a stray keep-out point 9 m away does not send it across the lab.
    over = way_out(centroid.copy(), centroid, keepout[1:], 0.35)
    assert over[0] == pytest.approx(radius + 0.01)
    stray = np.vstack([keepout, centroid + np.array([9.0, 0.0, 0.0])])
    far = way_out(centroid + np.array([0.5, 0.0, 0.0]), centroid, stray, 0.35)
    assert far[0] == pytest.approx(LANDING_RADIUS_LIMIT_M - 0.5 + 0.01)
    assert landing_move(centroid, centroid, np.zeros((0, 3)), 0.35) == ClearBelow()
    assert landing_move(np.full(3, np.nan), centroid, keepout, 0.35) == ClearBelow()


def test_the_way_out_to_land_passes_no_other_chaser_and_closes_on_no_keep_out() -> None:
    centroid = np.zeros(3)
    keepout = np.array([[0.0, 0.85, 0.0], [0.0, -0.85, 0.0]])
    position = np.array([0.5, 0.0, -0.4])
    # Monte Carlo run 355 of seed 0: straight out ran into a chaser waiting beyond the circle.
    waiting = np.array([[1.1, 0.0, -0.35]])
    move = way_out(position, centroid, keepout, 0.35, waiting, 0.5)
    assert abs(move[1]) > 0.1, "turned off the straight way out"
    t = np.clip((waiting[0] - position) @ move / (move @ move), 0, 1)
    assert np.linalg.norm(position + t * move - waiting[0]) >= 0.5
    # Turned off it, the way must not pass a panel either: with a panel point off to each side at
    # 0.6 m, the +-30 deg ways pass them closer than 0.35 m, so it goes farther round.
    panels = np.vstack([keepout, [[0.95, 0.45, -0.4], [0.95, -0.45, -0.4]]])
    around = way_out(position, centroid, panels, 0.35, waiting, 0.5)
    s = np.linspace(0, 1, 101)[:, None]
    path = position + s * around
    assert (np.linalg.norm(path[:, None, :] - panels[None, 2:, :], axis=2) >= 0.35 - 1e-9).all()
    # One already nearer than the separation: any way that does not close on it.
    close = np.array([[0.8, 0.0, -0.4]])
    away = way_out(position, centroid, keepout, 0.35, close, 0.5)
    assert away[1] > 0
    # Hemmed in on every way out: wait; with no one near, straight out.
    ring = np.array([[0.5 + 0.45 * np.cos(a), 0.45 * np.sin(a), -0.4] for a in np.radians(np.arange(-90, 91, 15))])
    assert landing_move(position, centroid, keepout, 0.35, ring, 0.5) == NoWayOut()
    straight = way_out(position, centroid, keepout, 0.35, np.zeros((0, 3)), 0.5)
    assert straight[1] == pytest.approx(0.0)


def test_no_chaser_lands_on_another_nor_in_a_lander_s_column() -> None:
    centroid = np.zeros(3)
    keepout = np.array([[0.0, 0.85, 0.0]])
    position = np.array([0.5, 0.0, 0.4])  # APF z down: 0.4 m below the centroid's height
    # Monte Carlo seed 1 run 623: a chaser told to land 0.6 m higher up came down across the way out.
    lander_above = np.array([[1.0, 0.05, -0.2]])
    move = way_out(position, centroid, keepout, 0.35, None, 0.5, lander_above)
    assert abs(move[1]) > 0.1
    # A chaser that landed (or is landing) holds its spot: the second one to leave by the same port
    # does not come down on it, nor 0.2 m beside it.
    landed = np.array([[1.2, 0.0, 1.0]])
    beside = way_out(position, centroid, keepout, 0.35, None, 0.5, landed)
    assert np.linalg.norm((position + beside)[:2] - landed[0, :2]) >= 0.5
    # Outside the circle already, but over a chaser hovering lower down: step aside, then land.
    outside = np.array([1.4, 0.0, 0.4])
    below = np.array([[1.45, 0.1, 0.9]])
    aside = way_out(outside, centroid, keepout, 0.35, below, 0.5)
    assert np.linalg.norm((outside + aside)[:2] - below[0, :2]) >= 0.5
    assert landing_move(outside, centroid, keepout, 0.35, np.array([[1.45, 0.1, 0.2]]), 0.5) == ClearBelow(), (
        "it is above"
    )
    assert landing_move(outside, centroid, keepout, 0.35, np.array([[2.1, 0.1, 0.9]]), 0.5) == ClearBelow(), (
        "0.7 m across"
    )


TIMEOUT_S = 5.0


def step(plan: object, departures: int = 0, idle: bool = True, lost: bool = False, waited_s: float = 0.0) -> object:
    return next_step(
        plan,  # type: ignore[arg-type]
        departures=departures,
        idle=idle,
        lost=lost,
        waited_s=waited_s,
        timeout_s=TIMEOUT_S,
    )


def test_a_way_out_is_flown_once_the_drone_has_stopped_while_moves_are_left() -> None:
    plan = WayOut(np.array([0.3, 0.0, 0.0]))
    assert step(plan) is plan
    assert step(plan, departures=MAX_DEPARTURES - 1) is plan
    assert step(plan, idle=False) == Hover(), "still flying its last move"
    assert step(plan, idle=False, waited_s=TIMEOUT_S) == LandHere(), "never stops: down where it is"
    # Out of moves (a drone that does not get there): land where it is, once it has stopped.
    assert step(plan, departures=MAX_DEPARTURES) == LandHere()
    assert step(plan, departures=MAX_DEPARTURES, idle=False) == Hover()


def test_clear_below_lands_at_once_unless_its_last_move_is_still_flying() -> None:
    assert step(ClearBelow(), idle=False) == LandHere(), "docked and never moved: no move to wait for"
    assert step(ClearBelow(), departures=1, idle=False) == Hover()
    assert step(ClearBelow(), departures=1) == LandHere()


@pytest.mark.parametrize("plan", [NoWayOut(), AwaitFix()])
def test_no_way_out_or_no_fix_hovers_until_the_timeout_or_the_fix_is_lost(plan: object) -> None:
    assert step(plan) == Hover()
    assert step(plan, departures=MAX_DEPARTURES) == Hover()
    assert step(plan, waited_s=TIMEOUT_S - 0.01) == Hover()
    assert step(plan, waited_s=TIMEOUT_S) == LandHere()
    assert step(plan, lost=True) == LandHere(), "nobody can steer round it: down at once"


def test_taking_a_step_notes_the_move_and_where_the_chaser_comes_down() -> None:
    track = Track(np.array([1.0, 2.0, -0.5]), np.zeros(3), True, 0.0)
    progress = ChaserProgress(chaser_id="d1", dt_s=0.5)
    # Facing APF +y (heading 90 deg), APF +x is the drone's left: the Go is in its body axes.
    go = take_step(progress, WayOut(np.array([0.3, 0.0, 0.0])), track, math.radians(90.0))
    assert isinstance(go, Go) and go.speed_cmps == GO_SPEED_MAX_CMPS
    assert (go.x_cm, go.y_cm, go.z_cm) == (0, 30, 0)
    assert progress.departures == 1 and progress.landing_spot == pytest.approx((1.3, 2.0))
    assert not progress.landing_sent
    assert take_step(progress, Hover(), track, 0.0) is None
    assert progress.departures == 1 and not progress.landing_sent
    assert isinstance(take_step(progress, LandHere(), track, 0.0), Land)
    assert progress.landing_sent and progress.landing_spot == (1.0, 2.0), "where it is, not where it was going"
    untracked = ChaserProgress(chaser_id="d2", dt_s=0.5)
    assert isinstance(take_step(untracked, LandHere(), None, 0.0), Land)
    assert untracked.landing_sent and untracked.landing_spot is None
