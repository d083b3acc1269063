# The second router board: the same Zenoh router as router.yaml (the secure profile, or the plain one when
# the lab sets INSECURE_BUS_REASON), dialling the first, so that a lab whose router board dies or loses its
# cable keeps its bus (docs/decisions/0016-router-failover.md). Every other board lists both routers in
# ROUTER_ENDPOINT. On the secure profile it presents the router certificate, which must name both router
# boards (`marvin certs init --router-host A --router-host B`), and router.json5's `router-relay` rule lets
# it relay the lab's messages.
#
#   marvin certs export router --ca CA --out <this board's MARVIN_CERTS_DIR>
#   docker compose -f deploy/compose/second-router.yaml --env-file deploy/boards.env up -d
name: marvin-z-second-router

services:
  second-router:
    # MARVIN_ROUTER=marvin (boards.env): the project's own router image, the same files and command.
    extends: {file: base.yaml, service: "${MARVIN_ROUTER:-zenoh}-secure-router"}
    command: ["-c", "/etc/marvin/zenoh/${INSECURE_BUS_REASON:+plain-}router.json5",
              "-e", "${FIRST_ROUTER_ENDPOINT:?set FIRST_ROUTER_ENDPOINT to the first router board, e.g. tls/10.0.0.10:7447}"]
