# The router board: the Zenoh router every other board dials (set their ROUTER_ENDPOINT to
# tcp/<this board's address>:7447).
#
#   docker compose -f deploy/compose/router.yaml up -d
name: marvin-z-router

services:
  router:
    extends: {file: base.yaml, service: router}
