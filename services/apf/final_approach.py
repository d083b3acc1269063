"""The final approach: from near a free docking port, measured moves in to a stand-off off its face.

The paper's field sums every attractive node (the inflated body points, their mirror images, the ports)
and flies minimum moves of 20 cm: it brings a chaser near the body, but its equilibrium lies where the
pulls of all those nodes balance, and a chaser rarely comes within 0.3 m of a face centre (the newer
checker's range) before the field is too weak for a minimum move. Under full guidance, a chaser within
`range_m` of a free port, on the port's outward side and inside the cone `cone_deg` about its normal,
stops flying the field and makes the approach a docking rig would: to the approach point `approach_m`
out along the port's normal, then, once the stand-off point (`standoff_m` off the face) is within
`last_leg_m`, in to it in one move at `last_leg_speed_cmps`. There the docking check (a chaser within
r_dock of the face port) freezes every chaser and counts while it hovers.

The last leg is short because a Tello overshoots a move by 10-30 % of its length (the paper's "Drone
Overshoot"): 0.45 m in ends at most 0.14 m past the stand-off point, which for a 0.28 m stand-off leaves
the guarded 18 cm frame (half 9 cm) short of the face even where the estimate puts the face a few cm
off. Inside the cone the straight way to the stand-off point stays in front of the docking face; the
solar arrays stand beside it, behind its plane. The panel guard judges these moves as it judges the
field's, with the body's clearance at `body_clearance_m` and keep-out points on the chaser itself
(`own_image_m`) ignored. Fixed ports only: with moving ports, ports.PortPlanner already flies each chaser
in along its port's normal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from schemas.tello import GO_MIN_MOVE_CM
from services.apf.departures import segment_distances
from services.apf.integrate import go_axes_cm


class FinalApproachSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """The last metre to a docking port (`guidance = "full"`, fixed ports)."""

    enabled: bool = True
    """Fly the final approach near a free port; False: the paper's field all the way (off under
    `guidance = "paper"` whatever this says)."""
    range_m: Annotated[float, Meta(gt=0.0, le=5.0)] = 1.0
    """A chaser this close to a free port's face centre, on its outward side, flies the final approach."""
    cone_deg: Annotated[float, Meta(gt=0.0, lt=90.0)] = 45.0
    """...and within this angle of the port's outward normal: wider than this, the way in would pass the
    solar arrays, which stand beside the docking faces."""
    approach_m: Annotated[float, Meta(gt=0.0, le=2.0)] = 0.6
    """The approach point stands this far out from the face along the port's normal: beyond the paper's
    0.5 m docking range, so the check does not freeze a chaser on its way there. The last leg in still
    crosses that range, and under the paper preset the check may dock a chaser during it, short of its
    stand-off (the newer preset's 0.3 m lies inside the stand-off's reach)."""
    standoff_m: Annotated[float, Meta(gt=0.0, le=1.0)] = 0.28
    """The chaser's centre stops this far off the face as guidance estimates it: the guarded Tello's half
    length (9 cm), the worst overshoot of the last leg (30 % of `last_leg_m`) and the estimate's own
    error (the lab's centroid sits up to 5 cm off, towards the camera)."""
    last_leg_m: Annotated[float, Meta(gt=0.0, le=1.0)] = 0.45
    """A chaser this close to its stand-off point flies there in one move; farther out it first flies to
    the approach point (0.32 m out from the stand-off point; the rest is room for the approach leg's miss,
    a minimum move scaled up from a shorter one among it). Its worst overshoot, 30 % of 0.45 m, still leaves
    the frame 5 cm off the face at the stand-off."""
    hold_m: Annotated[float, Meta(gt=0.0, le=1.0)] = 0.05
    """This close to its stand-off point a chaser holds (no command). Farther, but nearer than a Tello's
    20 cm minimum move, it backs out to the approach point and comes in again: the minimum move itself
    would end past the point, towards the face."""
    body_clearance_m: Annotated[float, Meta(ge=0.0, le=1.0)] = 0.12
    """The panel guard's clearance to the body for a chaser on its final approach or docking (its own
    `body_clearance_m` for every other): the guarded Tello's half length (9 cm) and 3 cm."""
    own_image_m: Annotated[float, Meta(ge=0.0, le=1.0)] = 0.15
    """Keep-out points this close to a chaser on its final approach are taken for the chaser itself: in
    front of the face, between it and the camera, the chaser covers part of the body and the panels'
    roots in the image, and detections there carry its depth, so their faces put keep-out points on it,
    which the guard would then flee. The guarded Tello's half-diagonal (0.13 m) and the depth error."""
    separation_m: Annotated[float, Meta(ge=0.0, le=5.0)] = 0.5
    """A leg passing nearer than this to another flying chaser is not flown (the field, which pushes
    chasers apart, flies that cycle): the legs ignore the other chasers, the field does not. Twice the
    25 cm at which two guarded Tellos' rotors meet."""
    speed_cmps: Annotated[int, Meta(ge=10, le=100)] = 40
    """The speed of the leg to the approach point."""
    last_leg_speed_cmps: Annotated[int, Meta(ge=10, le=100)] = 15
    """The speed of the last leg in: below the 0.2 m/s at which a docking fixture still captures a
    touching drone instead of being struck (the simulated lab's `sim.collision` figure, a judgment), so an
    overshoot onto the face at the port is a dock, not a crash."""

    def __post_init__(self) -> None:
        if self.body_clearance_m >= self.standoff_m:
            raise ValueError(
                f"Expected body_clearance_m < standoff_m, got {self.body_clearance_m} and {self.standoff_m}"
                " - at FinalApproachSettings"
            )
        if self.standoff_m >= self.approach_m:
            raise ValueError(
                f"Expected standoff_m < approach_m, got {self.standoff_m} and {self.approach_m}"
                " - at FinalApproachSettings"
            )


@dataclass(frozen=True)
class Leg:
    """One chaser's final approach this cycle: a Go (body axes, cm, speed), or a hold (`go` None)."""

    port: int
    goal_m: np.ndarray
    """(3,) APF: where this leg ends."""
    go: tuple[int, int, int, int] | None


def plan_leg(
    position_m: np.ndarray,
    yaw_rad: float,
    ports_m: np.ndarray,
    normals: np.ndarray,
    free: list[bool],
    settings: FinalApproachSettings,
    others_m: np.ndarray | None = None,
    hold_within_m: float = float("inf"),
) -> Leg | None:
    """The final-approach leg of a chaser at `position_m` (APF) with heading `yaw_rad`, towards the nearest
    free port whose approach region it is in; None: it is in none, or its leg would pass within
    separation_m of another flying chaser (`others_m` (K, 3)), and the field flies it. It holds only within
    `hold_within_m` of the port (the docking check's range): held beyond it, nothing would ever dock it."""
    position = np.asarray(position_m, dtype=np.float64).reshape(3)
    if not np.isfinite(position).all() or not math.isfinite(yaw_rad):
        return None
    cone = math.cos(math.radians(settings.cone_deg))
    best: tuple[float, int] | None = None
    for port, (center, normal) in enumerate(zip(ports_m, normals, strict=True)):
        if not free[port]:
            continue
        offset = position - center
        distance = float(np.linalg.norm(offset))
        if distance > settings.range_m or distance == 0.0:
            continue
        if float(offset @ normal) < cone * distance:
            continue
        if best is None or distance < best[0]:
            best = (distance, port)
    if best is None:
        return None
    port = best[1]
    center, normal = np.asarray(ports_m[port], dtype=np.float64), np.asarray(normals[port], dtype=np.float64)
    docked_at = center + normal * settings.standoff_m
    approach_at = center + normal * settings.approach_m
    short_m = float(np.linalg.norm(docked_at - position))
    if short_m < settings.hold_m and float(np.linalg.norm(position - center)) < hold_within_m:
        return Leg(port, docked_at, None)
    # Short of the stand-off point by less than a Tello's minimum move (or held out of the check's range):
    # that move, scaled up, would end past the point towards the face, so back out and come in again.
    near = GO_MIN_MOVE_CM / 100.0 <= short_m <= settings.last_leg_m
    goal = docked_at if near else approach_at
    move = goal - position
    others = np.zeros((0, 3)) if others_m is None else np.asarray(others_m, dtype=np.float64).reshape(-1, 3)
    others = others[np.isfinite(others).all(axis=1)]
    if len(others) and float(segment_distances(position, move, others).min()) < settings.separation_m:
        return None
    x, y, z = go_axes_cm(yaw_rad, move)
    return Leg(port, goal, (x, y, z, settings.last_leg_speed_cmps if near else settings.speed_cmps))


__all__ = ["FinalApproachSettings", "Leg", "plan_leg"]
