"""One fixed example message per schema, for the contract tests and for benchmarks that need realistic
messages without a running lab.

tests/contract/golden/ pins the msgpack encoding of each; an intended wire change rewrites them with
`python -m tests.contract.examples --write` (and comes with the major/minor bump that goes with it).
"""

from __future__ import annotations

from schemas import (
    CameraIntrinsics,
    ChaserGuidance,
    ChaserStates,
    ClockTick,
    CommandReply,
    Detection,
    DroneCommand,
    DroneStatus,
    EStop,
    Go,
    GuidanceRecord,
    Header,
    Message,
    MissionControl,
    MissionEvent,
    RgbdFrame,
    RigidBodyState,
    ServiceHealth,
    TargetMotion,
    TargetObservation,
    TargetPoint,
)
from schemas.mission import ChaserOutcome, MissionSummary
from schemas.system import EStopAck, EStopDrone, EStopFailure, EStopRelease

HEADER = Header(
    stamp_mono_ns=1_500_000_000, stamp_wall_ns=1_797_000_000_000_000_000, seq=42, frame_id="apf", source="vision/0"
)

_POINTS = [
    TargetPoint(0.1, -0.2, 0.05, True),
    TargetPoint(0.3, -0.25, 0.1, True),
    TargetPoint(0.0, 0.0, 0.0, False),
    TargetPoint(-0.3, 0.25, -0.1, True),
    TargetPoint(-0.1, 0.2, -0.05, True),
]
_INTRINSICS = CameraIntrinsics(
    width=4, height=2, fx=615.0, fy=615.5, ppx=2.0, ppy=1.0, model="brown_conrady", coeffs=(0.1, -0.05, 0.0, 0.0, 0.01)
)
_BODY = RigidBodyState(
    id="d1",
    position_m=(1.5, -0.25, 0.2),
    velocity_mps=(-0.1, 0.0, 0.02),
    orientation_xyzw=(0.0, 0.0, 0.0, 1.0),
    tracking_valid=True,
    mean_marker_error_m=0.0004,
    mocap_stamp_ns=1_499_000_000,
    frame_number=1234,
)

EXAMPLES: dict[type[Message], Message] = {
    TargetObservation: TargetObservation(
        header=HEADER,
        camera_id="cam0",
        frame_seq=7,
        capture_stamp_ns=1_490_000_000,
        latency_ns=9_000_000,
        detections=[Detection(part="solar_panel", confidence=0.875, box_px=(10.0, 20.0, 110.5, 90.25), points=_POINTS)],
        camera_position_m=(-3.0, 0.0, -1.25),
    ),
    RgbdFrame: RgbdFrame(
        header=HEADER,
        camera_id="cam0",
        frame_seq=7,
        capture_stamp_ns=1_490_000_000,
        intrinsics=_INTRINSICS,
        depth_scale_m=0.001,
        color_bgr8=bytes(range(24)),
        depth_u16=bytes(range(16)),
    ),
    ChaserStates: ChaserStates(header=HEADER, chasers=[_BODY], target=None),
    DroneCommand: DroneCommand(
        header=HEADER,
        drone_id="d2",
        command_id=17,
        action=Go(x_cm=20, y_cm=0, z_cm=-20, speed_cmps=100),
        observation_age_s=0.375,
        mocap_age_s=0.125,
    ),
    CommandReply: CommandReply(
        header=HEADER,
        drone_id="d2",
        command_id=17,
        outcome="ok",
        detail="ok",
        sent_attempts=1,
        round_trip_s=0.8,
        observation_age_s=0.5,
        mocap_age_s=0.25,
    ),
    DroneStatus: DroneStatus(
        header=HEADER,
        drone_id="d3",
        link_up=True,
        sdk_mode=True,
        flying=True,
        busy=False,
        battery_pct=87,
        height_cm=80,
        tof_cm=85,
        flight_time_s=31,
        last_command_id=16,
        last_response="ok",
    ),
    MissionEvent: MissionEvent(
        header=HEADER,
        mission_id="test-01",
        event=MissionSummary(
            mission_id="test-01",
            duration_s=62.5,
            chasers=[ChaserOutcome(chaser_id="d1", outcome="docked", time_to_dock_s=41.0, min_separation_m=0.9)],
        ),
    ),
    TargetMotion: TargetMotion(
        header=HEADER,
        valid=True,
        capture_stamp_ns=1_490_000_000,
        centroid_m=(0.02, -0.01, 0.0),
        velocity_mps=(0.0, 0.0, 0.0),
        attitude_xyzw=(0.0, 0.0, 0.0871557, 0.9961947),
        angular_velocity_radps=(0.0, 0.0, 0.0523599),
        attitude_sigma_rad=0.02,
        angular_velocity_sigma_radps=0.004,
        cameras=["cam0", "cam1"],
    ),
    GuidanceRecord: GuidanceRecord(
        header=HEADER,
        mission_id="test-01",
        cycle=3,
        attractive_m=[(0.4375, 0.0, 0.0)],
        repulsive_m=[(0.0, 0.875, 0.0)],
        ports_m=[(0.4375, 0.0, 0.0)],
        centroid_m=(0.0, 0.0, 0.0),
        chasers=[
            ChaserGuidance(
                chaser_id="d1",
                phase="approaching",
                position_m=(1.5, 0.0, 0.0),
                acceleration_mps2=(-0.1, 0.0, 0.0),
                dt_s=0.25,
                command=(-20, 0, 0, 100),
            )
        ],
        inputs={"vision/cam0/observation": 17, "tracker/chasers": 240, "tello/d1/status": 61, "tello/d1/reply": 2},
        inputs_received_ns={
            "vision/cam0/observation": 1_460_000_000,
            "tracker/chasers": 1_495_000_000,
            "tello/d1/status": 1_400_000_000,
            "tello/d1/reply": 1_210_000_000,
        },
        cycle_ns=1_499_000_000,
    ),
    MissionControl: MissionControl(
        header=HEADER, mission_id="test-01", command="start", chaser_ids=["d1", "d2"], preset="paper"
    ),
    EStop: EStop(header=HEADER, engaged=True, sender="alice@ground-station", reason="operator"),
    EStopRelease: EStopRelease(header=HEADER, sender="alice@ground-station", reason="drones on the floor, area clear"),
    EStopAck: EStopAck(
        header=HEADER,
        answers_source="operator/op-1",
        answers_seq=3,
        action="engaged",
        sent_to=["d1", "d2"],
        failed=[EStopFailure(drone_id="d3", detail="[Errno 101] Network is unreachable")],
        sent_mono_ns=1_500_000_000,
        sent_wall_ns=1_797_000_000_000_000_000,
        drones=[
            EStopDrone(drone_id="d1", down="confirmed down", detail="on the floor 0.6 s after the e-stop"),
            EStopDrone(drone_id="d2", down="unconfirmed", detail="still airborne after 1.0 s (h 80 cm)"),
            EStopDrone(drone_id="d3", down="unconfirmed", detail="link down: no state for 3.2 s"),
        ],
        answers_wall_ns=1_796_999_999_000_000_000,
        sender="alice@ground-station",
        reason="operator",
    ),
    ServiceHealth: ServiceHealth(
        header=HEADER,
        service="vision",
        instance="0",
        state="running",
        uptime_s=12.5,
        counters={"published": 10, "bad_messages": 1},
        gauges={"latency_ms": 8.5},
    ),
    ClockTick: ClockTick(header=HEADER, sim_time_ns=2_000_000_000, rate=4.0),
}
