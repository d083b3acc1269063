"""SyntheticCamera: the simulated lab's RealSense, publishing RgbdFrame on `marvin/<lab>/sim/camera/<id>/frame`.

    camera = SyntheticCamera(world, lock, clock, ctx, camera_id="cam0", pose=recommended_pose())
    camera.start(); ...; camera.faults.depth_error_scale = 5.0; ...; camera.close()

Frames follow `clock` (simulated time): one every 1/rate_hz; when rendering cannot keep up, missed
frames are skipped (counted in `stats["skipped"]`), never queued. The world is read under `lock` only
long enough to copy the target attitude and drone positions; rendering runs outside it.

Faults (attribute `faults`, a CameraFaults; the campaign sets them per test):
  depth_error_scale  multiplies the D435i range-squared depth noise (the paper's RealSense failure, test 5)
  depth_bias_m       added to every valid depth
  hole_rate          extra random depth dropouts (0..1)
  disconnected       True: no frames at all (a camera unplugged), False: frames resume
Realism (the `lab` world: glints of the overhead lamps, motion blur over the exposure, glare, read noise):
the `realism` argument, sim.camera.optics.
"""

from __future__ import annotations

import dataclasses
import logging
import threading
from collections import Counter, deque
from dataclasses import dataclass

import numpy as np

from schemas.vision import CameraIntrinsics, RgbdFrame
from services.common.bus import TypedPublisher
from services.common.clock import Clock
from services.common.service import ServiceContext
from sim.camera.depth_model import DepthFaults
from sim.camera.geometry import D435I_COLOR_848X480, CameraPose, recommended_pose
from sim.camera.optics import CameraRealism
from sim.camera.rig import LabCameraRig, LightingDrift
from sim.world import World

log = logging.getLogger("marvin.sim.camera")


@dataclass
class CameraFaults(DepthFaults):
    disconnected: bool = False


class SyntheticCamera:
    def __init__(
        self,
        world: World,
        lock: threading.RLock,
        clock: Clock,
        publisher: TypedPublisher[RgbdFrame] | ServiceContext,
        camera_id: str = "cam0",
        pose: CameraPose | None = None,
        intrinsics: CameraIntrinsics = D435I_COLOR_848X480,
        rate_hz: float = 15.0,
        *,
        floor: bool = True,
        lighting: LightingDrift | None = None,
        seed: int = 0,
        realism: CameraRealism | None = None,
        phase_s: float = 0.0,
        publish_delay_s: float = 0.0,
    ) -> None:
        """`pose` is the true pose the frames are rendered from (the vision service gets a calibrated one,
        sim.camera.geometry.calibrated_pose); `realism` the lab's optics (sim.camera.optics), None: ideal.
        `phase_s`: simulated seconds from `start` to the first frame (free-running cameras of one lab are
        not in step; spreading their renders also spreads the load). `publish_delay_s`: simulated seconds
        from a frame's capture to its publication (a slower vision board's latency: the frame keeps its
        capture stamp, so what is detected in it is that much older when it arrives)."""
        if publish_delay_s < 0:
            raise ValueError(f"Expected publish_delay_s >= 0, got {publish_delay_s}")
        self.publish_delay_s = publish_delay_s
        if not 0.1 <= rate_hz <= 90.0:
            raise ValueError(f"Expected rate_hz in 0.1..90 (D435i streams up to 90 Hz), got {rate_hz}")
        if not 0.0 <= phase_s < 1.0 / rate_hz:
            raise ValueError(f"Expected phase_s in [0, one frame period {1.0 / rate_hz:g} s), got {phase_s}")
        self.phase_s = phase_s
        self.world, self.lock, self.clock = world, lock, clock
        self.camera_id = camera_id
        self.pose = pose or recommended_pose()
        self.intrinsics = intrinsics
        self.rate_hz = rate_hz
        if isinstance(publisher, ServiceContext):
            publisher = publisher.bus.publisher(publisher.keys.camera_frame(camera_id), RgbdFrame)
        self._publisher = publisher
        floor_depth = world.floor_depth_m if floor else None
        self.rig = LabCameraRig(intrinsics, self.pose, floor_depth, lighting=lighting, seed=seed, realism=realism)
        self.faults = CameraFaults()
        self.rig.depth_model.faults = self.faults
        self.stats: Counter[str] = Counter()
        self._seq = 0
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def start(self) -> None:
        if self._thread is not None:
            raise RuntimeError("SyntheticCamera already started")
        self._stop.clear()
        self._thread = threading.Thread(target=self._run, name=f"camera-{self.camera_id}", daemon=True)
        self._thread.start()

    def close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
            self._thread = None

    def capture(self) -> RgbdFrame:
        """Render the world as it is now into one frame (not published)."""
        with self.lock:
            target = dataclasses.replace(self.world.target)
            drones = [np.array(d.position_m, float) for d in self.world.drones.values()]
            time_s = self.world.time_s
            stamp_ns = self.clock.now_ns()
        shot = self.rig.capture(target, drones, time_s)
        seq, self._seq = self._seq, self._seq + 1
        return RgbdFrame(
            header=self._publisher.header(frame_id="camera"),
            camera_id=self.camera_id,
            frame_seq=seq,
            capture_stamp_ns=stamp_ns,
            intrinsics=self.intrinsics,
            depth_scale_m=self.rig.depth_model.config.depth_scale_m,
            color_bgr8=shot.color_bgr8.tobytes(),
            depth_u16=shot.depth_u16.astype("<u2", copy=False).tobytes(),
        )

    def _run(self) -> None:
        period_ns = round(1e9 / self.rate_hz)
        due_ns = self.clock.now_ns() + round(self.phase_s * 1e9)
        delay_ns = round(self.publish_delay_s * 1e9)
        held: deque[tuple[int, RgbdFrame]] = deque()
        while not self._stop.is_set():
            now_ns = self.clock.now_ns()
            while held and held[0][0] <= now_ns:
                self._publisher.put(held.popleft()[1])
                self.stats["published"] += 1
            wake_ns = min(due_ns, held[0][0]) if held else due_ns
            if now_ns < wake_ns:
                if not self.clock.sleep((wake_ns - now_ns) * 1e-9, self._stop):
                    return
                continue
            missed = (now_ns - due_ns) // period_ns
            if missed:
                self.stats["skipped"] += missed
            due_ns += (missed + 1) * period_ns
            if self.faults.disconnected:
                self.stats["suppressed"] += 1
                continue
            try:
                frame = self.capture()
                if delay_ns > 0:
                    held.append((frame.capture_stamp_ns + delay_ns, frame))
                else:
                    self._publisher.put(frame)
                    self.stats["published"] += 1
            except Exception:  # a bad render must not kill the camera thread
                self.stats["errors"] += 1
                log.exception("camera %s: frame failed", self.camera_id)
