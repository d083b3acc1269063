"""The single-host stack in containers: every image built from the Dockerfile on a base made from Debian's
packages, offline, and `docker compose --profile sim up` (compose.yaml: the router, the four services and
the simulated lab) flying campaign test 1 at real time, judged by the campaign's truth."""

from __future__ import annotations

import json
import os
import tarfile
import time
from collections.abc import Iterator
from io import BytesIO

import pytest

from tests.deploy.compose import DEV_STACK, ROOT
from tests.docker import engine as docker
from tests.docker.conftest import FIGURES

pytestmark = pytest.mark.docker

LIGHT_IMAGES = ("apf", "tracker-bridge", "tello-gateway", "router")
"""The images a Pi board runs beside the camera's: no inference, no image processing."""
HEAVY_MODULES = ("openvino", "cv2", "torch")
PROJECT = "marvin-z-dockertest"
"""The compose project the suite runs, apart from any stack a developer has up."""
SERVICES = ("vision", "tracker-bridge", "apf", "tello-gateway")
"""compose.yaml's services with a healthcheck of their own (`marvin health`)."""
MISSION_TIMEOUT_S = 900.0
"""Test 1 at real time, with the stack's start and every service's first health check, well inside it."""
POLL_S = 5.0
LOG_CAP = {"max-size": "10m", "max-file": "5"}
"""deploy/compose/base.yaml's json-file limits."""


def _importable(image: str, modules: tuple[str, ...]) -> list[str]:
    code = f"import importlib.util as u; print(' '.join(m for m in {modules!r} if u.find_spec(m)))"
    return docker.run("docker", "run", "--rm", image, "python", "-c", code).stdout.split()


def test_light_images_carry_no_openvino_opencv_or_torch(images: dict[str, str]) -> None:
    for target in LIGHT_IMAGES:
        assert _importable(images[target], HEAVY_MODULES) == [], f"{target} carries inference or OpenCV"
    # The check sees them where they belong.
    assert _importable(images["vision"], HEAVY_MODULES) == ["openvino", "cv2"]


def test_every_image_runs_its_entry_point_as_the_service_user(images: dict[str, str]) -> None:
    for target, image in images.items():
        done = docker.run("docker", "run", "--rm", image, "sh", "-c", "id -u && marvin health --help", check=False)
        assert done.returncode == 0, f"{target}: {done.stderr}"
        assert done.stdout.splitlines()[0] == "1000", f"{target} runs as uid {done.stdout.splitlines()[0]}"


def _compose(compose: str, *args: str, timeout: float = 600) -> str:
    env = {**os.environ, "MARVIN_ROUTER": "marvin", "SIM_TESTS": "1", "SIM_RATE": "1"}
    command = [compose, "--project-name", PROJECT, "--file", str(DEV_STACK), "--profile", "sim", *args]
    done = docker.run(*command, timeout=timeout, check=False, env=env, cwd=ROOT)
    assert done.returncode == 0, f"docker compose {' '.join(args)} failed:\n{done.stdout[-2000:]}{done.stderr[-2000:]}"
    return done.stdout


def _container(service: str) -> str:
    found = docker.run("docker", "ps", "-aq", "--filter", f"label=com.docker.compose.project={PROJECT}",
                       "--filter", f"label=com.docker.compose.service={service}").stdout.split()  # fmt: skip
    assert len(found) == 1, f"{service}: containers {found}"
    return found[0]


def _inspect(container: str) -> dict:
    return json.loads(docker.run("docker", "inspect", container).stdout)[0]


@pytest.fixture
def sim_stack(compose: str, images: dict[str, str]) -> Iterator[str]:
    _compose(compose, "down", "--volumes", "--remove-orphans")
    try:
        _compose(compose, "up", "--detach", "--no-build")
        yield compose
    finally:
        logs = docker.run(compose, "--project-name", PROJECT, "--file", str(DEV_STACK), "--profile", "sim",
                          "logs", "--no-color", "--tail", "200", check=False, cwd=ROOT)  # fmt: skip
        (ROOT / "build").mkdir(exist_ok=True)
        (ROOT / "build" / "docker-sim-stack.log").write_text(logs.stdout + logs.stderr)
        _compose(compose, "down", "--volumes", "--remove-orphans")


def _files(container: str, path: str) -> dict[str, tuple[int, bytes]]:
    """The files under `path` of a (stopped) container, its volumes included -> (owner's uid, bytes)."""
    archive = docker.run("docker", "cp", f"{container}:{path}", "-", text=False).stdout
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        return {m.name: (m.uid, tar.extractfile(m).read()) for m in tar.getmembers() if m.isfile()}


def test_the_sim_stack_flies_test_1_in_containers_at_real_time(sim_stack: str, images: dict[str, str]) -> None:
    lab = _container("sim-lab")
    services = {service: _container(service) for service in SERVICES}
    healthy: set[str] = set()
    deadline = time.monotonic() + MISSION_TIMEOUT_S
    while _inspect(lab)["State"]["Running"]:
        assert time.monotonic() < deadline, f"test 1 did not end within {MISSION_TIMEOUT_S:.0f} s"
        for service, container in services.items():
            state = _inspect(container)["State"]
            assert state["Running"], f"{service} stopped mid-mission: {state}"
            if state["Health"]["Status"] == "healthy":
                healthy.add(service)
        time.sleep(POLL_S)
    assert _inspect(lab)["State"]["ExitCode"] == 0, "the campaign reported an error (build/docker-sim-stack.log)"
    assert healthy == set(SERVICES), f"never healthy by their own healthcheck: {set(SERVICES) - healthy}"

    runs = _files(lab, "/var/lib/marvin/runs")
    (summary_name,) = [name for name in runs if name.endswith("summary.json")]
    summary = json.loads(runs[summary_name][1])
    (test,) = summary["tests"]
    FIGURES["test 1 in containers"] = (
        f"docked by the truth {summary['truth']['docked_by_truth']}/{len(test['drones'])}, "
        f"contacts {summary['contacts']}, lab_max_lag_s {test['lab_max_lag_s']}"
    )

    # Every file of the run and of the apf's plots and checkpoint is the service user's (uid 1000), not root's.
    written = {**runs, **_files(services["apf"], "/var/lib/marvin")}
    assert any(name.endswith(".png") for name in written), "the apf wrote no mission plot"
    others = sorted(name for name, (uid, _) in written.items() if uid != 1000)
    assert not others, f"written by another user than the service's: {others[:5]}"
    for service, container in {**services, "sim-lab": lab, "router": _container("router")}.items():
        logging = _inspect(container)["HostConfig"]["LogConfig"]
        assert logging["Type"] == "json-file" and logging["Config"] == LOG_CAP, f"{service}'s logs: {logging}"
    # Last, so a run judged short still has the checks above reported.
    assert summary["truth"]["docked_by_truth"] == len(test["drones"]) == 3
    assert summary["truth"]["crashes"] == 0 and summary["contacts"] == 0


def test_the_run_leaves_no_container_behind(compose: str) -> None:
    left = docker.run("docker", "ps", "-aq", "--filter", f"label=com.docker.compose.project={PROJECT}").stdout
    assert left.split() == []
