"""The target model's input: the cameras' observations -> the target's centroid -> this cycle's TargetModel.

`TargetInput` keeps what that needs between cycles: the vision estimate of the body, smoothed over
frames; which frames it was fed and which were counted; the last model built and why none was; the
target's motion estimate (motion.MotionTracker), fed every frame guidance keeps.

Several cameras under `guidance = "full"` (fusion): the detections the joint fit calls outliers are left
out, a node is mirrored only where no camera sees its image's side, and once the motion estimate is valid
(ports.PortSettings.min_cameras cameras at least) every camera's points are carried from their capture to
when this cycle's commands land, as are the centroid and the ports, which then sit on the body's faces.
One camera, or `paper` (concatenation only), builds the model exactly as the paper's single view does.
"""

from __future__ import annotations

import dataclasses

import msgspec
import numpy as np

from schemas.mission import Event, Hold
from schemas.vision import TargetObservation, TargetPoint
from services.apf.centroid import CentroidFilter, CentroidSettings, estimate_body
from services.apf.fusion import FusionSettings, camera_position
from services.apf.model import TargetModel, TargetModelError, build_target_model, without_chaser_points
from services.apf.motion import MotionEstimate, MotionSettings, MotionTracker
from services.apf.ports import BodyPose, body_pose
from services.apf.settings import GuidanceSettings
from services.apf.state import Inputs, Track

MAX_CAPTURE_LAG_S = 0.5
"""Move a track back by at most this to its frame's capture: beyond it the velocity says little."""


class TargetInput:
    """This cycle's target model from the newest observations, by centroid.source."""

    def __init__(
        self, settings: CentroidSettings, motion: MotionSettings | None = None, fusion: FusionSettings | None = None
    ) -> None:
        self.motion = MotionTracker(
            motion or MotionSettings(),
            fusion or FusionSettings(),
            settings.body_size_m,
            dict(settings.camera_positions_m),
        )
        """The target's motion estimate, over frames."""
        self.pose: BodyPose | None = None
        """The body's pose this cycle's model was built on (moving ports), or None (the paper's ports)."""
        self.centroid_filter = CentroidFilter(settings)
        """The vision estimate of the target's body (centroid.source vision), smoothed over frames."""
        self.last_model: TargetModel | None = None
        self.hold_reason = ""
        """Why the last cycle had no model ("" when it had one)."""
        self.chaser_points = 0
        """Observed target points dropped for lying on a chaser (the camera sees the drones too), over
        the service's life, each frame counted once."""
        self._centroid_frames: dict[str, int] = {}
        """Per camera, the capture stamp of the last frame fed to the centroid filter."""
        self._filtered: dict[str, int] = {}
        """Per camera, the capture stamp of the last frame whose dropped points were counted."""

    def reset(self) -> None:
        """A new mission: no model, no hold, the body estimated afresh."""
        self.hold_reason, self.last_model, self.pose = "", None, None
        self.centroid_filter.reset()
        self._centroid_frames = {}
        self.motion.reset()

    def observe(self, observation: TargetObservation, received_s: float, inputs: Inputs) -> None:
        """A frame that reached guidance: the motion estimate takes it once guidance kept it (the newest)."""
        kept = inputs.observations.get(observation.camera_id)
        if kept is not None and kept[0] is observation:
            self.motion.observe(observation, received_s)

    def motion_estimate(self, now_s: float) -> MotionEstimate | None:
        """The current estimate (valid or not), None before the first."""
        return self.motion.estimate

    def build(self, inputs: Inputs, settings: GuidanceSettings, now_s: float) -> tuple[TargetModel | None, list[Event]]:
        """This cycle's target model, or None with a Hold event when the inputs cannot make one (and a
        Hold released once they can again)."""
        t_stale = settings.mission.t_stale_s
        fresh = [(obs, received_s) for obs, received_s in inputs.observations.values() if now_s - received_s <= t_stale]
        centroid, half = self._centroid([obs for obs, _ in fresh], inputs, settings, now_s)
        if settings.motion.enabled:
            prior = settings.centroid_m if centroid is None else centroid
            self.motion.update(fresh, np.asarray(prior, dtype=np.float64), now_s)
        chasers = [chasers_at_capture(inputs.tracks, obs, received_s, now_s, t_stale) for obs, received_s in fresh]
        fused, views, pose, dropped = self._fuse(fresh, chasers, settings, now_s)
        self.pose = pose
        if pose is not None:
            centroid = pose.centroid
            # The chaser filter ran on the points as captured (where the chasers were then), before they
            # were carried to the command's time.
            chasers = None
        model, reason = None, ""
        if not fresh:
            reason = f"no target observation for more than {t_stale} s"
        elif centroid is None:
            # No guess to fly towards: the field waits for the body to be seen.
            reason = "no target body seen yet to estimate its centroid from"
        else:
            try:
                model = build_target_model(
                    fused,
                    centroid,
                    settings.model,
                    chasers,
                    half,
                    views=views,
                    pose=pose,
                    body_frame_half_m=np.asarray(settings.centroid.body_size_m) / 2.0,
                )
            except TargetModelError as exc:
                reason = str(exc)
            else:
                if dropped is not None:
                    model = dataclasses.replace(model, chaser_points=dropped)
                self._count_chaser_points([obs for obs, _ in fresh], model)
        events: list[Event] = []
        if reason and not self.hold_reason:
            events.append(Hold(reason=reason[:1024], held=True))
        elif not reason and self.hold_reason:
            events.append(Hold(reason="target model rebuilt", held=False))
        self.hold_reason = reason
        if model is not None:
            self.last_model = model
        return model, events

    def _fuse(
        self,
        fresh: list[tuple[TargetObservation, float]],
        chasers: list[np.ndarray],
        settings: GuidanceSettings,
        now_s: float,
    ) -> tuple[list[TargetObservation], list[np.ndarray | None] | None, BodyPose | None, tuple[int, ...] | None]:
        """The observations the model is built from, each camera's position (None: the paper's mirror
        rule), the body's pose for moving ports (None: the paper's), and with a pose the chaser points
        already dropped per observation."""
        observations = [obs for obs, _ in fresh]
        cameras = {obs.camera_id for obs in observations}
        if settings.guidance != "full" or len(cameras) < 2:
            return observations, None, None, None
        outliers = self.motion.outliers
        observations = [
            msgspec.structs.replace(
                obs,
                detections=[
                    d for k, d in enumerate(obs.detections) if (obs.camera_id, obs.capture_stamp_ns, k) not in outliers
                ],
            )
            if any(key[0] == obs.camera_id and key[1] == obs.capture_stamp_ns for key in outliers)
            else obs
            for obs in observations
        ]
        views = [camera_position(obs, settings.centroid.camera_positions_m) for obs in observations]
        estimate = self.motion.valid_at(now_s)
        t_now = self.motion.capture_time_at(now_s)
        ports = settings.ports
        if not (ports.moving and settings.motion.enabled) or estimate is None or t_now is None:
            return observations, views, None, None
        if len(set(estimate.cameras)) < ports.min_cameras:
            return observations, views, None, None
        t_command = t_now + settings.mission.cycle_s + settings.motion.response_s
        pose = body_pose(
            estimate,
            t_now,
            t_command,
            np.asarray(settings.centroid.body_size_m) / 2.0,
            settings.model.inflation,
            settings.model.arm_root_ports,
            ports,
        )
        cleaned = [
            without_chaser_points(obs, at_capture, settings.model.chaser_exclusion_m)
            for obs, at_capture in zip(observations, chasers, strict=True)
        ]
        carried = [carry(obs, estimate, obs.capture_stamp_ns / 1e9, t_command) for obs, _ in cleaned]
        return carried, views, pose, tuple(n for _, n in cleaned)

    def _count_chaser_points(self, fresh: list[TargetObservation], model: TargetModel) -> None:
        """Each frame once: a frame stays the newest for several cycles and is filtered each time."""
        for obs, dropped in zip(fresh, model.chaser_points, strict=True):
            if self._filtered.get(obs.camera_id) != obs.capture_stamp_ns:
                self._filtered[obs.camera_id] = obs.capture_stamp_ns
                self.chaser_points += dropped

    def _centroid(
        self, fresh: list[TargetObservation], inputs: Inputs, settings: GuidanceSettings, now_s: float
    ) -> tuple[np.ndarray | tuple[float, float, float] | None, np.ndarray | None]:
        """This cycle's target centroid and body half extents (None: measured from the points) by
        centroid.source; vision: (None, None) until a body has been seen."""
        source = settings.centroid.source
        if source == "fixed":
            return settings.centroid_m, None
        if source == "tracker":
            tracked = inputs.target_centroid
            if tracked is not None and now_s - tracked[1] <= settings.mission.t_stale_s:
                return tracked[0], None
            return settings.centroid_m, None
        body = self.centroid_filter
        # Each frame feeds the filter once: a frame stays the newest for several cycles and counted
        # again it would outweigh the others.
        if any(self._centroid_frames.get(obs.camera_id) != obs.capture_stamp_ns for obs in fresh):
            for obs in fresh:
                self._centroid_frames[obs.camera_id] = obs.capture_stamp_ns
            prior = settings.centroid_m if body.centroid is None else body.centroid
            estimate = estimate_body(
                fresh, body.half_extents_m, settings.centroid.camera_positions_m, prior, settings.model.min_confidence
            )
            if estimate is not None:
                body.update(estimate, now_s)
        if body.centroid is None:
            return None, None
        return body.centroid.copy(), body.half_extents_m.copy()


def chasers_at_capture(
    tracks: dict[str, Track], observation: TargetObservation, received_s: float, now_s: float, t_stale_s: float
) -> np.ndarray:
    """(K, 3) where every recently tracked chaser was when the frame was captured: each track moved
    back by its velocity over the time from the capture (the frame's age on arrival, reported by
    vision as its latency) to the track's sample; both read on this clock but the latency."""
    captured_s = received_s - observation.latency_ns / 1e9
    rows = [
        track.position - track.velocity * min(max(track.received_s - captured_s, 0.0), MAX_CAPTURE_LAG_S)
        for track in tracks.values()
        if now_s - track.received_s <= t_stale_s
    ]
    return np.array(rows).reshape(-1, 3)


def carry(observation: TargetObservation, estimate: MotionEstimate, from_s: float, to_s: float) -> TargetObservation:
    """The observation's valid points moved with the body from `from_s` to `to_s` (the estimate's motion)."""
    r_from, c_from = estimate.predict(from_s)
    r_to, c_to = estimate.predict(to_s)
    turn = r_to @ r_from.T
    detections = []
    for detection in observation.detections:
        points = [
            TargetPoint(*(float(v) for v in c_to + turn @ (np.array((p.x_m, p.y_m, p.z_m)) - c_from)), True)
            if p.valid
            else p
            for p in detection.points
        ]
        detections.append(msgspec.structs.replace(detection, points=points))
    return msgspec.structs.replace(observation, detections=detections)


__all__ = ["MAX_CAPTURE_LAG_S", "TargetInput", "carry", "chasers_at_capture"]
