"""`marvin certs`: the lab's certificate authority, kept on the operator's desk, and one certificate per role
for Zenoh mTLS.

    marvin certs init --ca DIR --router-host 10.0.0.10   # the CA and a certificate for every role of the lab
    marvin certs issue vision --ca DIR                   # a new vision certificate; the old one is revoked
    marvin certs revoke vision --ca DIR                  # a stolen board's certificate shut out
    marvin certs export vision --ca DIR --out BOARD      # exactly that board's three files
    marvin certs list --ca DIR

The router's access control (deploy/zenoh/router.json5) keys every rule on a certificate's common name,
which is the role. Revocation: Zenoh 1.10's TLS has no revocation list (its `transport/link/tls` knows the
root CA, the keys and certificates, `enable_mtls`, `verify_name_on_connect` and `close_link_on_expiration`
only), so it is done in the chain. The CA signs, for each certificate it issues, an issuer of its own that
signs that one certificate and whose key is thrown away at once. Clients trust the CA (`ca.pem`) and verify
the router through its issuer; the router trusts no CA but the issuers of the certificates still live
(`trusted.pem`), so a revoked certificate has no path to a trusted anchor and its TLS handshake fails: the
link is refused before any access control runs. `crl.pem` is the same revocation as a standard X.509 list
signed by the CA (it names the revoked issuers), for any other TLS stack that reads one.

After `issue` or `revoke`, the router's `trusted.pem` changed: export the router's files to its board again
and restart the router. The other boards keep theirs: no one is re-keyed but the role re-issued.
"""

from __future__ import annotations

import argparse
import datetime
import ipaddress
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import msgspec
from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import ec
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

ROUTER = "router"
ROLES = (ROUTER, "vision", "tracker", "apf", "gateway", "operator", "recorder")
"""The roles of a lab, each the CN of its certificate and a subject of the lab router's access control."""
SIM_ROLES = ("sim",)
"""Roles only the simulated lab's router (deploy/zenoh/sim-router.json5) allows; `init --sim` issues them."""
ALL_ROLES = ROLES + SIM_ROLES
DEFAULT_ROUTER_HOSTS = ("localhost", "127.0.0.1")
CA_NAME = "MARVIN-Z lab CA"
CA_VALIDITY = datetime.timedelta(days=3650)
"""The CA outlives many role certificates: re-keying the lab means visiting every board."""
CERTIFICATE_VALIDITY = datetime.timedelta(days=90)
"""A role certificate's life: a lost one stops opening links within a season, and the secure profile's
`close_link_on_expiration` ends a link still open when it expires; `issue ROLE` renews one board."""
CA_CERTIFICATE = Path("ca.pem")
"""What every client verifies the router with."""
TRUSTED = Path("trusted.pem")
"""The router's anchors: the issuer of every certificate neither revoked nor expired."""
CRL = Path("crl.pem")
"""The revoked issuers as an X.509 revocation list signed by the CA."""
CA_KEY = Path("private") / "ca-key.pem"
"""Where the CA's key goes, relative to the CA folder: a folder of its own (0700) that no board needs."""
LEDGER = Path("private") / "issued.json"
"""Every certificate the CA issued, its issuer and whether it was revoked: what `trusted.pem` is made of."""
# Backdated so a board whose clock lags the operator's desk by a few minutes still accepts a fresh certificate.
_BACKDATE = datetime.timedelta(hours=1)


def certificate_file(role: str) -> Path:
    return Path(f"{role}.pem")


def key_file(role: str) -> Path:
    return Path(f"{role}-key.pem")


def board_files(role: str) -> tuple[Path, Path, Path]:
    """The three files a board of `role` is given: what it verifies the other end with, its certificate
    (with its issuer) and its key."""
    anchors = TRUSTED if role == ROUTER else CA_CERTIFICATE
    return (anchors, certificate_file(role), key_file(role))


@dataclass(frozen=True)
class Issued:
    """PEM bytes of one certificate, followed by its issuer's, and its private key."""

    certificate: bytes
    key: bytes
    issuer: bytes
    serial: int
    issuer_serial: int
    not_after: datetime.datetime


class Record(msgspec.Struct, frozen=True, kw_only=True):
    """One certificate in the ledger."""

    role: str
    serial: int
    issuer_serial: int
    issuer_pem: str
    not_after: str
    """ISO 8601, UTC."""
    hosts: list[str] = []
    revoked_at: str = ""
    """ISO 8601, UTC; empty while the certificate is live."""
    reason: str = ""
    """Why it was revoked: `superseded` (re-issued) or `key_compromise`."""

    def live(self, now: datetime.datetime) -> bool:
        return not self.revoked_at and datetime.datetime.fromisoformat(self.not_after) > now


_REASONS = {"superseded": x509.ReasonFlags.superseded, "key_compromise": x509.ReasonFlags.key_compromise}


def _key() -> ec.EllipticCurvePrivateKey:
    # P-256: accepted by rustls (Zenoh's TLS), small and fast to sign on a Pi.
    return ec.generate_private_key(ec.SECP256R1())


def _key_pem(key: ec.EllipticCurvePrivateKey) -> bytes:
    pkcs8, plain = serialization.PrivateFormat.PKCS8, serialization.NoEncryption()
    return key.private_bytes(serialization.Encoding.PEM, pkcs8, plain)


def _pem(certificate: x509.Certificate) -> bytes:
    return certificate.public_bytes(serialization.Encoding.PEM)


def _name(common_name: str) -> x509.Name:
    organization = x509.NameAttribute(NameOID.ORGANIZATION_NAME, "MARVIN-Z")
    return x509.Name([organization, x509.NameAttribute(NameOID.COMMON_NAME, common_name)])


def common_name(certificate: x509.Certificate) -> str:
    return str(certificate.subject.get_attributes_for_oid(NameOID.COMMON_NAME)[0].value)


def subject_alt_names(hosts: Sequence[str]) -> list[x509.GeneralName]:
    """An IP address SAN for each host that parses as one, a DNS name for the others."""
    names: list[x509.GeneralName] = []
    for host in dict.fromkeys(hosts):  # once each, in order
        try:
            names.append(x509.IPAddress(ipaddress.ip_address(host)))
        except ValueError:
            names.append(x509.DNSName(host))
    return names


def _usage(ca: bool) -> x509.KeyUsage:
    return x509.KeyUsage(
        digital_signature=not ca,
        content_commitment=False,
        key_encipherment=False,
        data_encipherment=False,
        key_agreement=False,
        key_cert_sign=ca,
        crl_sign=ca,
        encipher_only=False,
        decipher_only=False,
    )


def _builder(
    subject: x509.Name,
    public: ec.EllipticCurvePublicKey,
    issuer: x509.Name,
    issuer_key: ec.EllipticCurvePrivateKey,
    not_before: datetime.datetime,
    not_after: datetime.datetime,
    path_length: int | None,
) -> x509.CertificateBuilder:
    """A certificate's common part; `path_length` None for an end entity, else a CA's."""
    ca = path_length is not None
    return (
        x509.CertificateBuilder()
        .subject_name(subject)
        .issuer_name(issuer)
        .public_key(public)
        .serial_number(x509.random_serial_number())
        .not_valid_before(not_before)
        .not_valid_after(not_after)
        .add_extension(x509.BasicConstraints(ca=ca, path_length=path_length), critical=True)
        .add_extension(_usage(ca), critical=True)
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(public), critical=False)
        .add_extension(x509.AuthorityKeyIdentifier.from_issuer_public_key(issuer_key.public_key()), critical=False)
    )


class LabCA:
    """The lab's self-signed CA. `issue` gives each certificate an issuer of its own (see the module's
    docstring); times are passed in so validity is reproducible."""

    def __init__(self, certificate: x509.Certificate, key: ec.EllipticCurvePrivateKey) -> None:
        self.certificate = certificate
        self._key = key

    @classmethod
    def create(cls, now: datetime.datetime) -> LabCA:
        key = _key()
        name = _name(CA_NAME)
        # Path length 1: the CA signs issuers, each issuer one end-entity certificate.
        builder = _builder(name, key.public_key(), name, key, now - _BACKDATE, now + CA_VALIDITY, path_length=1)
        return cls(builder.sign(key, hashes.SHA256()), key)

    @classmethod
    def from_pem(cls, certificate: bytes, key: bytes) -> LabCA:
        private = serialization.load_pem_private_key(key, password=None)
        if not isinstance(private, ec.EllipticCurvePrivateKey):
            raise ValueError("the CA's key is not an EC key")
        return cls(x509.load_pem_x509_certificate(certificate), private)

    def key_pem(self) -> bytes:
        return _key_pem(self._key)

    def issue(self, role: str, now: datetime.datetime, hosts: Sequence[str] = ()) -> Issued:
        """A certificate whose CN is `role`, valid CERTIFICATE_VALIDITY. The router's may serve TLS (and dial
        other routers), with `hosts` as the names clients verify; every other role's may only authenticate
        a client, and names no host."""
        not_before, not_after = now - _BACKDATE, now + CERTIFICATE_VALIDITY
        issuer_key = _key()
        issuer_name = _name(f"{CA_NAME} issuer for {role}")
        issuer = _builder(
            issuer_name, issuer_key.public_key(), self.certificate.subject, self._key, not_before, not_after, 0
        ).sign(self._key, hashes.SHA256())
        key = _key()
        builder = _builder(_name(role), key.public_key(), issuer_name, issuer_key, not_before, not_after, None)
        if role == ROUTER:
            usages = [ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]
            builder = builder.add_extension(
                x509.SubjectAlternativeName(subject_alt_names(hosts or DEFAULT_ROUTER_HOSTS)), critical=False
            )
        else:
            usages = [ExtendedKeyUsageOID.CLIENT_AUTH]
        builder = builder.add_extension(x509.ExtendedKeyUsage(usages), critical=False)
        certificate = builder.sign(issuer_key, hashes.SHA256())
        # issuer_key goes out of scope here: nothing else can ever be signed under this issuer.
        return Issued(
            _pem(certificate) + _pem(issuer),
            _key_pem(key),
            _pem(issuer),
            certificate.serial_number,
            issuer.serial_number,
            not_after,
        )

    def revocation_list(self, records: Sequence[Record], now: datetime.datetime) -> bytes:
        """The revoked issuers, as a CRL signed by the CA; next update when the CA could next issue."""
        builder = (
            x509.CertificateRevocationListBuilder()
            .issuer_name(self.certificate.subject)
            .last_update(now - _BACKDATE)
            .next_update(now + CERTIFICATE_VALIDITY)
        )
        for record in records:
            if record.revoked_at:
                revoked = (
                    x509.RevokedCertificateBuilder()
                    .serial_number(record.issuer_serial)
                    .revocation_date(datetime.datetime.fromisoformat(record.revoked_at))
                    .add_extension(x509.CRLReason(_REASONS[record.reason]), critical=False)
                    .build()
                )
                builder = builder.add_revoked_certificate(revoked)
        return builder.sign(self._key, hashes.SHA256()).public_bytes(serialization.Encoding.PEM)


def write_files(out: Path, files: dict[Path, tuple[bytes, int]], force: bool) -> list[Path]:
    """Writes every file or none: FileExistsError naming the first one already there unless `force`."""
    targets = [out / relative for relative in files]
    if not force:
        existing = [path for path in targets if path.exists()]
        if existing:
            raise FileExistsError(f"{existing[0]} exists (and {len(existing) - 1} more)")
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


class CertificateAuthority:
    """The CA folder on the operator's desk: the CA, its ledger and the live certificates' files."""

    def __init__(self, folder: Path, ca: LabCA, records: list[Record]) -> None:
        self.folder = folder
        self.ca = ca
        self.records = records

    @classmethod
    def init(
        cls,
        folder: Path,
        now: datetime.datetime,
        router_hosts: Sequence[str] = DEFAULT_ROUTER_HOSTS,
        roles: Sequence[str] = ROLES,
    ) -> CertificateAuthority:
        """A new CA in `folder` and a certificate for each of `roles`; FileExistsError if `folder` holds a
        CA already (a second `init` would re-key the whole lab)."""
        for existing in (folder / CA_CERTIFICATE, folder / CA_KEY):
            if existing.exists():
                raise FileExistsError(f"{existing} exists: this folder has its CA; `issue ROLE` renews one role")
        ca = LabCA.create(now)
        write_files(folder, {CA_CERTIFICATE: (_pem(ca.certificate), 0o644), CA_KEY: (ca.key_pem(), 0o600)}, False)
        authority = cls(folder, ca, [])
        for role in roles:
            authority.issue(role, now, router_hosts if role == ROUTER else ())
        return authority

    @classmethod
    def open(cls, folder: Path) -> CertificateAuthority:
        """FileNotFoundError if `folder` has no CA."""
        for needed in (CA_CERTIFICATE, CA_KEY):
            if not (folder / needed).is_file():
                raise FileNotFoundError(f"{folder / needed} is missing: `marvin certs init --ca {folder}` makes a CA")
        ca = LabCA.from_pem((folder / CA_CERTIFICATE).read_bytes(), (folder / CA_KEY).read_bytes())
        ledger = folder / LEDGER
        records = msgspec.json.decode(ledger.read_bytes(), type=list[Record]) if ledger.is_file() else []
        return cls(folder, ca, records)

    def current(self, role: str) -> Record | None:
        """The role's certificate not revoked (expired or not), if any."""
        return next((r for r in reversed(self.records) if r.role == role and not r.revoked_at), None)

    def issue(self, role: str, now: datetime.datetime, hosts: Sequence[str] = ()) -> Record:
        """A new certificate for `role`, its files in the folder; the role's previous one is revoked as
        superseded. The router's keeps its previous names unless `hosts` gives new ones."""
        if role not in ALL_ROLES:
            raise ValueError(f"unknown role {role!r}: one of {', '.join(ALL_ROLES)}")
        previous = self.current(role)
        if role == ROUTER and not hosts:
            hosts = previous.hosts if previous is not None else DEFAULT_ROUTER_HOSTS
        issued = self.ca.issue(role, now, hosts)
        if previous is not None:
            self._revoke(previous, now, "superseded")
        record = Record(
            role=role,
            serial=issued.serial,
            issuer_serial=issued.issuer_serial,
            issuer_pem=issued.issuer.decode(),
            not_after=issued.not_after.isoformat(),
            hosts=list(hosts) if role == ROUTER else [],
        )
        self.records.append(record)
        files = {certificate_file(role): (issued.certificate, 0o644), key_file(role): (issued.key, 0o600)}
        write_files(self.folder, files, force=True)
        self._save(now)
        return record

    def revoke(self, role: str, now: datetime.datetime) -> Record:
        """Revoke the role's certificate (a stolen board's) and remove its files; LookupError if it has none."""
        current = self.current(role)
        if current is None:
            raise LookupError(f"{role} has no certificate to revoke")
        revoked = self._revoke(current, now, "key_compromise")
        for stale in (certificate_file(role), key_file(role)):
            (self.folder / stale).unlink(missing_ok=True)
        self._save(now)
        return revoked

    def _revoke(self, record: Record, now: datetime.datetime, reason: str) -> Record:
        revoked = msgspec.structs.replace(record, revoked_at=now.isoformat(), reason=reason)
        self.records[self.records.index(record)] = revoked
        return revoked

    def trusted(self, now: datetime.datetime) -> bytes:
        """The router's anchors: the issuer of every live certificate."""
        return b"".join(r.issuer_pem.encode() for r in self.records if r.live(now))

    def _save(self, now: datetime.datetime) -> None:
        files = {
            LEDGER: (msgspec.json.format(msgspec.json.encode(self.records)), 0o600),
            TRUSTED: (self.trusted(now), 0o644),
            CRL: (self.ca.revocation_list(self.records, now), 0o644),
        }
        write_files(self.folder, files, force=True)

    def export(self, role: str, out: Path, now: datetime.datetime) -> list[Path]:
        """Exactly the three files a board of `role` needs into `out` (replacing any there); LookupError if
        the role has no live certificate."""
        current = self.current(role)
        if current is None or not current.live(now) or not (self.folder / certificate_file(role)).is_file():
            raise LookupError(f"{role} has no live certificate: `marvin certs issue {role}` makes one")
        if role == ROUTER:
            # trusted.pem as of now, so an issuer that expired since the last issue is not exported.
            write_files(self.folder, {TRUSTED: (self.trusted(now), 0o644)}, force=True)
        files: dict[Path, tuple[bytes, int]] = {}
        for name in board_files(role):
            mode = 0o600 if name == key_file(role) else 0o644
            files[name] = ((self.folder / name).read_bytes(), mode)
        return write_files(out, files, force=True)


def register(parser: argparse.ArgumentParser) -> None:
    actions = parser.add_subparsers(dest="action", metavar="ACTION")
    init = actions.add_parser("init", help="a new CA and a certificate for every role of the lab")
    issue = actions.add_parser("issue", help="a new certificate for one role; its previous one is revoked")
    revoke = actions.add_parser("revoke", help="revoke one role's certificate (a stolen or lost board's)")
    export = actions.add_parser("export", help="exactly one board's three files, to copy onto it")
    listing = actions.add_parser("list", help="every certificate the CA issued, live or revoked")
    for sub in (init, issue, revoke, export, listing):
        sub.add_argument("--ca", type=Path, required=True, metavar="DIR", help="the CA's folder (off the boards)")
    for sub in (issue, revoke, export):
        sub.add_argument("role", choices=ALL_ROLES)
    for sub in (init, issue):
        sub.add_argument(
            "--router-host",
            action="append",
            default=None,
            metavar="NAME/IP",
            help="a name or address clients dial the router at (repeat; default: localhost and 127.0.0.1; "
            "`issue router` keeps the previous ones)",
        )
    init.add_argument("--sim", action="store_true", help="also the simulated lab's `sim` role")
    export.add_argument("--out", type=Path, required=True, help="folder for the board's files")
    init.set_defaults(func=_init)
    issue.set_defaults(func=_issue)
    revoke.set_defaults(func=_revoke)
    export.set_defaults(func=_export)
    listing.set_defaults(func=_list)


def _now() -> datetime.datetime:
    return datetime.datetime.now(datetime.UTC)


_ROUTER_CHANGED = "the router's trusted.pem changed: `marvin certs export router` to its board and restart the router"


def _init(args: argparse.Namespace) -> int:
    roles = ROLES + (SIM_ROLES if args.sim else ())
    try:
        authority = CertificateAuthority.init(args.ca, _now(), args.router_host or DEFAULT_ROUTER_HOSTS, roles)
    except FileExistsError as exc:
        print(f"marvin certs: {exc}", file=sys.stderr)
        return 1
    router = authority.current(ROUTER)
    assert router is not None
    print(f"a new CA in {args.ca} and certificates for {', '.join(roles)}, valid until {router.not_after[:10]}")
    print(f"router certificate valid for: {', '.join(router.hosts)}")
    print(f"the CA's key is {args.ca / CA_KEY}: keep it off the boards")
    print(f"each board: `marvin certs export ROLE --ca {args.ca} --out DIR` writes its three files")
    return 0


def _open(args: argparse.Namespace) -> CertificateAuthority | None:
    try:
        return CertificateAuthority.open(args.ca)
    except FileNotFoundError as exc:
        print(f"marvin certs: {exc}", file=sys.stderr)
        return None


def _issue(args: argparse.Namespace) -> int:
    authority = _open(args)
    if authority is None:
        return 1
    record = authority.issue(args.role, _now(), args.router_host or ())
    print(f"{args.role}: certificate {record.serial:x} valid until {record.not_after[:10]}; the previous one revoked")
    print(_ROUTER_CHANGED)
    return 0


def _revoke(args: argparse.Namespace) -> int:
    authority = _open(args)
    if authority is None:
        return 1
    try:
        record = authority.revoke(args.role, _now())
    except LookupError as exc:
        print(f"marvin certs: {exc}", file=sys.stderr)
        return 1
    print(f"{args.role}: certificate {record.serial:x} revoked; `marvin certs issue {args.role}` makes a new one")
    print(_ROUTER_CHANGED)
    return 0


def _export(args: argparse.Namespace) -> int:
    authority = _open(args)
    if authority is None:
        return 1
    try:
        written = authority.export(args.role, args.out, _now())
    except LookupError as exc:
        print(f"marvin certs: {exc}", file=sys.stderr)
        return 1
    print(f"{args.role}'s board files in {args.out}: {', '.join(p.name for p in written)}")
    return 0


def _list(args: argparse.Namespace) -> int:
    authority = _open(args)
    if authority is None:
        return 1
    now = _now()
    for record in authority.records:
        state = f"revoked {record.revoked_at[:10]} ({record.reason})" if record.revoked_at else "live"
        if not record.revoked_at and not record.live(now):
            state = "expired"
        print(f"{record.role:<9} {record.serial:040x} until {record.not_after[:10]}  {state}")
    return 0
