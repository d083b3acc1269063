# One image per service, for linux/amd64 and linux/arm64: `docker buildx bake` (docker-bake.hcl names
# them) passes EXTRA, that service's extras, comma-separated (apf, tracker and gateway stay free of
# OpenVINO, OpenCV and torch; the vision image is `EXTRA=vision,realsense`).
#
# Installs from a wheelhouse only, binary wheels at the versions of constraints.txt: so a lab builds it on a
# network with no internet, `make wheelhouse PLATFORM=linux/amd64 PYTHON_VERSION=3.12` on a machine with an
# index writes wheelhouse/linux-amd64-py3.12/, and the build takes the folder of its own architecture and
# Python. Without that folder (a fresh clone, `docker compose up --build`) the build downloads the same
# wheels from the index first. BASE_IMAGE is any Debian image with python3 and its venv module: the
# official python image by default, or one made from Debian's own packages (tests/docker/engine.py).
# Python 3.12 by default, not the 3.11 the project also supports: pyrealsense2 publishes linux aarch64 wheels
# for cp310 and cp312 only, so on 3.11 a Pi's vision image would have no camera. Debian bookworm (glibc
# 2.36), the release `make check-arm64` emulates. tests/deploy/test_wheels.py checks that every image
# resolves to binary wheels on both architectures for this base; only those are installed (no compiler).
ARG BASE_IMAGE=python:3.12-slim-bookworm

FROM ${BASE_IMAGE} AS build
ARG EXTRA=apf
ENV PYTHONDONTWRITEBYTECODE=1 PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1
# The wildcard lets a checkout without a wheelhouse build: the folder's contents, if any, beside the pins.
COPY constraints.txt wheelhouse* /wheelhouse/
WORKDIR /opt/marvin/src
COPY pyproject.toml README.md ./
COPY schemas ./schemas
COPY services ./services
COPY sim ./sim
# A venv: Debian's own Python refuses installs into the system's (PEP 668), and the final stage takes the
# venv alone, without the wheelhouse or the sources. Nothing runs pip or setuptools there: Python 3.11's venv
# seeds both (10 MB; 3.12's seeds pip alone), and both go.
RUN set -e; \
    wheels="/wheelhouse/linux-$(dpkg --print-architecture)-py$(python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')"; \
    python3 -m venv /opt/marvin/venv; \
    export PIP_CONSTRAINT=/wheelhouse/constraints.txt; \
    if [ ! -d "$wheels" ]; then \
        echo "no $wheels in the build context: downloading its wheels from the package index"; \
        /opt/marvin/venv/bin/pip download --only-binary=:all: --dest "$wheels" ".[${EXTRA}]" setuptools; \
    fi; \
    /opt/marvin/venv/bin/pip install --no-index --find-links "$wheels" --only-binary=:all: ".[${EXTRA}]"; \
    /opt/marvin/venv/bin/pip uninstall --yes setuptools pip

FROM ${BASE_IMAGE}
ARG EXTRA=apf
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PATH=/opt/marvin/venv/bin:$PATH

# librealsense needs libusb at import time; only an image with the realsense extra carries it. A base that
# already has it (the local one tests/docker makes) needs no package index here.
RUN case ",$EXTRA," in *,realsense,*|*,all,*) \
        ldconfig -p | grep -q libusb-1.0 || { apt-get update && apt-get install -y --no-install-recommends \
            libusb-1.0-0 && rm -rf /var/lib/apt/lists/*; };; \
    esac

COPY --from=build /opt/marvin/venv /opt/marvin/venv
WORKDIR /opt/marvin
# plugdev (gid 46, as on the Debian and Ubuntu hosts): the group the host's udev rule gives the RealSense
# camera's USB node (deploy/udev/), so the vision service opens it without root or `privileged`.
RUN useradd --create-home --uid 1000 --groups plugdev marvin
# compose mounts its named volumes here; made and owned now, or Docker creates them root-owned and the
# service (not root) cannot write its plots or campaign runs.
RUN mkdir -p /var/lib/marvin/plots /var/lib/marvin/state /var/lib/marvin/runs && chown -R marvin:marvin /var/lib/marvin
USER marvin
