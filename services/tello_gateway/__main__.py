"""`marvin-tello-gateway`: run the gateway as a service until SIGINT/SIGTERM."""

from __future__ import annotations

from services.common.service import ServiceContext, run_service
from services.tello_gateway.config import GatewayConfig
from services.tello_gateway.service import TelloGateway

SERVICE_NAME = "tello_gateway"


def body(ctx: ServiceContext[GatewayConfig]) -> None:
    gateway = TelloGateway(ctx.config, ctx.clock, ctx.bus, ctx.keys, ctx.health)
    gateway.start()
    ctx.announce()
    try:
        ctx.log.info("gateway up: %s", ", ".join(f"{k}@{h}:{p}" for k, (h, p) in gateway.addresses.items()))
        ctx.wait()
    finally:
        gateway.close()


def main(argv: list[str] | None = None) -> int:
    return run_service(SERVICE_NAME, GatewayConfig, body, argv)


if __name__ == "__main__":
    raise SystemExit(main())
