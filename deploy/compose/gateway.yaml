# The gateway board: the Tello drones on the lab LAN in station mode (2.4 GHz).
#
#   docker compose -f deploy/compose/gateway.yaml --env-file deploy/boards.env up -d
name: marvin-z-gateway

services:
  tello-gateway:
    extends: {file: base.yaml, service: tello-gateway}
    environment:
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT:?set ROUTER_ENDPOINT to both router boards, e.g. tls/10.0.0.10:7447,tls/10.0.0.11:7447}
      # The secure profile unless the lab opts out (INSECURE_BUS_REASON, boards.env): then this file is
      # ignored, the bus is plain TCP and the service logs a warning with the reason at every start.
      MARVIN_ZENOH_CONFIG: /etc/marvin/zenoh/gateway.json5
      MARVIN_ZENOH_INSECURE_REASON: ${INSECURE_BUS_REASON:-}
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      MARVIN_DRONES: ${TELLO_DRONES:?set TELLO_DRONES to id=address for each drone, e.g. d1=192.168.10.11,d2=192.168.10.12}
      MARVIN_LISTEN_HOST: ${TELLO_LISTEN_HOST:-0.0.0.0}
      # Each gateway board its own name: it keys the board's e-stop acknowledgement, and the operator's
      # `gateways` setting lists the boards by it.
      MARVIN_INSTANCE: ${GATEWAY_INSTANCE:?set GATEWAY_INSTANCE to this gateway board's name, e.g. gw-a (one per board)}
      # The latched e-stop on the state volume: a restarted container is still e-stopped.
      MARVIN_STATE_DIR: /var/lib/marvin/state
    volumes:
      - state:/var/lib/marvin/state

volumes:
  state:
