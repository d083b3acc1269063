# The router board on the secure profile: mutual TLS and default-deny access control by certificate
# (deploy/zenoh/router.json5). The other boards then set ROUTER_ENDPOINT=tls/<this board>:7447,
# ZENOH_CONFIG=/etc/marvin/zenoh/<role>.json5 and MARVIN_CERTS_DIR to their role's certificates.
#
#   marvin certs --out /etc/marvin/certs --router-host <this board's address>   # once, on the operator's desk
#   docker compose -f deploy/compose/secure-router.yaml --env-file deploy/boards.env up -d
name: marvin-z-router

services:
  secure-router:
    extends: {file: base.yaml, service: secure-router}
