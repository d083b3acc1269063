# MARVIN-Z on one host, for development: a Zenoh router and the four services, built from this checkout,
# on the simulated lab's addresses and clock. The lab's boards each run their own file instead
# (deploy/compose/<board>.yaml, see docs/lab.md); every service's shape is in deploy/compose/base.yaml.
#
#   docker compose --profile sim up --build   # the whole lab simulated: adds the simulated lab and a campaign
#   docker compose up --build                 # the router and services only, for a simulated lab run from a
#                                             # checkout (`marvin campaign --external-services`)
#
# Every service is in client mode to the router with multicast scouting off (deploy/lab.env), on the
# simulated clock (deploy/sim.env).
name: marvin-z

x-dev: &dev
  env_file:
    - deploy/sim.env  # after base.yaml's deploy/lab.env
  depends_on: [router]

services:
  router:
    # MARVIN_ROUTER=marvin: the project's own router image (offline labs: no eclipse/zenoh to pull).
    extends: {file: deploy/compose/base.yaml, service: "${MARVIN_ROUTER:-zenoh}-router"}

  vision:
    extends: {file: deploy/compose/base.yaml, service: vision}
    <<: *dev
    build:
      context: .
      args:
        # pyrealsense2 too, as the vision board's image has it, though here the camera is simulated.
        EXTRA: vision,realsense
    environment:
      MARVIN_ZENOH_CONNECT: tcp/router:7447
      MARVIN_SOURCE: synthetic
      # The simulated lab's camera pose (camera -> APF, 4x4 row-major).
      MARVIN_EXTRINSICS_MATRIX: "[[0,-0.371391,0.928477,-3],[1,0,0,0],[0,0.928477,0.371391,-1.2],[0,0,0,1]]"

  tracker-bridge:
    extends: {file: deploy/compose/base.yaml, service: tracker-bridge}
    <<: *dev
    build:
      context: .
      args:
        EXTRA: tracker
    environment:
      # Host networking: the router through its published port.
      MARVIN_ZENOH_CONNECT: tcp/127.0.0.1:7447
      # The simulated Motive, unicast on loopback.
      MARVIN_SERVER_ADDRESS: 127.0.0.1
      MARVIN_LOCAL_ADDRESS: 127.0.0.1
      MARVIN_MULTICAST: "false"
      MARVIN_ACCEPT_ANY_SOURCE: "false"

  apf:
    extends: {file: deploy/compose/base.yaml, service: apf}
    <<: *dev
    build:
      context: .
      args:
        EXTRA: apf
    environment:
      MARVIN_ZENOH_CONNECT: tcp/router:7447

  tello-gateway:
    extends: {file: deploy/compose/base.yaml, service: tello-gateway}
    <<: *dev
    build:
      context: .
      args:
        EXTRA: gateway
    environment:
      MARVIN_ZENOH_CONNECT: tcp/127.0.0.1:7447
      # The simulated Tellos, one loopback address each.
      MARVIN_DRONES: d1=127.0.0.2,d2=127.0.0.3,d3=127.0.0.4
      MARVIN_LISTEN_HOST: 127.0.0.1

  sim-lab:
    extends: {file: deploy/compose/base.yaml, service: sim-lab}
    profiles: ["sim"]
    build:
      context: .
      args:
        EXTRA: sim
    depends_on: [router]
    command:
      - marvin
      - campaign
      - --external-services
      - --tests
      - ${SIM_TESTS:-1}
      # The simulated Tellos and Motive, where the gateway and the bridge above look for them.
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
      MARVIN_ZENOH_CONNECT: tcp/127.0.0.1:7447

volumes:
  plots:
  state:
  runs:
