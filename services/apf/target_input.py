"""The target model's input: the cameras' observations -> the target's centroid -> this cycle's TargetModel.

`TargetInput` keeps what that needs between cycles: the vision estimate of the body, smoothed over
frames; which frames it was fed and which were counted; the last model built and why none was.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from schemas.mission import Event, Hold
from schemas.vision import TargetObservation
from services.apf.model import (
    CentroidFilter,
    CentroidSettings,
    TargetModel,
    TargetModelError,
    build_target_model,
    estimate_body,
)
from services.apf.state import Inputs, Track

if TYPE_CHECKING:
    from services.apf.guidance import GuidanceSettings

MAX_CAPTURE_LAG_S = 0.5
"""Move a track back by at most this to its frame's capture: beyond it the velocity says little."""


class TargetInput:
    """This cycle's target model from the newest observations, by centroid.source."""

    def __init__(self, settings: CentroidSettings) -> None:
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
        self.hold_reason, self.last_model = "", None
        self.centroid_filter.reset()
        self._centroid_frames = {}

    def build(self, inputs: Inputs, settings: GuidanceSettings, now_s: float) -> tuple[TargetModel | None, list[Event]]:
        """This cycle's target model, or None with a Hold event when the inputs cannot make one (and a
        Hold released once they can again)."""
        t_stale = settings.mission.t_stale_s
        fresh = [(obs, received_s) for obs, received_s in inputs.observations.values() if now_s - received_s <= t_stale]
        centroid, half = self._centroid([obs for obs, _ in fresh], inputs, settings, now_s)
        model, reason = None, ""
        if not fresh:
            reason = f"no target observation for more than {t_stale} s"
        elif centroid is None:
            # No guess to fly towards: the field waits for the body to be seen.
            reason = "no target body seen yet to estimate its centroid from"
        else:
            chasers = [chasers_at_capture(inputs.tracks, obs, received_s, now_s, t_stale) for obs, received_s in fresh]
            try:
                model = build_target_model([obs for obs, _ in fresh], centroid, settings.model, chasers, half)
            except TargetModelError as exc:
                reason = str(exc)
            else:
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


__all__ = ["MAX_CAPTURE_LAG_S", "TargetInput", "chasers_at_capture"]
