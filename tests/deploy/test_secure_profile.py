"""The secure profile's files, without a network: the router's access control read against schemas/keys.py
(every service can do what it does, the guarded keys belong to their roles only, the `sim` role only on
the simulated lab's router), the TLS settings of every file, and `marvin router --secure` refusing what
would open the bus. `marvin certs` itself is tests/deploy/test_secure_certs.py's."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import zenoh

pytest.importorskip("cryptography", reason="the secure profile's certificates need the `certs` extra")

from schemas.keys import Keys
from services.cli import main
from services.desk.certs import ALL_ROLES, ROLES, SIM_ROLES
from services.desk.operator import SECURE_CONFIG

DEPLOY = SECURE_CONFIG.parent
K = Keys("orion")


LAB_ROUTER = DEPLOY / "router.json5"
SIM_ROUTER = DEPLOY / "sim-router.json5"


def _acl(router: Path = LAB_ROUTER) -> dict:
    return json.loads(zenoh.Config.from_file(str(router)).get_json("access_control"))


def _allowed(acl: dict, message: str, flow: str, key: str) -> set[str]:
    """The roles (certificate CNs) the router lets send (ingress) or receive (egress) `message` on `key`."""
    assert acl["default_permission"] == "deny" and acl["enabled"]
    rules = {
        r["id"]: r
        for r in acl["rules"]
        if r["permission"] == "allow"
        and message in r["messages"]
        and flow in r["flows"]
        and any(zenoh.KeyExpr(e).includes(zenoh.KeyExpr(key)) for e in r["key_exprs"])
    }
    names = {s["id"]: set(s["cert_common_names"]) for s in acl["subjects"]}
    return {cn for p in acl["policies"] if rules.keys() & set(p["rules"]) for s in p["subjects"] for cn in names[s]}


GUARDED = {
    # key -> the only roles that may put on it
    K.command("d1"): {"apf"},
    K.events(): {"apf"},
    K.guidance(): {"apf"},
    K.estop(): {"operator"},
    f"{K.estop()}/release": {"operator"},
    K.mission_control(): {"apf", "operator"},
    K.chasers(): {"tracker"},
    K.observation("cam0"): {"vision"},
    K.status("d1"): {"gateway"},
    K.reply("d1"): {"gateway"},
    K.estop_ack("0"): {"gateway"},
    K.clock(): set(),  # the simulated lab's: no role of a real lab drives the clock or the camera's frames
    K.camera_frame("cam0"): set(),
}
SIM_GUARDED = {K.mission_control(): {"sim"}, K.clock(): {"sim"}, K.camera_frame("cam0"): {"sim"}}
"""What the simulated lab's router adds: its campaign is its own operator, and it drives clock and camera."""


RELAY = "router"
"""The lab's other router (decision 0016): it passes on what its own clients were allowed, under this same
file, so it may put any key; no role's certificate is it."""


@pytest.mark.parametrize("key", sorted(GUARDED))
def test_only_its_roles_put_on_a_guarded_key(key: str) -> None:
    assert _allowed(_acl(), "put", "ingress", key) == GUARDED[key] | {RELAY}
    assert _allowed(_acl(SIM_ROUTER), "put", "ingress", key) == GUARDED[key] | SIM_GUARDED.get(key, set()) | {RELAY}


def test_only_the_apf_holds_the_guidance_token() -> None:
    assert _allowed(_acl(), "liveliness_token", "ingress", K.alive("apf", "0")) == {"apf", RELAY}
    assert _allowed(_acl(SIM_ROUTER), "liveliness_token", "ingress", K.alive("apf", "0")) == {"apf", RELAY}


def test_the_recorder_reads_everything_and_puts_nothing_but_its_own_health() -> None:
    acl = _acl()
    for key in [*GUARDED, K.everything(), K.health("apf", "0")]:
        assert "recorder" in _allowed(acl, "declare_subscriber", "ingress", key)
        assert "recorder" in _allowed(acl, "put", "egress", key)
        assert "recorder" not in _allowed(acl, "put", "ingress", key)
    for service in ("recorder", "view"):
        assert "recorder" in _allowed(acl, "put", "ingress", K.health(service, "0"))
        assert "recorder" in _allowed(acl, "liveliness_token", "ingress", K.alive(service, "0"))
    assert "recorder" not in _allowed(acl, "liveliness_token", "ingress", K.alive("apf", "0"))


def test_the_sim_role_is_only_on_the_simulated_labs_router() -> None:
    lab, sim = _acl(), _acl(SIM_ROUTER)
    assert not [s for s in lab["subjects"] if set(s["cert_common_names"]) & set(SIM_ROLES)]
    assert {cn for s in sim["subjects"] for cn in s["cert_common_names"]} == set(ALL_ROLES)
    assert {cn for s in lab["subjects"] for cn in s["cert_common_names"]} == set(ROLES)

    # Beside the sim role's own entries the two routers are one: nothing else may drift apart.
    def without_sim(acl: dict) -> dict:
        policies = [p for p in acl["policies"] if not set(p["subjects"]) & set(SIM_ROLES)]
        sim_rules = {r for p in acl["policies"] if set(p["subjects"]) & set(SIM_ROLES) for r in p["rules"]}
        kept = {r for p in policies for r in p["rules"]}
        rules = [r for r in acl["rules"] if r["id"] in kept or r["id"] not in sim_rules]
        subjects = [s for s in acl["subjects"] if s["id"] not in SIM_ROLES]
        return {**acl, "rules": rules, "subjects": subjects, "policies": policies}

    assert without_sim(sim) == lab
    lab_conf = json.loads(str(zenoh.Config.from_file(str(LAB_ROUTER))))
    sim_conf = json.loads(str(zenoh.Config.from_file(str(SIM_ROUTER))))
    assert {**sim_conf, "access_control": None} == {**lab_conf, "access_control": None}


def test_the_relay_is_the_router_certificate_alone() -> None:
    acl = _acl()
    relaying = {p["id"]: p["subjects"] for p in acl["policies"] if "router-relay" in p["rules"]}
    assert relaying == {"router": ["router"]}
    assert {s["id"]: s["cert_common_names"] for s in acl["subjects"]}["router"] == [RELAY]


# What each role's service does today (names as in the services: tracker_bridge, tello_gateway).
SERVICES = {
    "vision": ("vision", [K.observation("cam0")], [K.camera_frame("*"), K.clock()], []),
    "tracker": ("tracker_bridge", [K.chasers()], [K.clock()], []),
    "apf": (
        "apf",
        [K.command("d1"), K.events(), K.guidance()],
        [K.observation("*"), K.chasers(), K.status("*"), K.reply("*"), K.mission_control(), K.clock()],
        [],
    ),
    "gateway": ("tello_gateway", [K.status("d1"), K.reply("d1")], [K.command("*"), K.estop(), K.clock()], ["apf"]),
    # The operator's pre-flight checks read the drones' and the tracker's state.
    "operator": (
        "operator",
        [K.mission_control(), K.estop(), K.estop_release()],
        [K.events(), K.estop_ack("*"), K.status("*"), K.reply("*"), K.chasers()],
        ["tello_gateway", "*"],
    ),
    "recorder": ("recorder", [], [K.everything()], ["*"]),
    "sim": ("sim", [K.clock(), K.camera_frame("cam0"), K.mission_control()], [K.everything()], ["*"]),
}


@pytest.mark.parametrize("role", sorted(SERVICES))
def test_every_role_can_do_what_its_service_does(role: str) -> None:
    acl = _acl(SIM_ROUTER if role in SIM_ROLES else LAB_ROUTER)
    service, puts, reads, watches = SERVICES[role]
    for key in [*puts, K.health(service, "0")]:
        assert role in _allowed(acl, "put", "ingress", key), f"{role} cannot put {key}"
    assert role in _allowed(acl, "liveliness_token", "ingress", K.alive(service, "0"))
    for key in [*reads, K.health(service, "*")]:
        assert role in _allowed(acl, "declare_subscriber", "ingress", key), f"{role} cannot subscribe {key}"
        assert role in _allowed(acl, "put", "egress", key), f"{role} is not given {key}"
    for watched in [*watches, service]:
        key = K.alive(watched, "*")
        assert role in _allowed(acl, "declare_liveliness_subscriber", "ingress", key), f"{role} cannot watch {key}"
        # `marvin health` and `marvin mission estop` ask who is alive with a liveliness query.
        assert role in _allowed(acl, "liveliness_query", "ingress", key), f"{role} cannot ask who holds {key}"
        assert role in _allowed(acl, "liveliness_token", "egress", key)


@pytest.mark.parametrize("role", sorted(SERVICES))
def test_each_client_file_presents_its_own_role_over_mutual_tls(role: str) -> None:
    conf = zenoh.Config.from_file(str(DEPLOY / f"{role}.json5"))
    tls = json.loads(conf.get_json("transport/link/tls"))
    assert json.loads(conf.get_json("mode")) == "client"
    assert tls["enable_mtls"] is True
    assert tls["connect_certificate"] == f"/etc/marvin/certs/{role}.pem"
    assert tls["connect_private_key"] == f"/etc/marvin/certs/{role}-key.pem"
    assert tls["root_ca_certificate"] == "/etc/marvin/certs/ca.pem"
    assert tls["close_link_on_expiration"] is True


@pytest.mark.parametrize("router", [LAB_ROUTER, SIM_ROUTER], ids=lambda p: p.stem)
def test_the_secure_router_listens_on_tls_only_and_trusts_the_live_certificates_only(router: Path) -> None:
    conf = zenoh.Config.from_file(str(router))
    assert all(e.startswith("tls/") for e in json.loads(conf.get_json("listen/endpoints")))
    tls = json.loads(conf.get_json("transport/link/tls"))
    assert tls["enable_mtls"] is True and tls["close_link_on_expiration"] is True
    # `marvin certs`' trusted.pem: the issuers of the certificates neither revoked nor expired, not the CA.
    assert tls["root_ca_certificate"] == "/etc/marvin/certs/trusted.pem"


def test_router_secure_refuses_a_plain_listener_and_missing_certificates(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["router", "--secure", str(tmp_path)]) == 2
    assert "missing trusted.pem, router.pem, router-key.pem" in capsys.readouterr().err
    assert main(["certs", "init", "--ca", str(tmp_path)]) == 0
    assert main(["router", "--secure", str(tmp_path), "--listen", "tls/127.0.0.1:7447,tcp/127.0.0.1:7448"]) == 2
    assert "tls/ endpoints only" in capsys.readouterr().err


def test_a_board_that_opts_out_of_the_secure_profile_is_plain_and_says_why_at_every_start(
    caplog: pytest.LogCaptureFixture,
) -> None:
    from services.common.bus import zenoh_config
    from services.common.config import RuntimeConfig, load_config

    board = {"MARVIN_ZENOH_CONFIG": str(DEPLOY / "apf.json5"), "MARVIN_ZENOH_CONNECT": "tls/10.0.0.10:7447"}
    with caplog.at_level("WARNING", logger="marvin.bus"):
        secure = zenoh_config(load_config(RuntimeConfig, [], board))
    assert json.loads(secure.get_json("transport/link/tls/enable_mtls")) is True
    assert not caplog.records
    opted_out = {**board, "MARVIN_ZENOH_CONNECT": "tcp/10.0.0.10:7447", "MARVIN_ZENOH_INSECURE_REASON": "closed lab"}
    for _start in range(2):
        with caplog.at_level("WARNING", logger="marvin.bus"):
            plain = zenoh_config(load_config(RuntimeConfig, [], opted_out))
        assert json.loads(plain.get_json("transport/link/tls/enable_mtls")) is None
        assert json.loads(plain.get_json("connect/endpoints")) == ["tcp/10.0.0.10:7447"]
    warnings = [r.getMessage() for r in caplog.records if r.levelname == "WARNING"]
    assert len(warnings) == 2 and all("plain bus" in w and "closed lab" in w for w in warnings)
