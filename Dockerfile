# One image per service, for linux/amd64 and linux/arm64: `docker buildx bake` (docker-bake.hcl names
# them) passes EXTRA, that service's extras, comma-separated (apf, tracker and gateway stay free of
# OpenVINO, OpenCV and torch; the vision image is `EXTRA=vision,realsense`).
# Python 3.12, not the 3.11 the project also supports: pyrealsense2 publishes linux aarch64 wheels for
# cp310 and cp312 only, so on 3.11 a Pi's vision image would have no camera. Debian bookworm (glibc 2.36),
# the release `make check-arm64` emulates. tests/deploy/test_wheels.py checks that every image resolves to
# binary wheels on both architectures for this base; only those are installed (no compiler in the image).
FROM python:3.12-slim-bookworm

ARG EXTRA=apf
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1

# librealsense needs libusb at import time; only an image with the realsense extra carries it.
RUN case ",$EXTRA," in *,realsense,*|*,all,*) \
        apt-get update && apt-get install -y --no-install-recommends libusb-1.0-0 && rm -rf /var/lib/apt/lists/*;; \
    esac

WORKDIR /opt/marvin
COPY pyproject.toml README.md ./
COPY schemas ./schemas
COPY services ./services
COPY sim ./sim
RUN pip install --only-binary=:all: ".[${EXTRA}]"

# plugdev (gid 46, as on the Debian and Ubuntu hosts): the group the host's udev rule gives the RealSense
# camera's USB node (deploy/udev/), so the vision service opens it without root or `privileged`.
RUN useradd --create-home --uid 1000 --groups plugdev marvin
# compose mounts its named volumes here; made and owned now, or Docker creates them root-owned and the
# service (not root) cannot write its plots or campaign runs.
RUN mkdir -p /var/lib/marvin/plots /var/lib/marvin/state /var/lib/marvin/runs && chown -R marvin:marvin /var/lib/marvin
USER marvin
