"""`marvin certs` as a lab runs it, without a network: one CA made once, one role re-issued or revoked
without touching the others, and each board's three files exported. That a revoked certificate's link is
refused by the router is tests/deploy/test_secure_netns.py's."""

from __future__ import annotations

import datetime
import stat
from pathlib import Path

import pytest

pytest.importorskip("cryptography", reason="the secure profile's certificates need the `certs` extra")

from cryptography import x509
from cryptography.x509.oid import ExtendedKeyUsageOID

from services.cli import main
from services.desk.certs import (
    CA_KEY,
    CERTIFICATE_VALIDITY,
    CRL,
    ROLES,
    ROUTER,
    TRUSTED,
    CertificateAuthority,
    common_name,
)


def _chain(path: Path) -> list[x509.Certificate]:
    return x509.load_pem_x509_certificates(path.read_bytes())


def _ca(folder: Path) -> x509.Certificate:
    return x509.load_pem_x509_certificate((folder / "ca.pem").read_bytes())


def _serials(path: Path) -> set[int]:
    return {c.serial_number for c in _chain(path)}


def _crl(folder: Path) -> x509.CertificateRevocationList:
    crl = x509.load_pem_x509_crl((folder / CRL).read_bytes())
    assert crl.is_signature_valid(_ca(folder).public_key())
    return crl


@pytest.fixture
def ca(tmp_path: Path) -> Path:
    folder = tmp_path / "ca"
    assert main(["certs", "init", "--ca", str(folder), "--router-host", "10.0.0.5", "--router-host", "router.lab"]) == 0
    return folder


def test_init_makes_the_ca_and_one_certificate_per_lab_role_chained_to_it(ca: Path) -> None:
    root = _ca(ca)
    for role in ROLES:
        leaf, issuer = _chain(ca / f"{role}.pem")
        assert common_name(leaf) == role
        leaf.verify_directly_issued_by(issuer)
        issuer.verify_directly_issued_by(root)
        assert issuer.extensions.get_extension_for_class(x509.BasicConstraints).value.path_length == 0
        assert stat.S_IMODE((ca / f"{role}-key.pem").stat().st_mode) == 0o600
        assert leaf.not_valid_after_utc - leaf.not_valid_before_utc <= CERTIFICATE_VALIDITY + datetime.timedelta(
            hours=1
        )
    # The sim role belongs to the simulated lab: a lab's CA issues it only when asked.
    assert not (ca / "sim.pem").exists()
    # The CA's key lies apart from every file a board is given.
    assert not list(ca.glob("ca-key*")) and stat.S_IMODE((ca / CA_KEY).stat().st_mode) == 0o600
    # The router trusts the issuers of the live certificates, not the CA itself.
    assert root.serial_number not in _serials(ca / TRUSTED)
    assert {_chain(ca / f"{role}.pem")[1].serial_number for role in ROLES} == _serials(ca / TRUSTED)


def test_role_certificates_authenticate_clients_only_and_name_no_host(ca: Path) -> None:
    for role in ROLES:
        leaf = _chain(ca / f"{role}.pem")[0]
        usages = list(leaf.extensions.get_extension_for_class(x509.ExtendedKeyUsage).value)
        if role == ROUTER:
            assert usages == [ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]
            names = leaf.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
            assert names.get_values_for_type(x509.DNSName) == ["router.lab"]
            assert [str(a) for a in names.get_values_for_type(x509.IPAddress)] == ["10.0.0.5"]
        else:
            assert usages == [ExtendedKeyUsageOID.CLIENT_AUTH], f"{role}: {usages}"
            with pytest.raises(x509.ExtensionNotFound):
                leaf.extensions.get_extension_for_class(x509.SubjectAlternativeName)


def test_a_second_init_is_refused_and_changes_nothing(ca: Path) -> None:
    before = {p.name: p.read_bytes() for p in ca.iterdir() if p.is_file()}
    assert main(["certs", "init", "--ca", str(ca)]) == 1
    assert {p.name: p.read_bytes() for p in ca.iterdir() if p.is_file()} == before


def test_issue_renews_one_role_and_revokes_its_previous_certificate_only(ca: Path) -> None:
    before = {p.name: p.read_bytes() for p in ca.glob("*.pem")}
    old_issuer = _chain(ca / "vision.pem")[1]
    assert main(["certs", "issue", "vision", "--ca", str(ca)]) == 0
    changed = {p.name for p in ca.glob("*.pem") if p.read_bytes() != before.get(p.name)}
    assert changed == {"vision.pem", "vision-key.pem", TRUSTED.name, CRL.name}
    new_issuer = _chain(ca / "vision.pem")[1]
    new_issuer.verify_directly_issued_by(_ca(ca))
    trusted = _serials(ca / TRUSTED)
    assert new_issuer.serial_number in trusted and old_issuer.serial_number not in trusted
    (entry,) = list(_crl(ca))
    assert entry.serial_number == old_issuer.serial_number
    assert entry.extensions.get_extension_for_class(x509.CRLReason).value.reason == x509.ReasonFlags.superseded


def test_issue_router_keeps_its_names_unless_given_new_ones(ca: Path) -> None:
    def names() -> list[str]:
        leaf = _chain(ca / "router.pem")[0]
        value = leaf.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
        return [str(n.value) for n in value]

    assert main(["certs", "issue", "router", "--ca", str(ca)]) == 0
    assert names() == ["10.0.0.5", "router.lab"]
    assert main(["certs", "issue", "router", "--ca", str(ca), "--router-host", "10.0.0.6"]) == 0
    assert names() == ["10.0.0.6"]


def test_revoke_shuts_a_certificate_out_of_the_routers_trust_and_its_export_is_refused(
    ca: Path, tmp_path: Path
) -> None:
    issuer = _chain(ca / "apf.pem")[1]
    assert main(["certs", "revoke", "apf", "--ca", str(ca)]) == 0
    assert issuer.serial_number not in _serials(ca / TRUSTED)
    assert not (ca / "apf.pem").exists() and not (ca / "apf-key.pem").exists()
    (entry,) = list(_crl(ca))
    assert entry.serial_number == issuer.serial_number
    assert entry.extensions.get_extension_for_class(x509.CRLReason).value.reason == x509.ReasonFlags.key_compromise
    assert main(["certs", "export", "apf", "--ca", str(ca), "--out", str(tmp_path / "apf")]) == 1
    assert main(["certs", "revoke", "apf", "--ca", str(ca)]) == 1  # nothing left to revoke
    assert main(["certs", "issue", "apf", "--ca", str(ca)]) == 0
    assert main(["certs", "export", "apf", "--ca", str(ca), "--out", str(tmp_path / "apf")]) == 0


def test_export_writes_exactly_the_boards_three_files(ca: Path, tmp_path: Path) -> None:
    for role, anchors in (("gateway", "ca.pem"), (ROUTER, TRUSTED.name)):
        out = tmp_path / role
        assert main(["certs", "export", role, "--ca", str(ca), "--out", str(out)]) == 0
        assert sorted(p.name for p in out.iterdir()) == sorted([anchors, f"{role}.pem", f"{role}-key.pem"])
        for name in (anchors, f"{role}.pem", f"{role}-key.pem"):
            assert (out / name).read_bytes() == (ca / name).read_bytes()
        assert stat.S_IMODE((out / f"{role}-key.pem").stat().st_mode) == 0o600


def test_an_expired_certificate_leaves_the_routers_trust(tmp_path: Path) -> None:
    then = datetime.datetime(2026, 1, 1, tzinfo=datetime.UTC)
    authority = CertificateAuthority.init(tmp_path, then, roles=(ROUTER, "vision"))
    assert len(x509.load_pem_x509_certificates(authority.trusted(then))) == 2
    later = then + CERTIFICATE_VALIDITY + datetime.timedelta(minutes=1)
    assert authority.trusted(later) == b""
    with pytest.raises(LookupError, match="no live certificate"):
        authority.export("vision", tmp_path / "out", later)


def test_commands_on_a_folder_without_a_ca_say_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["certs", "issue", "vision", "--ca", str(tmp_path)]) == 1
    assert "marvin certs init" in capsys.readouterr().err
