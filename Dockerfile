# One image per service: `docker buildx build --platform linux/amd64,linux/arm64 --build-arg EXTRA=apf .`
# installs only that service's extra (apf, tracker and gateway stay free of OpenVINO, OpenCV and torch).
FROM python:3.11-slim

ARG EXTRA=apf
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1

# librealsense needs libusb at import time; only the vision image carries it.
RUN if [ "$EXTRA" = "vision" ] || [ "$EXTRA" = "all" ]; then \
        apt-get update && apt-get install -y --no-install-recommends libusb-1.0-0 && rm -rf /var/lib/apt/lists/*; \
    fi

WORKDIR /opt/marvin
COPY pyproject.toml README.md ./
COPY schemas ./schemas
COPY services ./services
COPY sim ./sim
RUN pip install ".[${EXTRA}]"

RUN useradd --create-home --uid 1000 marvin
USER marvin
