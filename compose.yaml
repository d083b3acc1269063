# MARVIN-Z in the lab: a Zenoh router and the four services, each in client mode to the router with
# multicast scouting off (scouting does not cross container bridges).
#
#   docker compose up                                        # the lab: hardware addresses below
#   docker compose --env-file deploy/sim.env --profile sim up   # no hardware: adds the simulated lab
#
# Addresses and modes come from variables (defaults: the ORION lab's hardware); deploy/lab.env holds
# the settings every container shares.
name: marvin-z

x-service: &service
  env_file:
    - deploy/lab.env
  restart: unless-stopped
  depends_on:
    - router

services:
  router:
    image: eclipse/zenoh:1.10.2
    command: ["--cfg", "scouting/multicast/enabled:false"]
    ports:
      - "7447:7447"
      - "8000:8000"
    restart: unless-stopped

  vision:
    <<: *service
    build:
      context: .
      args:
        # pyrealsense2 for the default source, a live D435i (the wheel is x86_64 only: an arm64 board
        # installs none and runs synthetic or recorded frames).
        EXTRA: vision,realsense
    command: ["marvin-vision"]
    environment:
      MARVIN_INSTANCE: cam0
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT_BRIDGED:-tcp/router:7447}
      MARVIN_SOURCE: ${VISION_SOURCE:-realsense}
      MARVIN_CAMERA_ID: cam0
      # Camera -> APF (4x4, row-major), measured in the lab; the default is the simulated lab's camera.
      MARVIN_EXTRINSICS_MATRIX: ${CAMERA_EXTRINSICS:-[[0,-0.371391,0.928477,-3],[1,0,0,0],[0,0.928477,0.371391,-1.2],[0,0,0,1]]}
    # The RealSense camera is a USB device of the vision board.
    privileged: true
    devices:
      - /dev/bus/usb:/dev/bus/usb

  tracker-bridge:
    <<: *service
    build:
      context: .
      args:
        EXTRA: tracker
    command: ["marvin-tracker-bridge"]
    environment:
      MARVIN_INSTANCE: "0"
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      # Host networking has no service names: reach the router through its published port.
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT_HOST:-tcp/127.0.0.1:7447}
      MARVIN_SERVER_ADDRESS: ${MOTIVE_ADDRESS:-192.168.10.2}
      MARVIN_LOCAL_ADDRESS: ${MOTIVE_LOCAL_ADDRESS:-0.0.0.0}
      MARVIN_MULTICAST: ${MOTIVE_MULTICAST:-true}
      # Only Motive's own datagrams are taken; true for a Motive that streams from another address.
      MARVIN_ACCEPT_ANY_SOURCE: ${MOTIVE_ACCEPT_ANY_SOURCE:-false}
      MARVIN_DECIMATION: "2"
      MARVIN_TRACK_CONFIRM_FRAMES: "600"
      MARVIN_TRACK_V_MAX_MPS: "1.5"
      MARVIN_TRACK_MAX_JUMP_M: "0.3"
    # NatNet multicast from Motive arrives on the lab LAN.
    network_mode: host

  apf:
    <<: *service
    build:
      context: .
      args:
        EXTRA: apf
    command: ["marvin-apf"]
    environment:
      MARVIN_INSTANCE: "0"
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT_BRIDGED:-tcp/router:7447}
      MARVIN_CHASER_IDS: d1,d2,d3
      MARVIN_PLOT_DIR: /var/lib/marvin/plots
    volumes:
      - plots:/var/lib/marvin/plots

  tello-gateway:
    <<: *service
    build:
      context: .
      args:
        EXTRA: gateway
    command: ["marvin-tello-gateway"]
    environment:
      MARVIN_INSTANCE: "0"
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT_HOST:-tcp/127.0.0.1:7447}
      MARVIN_DRONES: ${TELLO_DRONES:-d1=192.168.10.11,d2=192.168.10.12,d3=192.168.10.13}
      MARVIN_LISTEN_HOST: ${TELLO_LISTEN_HOST:-0.0.0.0}
    # The drones answer on UDP 8889 and push state to port 8890 of the sender's address.
    network_mode: host

  # --profile sim: the simulated lab (Tello drones, Motive, RealSense camera, clock) and the campaign
  # operator, in place of the hardware. It shares the host's network with the gateway and the bridge.
  sim-lab:
    <<: *service
    profiles: ["sim"]
    build:
      context: .
      args:
        EXTRA: sim
    command:
      - marvin
      - campaign
      - --external-services
      - --tests
      - ${SIM_TESTS:-1}
      - --drone-base
      - ${SIM_DRONE_BASE:-127.0.0.2}
      - --natnet-address
      - ${SIM_NATNET_ADDRESS:-127.0.0.1}
      - --rate
      - ${SIM_RATE:-4}
      - --quiet
      - --out
      - /var/lib/marvin/runs
    environment:
      MARVIN_INSTANCE: lab
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT_HOST:-tcp/127.0.0.1:7447}
    network_mode: host
    restart: "no"
    volumes:
      - runs:/var/lib/marvin/runs

volumes:
  plots:
  runs:
