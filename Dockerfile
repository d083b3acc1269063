# One image per service: `docker buildx build --platform linux/amd64,linux/arm64 --build-arg EXTRA=apf .`
# installs only that service's extras, comma-separated (apf, tracker and gateway stay free of OpenVINO,
# OpenCV and torch; the vision image is `EXTRA=vision,realsense`).
FROM python:3.11-slim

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
RUN pip install ".[${EXTRA}]"

RUN useradd --create-home --uid 1000 marvin
# compose mounts its named volumes here; made and owned now, or Docker creates them root-owned and the
# service (not root) cannot write its plots or campaign runs.
RUN mkdir -p /var/lib/marvin/plots /var/lib/marvin/state /var/lib/marvin/runs && chown -R marvin:marvin /var/lib/marvin
USER marvin
