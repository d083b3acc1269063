"""Every image's requirements resolve to binary wheels for linux/amd64 and linux/arm64 at the image's Python.

pip resolves for a platform it does not run on (`--platform`, `--python-version`, `--only-binary=:all:`), from
index metadata only, so no emulation is needed. It still evaluates environment markers on this host, so the
image requirements carry none, and a marker further down the tree that would decide otherwise on the target
fails here too. The images come from docker-bake.hcl, their Python and Debian release from the Dockerfile.

The table for every image and platform: `python -m tests.deploy.test_wheels`.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
import urllib.request
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from packaging.markers import default_environment
from packaging.requirements import Requirement

ROOT = Path(__file__).resolve().parents[2]
PLATFORMS = {"linux/amd64": "x86_64", "linux/arm64": "aarch64"}
"""Docker platform -> the machine name in wheel tags and in `platform_machine`."""
GLIBC = {"bookworm": 36, "trixie": 41}
"""glibc 2.N of each Debian release a python image is built on: the newest manylinux tag it runs."""
KEY_PACKAGES = (
    "eclipse-zenoh",
    "msgspec",
    "numpy",
    "matplotlib",
    "openvino",
    "opencv-python-headless",
    "onnx",
    "pyrealsense2",
    "mcap",
)
"""Those whose resolved versions the table shows."""
CONSTRAINTS = ROOT / "constraints.txt"
"""The versions every image installs (the Dockerfile and `make wheelhouse` read the same file)."""
PIP_CACHE = Path(tempfile.gettempdir()) / "marvin-z-wheel-check-cache"
"""Outside the test's tmp dirs so a rerun takes the metadata it already fetched."""

_TARGET = re.compile(r'^target\s+"([^"]+)"\s*\{(.*?)^\}', re.MULTILINE | re.DOTALL)
_EXTRA = re.compile(r'\bEXTRA\s*=\s*"([^"]*)"')
_DEFAULT_GROUP = re.compile(r'^group\s+"default"\s*\{\s*targets\s*=\s*\[([^\]]*)\]', re.MULTILINE)
_VERSION = re.compile(r'^variable\s+"VERSION"\s*\{\s*default\s*=\s*"([^"]+)"', re.MULTILINE)
_BASE = re.compile(r"^ARG\s+BASE_IMAGE=python:(\d+\.\d+)-slim-(\w+)\s*$", re.MULTILINE)
_NOT_FOUND = re.compile(r"Could not find a version that satisfies the requirement (\S+)(?: \(from ([^)]*)\))?")


def bake_images(text: str | None = None) -> dict[str, str]:
    """docker-bake.hcl's targets (those not named `_...`, which are only inherited) -> their EXTRA."""
    text = (ROOT / "docker-bake.hcl").read_text() if text is None else text
    images = {}
    for name, body in _TARGET.findall(text):
        if not name.startswith("_"):
            extra = _EXTRA.search(body)
            assert extra, f"bake target {name} sets no EXTRA build argument"
            images[name] = extra.group(1)
    assert images, "docker-bake.hcl defines no target"
    return images


def image_python() -> tuple[str, str]:
    """The images' Python version and Debian release, from the Dockerfile's default base image."""
    found = _BASE.search((ROOT / "Dockerfile").read_text())
    assert found, "the Dockerfile's default BASE_IMAGE is not `python:X.Y-slim-RELEASE`"
    return found.group(1), found.group(2)


def platform_tags(machine: str, release: str) -> list[str]:
    """Every manylinux tag a Debian `release` runs for `machine`: pip takes `--platform` literally."""
    assert release in GLIBC, f"glibc of Debian {release} unknown: add it to GLIBC"
    tags = [f"manylinux_2_{minor}_{machine}" for minor in range(17, GLIBC[release] + 1)]
    return [f"manylinux2014_{machine}", *tags]


def extras() -> dict[str, list[str]]:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]


def image_requirements(extra: str) -> list[str]:
    """What `pip install '.[EXTRA]'` asks for directly: the core and each named extra."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    wanted = list(project["dependencies"])
    for name in extra.split(","):
        wanted += project["optional-dependencies"][name]
    return wanted


@dataclass
class Resolution:
    image: str
    platform: str
    versions: dict[str, str] = field(default_factory=dict)
    """Every resolved distribution (normalised name) -> version; empty when it did not resolve."""
    missing: str = ""
    """pip's complaint when it did not resolve: the requirement no binary wheel satisfies."""
    marker_drift: list[str] = field(default_factory=list)
    """Requirements whose marker pip decided on this host and the target decides otherwise."""

    @property
    def cell(self) -> str:
        if self.missing:
            return f"MISSING {self.missing}"
        key = [f"{name} {self.versions[name]}" for name in KEY_PACKAGES if name in self.versions]
        return "OK: " + ", ".join(key)


def _normalise(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _drift(report: dict, machine: str, python: str) -> list[str]:
    host = report["environment"]
    target = {
        **host,
        "platform_machine": machine,
        "python_version": python,
        "python_full_version": f"{python}.0",
        "implementation_version": f"{python}.0",
    }
    drift = []
    for item in report["install"]:
        name = item["metadata"]["name"]
        for extra in ["", *item.get("requested_extras", [])]:
            for line in item["metadata"].get("requires_dist", []):
                requirement = Requirement(line)
                marker = requirement.marker
                if marker and marker.evaluate({**host, "extra": extra}) != marker.evaluate({**target, "extra": extra}):
                    drift.append(f"{name} requires {line}")
    return sorted(set(drift))


def resolve(wheel: Path, image: str, extra: str, platform: str, cache: Path, target_dir: Path) -> Resolution:
    python, release = image_python()
    machine = PLATFORMS[platform]
    command = [sys.executable, "-m", "pip", "install", "--dry-run", "--report", "-", "--quiet", "--ignore-installed"]
    command += ["--only-binary=:all:", "--python-version", python, "--target", str(target_dir)]
    command += ["--cache-dir", str(cache), "--disable-pip-version-check", "--constraint", str(CONSTRAINTS)]
    for tag in platform_tags(machine, release):
        command += ["--platform", tag]
    done = subprocess.run([*command, f"{wheel}[{extra}]"], capture_output=True, text=True, timeout=600)
    result = Resolution(image, platform)
    if done.returncode != 0:
        errors = [line for line in done.stderr.splitlines() if line.startswith("ERROR:")]
        found = _NOT_FOUND.search(done.stderr)
        if found:
            result.missing = found.group(1) + (f" (from {found.group(2)})" if found.group(2) else "")
        else:
            result.missing = " ".join(errors) or done.stderr.strip()[-500:]
        return result
    report = json.loads(done.stdout)
    result.versions = {_normalise(i["metadata"]["name"]): i["metadata"]["version"] for i in report["install"]}
    result.marker_drift = _drift(report, machine, python)
    return result


def index_unreachable() -> str:
    """Why the package index cannot be used from here, or "" when it answers."""
    index = os.environ.get("PIP_INDEX_URL", "https://pypi.org/simple/").rstrip("/")
    try:
        urllib.request.urlopen(urllib.request.Request(f"{index}/msgspec/", method="HEAD"), timeout=5).close()
    except (OSError, ValueError) as exc:
        return f"the package index {index} is unreachable ({exc}): cannot resolve the images' wheels"
    return ""


def project_wheel(out: Path) -> Path:
    """The project's own wheel, built from what the Dockerfile copies into the image."""
    source = out / "src"
    source.mkdir()
    for line in (ROOT / "Dockerfile").read_text().splitlines():
        if line.startswith("COPY "):
            if line.split()[-1].startswith("/"):
                continue  # the wheelhouse and the constraints, not the project's sources
            for name in line.split()[1:-1]:
                copy = shutil.copytree if (ROOT / name).is_dir() else shutil.copy2
                copy(ROOT / name, source / name)
    command = [sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--disable-pip-version-check"]
    subprocess.run([*command, "--wheel-dir", str(out), str(source)], check=True, capture_output=True, timeout=300)
    return next(out.glob("marvin_z-*.whl"))


def resolve_all(work: Path) -> Iterator[Resolution]:
    wheel = project_wheel(work)
    jobs = [(image, extra, platform) for image, extra in bake_images().items() for platform in PLATFORMS]
    with ThreadPoolExecutor(max_workers=4) as pool:
        futures = [
            pool.submit(resolve, wheel, image, extra, platform, PIP_CACHE, work / f"target-{n}")
            for n, (image, extra, platform) in enumerate(jobs)
        ]
        for future in futures:
            yield future.result()


@pytest.fixture(scope="module")
def resolutions(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, str], Resolution]:
    reason = index_unreachable()
    if reason:
        pytest.skip(reason)
    return {(r.image, r.platform): r for r in resolve_all(tmp_path_factory.mktemp("wheels"))}


CASES = [(image, platform) for image in bake_images() for platform in PLATFORMS]


@pytest.mark.slow
@pytest.mark.parametrize(("image", "platform"), CASES, ids=[f"{i}-{p.split('/')[1]}" for i, p in CASES])
def test_every_image_resolves_to_binary_wheels(
    resolutions: dict[tuple[str, str], Resolution], image: str, platform: str
) -> None:
    result = resolutions[image, platform]
    python, _ = image_python()
    assert not result.missing, f"{image} on {platform}, Python {python}: no binary wheel for {result.missing}"
    assert not result.marker_drift, f"{image} on {platform}: pip decided these on this host: {result.marker_drift}"


@pytest.mark.parametrize("image", sorted(bake_images()))
def test_image_requirements_carry_no_environment_marker(image: str) -> None:
    marked = [r for r in image_requirements(bake_images()[image]) if Requirement(r).marker is not None]
    assert not marked, f"{image}: {marked} are decided on the building host's platform, not the image's"


def test_the_bake_file_builds_every_image_both_platforms_at_the_project_version() -> None:
    text = (ROOT / "docker-bake.hcl").read_text()
    default = _DEFAULT_GROUP.search(text)
    assert default, "docker-bake.hcl has no default group"
    assert set(re.findall(r'"([^"]+)"', default.group(1))) == set(bake_images(text))
    version = _VERSION.search(text)
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert version and version.group(1) == project["version"]
    assert all(set(extra.split(",")) <= set(extras()) for extra in bake_images(text).values())
    assert set(PLATFORMS) <= set(re.findall(r"linux/\w+", text))


def test_a_marker_the_host_decides_otherwise_is_found() -> None:
    """The check the resolution relies on, against a report shaped as pip writes it."""
    report = {
        "environment": {**default_environment(), "platform_machine": "x86_64"},
        "install": [
            {
                "metadata": {
                    "name": "camera-lib",
                    "requires_dist": ["usb-x86 ; platform_machine == 'x86_64'", "numpy>=2; python_version >= '3.9'"],
                }
            }
        ],
    }
    assert _drift(report, "aarch64", "3.12") == ["camera-lib requires usb-x86 ; platform_machine == 'x86_64'"]
    assert _drift(report, "x86_64", "3.12") == []


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as work:
        python, release = image_python()
        print(f"Python {python} on Debian {release} (glibc 2.{GLIBC[release]})\n")
        print("| image | platform | wheels |\n|---|---|---|")
        for resolution in resolve_all(Path(work)):
            drift = f" (host-decided markers: {resolution.marker_drift})" if resolution.marker_drift else ""
            print(f"| {resolution.image} | {resolution.platform} | {resolution.cell}{drift} |")
