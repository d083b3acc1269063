"""The four services as separate processes, started with their real entry points and environment."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

SERVICE_MODULES: dict[str, str] = {
    "vision": "services.vision",
    "tracker_bridge": "services.tracker_bridge",
    "apf": "services.apf",
    "tello_gateway": "services.tello_gateway",
}


@dataclass
class ServiceProcess:
    name: str
    """The process's name in the campaign (drills, logs, restarts): the service's, or `vision-cam1`."""
    env: dict[str, str]
    log_path: Path
    module_of: str = ""
    """The service it runs (a SERVICE_MODULES key); empty: `name`'s."""
    process: subprocess.Popen[bytes] | None = None
    restarts: int = 0
    exit_codes: list[int] = field(default_factory=list)

    def start(self) -> None:
        env = {**os.environ, **self.env}
        env.setdefault("PYTHONUNBUFFERED", "1")
        log = open(self.log_path, "ab")  # noqa: SIM115 - owned by the child from here on
        try:
            self.process = subprocess.Popen(
                [sys.executable, "-m", SERVICE_MODULES[self.module_of or self.name]],
                env=env,
                stdout=log,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )
        finally:
            log.close()

    @property
    def alive(self) -> bool:
        return self.process is not None and self.process.poll() is None

    def kill(self) -> None:
        """kill -9, as a crashed board would die."""
        if self.alive and self.process is not None:
            self.process.kill()
            self.process.wait(timeout=10)
            self.exit_codes.append(self.process.returncode)

    def restart(self) -> None:
        self.kill()
        self.restarts += 1
        self.start()

    def stop(self, timeout_s: float = 10.0) -> None:
        if self.process is None:
            return
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=5)
        self.exit_codes.append(self.process.returncode)


class ServiceSet:
    def __init__(self, services: list[ServiceProcess]) -> None:
        self.services = {s.name: s for s in services}

    def start(self) -> None:
        for service in self.services.values():
            service.start()

    def dead(self) -> list[str]:
        return [name for name, s in self.services.items() if not s.alive]

    def stop(self) -> None:
        deadline = time.monotonic() + 10
        for service in self.services.values():
            if service.alive and service.process is not None:
                service.process.send_signal(signal.SIGTERM)
        for service in self.services.values():
            service.stop(timeout_s=max(0.5, deadline - time.monotonic()))
