# The shape every MARVIN-Z container shares: image, command, healthcheck, log limits and the settings
# that do not depend on where it runs. Not a stack to run (no service here knows its router): the stacks
# extend these services and add where each one runs and whom it talks to:
#
#   compose.yaml (repository root)   the single-host development stack, with the simulated lab
#   deploy/compose/<board>.yaml      one board of the lab each: router, vision, tracker, apf, gateway
#
# Relative paths here are relative to this file, wherever it is extended from.

x-logging: &logging
  # Docker keeps json-file logs forever by default; a board's SD card fills with a chatty service.
  driver: json-file
  options:
    max-size: 10m
    max-file: "5"

x-healthcheck: &healthcheck
  # The command asks the service itself over the bus (`marvin health`); a check opens its own Zenoh
  # session, so keep it infrequent on a Pi.
  interval: 30s
  timeout: 10s
  retries: 3
  start_period: 30s

x-service: &service
  env_file:
    - ../lab.env
  restart: unless-stopped
  logging: *logging

x-marvin-router: &marvin-router
  # The router for a lab with no registry, or none holding the official image (MARVIN_ROUTER=marvin, the
  # stacks extend `${MARVIN_ROUTER:-zenoh}-...`): `marvin router` in the project's own image, the
  # eclipse-zenoh of constraints.txt (the official image's version), taking the same `-c FILE`.
  image: ghcr.io/orion-lab/marvin-z-router:${MARVIN_VERSION:-0.1.0}
  entrypoint: ["marvin", "router"]
  env_file:
    - ../lab.env

services:
  zenoh-router:
    image: eclipse/zenoh:1.10.2
    # Plain TCP: the development stack's (compose.yaml), on one host. The lab's router boards run
    # zenoh-secure-router below (deploy/compose/router.yaml). plain-router.json5 holds every session's lease,
    # keep-alives and open timeout (services/common/bus.py): clients notice a lost router within 2 s and
    # reach the other one (docs/decisions/0016-router-failover.md).
    command: ["-c", "/etc/marvin/zenoh/plain-router.json5"]
    ports:
      - "7447:7447"  # Zenoh, the only port anything uses
    volumes:
      - ../zenoh:/etc/marvin/zenoh:ro
    restart: unless-stopped
    logging: *logging

  marvin-router:
    extends: zenoh-router
    <<: *marvin-router

  vision:
    <<: *service
    image: ghcr.io/orion-lab/marvin-z-vision:${MARVIN_VERSION:-0.1.0}
    command: ["marvin-vision"]
    healthcheck:
      <<: *healthcheck
      test: ["CMD", "marvin", "health", "vision", "--timeout", "5"]
    environment:
      MARVIN_INSTANCE: cam0
      MARVIN_CAMERA_ID: cam0
    # The RealSense camera is a USB device of the vision board, reached without `privileged`. The host's
    # /dev/bus/usb is bind-mounted, not listed under `devices:`, which copies the device nodes present at
    # start: a D435i re-enumerates after a reset at a new bus path that only the live host directory shows.
    # The cgroup rule lets the container open any USB device node (char major 189) there; the host's udev
    # rule (deploy/udev/99-marvin-realsense.rules) gives the camera's node to group plugdev, which the
    # service user joins by number (CAMERA_GID: the host's plugdev, 46 on Debian and Ubuntu). Read-only
    # still lets libusb write to a device node (Linux checks a mount's write access for regular files
    # only); it keeps the container from adding anything to the host's directory.
    device_cgroup_rules:
      - "c 189:* rmw"
    group_add:
      - "${CAMERA_GID:-46}"
    volumes:
      - /dev/bus/usb:/dev/bus/usb:ro
      # The secure profile (docs/lab.md), which the board files select: every role's Zenoh file, and this
      # board's three files from `marvin certs export ROLE` (ca.pem, ROLE.pem, ROLE-key.pem).
      - ../zenoh:/etc/marvin/zenoh:ro
      - ${MARVIN_CERTS_DIR:-/etc/marvin/certs}:/etc/marvin/certs:ro

  tracker-bridge:
    <<: *service
    image: ghcr.io/orion-lab/marvin-z-tracker-bridge:${MARVIN_VERSION:-0.1.0}
    command: ["marvin-tracker-bridge"]
    healthcheck:
      <<: *healthcheck
      test: ["CMD", "marvin", "health", "tracker_bridge", "--timeout", "5"]
    environment:
      MARVIN_INSTANCE: "0"
      MARVIN_DECIMATION: "2"
      MARVIN_TRACK_CONFIRM_FRAMES: "600"
      MARVIN_TRACK_V_MAX_MPS: "1.5"
      MARVIN_TRACK_MAX_JUMP_M: "0.3"
    # NatNet multicast from Motive arrives on the lab LAN. Host networking has no service names: the
    # router is reached by address.
    network_mode: host
    volumes:
      # The secure profile (docs/lab.md), which the board files select: every role's Zenoh file, and this
      # board's three files from `marvin certs export ROLE` (ca.pem, ROLE.pem, ROLE-key.pem).
      - ../zenoh:/etc/marvin/zenoh:ro
      - ${MARVIN_CERTS_DIR:-/etc/marvin/certs}:/etc/marvin/certs:ro

  apf:
    <<: *service
    image: ghcr.io/orion-lab/marvin-z-apf:${MARVIN_VERSION:-0.1.0}
    command: ["marvin-apf"]
    healthcheck:
      <<: *healthcheck
      test: ["CMD", "marvin", "health", "apf", "--timeout", "5"]
    environment:
      MARVIN_INSTANCE: "0"
      MARVIN_CHASER_IDS: d1,d2,d3
      MARVIN_PLOT_DIR: /var/lib/marvin/plots
      # The mission checkpoint a restarted container resumes (within checkpoint.resume_s): on a volume,
      # so it outlives the container compose replaces.
      MARVIN_CHECKPOINT_DIR: /var/lib/marvin/state
    volumes:
      # The secure profile (docs/lab.md), which the board files select: every role's Zenoh file, and this
      # board's three files from `marvin certs export ROLE` (ca.pem, ROLE.pem, ROLE-key.pem).
      - ../zenoh:/etc/marvin/zenoh:ro
      - ${MARVIN_CERTS_DIR:-/etc/marvin/certs}:/etc/marvin/certs:ro
      - plots:/var/lib/marvin/plots
      - state:/var/lib/marvin/state

  tello-gateway:
    <<: *service
    image: ghcr.io/orion-lab/marvin-z-tello-gateway:${MARVIN_VERSION:-0.1.0}
    command: ["marvin-tello-gateway"]
    healthcheck:
      <<: *healthcheck
      test: ["CMD", "marvin", "health", "tello_gateway", "--timeout", "5"]
    environment:
      MARVIN_INSTANCE: "0"
      # The latched e-stop (docs/decisions/0015-latched-estop.md), on a volume the stack declares.
      MARVIN_STATE_DIR: /var/lib/marvin/state
    # The drones answer on UDP 8889 and push state to port 8890 of the sender's address.
    network_mode: host

  # The simulated lab (Tello drones, Motive, RealSense camera, clock) and the campaign operator, in place
  # of the hardware: only the development stack runs it (compose.yaml gives its command), on the host's
  # network beside the gateway and the bridge. A campaign run ends; nothing restarts it.
    volumes:
      # The secure profile (docs/lab.md), which the board files select: every role's Zenoh file, and this
      # board's three files from `marvin certs export ROLE` (ca.pem, ROLE.pem, ROLE-key.pem).
      - ../zenoh:/etc/marvin/zenoh:ro
      - ${MARVIN_CERTS_DIR:-/etc/marvin/certs}:/etc/marvin/certs:ro
      - state:/var/lib/marvin/state

  sim-lab:
    <<: *service
    image: ghcr.io/orion-lab/marvin-z-sim-lab:${MARVIN_VERSION:-0.1.0}
    environment:
      MARVIN_INSTANCE: lab
    network_mode: host
    restart: "no"
    volumes:
      - runs:/var/lib/marvin/runs

  zenoh-secure-router:
    # Mutual TLS and access control by certificate (deploy/zenoh/router.json5), with the router board's
    # trusted.pem, router.pem and router-key.pem from `marvin certs export router`.
    image: eclipse/zenoh:1.10.2
    command: ["-c", "/etc/marvin/zenoh/router.json5"]
    ports:
      - "7447:7447"  # Zenoh over TLS only (deploy/zenoh/router.json5 listens on tls/ alone)
    volumes:
      - ../zenoh:/etc/marvin/zenoh:ro
      - ${MARVIN_CERTS_DIR:-/etc/marvin/certs}:/etc/marvin/certs:ro
    restart: unless-stopped
    logging: *logging

  marvin-secure-router:
    extends: zenoh-secure-router
    <<: *marvin-router

# Each stack that runs a service with a volume declares the volume again: Compose takes top-level
# volumes from the file it runs, not from the one a service extends.
volumes:
  plots:
  state:
  runs:
