"""What one campaign test runs, and with which settings: `CampaignOptions`, the service processes
(`service_plan`: the gateway, the tracker bridge, one vision per camera, the APF), each one's MARVIN_*
environment (`service_settings`, `service_env`, through `env_for`) and the liveliness tokens the test
waits for (`expected_tokens`). The run loop that starts them is sim.campaign.runner.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from services.common.config import RuntimeConfig, env_for
from services.desk.settings import config_class
from sim.campaign.labsetup import LabWorld, addresses, tracker_settings
from sim.campaign.processes import ServiceProcess
from sim.campaign.scenarios import DRONE_IDS

SERVICES = ("tello_gateway", "tracker_bridge", "vision", "apf")


@dataclass
class CampaignOptions:
    """How the campaign runs a test: its pace and limits, the lab's addresses and world, the services' settings."""

    out_dir: Path
    rate: float = 1.0
    preset: str = "paper"
    timeout_sim_s: float = 300.0
    startup_timeout_s: float = 90.0
    record: bool = True
    drone_base: str = "127.0.0.2"
    natnet_address: str = "127.0.0.1"
    gateway_address: str = "127.0.0.1"
    """Where the gateway binds its Tello state port (8890) and command sockets."""
    chaos: Callable[[Any], None] | None = None
    """Called every 0.2 s (real time) while the mission runs, with the test's TestRun (sim.campaign.runner):
    the reliability checks' hook."""
    external_services: bool = False
    """The services run elsewhere (compose, network namespaces): wait for them instead of starting them."""
    runtime: RuntimeConfig | None = None
    """Bus settings of the lab's own session; with external services its `lab` names the lab."""
    service_settings: dict[str, dict[str, Any]] = field(default_factory=dict)
    """Extra settings per service or per process (`vision-cam1`), as in TOML (`{"apf": {"guard":
    {"clearance_m": 0.4}}}`), applied over the campaign's own."""
    lab_world: LabWorld = field(default_factory=LabWorld)
    guidance: str = "full"
    """The APF's `guidance` setting: full (MARVIN-Z) or paper (the paper's algorithm alone)."""


VISION = "vision"


def vision_name(index: int) -> str:
    """Camera `index`'s vision process: cam0's is `vision` (the one-camera lab's name, so its drills and
    logs stay), the others' `vision-cam<k>`."""
    return VISION if index == 0 else f"{VISION}-cam{index}"


def service_plan(lab: str, test_dir: Path, options: CampaignOptions) -> list[ServiceProcess]:
    """The processes one test starts: the gateway, the tracker bridge, one vision per camera, the APF."""
    plan = []
    for name in SERVICES:
        if name != VISION:
            plan.append(ServiceProcess(name, service_env(name, lab, test_dir, options), test_dir / f"{name}.log"))
            continue
        for index in range(options.lab_world.cameras):
            process = vision_name(index)
            env = service_env(VISION, lab, test_dir, options, camera=index)
            plan.append(ServiceProcess(process, env, test_dir / f"{process}.log", module_of=VISION))
    return plan


ANY_INSTANCE = "*"
"""In an expected token: any instance of the service will do."""


def expected_tokens(options: CampaignOptions) -> set[tuple[str, str]]:
    """The (service, instance) liveliness tokens of a test's services: one vision per camera, its instance
    the camera's id (`cam0`, as the compose files name a vision board). External services' gateway runs as
    its board's own instance (each gateway board names its own, GATEWAY_INSTANCE): any will do."""
    gateway = ANY_INSTANCE if options.external_services else "0"
    tokens = {(name, gateway if name == "tello_gateway" else "0") for name in SERVICES if name != VISION}
    return tokens | {(VISION, camera) for camera in options.lab_world.camera_ids()}


def service_settings(
    name: str, lab: str, test_dir: Path, options: CampaignOptions, *, camera: int = 0
) -> dict[str, Any]:
    """The settings (as in TOML) the campaign gives a service; `camera` picks the vision service's camera
    (its own board: its own instance, camera id and calibrated extrinsics)."""
    if name == VISION and not 0 <= camera < options.lab_world.cameras:
        raise ValueError(f"Expected a camera in 0..{options.lab_world.cameras - 1}, got {camera}")
    where = addresses(options.drone_base, options.natnet_address)
    camera_id = options.lab_world.camera_ids()[camera]
    shared = {"lab": lab, "instance": camera_id if name == VISION else "0", "clock": "bus", "log": {"level": "INFO"}}
    own: dict[str, Any]
    if name == "tello_gateway":
        own = {
            "drones": {drone: f"{host}:{port}" for drone, (host, port) in where.drones.items()},
            "listen_host": options.gateway_address,
        }
    elif name == "tracker_bridge":
        own = {
            "server_address": where.natnet_host,
            "command_port": where.natnet_command_port,
            "local_address": "127.0.0.1",
            "multicast": False,
            **tracker_settings(options.guidance),
        }
    elif name == VISION:
        pose = options.lab_world.camera_poses_for_vision()[camera]
        own = {
            "source": "synthetic",
            "camera_id": camera_id,
            "extrinsics": {"matrix": pose.camera_to_apf_matrix().round(6).tolist()},
        }
    elif name == "apf":
        own = {
            "mission": {"preset": options.preset},
            "guidance": options.guidance,
            "plot_dir": str(test_dir),
            "chaser_ids": list(DRONE_IDS),
        }
    else:
        raise ValueError(f"Expected one of {SERVICES}, got {name!r}")
    return shared | own


def service_env(name: str, lab: str, test_dir: Path, options: CampaignOptions, *, camera: int = 0) -> dict[str, str]:
    """A service's MARVIN_* environment: its settings through `env_for`, so every variable is one its config
    declares (ConfigError otherwise); the extra settings of the service, then of its process (`vision-cam1`),
    over the campaign's."""
    config = config_class(name)
    extra = [options.service_settings.get(name, {})]
    if name == VISION and camera:
        extra.append(options.service_settings.get(vision_name(camera), {}))
    env = env_for(config, service_settings(name, lab, test_dir, options, camera=camera))
    for settings in extra:
        env |= env_for(config, settings)
    return env
