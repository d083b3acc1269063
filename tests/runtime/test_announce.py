"""A service announces itself (its liveliness token) only once its body says it listens: whoever waits for
the token, as the campaign does before it starts a mission, must not put a message the service has not
subscribed to yet."""

from __future__ import annotations

import uuid

import pytest

from services.common.config import RuntimeConfig, ZenohSettings
from services.common.service import ServiceContext

pytestmark = pytest.mark.integration


def _alive(ctx: ServiceContext, name: str) -> list[str]:
    replies = ctx.session.liveliness().get(ctx.keys.alive(name, "*"), timeout=2.0)
    return [str(reply.ok.key_expr) for reply in replies if reply.ok is not None]


def test_the_token_waits_for_announce_and_appears_once() -> None:
    config = RuntimeConfig(lab=f"t{uuid.uuid4().hex[:8]}", zenoh=ZenohSettings(multicast_scouting=False))
    with ServiceContext("demo", config, announce_on_open=False) as ctx:
        assert _alive(ctx, "demo") == []
        ctx.announce()
        ctx.announce()
        assert _alive(ctx, "demo") == [ctx.keys.alive("demo", "0")]


def test_a_tool_s_context_announces_on_open() -> None:
    config = RuntimeConfig(lab=f"t{uuid.uuid4().hex[:8]}", zenoh=ZenohSettings(multicast_scouting=False))
    with ServiceContext("tool", config) as ctx:
        assert _alive(ctx, "tool") == [ctx.keys.alive("tool", "0")]
