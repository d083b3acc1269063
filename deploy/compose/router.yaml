# The router board: the Zenoh router every other board dials (their ROUTER_ENDPOINT is
# tls/<this board's address>:7447), on the secure profile: mutual TLS and default-deny access control by
# certificate (deploy/zenoh/router.json5), with this board's files from `marvin certs export router` in
# MARVIN_CERTS_DIR. A lab that sets INSECURE_BUS_REASON (boards.env) gets a plain TCP router instead
# (deploy/zenoh/plain-router.json5; its boards then dial tcp/...), and every service board warns of it.
#
#   marvin certs init --ca CA --router-host <this board's address>       # once, on the operator's desk
#   marvin certs export router --ca CA --out <this board's MARVIN_CERTS_DIR>
#   docker compose -f deploy/compose/router.yaml --env-file deploy/boards.env up -d
name: marvin-z-router

services:
  router:
    # MARVIN_ROUTER=marvin (boards.env): the project's own router image, the same files and command.
    extends: {file: base.yaml, service: "${MARVIN_ROUTER:-zenoh}-secure-router"}
    command: ["-c", "/etc/marvin/zenoh/${INSECURE_BUS_REASON:+plain-}router.json5"]
