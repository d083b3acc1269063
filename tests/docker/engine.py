"""The container suite's Docker: an engine (started here when the machine is root and has none), a base
image made from Debian's own packages (no registry), the wheelhouse and every image built from the
repository's Dockerfile on that base. Each step is cached: the base image by its tag, the wheelhouse by its
folder, the images by Docker's layer cache, so a rerun rebuilds only what the checkout changed."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

from tests.deploy.compose import ROOT, compose_binary
from tests.deploy.test_wheels import bake_images

BASE_IMAGE = "marvin-z-base:bookworm-debian"
"""The local base: Debian bookworm's python3 and venv module from `debootstrap`, imported as an image."""
BASE_PACKAGES = "python3,python3-venv,ca-certificates,libusb-1.0-0,passwd"
"""What the images need of the base: Python and its venv, libusb for librealsense, `useradd`."""
ENGINE_START_S = 60.0
"""How long a freshly started dockerd may take to answer."""
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
IMAGE_REPOSITORY = "ghcr.io/orion-lab/marvin-z"
"""Images are tagged as the compose files name them (deploy/compose/base.yaml), so the stacks run them."""


class DockerUnavailableError(RuntimeError):
    """No Docker engine can be had here; the text says why (the suite skips with it)."""


def run(*command: str, timeout: float = 600, check: bool = True, **kwargs) -> subprocess.CompletedProcess:
    """The command's result, its output as text unless `text=False`."""
    kwargs.setdefault("text", True)
    return subprocess.run(command, capture_output=True, timeout=timeout, check=check, **kwargs)


def _answers() -> bool:
    return shutil.which("docker") is not None and run("docker", "info", timeout=30, check=False).returncode == 0


@dataclass
class Engine:
    started: subprocess.Popen | None
    """The dockerd this suite started, stopped at its end; None when one was running already."""

    def stop(self) -> None:
        if self.started is not None:
            self.started.terminate()
            self.started.wait(timeout=60)


def start_engine(log_dir: Path) -> Engine:
    """The running engine, or one started here: root installs Debian's docker.io when dockerd is absent."""
    if _answers():
        return Engine(None)
    if os.geteuid() != 0:
        raise DockerUnavailableError("no Docker engine answers and this user is not root: cannot start dockerd")
    if shutil.which("dockerd") is None:
        if shutil.which("apt-get") is None:
            raise DockerUnavailableError("no Docker engine, no dockerd and no apt-get to install Debian's docker.io")
        _apt_install("docker.io")
    log = (log_dir / "dockerd.log").open("w")
    process = subprocess.Popen(["dockerd"], stdout=log, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + ENGINE_START_S
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise DockerUnavailableError(f"dockerd exited with {process.returncode}; see {log.name}")
        if _answers():
            return Engine(process)
        time.sleep(1)
    process.terminate()
    raise DockerUnavailableError(f"dockerd did not answer within {ENGINE_START_S:.0f} s; see {log.name}")


def _apt_install(package: str) -> None:
    """Debian's `package`, installed as root; the package lists are fetched first only when they are stale."""
    installed = run("apt-get", "install", "-y", "-qq", package, timeout=900, check=False)
    if installed.returncode != 0:
        run("apt-get", "update", "-qq", timeout=600, check=False)
        installed = run("apt-get", "install", "-y", "-qq", package, timeout=900, check=False)
    if installed.returncode != 0:
        raise DockerUnavailableError(f"apt-get install {package} failed: {installed.stderr.strip()[-400:]}")


def compose_or_unavailable() -> str:
    found = compose_binary()
    if found is None:
        raise DockerUnavailableError(
            "Docker Compose v2 (`docker-compose`, the dev extra's compose-go) is not installed"
        )
    return found


def image_exists(name: str) -> bool:
    return run("docker", "image", "inspect", name, check=False).returncode == 0


def make_base_image() -> str:
    """BASE_IMAGE, made once from Debian's packages with debootstrap (about a minute) and kept by the engine."""
    if image_exists(BASE_IMAGE):
        return BASE_IMAGE
    if shutil.which("debootstrap") is None:
        if os.geteuid() != 0 or shutil.which("apt-get") is None:
            raise DockerUnavailableError(
                "no debootstrap, and no root apt-get to install it: cannot make the local base image"
            )
        _apt_install("debootstrap")
    with tempfile.TemporaryDirectory(prefix="marvin-base-") as work:
        root = Path(work) / "root"
        made = run("debootstrap", "--variant=minbase", f"--include={BASE_PACKAGES}", "bookworm", str(root),
                   timeout=1200, check=False)  # fmt: skip
        if made.returncode != 0:
            # The Debian mirror is the one thing outside this machine the base needs, as the package index is
            # for the wheelhouse: without it no image can be built here at all.
            raise DockerUnavailableError(f"debootstrap of bookworm failed (no Debian mirror?): {made.stdout[-400:]}")
        # No apt lists nor downloaded packages in the image: it never installs from Debian again.
        for cache in ("var/cache/apt/archives", "var/lib/apt/lists"):
            for item in (root / cache).glob("*.deb" if "archives" in cache else "*_*"):
                item.unlink()
        tar = subprocess.Popen(["tar", "-C", str(root), "-c", "."], stdout=subprocess.PIPE)
        subprocess.run(["docker", "import", "-", BASE_IMAGE], stdin=tar.stdout, check=True, capture_output=True)
        tar.wait()
    return BASE_IMAGE


def base_python(base: str) -> str:
    found = run("docker", "run", "--rm", base, "python3", "-c", "import sys; print('%d.%d' % sys.version_info[:2])")
    return found.stdout.strip()


def make_wheelhouse(python: str, platform: str = "linux/amd64") -> Path:
    """`make wheelhouse` for the base's Python, unless its folder is there already (it needs a package index)."""
    folder = ROOT / "wheelhouse" / f"{platform.replace('/', '-')}-py{python}"
    if not any(folder.glob("*.whl")):
        venv = Path(os.sys.executable).parent.parent
        made = run(
            "make", "wheelhouse", f"VENV={venv}", "STAMP=", f"PLATFORM={platform}", f"PYTHON_VERSION={python}",
            cwd=ROOT, timeout=1200, check=False,
        )  # fmt: skip
        if made.returncode != 0:
            raise DockerUnavailableError(f"make wheelhouse failed (no package index?): {made.stderr.strip()[-400:]}")
    return folder


def image_name(target: str) -> str:
    return f"{IMAGE_REPOSITORY}-{target}:{VERSION}"


def build_images(base: str) -> dict[str, str]:
    """Every docker-bake.hcl target built from the Dockerfile on `base`, with no network (the wheelhouse
    is all it installs from) -> its image, tagged as the compose files name it."""
    images = {}
    for target, extra in bake_images().items():
        name = image_name(target)
        command = ["docker", "build", "--network", "none", "--build-arg", f"BASE_IMAGE={base}"]
        command += ["--build-arg", f"EXTRA={extra}", "--tag", name, str(ROOT)]
        built = run(*command, timeout=1800, check=False, env={**os.environ, "DOCKER_BUILDKIT": "0"})
        assert built.returncode == 0, f"docker build of {target} failed:\n{built.stdout[-3000:]}{built.stderr[-3000:]}"
        images[target] = name
    return images


def image_size_mb(name: str) -> float:
    return json.loads(run("docker", "image", "inspect", name).stdout)[0]["Size"] / 1e6
