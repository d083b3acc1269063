"""A simulated Tello Talent (RoboMaster TT): pure flight model, no sockets, advanced by `step(dt)`.

Satisfies `sim.world.DroneBody`. The SDK front-end (`sim.tello.simulator`) turns datagrams into the
method calls below and sends the replies this model queues; the model itself knows nothing of UDP.

Behaviour, as the real drone does it:
- `takeoff` climbs to `params.takeoff_height_m` above the floor; `go` moves by (x, y, z) cm in the body
  frame (x forward, y left, z up; at yaw 0 body = world axes) on a trapezoidal speed profile
  (commanded speed, `params.accel_mps2`) that overshoots the goal slightly and settles back.
- The `ok` of takeoff / go / land is queued only when the motion has ended (`take_replies`).
- While busy (taking off, moving, landing) every command but `stop` and `emergency` is ignored:
  `busy` tells the front-end so.
- Battery drains over about `params.flight_endurance_s` of flight; at `params.forced_land_pct` the
  drone lands itself, below `params.takeoff_min_pct` it refuses to take off (`error motor stop`).
- `params.auto_land_s` (15 s) without a command after the last one finished: it lands itself.
- `crash(what)` (the world's collision model, `sim.collision`): motors off, it falls and stays down.

The lab's realism (`lab_drone_params`, `lab_link_params`, `Downwash`), all off in `DroneParams()`:
- Ringing (`settle_natural_hz` > 0): the drone overshoots by `overshoot_fraction` of the move (up to
  `overshoot_max_m`) plus a cross-axis error, then rings about the goal as a damped second-order system
  (`settle_natural_hz`, `settle_damping`), crossing it several times. Its `ok` comes when its own
  controller counts it arrived: when the remaining swing is inside `arrive_tolerance_m`, so the ringing
  is still dying out when the next command comes, and that command's move starts from wherever the
  swing has the drone (a Tello's `go` is relative to where it is).
- Yaw: the drone stands at `initial_yaw_deg` (as the operator placed it) and turns at `yaw_drift_dps`
  while flying, unseen by itself (its state string keeps reporting yaw 0). A `go` is flown in its body
  frame (x nose, y left, z up) rotated by the true yaw; `orientation_xyzw` is that yaw in the world frame.
- External pushes (`push`, e.g. `Downwash` from a drone above) and battery sag displace the drone from
  where its controller holds it; the hold pulls it back as a damped spring (`hold_natural_hz`,
  `hold_damping`), so a steady push leaves a steady offset of push / omega^2.
- Battery sag: with depletion d = 1 - charge, a `go` reaches only (1 - `speed_sag_at_empty` d^2) of its
  commanded speed and the hover sinks by `hover_sag_at_empty_m` d^2 (the pack's voltage knee makes both
  grow towards empty); the drain rises by `load_drain_factor` times the load (speed over the SDK's
  1 m/s plus the push against gravity).
- Hover wander (`hover_wander_*`): a flying drone holding position by its own vision positioning wanders
  slowly about where it believes it is (an Ornstein-Uhlenbeck goal it follows through a lag), unseen by it.
- Per-move scale error (`move_scale_error`): each `go` flies the commanded vector times (1 + e), e drawn
  per move (its optical-flow odometry misjudges distance).
- Command latency (`command_latency_min_s`, `_max_s`): a `go` starts a drawn time after it arrives (busy
  meanwhile, the last move's swing going on).
- The SDK link (`params.link`, a two-state `LinkParams` channel whose state per drone is `link_channel`,
  read by `sim.tello.simulator` and the Monte Carlo's radio through `link_loss_rate` and
  `link_reply_delay_s`): a loss rate on every datagram and a random delay on every reply, both far worse
  in a burst, on top of the faults' `packet_loss_rate` and `reply_delay_s`.

Faults (`drone.faults`, a `DroneFaults`; the campaign sets them per test, under the world lock):
- `imu_drift_mps`: after every finished move a random velocity of this standard deviation (per
  horizontal axis, a third of it vertically) is added to the drift the drone cannot see; the drift
  accumulates over moves, so a long mission wanders further and further (the paper's IMU failures).
- `link_lost`: the drone stops answering and stops streaming state (and hears no commands).
- `packet_loss_rate`: probability that any datagram to or from the drone is lost.
- `reply_delay_s`: extra simulated seconds before every reply leaves the drone.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np

Mode = Literal["landed", "taking_off", "hovering", "moving", "landing", "falling"]
BUSY_MODES: frozenset[str] = frozenset({"taking_off", "moving", "landing"})
FLYING_MODES: frozenset[str] = frozenset({"taking_off", "hovering", "moving", "landing"})

GRAVITY_MPS2 = 9.81
SDK_MAX_SPEED_MPS = 1.0
"""The fastest `go` the SDK accepts (100 cm/s): full load in the drain model."""

CRASHED_TAKEOFF_REPLY = "error motor stop"
"""What a crashed drone answers to `takeoff`. Judgment: no source states a Tello's words after a prop strike;
its firmware cuts the motors when a propeller stalls, and `error motor stop` is the reply it is seen to give
when it will not spin its motors up (DJITelloPy issue 15, a flat battery). Its Wi-Fi side is unharmed: it
goes on answering queries (`battery?`, `height?` 0dm) and `go` as on the ground (`error motor stop`), `land`
with `error`, and streaming its state (h 0, no speed, the floor under its ToF)."""


class DroneRefusedError(Exception):
    """The drone answers this text instead of acting (e.g. `error motor stop`)."""

    def __init__(self, reply: str) -> None:
        super().__init__(reply)
        self.reply = reply


@dataclass(frozen=True)
class LinkParams:
    """The Wi-Fi link's own imperfection, present without any fault (`sim.tello.simulator` applies it).

    A two-state (Gilbert-Elliott) channel: mostly good, with the base loss and delay; now and then a burst
    (interference, a retry storm on the access point) in which datagrams are lost far more often and wait
    longer. Each state lasts an exponential time (`between_bursts_mean_s`, `burst_mean_s`); with either at 0
    the channel never bursts and every datagram is lost independently at `loss_rate`.
    """

    loss_rate: float = 0.0
    """Good state: probability that any datagram to or from the drone is lost (combined with the fault's)."""
    delay_min_s: float = 0.0
    """Every reply leaves at least this long after its cause."""
    delay_mean_extra_s: float = 0.0
    """Good state: mean of the exponential extra delay on top of `delay_min_s` (0: no random part)."""
    delay_max_s: float = 0.0
    """Good state: the random delay (min + extra) never exceeds this (retries in the Wi-Fi chip give up)."""
    burst_loss_rate: float = 0.0
    """In a burst: probability that any datagram is lost."""
    burst_delay_mean_extra_s: float = 0.0
    """In a burst: mean of the exponential extra delay on top of `delay_min_s`."""
    burst_delay_max_s: float = 0.0
    """In a burst: the delay's cap (more retries and back-off before the chip gives up)."""
    burst_mean_s: float = 0.0
    """Mean duration of a burst (exponential); 0: the channel never bursts."""
    between_bursts_mean_s: float = 0.0
    """Mean time between bursts (exponential); 0: the channel never bursts."""

    @property
    def bursty(self) -> bool:
        return self.burst_mean_s > 0 and self.between_bursts_mean_s > 0

    def reply_delay_s(self, rng: np.random.Generator, *, bursting: bool = False) -> float:
        """One reply's delay in the good state (or in a burst); draws from `rng` only when there is a random part."""
        mean, cap = (
            (self.burst_delay_mean_extra_s, self.burst_delay_max_s)
            if bursting
            else (self.delay_mean_extra_s, self.delay_max_s)
        )
        if mean <= 0:
            return self.delay_min_s
        extra = float(rng.exponential(mean))
        return min(self.delay_min_s + extra, max(cap, self.delay_min_s))

    def state_loss_rate(self, *, bursting: bool) -> float:
        return self.burst_loss_rate if bursting else self.loss_rate


@dataclass
class LinkChannel:
    """Where one drone's two-state channel stands: in a burst or not, as of simulated `at_s`."""

    bursting: bool = False
    at_s: float = 0.0

    def advance(self, link: LinkParams, now_s: float, rng: np.random.Generator) -> bool:
        """Move the channel on to `now_s` (the exact two-state Markov transition over the elapsed time, so the
        statistics do not depend on how often it is asked); whether it is bursting then."""
        elapsed = now_s - self.at_s
        if not link.bursty or elapsed <= 0:
            return self.bursting
        self.at_s = now_s
        into, out = 1.0 / link.between_bursts_mean_s, 1.0 / link.burst_mean_s
        share = into / (into + out)
        settled = math.exp(-(into + out) * elapsed)
        p_bursting = share + (1.0 - share) * settled if self.bursting else share * (1.0 - settled)
        self.bursting = bool(rng.random() < p_bursting)
        return self.bursting


@dataclass
class DroneParams:
    takeoff_height_m: float = 0.8
    takeoff_speed_mps: float = 0.5
    spin_up_s: float = 1.0
    """Motors spin up before the climb starts (a real takeoff `ok` takes about 3-4 s)."""
    land_speed_mps: float = 0.5
    accel_mps2: float = 1.5
    overshoot_fraction: float = 0.04
    """Overshoot past the goal as a fraction of the move, capped by `overshoot_max_m`."""
    overshoot_max_m: float = 0.05
    settle_speed_mps: float = 0.2
    flight_endurance_s: float = 420.0
    """100 % -> 0 % in this much flight (about 7 minutes)."""
    idle_drain_pct_per_s: float = 0.01
    auto_land_s: float = 15.0
    """Hovering this long without a command, it lands itself: the Tello SDK 2.0 User Guide (Ryze, 2018), "Tello
    will land automatically if there is no command for 15 seconds". The gateway's keep-alive holds normal
    hovering drones up; an e-stopped drone gets none, so this backs the e-stop up when its link is gone."""
    forced_land_pct: int = 5
    takeoff_min_pct: int = 10
    ground_contact_m: float = 0.05
    """A stop below this height leaves the drone standing on the floor."""
    settle_natural_hz: float = 0.0
    """Natural frequency of the ringing about the goal after a `go`; 0: no ringing, the drone creeps back
    from its overshoot at `settle_speed_mps` and stops exactly on the goal."""
    settle_damping: float = 0.3
    """Damping ratio of that ringing (below 1: it crosses the goal again and again)."""
    cross_axis_fraction: float = 0.0
    """Standard deviation of the cross-axis error at the overshoot, as a fraction of the overshoot."""
    arrive_tolerance_m: float = 0.03
    """With ringing: the `ok` comes once the remaining swing about the goal is within this."""
    initial_yaw_deg: float = 0.0
    """True heading (world, counter-clockwise from +x) at which the drone stands before takeoff."""
    yaw_drift_dps: float = 0.0
    """Rate at which the true heading turns while flying, unseen by the drone."""
    hold_natural_hz: float = 1.0
    """Natural frequency of the position hold that pulls the drone back against a push or a sag."""
    hold_damping: float = 0.7
    """Damping ratio of that hold."""
    speed_sag_at_empty: float = 0.0
    """Share of the commanded speed lost at an empty battery (times depletion squared)."""
    hover_sag_at_empty_m: float = 0.0
    """Hover height lost at an empty battery (times depletion squared)."""
    load_drain_factor: float = 0.0
    """Drain at full load is (1 + this) times the hover drain."""
    hover_wander_horizontal_m: float = 0.0
    """Standard deviation, per horizontal axis, of the slow wander of a drone holding position by its own
    vision positioning system; unseen by the drone. 0: it holds exactly."""
    hover_wander_vertical_m: float = 0.0
    """The same, vertically."""
    hover_wander_tau_s: float = 5.0
    """Correlation time of that wander (an Ornstein-Uhlenbeck process)."""
    hover_wander_lag_s: float = 1.0
    """The drone follows its wander through a first-order lag of this time constant, so it moves smoothly."""
    move_scale_error: float = 0.0
    """Standard deviation of each `go`'s scale error: the drone flies the commanded vector times (1 + e),
    e drawn afresh per move (its optical-flow odometry misjudges distance); 0: exact."""
    command_latency_min_s: float = 0.0
    """A `go` starts at least this long after its datagram arrives (the Tello's own processing)."""
    command_latency_max_s: float = 0.0
    """... and at most this long (uniform in between; 0 for both: at once)."""
    link: LinkParams = field(default_factory=LinkParams)
    """The SDK link's own delays and losses."""


@dataclass
class DroneFaults:
    """Injectable faults; see the module docstring."""

    imu_drift_mps: float = 0.0
    link_lost: bool = False
    packet_loss_rate: float = 0.0
    reply_delay_s: float = 0.0


@dataclass
class _Segment:
    """Straight-line trapezoidal (or triangular) move from `start` to `end`."""

    start: np.ndarray
    end: np.ndarray
    speed_mps: float
    accel_mps2: float
    elapsed_s: float = 0.0

    def __post_init__(self) -> None:
        delta = self.end - self.start
        self.length_m = float(np.linalg.norm(delta))
        self.direction = delta / self.length_m if self.length_m > 0 else np.zeros(3)
        if self.length_m < self.speed_mps**2 / self.accel_mps2:
            self.peak_mps = math.sqrt(self.length_m * self.accel_mps2)
            self.duration_s = 2.0 * self.peak_mps / self.accel_mps2
        else:
            self.peak_mps = self.speed_mps
            self.duration_s = self.length_m / self.speed_mps + self.speed_mps / self.accel_mps2

    def _distance_and_speed(self, t: float) -> tuple[float, float]:
        a, v, total = self.accel_mps2, self.peak_mps, self.duration_s
        t = min(max(t, 0.0), total)
        t_acc = v / a
        if t < t_acc:
            return 0.5 * a * t * t, a * t
        if t > total - t_acc:
            left = total - t
            return self.length_m - 0.5 * a * left * left, a * left
        return 0.5 * a * t_acc * t_acc + v * (t - t_acc), v

    def advance(self, dt_s: float) -> tuple[np.ndarray, np.ndarray, bool]:
        """Position, velocity, and whether the segment has ended, after `dt_s` more seconds."""
        self.elapsed_s += dt_s
        distance, speed = self._distance_and_speed(self.elapsed_s)
        done = self.elapsed_s >= self.duration_s
        return self.start + self.direction * distance, self.direction * (0.0 if done else speed), done


@dataclass
class _Ringing:
    """The damped second-order settle about `goal`: offset e0 * h(t), h(0) = 1, h'(0) = 0."""

    goal: np.ndarray
    offset0: np.ndarray
    natural_hz: float
    damping: float
    tolerance_m: float
    elapsed_s: float = 0.0

    def __post_init__(self) -> None:
        self.omega = 2.0 * math.pi * self.natural_hz
        self.zeta = min(max(self.damping, 1e-3), 0.999)
        self.omega_d = self.omega * math.sqrt(1.0 - self.zeta**2)
        amplitude = float(np.linalg.norm(self.offset0)) * self.omega / self.omega_d
        decay = self.zeta * self.omega
        self.arrive_s = math.log(amplitude / self.tolerance_m) / decay if amplitude > self.tolerance_m > 0 else 0.0
        # Below a tenth of a millimetre the swing is dropped: the drone simply sits on its goal.
        self.end_s = math.log(amplitude / 1e-4) / decay if amplitude > 1e-4 else 0.0

    def advance(self, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
        self.elapsed_s += dt_s
        t = self.elapsed_s
        envelope = math.exp(-self.zeta * self.omega * t)
        sin, cos = math.sin(self.omega_d * t), math.cos(self.omega_d * t)
        h = envelope * (cos + self.zeta * self.omega / self.omega_d * sin)
        dh = -envelope * sin * self.omega**2 / self.omega_d
        return self.goal + self.offset0 * h, self.offset0 * dh

    @property
    def arrived(self) -> bool:
        return self.elapsed_s >= self.arrive_s

    @property
    def over(self) -> bool:
        return self.elapsed_s >= self.end_s


@dataclass
class TelloDrone:
    """One Tello Talent in the world frame. Thread safety is the caller's: hold the world lock."""

    drone_id: str
    start_position_m: tuple[float, float, float]
    rng: np.random.Generator
    floor_z_m: float = -1.0
    params: DroneParams = field(default_factory=DroneParams)
    faults: DroneFaults = field(default_factory=DroneFaults)

    def __post_init__(self) -> None:
        # The drone's own estimate (what its IMU integrates) and the drift it cannot see, kept apart.
        self._nominal = np.array(self.start_position_m, dtype=float)
        self._nominal[2] = max(self._nominal[2], self.floor_z_m)
        self._drift_offset = np.zeros(3)
        self._velocity = np.zeros(3)
        self._drift_velocity = np.zeros(3)
        self._land_replies = False
        self._segments: deque[_Segment] = deque()
        self._spin_up_left_s = 0.0
        self._replies: deque[str] = deque()
        self.mode: Mode = "landed"
        self.sdk_mode = False
        self.battery_pct_exact = 100.0
        self.time_s = 0.0
        self.flight_time_s = 0.0
        self.idle_since_s = 0.0
        self.commanded_speed_cmps = 100
        self.auto_landings = 0
        self.crashed_on: str | None = None
        """What the drone hit, once it has crashed (`crash`); None while it has not."""
        self.yaw_rad = math.radians(self.params.initial_yaw_deg)
        self._ringing: _Ringing | None = None
        # Displacement from where the controller holds the drone (pushes, battery sag); it sees it and
        # pulls back. Only drones with such effects switch it on, so an ideal drone's arithmetic is untouched.
        self._held = self.params.hover_sag_at_empty_m > 0
        self._hold_offset = np.zeros(3)
        self._hold_velocity = np.zeros(3)
        self._push: np.ndarray | None = None
        self._last_push_mps2 = 0.0
        self.link_channel = LinkChannel()
        """Where this drone's Wi-Fi channel stands (`link_loss_rate`, `link_reply_delay_s`)."""
        # A `go` waiting out the drone's own processing: its body-frame vector (m) and speed (cm/s).
        self._pending_go: tuple[np.ndarray, int] | None = None
        self._latency_left_s = 0.0
        # The hover wander, folded into the unseen drift offset as it moves; only wandering drones draw for it.
        p = self.params
        self._wanders = p.hover_wander_horizontal_m > 0 or p.hover_wander_vertical_m > 0
        self._wander_rng = np.random.default_rng(self.rng.integers(2**32)) if self._wanders else None
        self._wander_goal = np.zeros(3)
        self._wander = np.zeros(3)
        self._wander_velocity = np.zeros(3)

    # --- DroneBody -------------------------------------------------------------------------------
    @property
    def position_m(self) -> np.ndarray:
        if self._held:
            return self._nominal + self._drift_offset + self._hold_offset
        return self._nominal + self._drift_offset

    @property
    def velocity_mps(self) -> np.ndarray:
        drift = self._drift_velocity + self._wander_velocity if self.flying else np.zeros(3)
        if self._held:
            return self._velocity + drift + self._hold_velocity
        return self._velocity + drift

    @property
    def orientation_xyzw(self) -> tuple[float, float, float, float]:
        """The true heading about the world's z (up), as the mocap sees it."""
        if self.yaw_rad == 0.0:
            return (0.0, 0.0, 0.0, 1.0)
        return (0.0, 0.0, math.sin(self.yaw_rad / 2.0), math.cos(self.yaw_rad / 2.0))

    # --- what the SDK reads ----------------------------------------------------------------------
    @property
    def busy(self) -> bool:
        return self.mode in BUSY_MODES

    @property
    def flying(self) -> bool:
        return self.mode in FLYING_MODES

    @property
    def battery_pct(self) -> int:
        return max(0, min(100, math.ceil(self.battery_pct_exact)))

    @battery_pct.setter
    def battery_pct(self, value: float) -> None:
        self.battery_pct_exact = float(value)

    @property
    def height_m(self) -> float:
        """Above the floor (the takeoff point), as the Tello's `h` and `height?` report it."""
        if self._held:
            return float(self._nominal[2] + self._drift_offset[2] + self._hold_offset[2] - self.floor_z_m)
        return float(self._nominal[2] + self._drift_offset[2] - self.floor_z_m)

    @property
    def depletion(self) -> float:
        """0 on a full battery, 1 on an empty one."""
        return 1.0 - self.battery_pct_exact / 100.0

    @property
    def reported_velocity_mps(self) -> np.ndarray:
        """What the drone believes: its commanded motion, blind to the IMU drift, in its own axes (it does not
        know its heading has turned, so those are its body axes)."""
        if self.yaw_rad != 0.0:
            return _yaw_matrix(self.yaw_rad).T @ self._velocity
        return self._velocity.copy()

    def push(self, accel_mps2: np.ndarray) -> None:
        """An external acceleration (world frame) acting over the next `step` only (e.g. a rotor wake)."""
        accel = np.asarray(accel_mps2, dtype=float)
        self._push = accel if self._push is None else self._push + accel
        self._held = True

    def link_loss_rate(self) -> float:
        """Chance that a datagram to or from the drone is lost on its link now (the channel's state at the
        drone's simulated time), without the fault's loss."""
        link = self.params.link
        return link.state_loss_rate(bursting=self.link_channel.advance(link, self.time_s, self.rng))

    def link_reply_delay_s(self) -> float:
        """One reply's delay on its link now, without the fault's delay."""
        link = self.params.link
        return link.reply_delay_s(self.rng, bursting=self.link_channel.advance(link, self.time_s, self.rng))

    def take_replies(self) -> list[str]:
        """Replies of finished motions, oldest first (the front-end sends them)."""
        replies = list(self._replies)
        self._replies.clear()
        return replies

    # --- commands --------------------------------------------------------------------------------
    def heard_command(self) -> None:
        """Any command resets the auto-land timer."""
        self.idle_since_s = self.time_s

    def takeoff(self) -> None:
        if self.flying:
            raise DroneRefusedError("error")
        if self.crashed_on is not None:
            raise DroneRefusedError(CRASHED_TAKEOFF_REPLY)
        if self.battery_pct < self.params.takeoff_min_pct:
            raise DroneRefusedError("error motor stop")
        goal = self._nominal.copy()
        goal[2] = self.floor_z_m + self.params.takeoff_height_m
        self._segments = deque([_Segment(self._nominal.copy(), goal, self.params.takeoff_speed_mps, 1.0)])
        self._spin_up_left_s = self.params.spin_up_s
        self._wander_goal, self._wander, self._wander_velocity = np.zeros(3), np.zeros(3), np.zeros(3)
        self.mode = "taking_off"

    def go(self, x_cm: int, y_cm: int, z_cm: int, speed_cmps: int) -> None:
        if not self.flying:
            raise DroneRefusedError("error motor stop")
        delta = np.array([x_cm, y_cm, z_cm], dtype=float) / 100.0
        p = self.params
        if p.command_latency_max_s > 0:
            # The move starts once the drone has processed it; the last move's swing goes on meanwhile.
            self._pending_go = (delta, speed_cmps)
            self._latency_left_s = float(self.rng.uniform(p.command_latency_min_s, p.command_latency_max_s))
            self.commanded_speed_cmps = speed_cmps
            self.mode = "moving"
            return
        self._start_go(delta, speed_cmps)

    def _start_go(self, delta: np.ndarray, speed_cmps: int) -> None:
        if self.params.move_scale_error > 0:
            delta = delta * (1.0 + self.params.move_scale_error * float(self.rng.normal()))
        if self.yaw_rad != 0.0:
            delta = _yaw_matrix(self.yaw_rad) @ delta
        self._ringing = None
        start = self._nominal.copy()
        goal = start + delta
        length = float(np.linalg.norm(delta))
        overshoot = min(self.params.overshoot_fraction * length, self.params.overshoot_max_m)
        speed = speed_cmps / 100.0
        if self.params.speed_sag_at_empty > 0:
            speed *= 1.0 - self.params.speed_sag_at_empty * self.depletion**2
        if self.params.settle_natural_hz > 0 and length > 0:
            direction = delta / length
            across = _across(direction) * self.params.cross_axis_fraction * float(self.rng.normal())
            offset = (direction + across) * overshoot
            self._segments = deque([_Segment(start, goal + offset, speed, self.params.accel_mps2)])
            if overshoot > 0:
                p = self.params
                self._ringing = _Ringing(goal, offset, p.settle_natural_hz, p.settle_damping, p.arrive_tolerance_m)
        else:
            past = goal + delta / length * overshoot if length > 0 else goal
            self._segments = deque([_Segment(start, past, speed, self.params.accel_mps2)])
            if overshoot > 0:
                settle = min(self.params.settle_speed_mps, speed)
                self._segments.append(_Segment(past, goal, settle, self.params.accel_mps2))
        self.commanded_speed_cmps = speed_cmps
        self.mode = "moving"

    def stop(self) -> None:
        """Hover where it is, at any time in flight; a running motion ends without its `ok`."""
        if not self.flying:
            return
        self._segments.clear()
        self._ringing = None
        self._pending_go = None
        self._spin_up_left_s = 0.0
        self._velocity = np.zeros(3)
        self.mode = "hovering" if self.height_m > self.params.ground_contact_m else "landed"
        self.idle_since_s = self.time_s

    def land(self) -> None:
        if not self.flying:
            raise DroneRefusedError("error")
        self._start_landing(reply=True)

    def emergency(self) -> None:
        """Motors off at once: the drone falls to the floor."""
        self._segments.clear()
        self._ringing = None
        self._pending_go = None
        self._fold_hold()
        if self.flying:
            self.mode = "falling"
            self._velocity = np.zeros(3)

    def crash(self, what: str) -> None:
        """A prop strike on `what` (`sim.collision`): the motors stop at once and the drone falls, as in
        `emergency`; a running motion ends without its `ok`. It stays down for the rest of the test: a takeoff
        is refused with CRASHED_TAKEOFF_REPLY, while its Wi-Fi keeps answering and streaming state (h 0)."""
        if self.crashed_on is None:
            self.crashed_on = what
        self.emergency()

    # --- physics ---------------------------------------------------------------------------------
    def step(self, dt_s: float) -> None:
        self.time_s += dt_s
        self._drain_battery(dt_s)
        if self.mode == "falling":
            self._fall(dt_s)
            return
        if self.flying:
            self.flight_time_s += dt_s
            self._drift_offset += self._drift_velocity * dt_s
            if self.params.yaw_drift_dps != 0.0:
                self.yaw_rad = _wrap(self.yaw_rad + math.radians(self.params.yaw_drift_dps) * dt_s)
        if self._held:
            self._step_hold(dt_s)
        if self._wanders and self.mode in ("hovering", "moving"):
            self._step_wander(dt_s)
        else:
            # Landing, on the floor or falling the drone no longer wanders: its velocity has none of it.
            self._wander_velocity = np.zeros(3)
        if self.mode in BUSY_MODES:
            self._follow_segments(dt_s)
        elif self.mode == "hovering":
            if self._ringing is not None:
                self._ring(dt_s)
            self._check_self_landing()
        # The floor stops whatever the drone believes.
        below = self.floor_z_m - (self._nominal[2] + self._drift_offset[2])
        if self._held:
            below -= self._hold_offset[2]
            if below > 0 and self._hold_offset[2] < 0:
                lift = min(below, -self._hold_offset[2])
                self._hold_offset[2] += lift
                self._hold_velocity[2] = max(self._hold_velocity[2], 0.0)
                below -= lift
        if below > 0:
            self._drift_offset[2] += below

    def _step_hold(self, dt_s: float) -> None:
        push, self._push = self._push, None
        self._last_push_mps2 = math.hypot(*push) if push is not None else 0.0
        if self.mode not in ("taking_off", "hovering", "moving"):
            return
        p = self.params
        omega = 2.0 * math.pi * p.hold_natural_hz
        accel = -2.0 * p.hold_damping * omega * self._hold_velocity - omega**2 * self._hold_offset
        accel[2] -= omega**2 * p.hover_sag_at_empty_m * self.depletion**2
        if push is not None:
            accel += push
        # Semi-implicit Euler: stable for omega * dt < 2, i.e. any sane hold at the lab's 10-20 ms steps.
        self._hold_velocity = self._hold_velocity + accel * dt_s
        self._hold_offset = self._hold_offset + self._hold_velocity * dt_s

    def _step_wander(self, dt_s: float) -> None:
        """Exact Ornstein-Uhlenbeck steps of the wander's goal (statistics independent of the step size), and
        the drone's lagged follow of it, added to the offset it cannot see."""
        p, rng = self.params, self._wander_rng
        assert rng is not None
        keep = math.exp(-dt_s / p.hover_wander_tau_s)
        sigma = np.array([p.hover_wander_horizontal_m, p.hover_wander_horizontal_m, p.hover_wander_vertical_m])
        self._wander_goal = self._wander_goal * keep + math.sqrt(1.0 - keep * keep) * sigma * rng.normal(size=3)
        move = (self._wander_goal - self._wander) * (1.0 - math.exp(-dt_s / p.hover_wander_lag_s))
        self._wander = self._wander + move
        self._drift_offset += move
        self._wander_velocity = move / dt_s

    def _ring(self, dt_s: float) -> None:
        ringing = self._ringing
        assert ringing is not None
        self._nominal, self._velocity = ringing.advance(dt_s)
        if ringing.over:
            self._nominal, self._velocity = ringing.goal.copy(), np.zeros(3)
            self._ringing = None

    def _drain_battery(self, dt_s: float) -> None:
        rate = 100.0 / self.params.flight_endurance_s if self.flying else self.params.idle_drain_pct_per_s
        if self.flying and self.params.load_drain_factor > 0:
            rate *= 1.0 + self.params.load_drain_factor * self.load
        self.battery_pct_exact = max(0.0, self.battery_pct_exact - rate * dt_s)

    @property
    def load(self) -> float:
        """0 in a still hover, 1 at the SDK's top speed (or fighting a push of 1 g); may exceed 1."""
        return math.hypot(*self._velocity) / SDK_MAX_SPEED_MPS + self._last_push_mps2 / GRAVITY_MPS2

    def _follow_segments(self, dt_s: float) -> None:
        if self._pending_go is not None:
            if self._ringing is not None:
                self._ring(dt_s)
            self._latency_left_s -= dt_s
            if self._latency_left_s <= 0:
                delta, speed_cmps = self._pending_go
                self._pending_go = None
                self._start_go(delta, speed_cmps)
            return
        if self._spin_up_left_s > 0:
            self._spin_up_left_s -= dt_s
            return
        if not self._segments and self._ringing is None:
            self._finish_motion()
            return
        if self._segments:
            position, velocity, done = self._segments[0].advance(dt_s)
            self._nominal = position
            self._velocity = velocity
            if done:
                self._segments.popleft()
                if not self._segments and self._ringing is None:
                    self._finish_motion()
            return
        self._ring(dt_s)
        if self._ringing is None or self._ringing.arrived:
            self._finish_motion(keep_velocity=self._ringing is not None)

    def _finish_motion(self, *, keep_velocity: bool = False) -> None:
        finished = self.mode
        if not keep_velocity:
            self._velocity = np.zeros(3)
        self.idle_since_s = self.time_s
        if finished == "landing":
            self.mode = "landed"
            self._drift_velocity = np.zeros(3)
            # On the floor, whatever drift the descent picked up: the gear stands on it.
            self._drift_offset[2] = 0.0
            self._nominal[2] = self.floor_z_m
            if self._land_replies:
                self._replies.append("ok")
            return
        self.mode = "hovering"
        self._add_drift()
        self._replies.append("ok")

    def _add_drift(self) -> None:
        sigma = self.faults.imu_drift_mps
        if sigma > 0:
            self._drift_velocity = self._drift_velocity + self.rng.normal(0.0, sigma, 3) * np.array([1.0, 1.0, 1 / 3])

    def _check_self_landing(self) -> None:
        if self.battery_pct <= self.params.forced_land_pct:
            self._start_landing(reply=False)
        elif self.time_s - self.idle_since_s >= self.params.auto_land_s:
            self.auto_landings += 1
            self._start_landing(reply=False)

    def _start_landing(self, *, reply: bool) -> None:
        # The drone lands to the floor under its true position: the landing gear finds the floor.
        self._nominal[2] += self._drift_offset[2]
        self._drift_offset[2] = 0.0
        self._ringing = None
        self._pending_go = None
        self._fold_hold()
        goal = self._nominal.copy()
        goal[2] = self.floor_z_m
        self._segments = deque([_Segment(self._nominal.copy(), goal, self.params.land_speed_mps, 1.0)])
        self._spin_up_left_s = 0.0
        self.mode = "landing"
        self._land_replies = reply

    def _fold_hold(self) -> None:
        """Hand the hold's displacement to the plain position: a landing or a fall starts from where it is."""
        if self._held:
            self._nominal += self._hold_offset
            self._hold_offset = np.zeros(3)
            self._hold_velocity = np.zeros(3)

    def _fall(self, dt_s: float) -> None:
        self._velocity = self._velocity + np.array([0.0, 0.0, -GRAVITY_MPS2]) * dt_s
        self._nominal += self._velocity * dt_s
        if self._nominal[2] + self._drift_offset[2] <= self.floor_z_m:
            self._nominal[2] = self.floor_z_m - self._drift_offset[2]
            self._velocity = np.zeros(3)
            self._drift_velocity = np.zeros(3)
            self.mode = "landed"


@dataclass
class Downwash:
    """The rotor wake of every flying drone pushes down (and jostles sideways) any flying drone below it.

    A `sim.world.World` interaction: `World(downwash=Downwash(rng))` calls `apply` once a step, before
    the drones move, with the positions at the start of the step. The wake of a drone is a cone below it:
    radius `radius_m + spread * depth`, down to `depth_m`; inside it the push downwards is
    `peak_accel_mps2 * exp(-depth / decay_m) * (1 - r / radius)^2`, so it is strongest straight under a
    close drone. Sideways, the wake's turbulence adds a push of `jostle_ratio` times the downward push
    times a unit-variance gust per axis, correlated over `jostle_tau_s` (exact Ornstein-Uhlenbeck steps,
    so its statistics do not depend on the step size). Pure and deterministic given `rng`.
    """

    rng: np.random.Generator
    peak_accel_mps2: float = 4.0
    """Downward push just under a drone, on the wake's axis."""
    decay_m: float = 0.6
    """Depth over which the wake's push falls by a factor e."""
    radius_m: float = 0.2
    """Wake radius just under the drone."""
    spread: float = 0.15
    """Growth of the wake radius per metre of depth."""
    depth_m: float = 2.0
    """No push from a drone further above than this."""
    jostle_ratio: float = 0.5
    """Sideways gust strength as a share of the downward push."""
    jostle_tau_s: float = 0.3
    """Correlation time of the sideways gusts."""
    _gusts: dict[str, np.ndarray] = field(default_factory=dict, init=False, repr=False)

    def accel_below(self, above_m: np.ndarray, below_m: np.ndarray) -> float:
        """Downward push (m/s^2, >= 0) of the wake of a drone at `above_m` on a drone at `below_m`."""
        depth = float(above_m[2] - below_m[2])
        if depth <= 0.0 or depth > self.depth_m:
            return 0.0
        radius = self.radius_m + self.spread * depth
        r = math.hypot(float(above_m[0] - below_m[0]), float(above_m[1] - below_m[1]))
        if r >= radius:
            return 0.0
        return self.peak_accel_mps2 * math.exp(-depth / self.decay_m) * (1.0 - r / radius) ** 2

    def apply(self, drones: Mapping[str, Any], dt_s: float) -> None:
        flying = [(k, d) for k, d in sorted(drones.items()) if isinstance(d, TelloDrone) and d.flying]
        positions = {k: d.position_m for k, d in flying}
        for drone_id, drone in flying:
            down = sum(self.accel_below(positions[j], positions[drone_id]) for j, _ in flying if j != drone_id)
            if down <= 0.0:
                self._gusts.pop(drone_id, None)
                continue
            gust = self._gust(drone_id, dt_s)
            sideways = self.jostle_ratio * down * gust
            drone.push(np.array([sideways[0], sideways[1], -down]))

    def _gust(self, drone_id: str, dt_s: float) -> np.ndarray:
        previous = self._gusts.get(drone_id)
        if previous is None:
            gust = self.rng.normal(0.0, 1.0, 2)
        else:
            keep = math.exp(-dt_s / self.jostle_tau_s)
            gust = previous * keep + math.sqrt(1.0 - keep * keep) * self.rng.normal(0.0, 1.0, 2)
        self._gusts[drone_id] = gust
        return gust


TELLO_TALENT_HOVER_S = 13 * 60.0
"""The Tello Talent's rated flight time (Ryze/DJI specifications: 13 min, 1100 mAh 3.8 V pack)."""


LAB_TELLOS_ON_ACCESS_POINT = 3
"""The campaign's Tellos share one access point (Table 2's three chasers)."""
TELLO_HOVER_ACCURACY_HORIZONTAL_M = 0.3
"""Tello data sheet: hover accuracy +-0.3 m horizontally with the vision positioning system."""
TELLO_HOVER_ACCURACY_VERTICAL_M = 0.1
"""Tello data sheet: hover accuracy +-0.1 m vertically."""


def lab_link_params(tellos_on_access_point: int = LAB_TELLOS_ON_ACCESS_POINT) -> LinkParams:
    """The lab's Wi-Fi link to one Tello among `tellos_on_access_point` on one access point (see `LinkParams`
    and the table in `lab_drone_params`).

    Contention: every station on the access point competes for the same air time (802.11 DCF: the chance
    that a frame collides, and the back-off before it goes, grow with the number of stations, Bianchi 2000),
    so the good state's loss and mean extra delay, and how often bursts come, scale with the number of
    Tellos, from the lab's three (2 % loss, 20 ms + Exp(40 ms), a burst every 10 s on average).
    """
    if tellos_on_access_point < 1:
        raise ValueError(f"Expected at least one Tello on the access point, got {tellos_on_access_point}")
    share = tellos_on_access_point / LAB_TELLOS_ON_ACCESS_POINT
    return LinkParams(
        loss_rate=min(0.02 * share, 0.5),
        delay_min_s=0.02,
        delay_mean_extra_s=0.04 * share,
        delay_max_s=0.25,
        burst_loss_rate=0.5,
        burst_delay_mean_extra_s=0.15,
        burst_delay_max_s=1.0,
        burst_mean_s=0.3,
        between_bursts_mean_s=10.0 / share,
    )


def lab_drone_params(rng: np.random.Generator, **overrides: Any) -> DroneParams:
    """One real Tello Talent in the ORION lab, drawn from `rng` (each drone flies differently).

    `overrides` are `DroneParams` fields set as given (e.g. `takeoff_height_m`); the draws happen first
    and always in the same order, so the same `rng` state gives the same drone whatever is overridden.

    | parameter | lab value | source |
    | overshoot_fraction | U(0.10, 0.30) of the move | paper "Drone Overshoot": overshoot that turns into
    |   | (2-6 cm on its 20 cm moves) | oscillation; Tello hover accuracy +-0.1 m vertical, +-0.3 m horizontal |
    | overshoot_max_m | 0.15 m | judgment: half the horizontal hover accuracy |
    | settle_natural_hz | U(0.6, 1.0) Hz | judgment: a small quad's position loop rings at about 1 Hz |
    | settle_damping | U(0.15, 0.35) | paper: "oscillation motion"; crosses the goal 2-4 times |
    | cross_axis_fraction | U(0.2, 0.5) | judgment: a lateral wobble a fraction of the overshoot |
    | arrive_tolerance_m | 0.03 m | judgment: a few cm, inside the +-0.1 m hover accuracy; `ok` comes mid-ring |
    | initial_yaw_deg | N(0, 3 deg) | an operator setting drones down by eye |
    | yaw_drift_dps | N(0, 0.05 deg/s) | the Tello has no compass: gyro-only heading, ~3 deg/min |
    | hold_natural_hz, hold_damping | 0.8 Hz, 0.6 | judgment: a softer loop than the goal-seeking one |
    | flight_endurance_s | 780 s x U(0.8, 1.0) | 13 min rated (Tello Talent spec), lab packs 0-20 % worn |
    | load_drain_factor | 0.5 | judgment: stop-and-go flying at ~0.5 m/s gives 8-10 min, not 13 |
    | speed_sag_at_empty | 0.3 | judgment: about -7 % at half charge, -20 % near forced landing |
    | hover_sag_at_empty_m | 0.12 m | judgment: about 3 cm low at half charge, 8 cm near forced landing |
    | hover_wander_horizontal_m, _vertical_m | 0.15 m, 0.05 m (std) | Tello data sheet hover accuracy
    |   | over tau 5 s, followed with a 1 s lag | +-0.3 m horizontal, +-0.1 m vertical (VPS) read as 2 sigma |
    | move_scale_error | 3 % (std, per move) | judgment: optical-flow odometry scaled by the ToF height |
    | command_latency | U(30, 100) ms before a `go` starts | judgment: the Tello's own command processing |
    | link (`lab_link_params`, 3 Tellos on one access point) | good: 2 % loss each way, | 2.4 GHz station mode |
    |   | 20 ms + Exp(40 ms) <= 250 ms; bursts every 10 s, | with the drones and the mocap on one band; |
    |   | 0.3 s long, 50 % loss, 20 ms + Exp(150 ms) <= 1 s | Gilbert-Elliott channel, contention per Bianchi |
    """
    drawn = DroneParams(
        overshoot_fraction=float(rng.uniform(0.10, 0.30)),
        overshoot_max_m=0.15,
        settle_natural_hz=float(rng.uniform(0.6, 1.0)),
        settle_damping=float(rng.uniform(0.15, 0.35)),
        cross_axis_fraction=float(rng.uniform(0.2, 0.5)),
        arrive_tolerance_m=0.03,
        initial_yaw_deg=float(rng.normal(0.0, 3.0)),
        yaw_drift_dps=float(rng.normal(0.0, 0.05)),
        hold_natural_hz=0.8,
        hold_damping=0.6,
        flight_endurance_s=TELLO_TALENT_HOVER_S * float(rng.uniform(0.8, 1.0)),
        load_drain_factor=0.5,
        speed_sag_at_empty=0.3,
        hover_sag_at_empty_m=0.12,
        hover_wander_horizontal_m=TELLO_HOVER_ACCURACY_HORIZONTAL_M / 2.0,
        hover_wander_vertical_m=TELLO_HOVER_ACCURACY_VERTICAL_M / 2.0,
        hover_wander_tau_s=5.0,
        hover_wander_lag_s=1.0,
        move_scale_error=0.03,
        command_latency_min_s=0.03,
        command_latency_max_s=0.1,
        link=lab_link_params(),
    )
    return replace(drawn, **overrides)


def _yaw_matrix(yaw_rad: float) -> np.ndarray:
    """Body -> world for a heading `yaw_rad` about the world's z (up)."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _wrap(angle_rad: float) -> float:
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def _across(direction: np.ndarray) -> np.ndarray:
    """A unit vector square to a move: horizontal for any move with a horizontal part, else x."""
    horizontal = np.array([-direction[1], direction[0], 0.0])
    norm = float(np.linalg.norm(horizontal))
    return horizontal / norm if norm > 1e-9 else np.array([1.0, 0.0, 0.0])
