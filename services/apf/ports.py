"""Docking ports on the body's faces that move with the estimated attitude, and each chaser's way in.

The paper's ports are the two body face centres on the APF x axis: right for a target that only yaws
about a vertical axis through them... and only while it has not turned. With a valid motion estimate
(`motion.MotionTracker`) from enough cameras, the ports are the faces' centres of the body as it will be
when the command lands: the primary pair on the body's +-x faces, the arm roots on +-y
(ModelSettings.arm_root_ports), each moved out by the model's inflation like every other node, with
its outward normal. One camera keeps the paper's fixed ports (`PortSettings.min_cameras`): its
unseen side is mirrored, not measured, and the Table 2 runs are what the paper flew.

Each chaser then flies to its own port (`PortPlanner`): first to the approach node out along the port's
normal (standoff_m beyond the port, moving with the body), then, once it is there and the port's
predicted motion over the final approach (final_approach_s) is below max_port_motion_m, to the port
itself. A port that turns away faster than that sends it back to the approach node (with hysteresis:
twice the limit). Under the mock-up stand its motion platform and the floor, and a Tello flies level: the
way in never comes from below its port (the approach node is out along the normal with its downward part
dropped, level with the port when the face looks down), and a port that faces further down than
max_port_down_deg is not docked at (its chaser holds level beside it until it turns back up). The
docking check measures the distance to each port where it is predicted at the
check, not where it will be when the next command lands.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

import msgspec
import numpy as np
from msgspec import Meta

from services.apf.motion import MotionEstimate


class PortSettings(msgspec.Struct, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """Ports that move with the target (`guidance = "full"` only) and each chaser's approach to its port."""

    moving: bool = True
    """Ports on the body's faces, turned by the motion estimate while it is valid; False: the paper's
    ports on the APF x axis always."""
    min_cameras: Annotated[int, Meta(ge=1, le=64)] = 2
    """The estimate moves the ports only while this many cameras see the target: one camera's far side
    is a mirror image, and its Table 2 runs fly the paper's fixed ports."""
    standoff_m: Annotated[float, Meta(gt=0.0, le=10.0)] = 0.8
    """The approach node lies this far beyond its port along the port's normal: more than the paper's
    0.5 m docking range, so a chaser holding there does not count as docking."""
    final_approach_s: Annotated[float, Meta(gt=0.0, le=60.0)] = 3.0
    """How long the last leg from the approach node to the port takes a Tello (about three Go moves of a
    cycle and a response each)."""
    max_port_motion_m: Annotated[float, Meta(gt=0.0, le=10.0)] = 0.2
    """The chaser holds at the approach node while its port is predicted to move more than this over
    final_approach_s (a Tello follows a port that creeps, not one that swings away)."""
    at_standoff_m: Annotated[float, Meta(gt=0.0, le=10.0)] = 0.35
    """Within this of the approach node a chaser may begin its final approach (a diagonal Tello minimum
    move: it cannot be placed closer)."""
    max_port_down_deg: Annotated[float, Meta(ge=0.0, le=90.0)] = 45.0
    """A port whose outward normal points further below the horizontal than this is not docked at: a level
    Tello would meet the face's lower edge first, and the way in from below crosses the motion platform
    and the floor (a pitching or rolling body turns each port down once a turn)."""


def port_frame(half_extents_m: np.ndarray, arm_roots: bool) -> tuple[np.ndarray, np.ndarray]:
    """(offsets (P, 3), normals (P, 3)) of the ports in the body frame: +-x faces, then +-y."""
    hx, hy = float(half_extents_m[0]), float(half_extents_m[1])
    normals = [(1.0, 0.0, 0.0), (-1.0, 0.0, 0.0)] + ([(0.0, 1.0, 0.0), (0.0, -1.0, 0.0)] if arm_roots else [])
    n = np.array(normals)
    return n * np.array([hx, hy, 0.0]), n


@dataclass(frozen=True)
class BodyPose:
    """Where guidance puts the target's body for one cycle: at the command's time and at the check's."""

    attitude: np.ndarray
    """(3, 3) target body -> APF when the command lands."""
    centroid: np.ndarray
    check_attitude: np.ndarray
    """At the docking check (now)."""
    check_centroid: np.ndarray
    port_motion_m: np.ndarray
    """(P,) how far each port is predicted to move over the final approach from the command's time."""


def body_pose(
    estimate: MotionEstimate,
    t_check_s: float,
    t_command_s: float,
    half_extents_m: np.ndarray,
    inflation: float,
    arm_roots: bool,
    settings: PortSettings,
) -> BodyPose:
    """The pose at the check and at the command, and each port's predicted motion after the command."""
    r_cmd, c_cmd = estimate.predict(t_command_s)
    r_now, c_now = estimate.predict(t_check_s)
    r_end, c_end = estimate.predict(t_command_s + settings.final_approach_s)
    offsets, _ = port_frame(half_extents_m, arm_roots)
    start = c_cmd + inflation * offsets @ r_cmd.T
    end = c_end + inflation * offsets @ r_end.T
    return BodyPose(r_cmd, c_cmd, r_now, c_now, np.linalg.norm(end - start, axis=1))


@dataclass
class PortPlanner:
    """Which port each chaser flies to, and whether it is on its final approach (one mission)."""

    assigned: dict[str, int] = field(default_factory=dict)
    final: set[str] = field(default_factory=set)
    holds: int = 0
    """Cycles a chaser at its approach node was held there because its port was turning away."""
    low_holds: int = 0
    """Cycles a chaser at its approach node was held there because its port faced too far down."""

    def reset(self) -> None:
        self.assigned, self.final, self.holds, self.low_holds = {}, set(), 0, 0

    def nodes(
        self,
        ids: list[str],
        positions: np.ndarray,
        flying_to_port: np.ndarray,
        ports: np.ndarray,
        normals: np.ndarray,
        port_motion_m: np.ndarray,
        occupied: dict[int, str],
        settings: PortSettings,
    ) -> np.ndarray:
        """(N, 3) each chaser's own attractive node this cycle; NaN rows fly the shared field (no port
        for it, or it is not approaching)."""
        out = np.full((len(ids), 3), np.nan)
        taken = {port for port, cid in occupied.items()}
        for cid, port in list(self.assigned.items()):
            k = ids.index(cid) if cid in ids else -1
            if k < 0 or not flying_to_port[k] or port >= len(ports) or (port in taken and occupied.get(port) != cid):
                del self.assigned[cid]
                self.final.discard(cid)
        # APF z points down: a normal's downward part is its positive z.
        down = np.degrees(np.arcsin(np.clip(normals[:, 2], -1.0, 1.0))) if len(normals) else np.zeros(0)
        dockable = down <= settings.max_port_down_deg
        busy = set(self.assigned.values()) | taken
        for k, cid in enumerate(ids):
            if cid in self.assigned or not flying_to_port[k] or not np.isfinite(positions[k]).all():
                continue
            free = [p for p in range(len(ports)) if p not in busy]
            if free:
                standoff = [approach_node(ports[p], normals[p], positions[k], settings) for p in free]
                # A port it can dock at first, then the nearest way in.
                best = min(
                    range(len(free)),
                    key=lambda j: (not dockable[free[j]], float(np.linalg.norm(positions[k] - standoff[j]))),
                )
                self.assigned[cid] = free[best]
                busy.add(free[best])
        for k, cid in enumerate(ids):
            port = self.assigned.get(cid)
            if port is None or not np.isfinite(positions[k]).all():
                continue
            standoff = approach_node(ports[port], normals[port], positions[k], settings)
            moving = float(port_motion_m[port])
            if cid in self.final and (moving > 2.0 * settings.max_port_motion_m or not dockable[port]):
                self.final.discard(cid)
            near = float(np.linalg.norm(positions[k] - standoff)) <= settings.at_standoff_m
            if cid not in self.final and near:
                if not dockable[port]:
                    self.low_holds += 1
                elif moving <= settings.max_port_motion_m:
                    self.final.add(cid)
                else:
                    self.holds += 1
            out[k] = ports[port] if cid in self.final else standoff
        return out


def approach_node(port: np.ndarray, normal: np.ndarray, chaser: np.ndarray, settings: PortSettings) -> np.ndarray:
    """The node standoff_m out from the port along its normal with the normal's downward part dropped
    (APF z points down): never below the port. A face looking straight down has no way out but sideways:
    the node is then level with the port on the chaser's side of it."""
    way = np.array([normal[0], normal[1], min(float(normal[2]), 0.0)])
    if float(np.linalg.norm(way)) < 1e-3:
        way = np.array([chaser[0] - port[0], chaser[1] - port[1], 0.0])
        if float(np.linalg.norm(way)) < 1e-3:
            way = np.array([1.0, 0.0, 0.0])
    return port + settings.standoff_m * way / float(np.linalg.norm(way))


__all__ = ["BodyPose", "PortPlanner", "PortSettings", "approach_node", "body_pose", "port_frame"]
