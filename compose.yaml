# MARVIN-Z in the lab: a Zenoh router and the four services, each in client mode to the router with
# multicast scouting off (scouting does not cross container bridges). Hardware addresses come from
# the environment (defaults below are the ORION lab's; override them in deploy/lab.env or the shell).
name: marvin-z

x-service: &service
  build:
    context: .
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
        EXTRA: vision
    command: ["marvin-vision"]
    environment:
      MARVIN_INSTANCE: cam0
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
      # Host networking has no service names: reach the router through its published port.
      MARVIN_ZENOH_CONNECT: tcp/${MARVIN_ROUTER_HOST:-127.0.0.1}:7447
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

  tello-gateway:
    <<: *service
    build:
      context: .
      args:
        EXTRA: gateway
    command: ["marvin-tello-gateway"]
    environment:
      MARVIN_INSTANCE: "0"
      MARVIN_ZENOH_CONNECT: tcp/${MARVIN_ROUTER_HOST:-127.0.0.1}:7447
    # The drones answer on UDP 8889 and push state to port 8890 of the sender's address.
    network_mode: host
