# The second router board: the same Zenoh router as router.yaml, dialling the first, so that a lab whose
# router board dies or loses its cable keeps its bus (docs/decisions/0015-router-failover.md). Every
# other board lists both routers in ROUTER_ENDPOINT.
#
#   docker compose -f deploy/compose/second-router.yaml --env-file deploy/boards.env up -d
name: marvin-z-second-router

services:
  second-router:
    extends: {file: base.yaml, service: router}
    # The router's own command (base.yaml), and its link to the first router.
    command: ["--cfg", "scouting/multicast/enabled:false", "--cfg", "transport/link/tx/lease:2000",
              "--cfg", "transport/link/tx/keep_alive:4", "--cfg", "transport/unicast/open_timeout:1000",
              "-e", "${FIRST_ROUTER_ENDPOINT:?set FIRST_ROUTER_ENDPOINT to the first router board, e.g. tcp/10.0.0.10:7447}"]
