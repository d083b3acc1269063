# The apf board: guidance, which needs nothing but the bus; its plots go to the `plots` volume, its mission
# checkpoint to `state`.
#
#   docker compose -f deploy/compose/apf.yaml --env-file deploy/boards.env up -d
name: marvin-z-apf

services:
  apf:
    extends: {file: base.yaml, service: apf}
    environment:
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT:?set ROUTER_ENDPOINT to both router boards, e.g. tls/10.0.0.10:7447,tls/10.0.0.11:7447}
      # The secure profile unless the lab opts out (INSECURE_BUS_REASON, boards.env): then this file is
      # ignored, the bus is plain TCP and the service logs a warning with the reason at every start.
      MARVIN_ZENOH_CONFIG: /etc/marvin/zenoh/apf.json5
      MARVIN_ZENOH_INSECURE_REASON: ${INSECURE_BUS_REASON:-}
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}

volumes:
  plots:
  state:
