# The tracker board: the bridge from OptiTrack Motive's NatNet stream, on the lab LAN.
#
#   docker compose -f deploy/compose/tracker.yaml --env-file deploy/boards.env up -d
name: marvin-z-tracker

services:
  tracker-bridge:
    extends: {file: base.yaml, service: tracker-bridge}
    environment:
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT:?set ROUTER_ENDPOINT to both router boards, e.g. tls/10.0.0.10:7447,tls/10.0.0.11:7447}
      # The secure profile unless the lab opts out (INSECURE_BUS_REASON, boards.env): then this file is
      # ignored, the bus is plain TCP and the service logs a warning with the reason at every start.
      MARVIN_ZENOH_CONFIG: /etc/marvin/zenoh/tracker.json5
      MARVIN_ZENOH_INSECURE_REASON: ${INSECURE_BUS_REASON:-}
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}
      MARVIN_SERVER_ADDRESS: ${MOTIVE_ADDRESS:?set MOTIVE_ADDRESS to the Motive PC's address on the lab LAN}
      MARVIN_LOCAL_ADDRESS: ${MOTIVE_LOCAL_ADDRESS:-0.0.0.0}
      MARVIN_MULTICAST: ${MOTIVE_MULTICAST:-true}
      # Only Motive's own datagrams are taken; true for a Motive that streams from another address.
      MARVIN_ACCEPT_ANY_SOURCE: ${MOTIVE_ACCEPT_ANY_SOURCE:-false}
