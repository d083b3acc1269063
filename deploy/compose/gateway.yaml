# The gateway board: the Tello drones on the lab LAN in station mode (2.4 GHz).
#
#   docker compose -f deploy/compose/gateway.yaml --env-file deploy/boards.env up -d
name: marvin-z-gateway

services:
  tello-gateway:
    extends: {file: base.yaml, service: tello-gateway}
    environment:
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT:?set ROUTER_ENDPOINT to both router boards, e.g. tcp/10.0.0.10:7447,tcp/10.0.0.11:7447}
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      MARVIN_DRONES: ${TELLO_DRONES:?set TELLO_DRONES to id=address for each drone, e.g. d1=192.168.10.11,d2=192.168.10.12}
      MARVIN_LISTEN_HOST: ${TELLO_LISTEN_HOST:-0.0.0.0}
