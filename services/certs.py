"""`marvin certs`: the lab's certificate authority and one certificate per role, for Zenoh mTLS.

The router's access control (deploy/zenoh/router.json5) keys every rule on a certificate's common name,
so each role's certificate carries the role as its CN. The CA's key signs nothing after this command:
it is written apart from the files a board needs (`ca.pem`, `ROLE.pem`, `ROLE-key.pem`), so copying a
board's files never copies the key that could mint an `operator`.
"""

from __future__ import annotations

import argparse
import datetime
import ipaddress
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import ec
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

ROLES = ("router", "vision", "tracker", "apf", "gateway", "operator", "sim")
"""Every role the router's access control names; the CN of each certificate."""
DEFAULT_ROUTER_HOSTS = ("localhost", "127.0.0.1")
CA_NAME = "MARVIN-Z lab CA"
CA_KEY = Path("private") / "ca-key.pem"
"""Where the CA's key goes, relative to --out: a folder of its own (0700) that no board needs."""
# Backdated so a board whose clock lags the operator's desk by a few minutes still accepts a fresh certificate.
_BACKDATE = datetime.timedelta(hours=1)


@dataclass(frozen=True)
class Issued:
    """PEM bytes of one certificate and its private key."""

    certificate: bytes
    key: bytes


def _key() -> ec.EllipticCurvePrivateKey:
    # P-256: accepted by rustls (Zenoh's TLS), small and fast to sign on a Pi.
    return ec.generate_private_key(ec.SECP256R1())


def _key_pem(key: ec.EllipticCurvePrivateKey) -> bytes:
    pkcs8, plain = serialization.PrivateFormat.PKCS8, serialization.NoEncryption()
    return key.private_bytes(serialization.Encoding.PEM, pkcs8, plain)


def _name(common_name: str) -> x509.Name:
    organization = x509.NameAttribute(NameOID.ORGANIZATION_NAME, "MARVIN-Z")
    return x509.Name([organization, x509.NameAttribute(NameOID.COMMON_NAME, common_name)])


def subject_alt_names(hosts: Sequence[str]) -> list[x509.GeneralName]:
    """An IP address SAN for each host that parses as one, a DNS name for the others."""
    names: list[x509.GeneralName] = []
    for host in dict.fromkeys(hosts):  # once each, in order
        try:
            names.append(x509.IPAddress(ipaddress.ip_address(host)))
        except ValueError:
            names.append(x509.DNSName(host))
    return names


class LabCA:
    """A self-signed CA that issues role certificates; `now` is injected so validity is reproducible."""

    def __init__(self, now: datetime.datetime, days: int = 3650) -> None:
        self._now = now
        self._key = _key()
        name = _name(CA_NAME)
        public = self._key.public_key()
        self.certificate = (
            x509.CertificateBuilder()
            .subject_name(name)
            .issuer_name(name)
            .public_key(public)
            .serial_number(x509.random_serial_number())
            .not_valid_before(now - _BACKDATE)
            .not_valid_after(now + datetime.timedelta(days=days))
            .add_extension(x509.BasicConstraints(ca=True, path_length=0), critical=True)
            .add_extension(
                x509.KeyUsage(
                    digital_signature=False,
                    content_commitment=False,
                    key_encipherment=False,
                    data_encipherment=False,
                    key_agreement=False,
                    key_cert_sign=True,
                    crl_sign=True,
                    encipher_only=False,
                    decipher_only=False,
                ),
                critical=True,
            )
            .add_extension(x509.SubjectKeyIdentifier.from_public_key(public), critical=False)
            .sign(self._key, hashes.SHA256())
        )

    def pem(self) -> Issued:
        return Issued(self.certificate.public_bytes(serialization.Encoding.PEM), _key_pem(self._key))

    def issue(self, role: str, hosts: Sequence[str] = (), days: int = 730) -> Issued:
        """A certificate whose CN is `role`, good for both ends of a TLS link (a router also dials
        other routers); `hosts` become its subject alternative names, which a client verifies."""
        key = _key()
        public = key.public_key()
        ca_public = self._key.public_key()
        builder = (
            x509.CertificateBuilder()
            .subject_name(_name(role))
            .issuer_name(self.certificate.subject)
            .public_key(public)
            .serial_number(x509.random_serial_number())
            .not_valid_before(self._now - _BACKDATE)
            .not_valid_after(self._now + datetime.timedelta(days=days))
            .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
            .add_extension(
                x509.KeyUsage(
                    digital_signature=True,
                    content_commitment=False,
                    key_encipherment=False,
                    data_encipherment=False,
                    key_agreement=False,
                    key_cert_sign=False,
                    crl_sign=False,
                    encipher_only=False,
                    decipher_only=False,
                ),
                critical=True,
            )
            .add_extension(
                x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]),
                critical=False,
            )
            .add_extension(x509.SubjectAlternativeName(subject_alt_names([role, *hosts])), critical=False)
            .add_extension(x509.SubjectKeyIdentifier.from_public_key(public), critical=False)
            .add_extension(x509.AuthorityKeyIdentifier.from_issuer_public_key(ca_public), critical=False)
        )
        certificate = builder.sign(self._key, hashes.SHA256())
        return Issued(certificate.public_bytes(serialization.Encoding.PEM), _key_pem(key))


def lab_files(
    now: datetime.datetime, router_hosts: Sequence[str] = DEFAULT_ROUTER_HOSTS, roles: Sequence[str] = ROLES
) -> dict[Path, tuple[bytes, int]]:
    """Relative path -> (contents, mode) of every file `marvin certs` writes."""
    ca = LabCA(now)
    ca_pem = ca.pem()
    files: dict[Path, tuple[bytes, int]] = {Path("ca.pem"): (ca_pem.certificate, 0o644), CA_KEY: (ca_pem.key, 0o600)}
    for role in roles:
        issued = ca.issue(role, router_hosts if role == "router" else ())
        files[Path(f"{role}.pem")] = (issued.certificate, 0o644)
        files[Path(f"{role}-key.pem")] = (issued.key, 0o600)
    return files


def write_files(out: Path, files: dict[Path, tuple[bytes, int]], force: bool) -> list[Path]:
    """Writes every file or none: FileExistsError naming the first one already there unless `force`."""
    targets = [out / relative for relative in files]
    if not force:
        existing = [path for path in targets if path.exists()]
        if existing:
            raise FileExistsError(f"{existing[0]} exists (and {len(existing) - 1} more); --force replaces them")
    out.mkdir(parents=True, exist_ok=True)
    for relative, (data, mode) in files.items():
        path = out / relative
        if path.parent != out:
            path.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
        path.unlink(missing_ok=True)
        # Created with its final mode: a key is never readable by others, not even for a moment.
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, mode)
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
    return targets


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, required=True, help="folder for ca.pem, ROLE.pem, ROLE-key.pem")
    parser.add_argument(
        "--router-host",
        action="append",
        default=None,
        metavar="NAME/IP",
        help="a name or address clients dial the router at (repeat; default: localhost and 127.0.0.1)",
    )
    parser.add_argument("--force", action="store_true", help="replace files that already exist")
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    hosts = args.router_host or list(DEFAULT_ROUTER_HOSTS)
    started = time.perf_counter()
    files = lab_files(datetime.datetime.now(datetime.UTC), hosts)
    try:
        write_files(args.out, files, args.force)
    except FileExistsError as exc:
        print(f"marvin certs: {exc}", file=sys.stderr)
        return 1
    elapsed_ms = (time.perf_counter() - started) * 1000
    print(f"wrote ca.pem and {len(ROLES)} role certificates ({', '.join(ROLES)}) to {args.out} in {elapsed_ms:.0f} ms")
    print(f"router certificate valid for: {', '.join(hosts)}")
    print(f"the CA's key is {args.out / CA_KEY}: keep it off the boards")
    print("each board needs ca.pem, its ROLE.pem and ROLE-key.pem")
    return 0
