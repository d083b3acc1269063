"""The secure profile's files, without a network: `marvin certs` output, the router's access control read
against schemas/keys.py (every service can do what it does, the guarded keys belong to their roles only),
and `marvin router --secure` refusing what would open the bus."""

from __future__ import annotations

import json
import stat
from pathlib import Path

import pytest
import zenoh

pytest.importorskip("cryptography", reason="the secure profile's certificates need the `certs` extra")

from cryptography import x509
from cryptography.x509.oid import NameOID

from schemas.keys import Keys
from services.certs import CA_KEY, ROLES
from services.cli import main
from services.operator import SECURE_CONFIG

DEPLOY = SECURE_CONFIG.parent
K = Keys("orion")


def _certificate(path: Path) -> x509.Certificate:
    return x509.load_pem_x509_certificate(path.read_bytes())


def _common_name(cert: x509.Certificate) -> str:
    return str(cert.subject.get_attributes_for_oid(NameOID.COMMON_NAME)[0].value)


def test_certs_issues_one_certificate_per_role_from_the_lab_ca(tmp_path: Path) -> None:
    out = tmp_path / "certs"
    assert main(["certs", "--out", str(out), "--router-host", "10.0.0.5", "--router-host", "router.lab"]) == 0
    ca = _certificate(out / "ca.pem")
    for role in ROLES:
        cert = _certificate(out / f"{role}.pem")
        assert _common_name(cert) == role
        cert.verify_directly_issued_by(ca)
        assert stat.S_IMODE((out / f"{role}-key.pem").stat().st_mode) == 0o600
    names = _certificate(out / "router.pem").extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    assert "router.lab" in names.get_values_for_type(x509.DNSName)
    assert [str(a) for a in names.get_values_for_type(x509.IPAddress)] == ["10.0.0.5"]
    # The CA's key lies apart from every file a board is given.
    assert not list(out.glob("ca-key*")) and (out / CA_KEY).is_file()
    assert stat.S_IMODE((out / CA_KEY).stat().st_mode) == 0o600


def test_certs_default_router_names_are_the_loopback_ones(tmp_path: Path) -> None:
    assert main(["certs", "--out", str(tmp_path)]) == 0
    names = _certificate(tmp_path / "router.pem").extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    assert "localhost" in names.get_values_for_type(x509.DNSName)
    assert [str(a) for a in names.get_values_for_type(x509.IPAddress)] == ["127.0.0.1"]


def test_certs_refuses_to_overwrite_unless_forced(tmp_path: Path) -> None:
    assert main(["certs", "--out", str(tmp_path)]) == 0
    before = (tmp_path / "ca.pem").read_bytes()
    (tmp_path / "apf-key.pem").unlink()  # one file gone: the others still stop it, and nothing is written
    assert main(["certs", "--out", str(tmp_path)]) == 1
    assert (tmp_path / "ca.pem").read_bytes() == before and not (tmp_path / "apf-key.pem").exists()
    assert main(["certs", "--out", str(tmp_path), "--force"]) == 0
    assert (tmp_path / "ca.pem").read_bytes() != before and (tmp_path / "apf-key.pem").exists()


def _acl() -> dict:
    return json.loads(zenoh.Config.from_file(str(DEPLOY / "router.json5")).get_json("access_control"))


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
    K.estop(): {"apf", "operator"},
    f"{K.estop()}/release": {"operator"},
    K.mission_control(): {"apf", "operator", "sim"},  # sim: the simulated lab's campaign is its own operator
    K.chasers(): {"tracker"},
    K.observation("cam0"): {"vision"},
    K.status("d1"): {"gateway"},
    K.reply("d1"): {"gateway"},
    K.clock(): {"sim"},
    K.camera_frame("cam0"): {"sim"},
}


RELAY = "router"
"""The lab's other router (decision 0015): it passes on what its own clients were allowed, under this same
file, so it may put any key; no role's certificate is it."""


@pytest.mark.parametrize("key", sorted(GUARDED))
def test_only_its_roles_put_on_a_guarded_key(key: str) -> None:
    assert _allowed(_acl(), "put", "ingress", key) == GUARDED[key] | {RELAY}


def test_only_the_apf_holds_the_guidance_token() -> None:
    assert _allowed(_acl(), "liveliness_token", "ingress", K.alive("apf", "0")) == {"apf", RELAY}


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
    "operator": ("operator", [K.mission_control(), K.estop()], [K.events()], ["tello_gateway"]),
    "sim": ("sim", [K.clock(), K.camera_frame("cam0"), K.mission_control()], [K.everything()], ["*"]),
}


@pytest.mark.parametrize("role", sorted(SERVICES))
def test_every_role_can_do_what_its_service_does(role: str) -> None:
    acl = _acl()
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


def test_the_secure_router_listens_on_tls_only() -> None:
    conf = zenoh.Config.from_file(str(DEPLOY / "router.json5"))
    assert all(e.startswith("tls/") for e in json.loads(conf.get_json("listen/endpoints")))
    assert json.loads(conf.get_json("transport/link/tls/enable_mtls")) is True


def test_router_secure_refuses_a_plain_listener_and_missing_certificates(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["router", "--secure", str(tmp_path)]) == 2
    assert "missing ca.pem, router.pem, router-key.pem" in capsys.readouterr().err
    assert main(["certs", "--out", str(tmp_path)]) == 0
    assert main(["router", "--secure", str(tmp_path), "--listen", "tls/127.0.0.1:7447,tcp/127.0.0.1:7448"]) == 2
    assert "tls/ endpoints only" in capsys.readouterr().err
