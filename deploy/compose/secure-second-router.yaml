# The second router board on the secure profile: the first's config (deploy/zenoh/router.json5, so the
# same access control) and the same router certificate, which must name both router boards
# (`marvin certs --router-host`); it dials the first (docs/decisions/0015-router-failover.md), presenting
# the router certificate, which router.json5's `router-relay` rule lets relay the lab's messages.
#
#   docker compose -f deploy/compose/secure-second-router.yaml --env-file deploy/boards.env up -d
name: marvin-z-second-router

services:
  secure-second-router:
    extends: {file: base.yaml, service: secure-router}
    command: ["-c", "/etc/marvin/zenoh/router.json5",
              "-e", "${FIRST_ROUTER_ENDPOINT:?set FIRST_ROUTER_ENDPOINT to the first router board, e.g. tls/10.0.0.10:7447}"]
