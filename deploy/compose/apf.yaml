# The apf board: guidance, which needs nothing but the bus; its plots go to the `plots` volume, its mission
# checkpoint to `state`.
#
#   docker compose -f deploy/compose/apf.yaml --env-file deploy/boards.env up -d
name: marvin-z-apf

services:
  apf:
    extends: {file: base.yaml, service: apf}
    environment:
      MARVIN_ZENOH_CONNECT: ${ROUTER_ENDPOINT:?set ROUTER_ENDPOINT to both router boards, e.g. tcp/10.0.0.10:7447,tcp/10.0.0.11:7447}
      MARVIN_CLOCK: ${MARVIN_CLOCK:-wall}

volumes:
  plots:
  state:
