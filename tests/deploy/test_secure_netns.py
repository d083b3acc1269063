"""The secure profile (deploy/zenoh) across network namespaces, as the lab would run it: `marvin certs`
into a folder, deploy/zenoh's files with that folder in place of /etc/marvin/certs (what a board's mount
gives), `marvin router --secure` on its own host, and peers on other hosts that open their session the way
every service does (the zenoh_* settings through services.common.bus).

What must hold: a peer without a lab certificate, or with a revoked one, delivers nothing; a vision peer
can neither command a drone, nor e-stop, nor pose as the guidance; an operator's e-stop and its release
reach the gateway; the apf's commands and its liveliness token do. Absence is shown by order, not by
waiting: each peer puts its forbidden messages first and then one it may put, on the same link; once the
observer has that last one, anything the router let through before it would have arrived.
"""

from __future__ import annotations

import datetime
import json
import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("cryptography", reason="the secure profile's certificates need the `certs` extra")

from cryptography import x509

from services.desk.certs import CERTIFICATE_VALIDITY, ROLES, SIM_ROLES, CertificateAuthority, LabCA, write_files
from tests.deploy.compose import ROOT
from tools.netns import NetLab, unavailable

DEPLOY = ROOT / "deploy" / "zenoh"
MOUNT = "/etc/marvin/certs"


def _pythonpath() -> str:
    return os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])


def make_certs(out: Path, router_hosts: list[str], sim: bool = False) -> Path:
    """`marvin certs init` into `out`: the CA folder holds every board's files (the router's trusted.pem,
    every client's ca.pem), so one folder serves every host of a test."""
    roles = ROLES + (SIM_ROLES if sim else ())
    CertificateAuthority.init(out, datetime.datetime.now(datetime.UTC), router_hosts, roles)
    return out


def keep_files(out: Path, certs: Path, role: str) -> Path:
    """A copy of the role's client files as they are now: what a board (or a thief) still holds after
    the CA re-issues or revokes its certificate."""
    files = {name: ((certs / name).read_bytes(), 0o600) for name in ("ca.pem", f"{role}.pem", f"{role}-key.pem")}
    write_files(out, {Path(name): content for name, content in files.items()}, force=False)
    return out


def rogue_certs(out: Path, lab: Path, role: str) -> Path:
    """A certificate whose CN is `role` from a CA of its own, beside the lab's (public) ca.pem: what anyone
    on the network can make. The router must refuse it."""
    now = datetime.datetime.now(datetime.UTC)
    issued = LabCA.create(now).issue(role, now)
    files = {
        Path("ca.pem"): ((lab / "ca.pem").read_bytes(), 0o644),
        Path(f"{role}.pem"): (issued.certificate, 0o644),
        Path(f"{role}-key.pem"): (issued.key, 0o600),
    }
    write_files(out, files, force=False)
    return out


def client_file(role: str, certs: Path, out: Path) -> Path:
    """deploy/zenoh/ROLE.json5 with the certificates where this test keeps them."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{role}.json5"
    path.write_text((DEPLOY / f"{role}.json5").read_text().replace(MOUNT, str(certs)))
    return path


def client_env(config: Path | None, endpoint: str) -> dict[str, str]:
    """A service's bus settings on the secure profile, as deploy/lab.env and its compose entry give them."""
    env = {"MARVIN_ZENOH_MODE": "client", "MARVIN_ZENOH_MULTICAST_SCOUTING": "false", "MARVIN_ZENOH_CONNECT": endpoint}
    if config is not None:
        env["MARVIN_ZENOH_CONFIG"] = str(config)
    return env


# A peer: opens its session from the MARVIN_ZENOH_* settings, subscribes and watches, holds its tokens,
# answers its queryables, asks its gets (printing the answers), puts in order (again every `every_s` if
# given), prints each event as one JSON line, then holds everything until its stdin closes.
PEER = r"""
import json, os, sys, threading, time
import zenoh
from services.common.bus import zenoh_config
from services.common.config import RuntimeConfig, load_config

plan = json.loads(sys.argv[1])
lock = threading.Lock()
def say(**event):
    with lock:
        sys.stdout.write(json.dumps(event) + "\n")
        sys.stdout.flush()
config = load_config(RuntimeConfig, [], os.environ, prog="peer")
started = time.perf_counter()
try:
    session = zenoh.open(zenoh_config(config))
except zenoh.ZError as exc:
    say(open="failed", error=str(exc))
    sys.exit(0)
say(open="ok", ms=(time.perf_counter() - started) * 1000)
keep = []
for key in plan.get("subscribe", []):
    keep.append(session.declare_subscriber(
        key, lambda s: say(key=str(s.key_expr), payload=s.payload.to_bytes().decode(errors="replace"))))
for key in plan.get("watch", []):
    keep.append(session.liveliness().declare_subscriber(
        key, lambda s: say(alive=str(s.key_expr), put=s.kind == zenoh.SampleKind.PUT), history=True))
keep += [session.liveliness().declare_token(key) for key in plan.get("tokens", [])]
for key, answer in plan.get("queryables", []):
    keep.append(session.declare_queryable(key, lambda q, key=key, answer=answer: q.reply(key, answer.encode())))
publishers = {}
for key, _ in plan.get("puts", []):  # declared, as every service's are
    if key not in publishers:
        publishers[key] = session.declare_publisher(key, congestion_control=zenoh.CongestionControl.BLOCK)
say(ready=True)
for key in plan.get("gets", []):
    answers = [r.ok.payload.to_bytes().decode() for r in session.get(key, timeout=3.0) if r.ok is not None]
    say(got=key, answers=answers)
closed = threading.Event()
threading.Thread(target=lambda: (sys.stdin.read(), closed.set()), daemon=True).start()
while True:
    for key, payload in plan.get("puts", []):
        publishers[key].put(payload.encode())
    say(done=True)
    if not plan.get("every_s") or closed.wait(plan["every_s"]):
        break
closed.wait()
session.close()
"""


class Peer:
    """One peer process (PEER, or another `script` that prints JSON lines); `events` fills as it prints."""

    def __init__(
        self, argv_prefix: list[str], env: dict[str, str], plan: dict[str, Any], log: Path, script: str = PEER
    ) -> None:
        self.events: list[dict[str, Any]] = []
        self._changed = threading.Condition()
        self._log = open(log, "wb")  # noqa: SIM115 - closed in close()
        self.process = subprocess.Popen(
            [*argv_prefix, sys.executable, "-c", script, json.dumps(plan)],
            env={**os.environ, **env, "PYTHONPATH": _pythonpath(), "PYTHONUNBUFFERED": "1"},
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self._log,
            cwd=ROOT,
        )
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.process.stdout is not None
        for line in self.process.stdout:
            with self._changed:
                self.events.append(json.loads(line))
                self._changed.notify_all()
        with self._changed:
            self.events.append({"exited": True})
            self._changed.notify_all()

    def wait_for(self, predicate: Callable[[dict[str, Any]], bool], timeout_s: float = 30.0) -> dict[str, Any]:
        """The first event matching `predicate`; AssertionError if the peer exits or `timeout_s` passes first."""
        deadline = time.monotonic() + timeout_s
        with self._changed:
            while True:
                for event in self.events:
                    if predicate(event):
                        return event
                if any("exited" in e for e in self.events):
                    raise AssertionError(f"the peer exited without it; events: {self.events}")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise AssertionError(f"not within {timeout_s} s; events: {self.events}")
                self._changed.wait(left)

    def payloads(self, key_part: str = "") -> list[str]:
        with self._changed:
            return [e["payload"] for e in self.events if "payload" in e and key_part in e["key"]]

    def tokens(self) -> list[str]:
        with self._changed:
            return [e["alive"] for e in self.events if e.get("put")]

    def close(self) -> None:
        if self.process.poll() is None:
            assert self.process.stdin is not None
            try:
                self.process.stdin.close()
                self.process.wait(timeout=10)
            except (subprocess.TimeoutExpired, BrokenPipeError):
                self.process.kill()
                self.process.wait()
        self._reader.join(timeout=5)
        self._log.close()


def start_router(
    argv_prefix: list[str],
    certs: Path,
    listen: str,
    log: Path,
    config: Path = DEPLOY / "router.json5",
    *extra: str,
) -> subprocess.Popen[bytes]:
    """`marvin router --secure` with `config` (the lab's router by default) and `extra` flags, returned once it
    says it listens."""
    command = ["router", "--secure", str(certs), "--listen", listen, "--config", str(config), *extra]
    with open(log, "wb") as handle:
        router = subprocess.Popen(
            [*argv_prefix, sys.executable, "-m", "services.cli", *command],
            env={**os.environ, "PYTHONPATH": _pythonpath(), "PYTHONUNBUFFERED": "1"},
            stdout=handle,
            stderr=subprocess.STDOUT,
            cwd=ROOT,
        )
    deadline = time.monotonic() + 30
    while "listening on" not in log.read_text():
        if router.poll() is not None or time.monotonic() > deadline:
            router.kill()
            raise AssertionError(f"the secure router did not start: {log.read_text()[-2000:]}")
        time.sleep(0.1)
    return router


def stop(process: subprocess.Popen[bytes]) -> None:
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


pytestmark = [pytest.mark.netns]

NET = "10.77.43"
HOSTS = {"router": [f"{NET}.10"], "sim": [f"{NET}.20"], "gateway": [f"{NET}.34"], "desk": [f"{NET}.40"]}
ROUTER = f"tls/{NET}.10:7447"
LAB = "marvin/orion"


@dataclass
class SecureLab:
    net: NetLab
    certs: Path
    configs: Path
    logs: Path
    everything: Peer  # the recorder role: reads every key of its lab, so it sees whatever the router lets through
    gateway: Peer  # the gateway role, subscribed as the gateway service is
    peers: list[Peer] = field(default_factory=list)

    def peer(self, host: str, role: str | None, plan: dict[str, Any], env: dict[str, str] | None = None) -> Peer:
        config = None if role is None else client_file(role, self.certs, self.configs)
        name = f"{role or 'none'}-{len(self.peers)}"
        peer = Peer(self.net.exec_prefix(host), env or client_env(config, ROUTER), plan, self.logs / f"{name}.log")
        self.peers.append(peer)
        return peer


@pytest.fixture(scope="module")
def lab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[SecureLab]:
    reason = unavailable()
    if reason is not None:
        pytest.skip(reason)
    root = tmp_path_factory.mktemp("secure")
    certs = make_certs(root / "certs", [f"{NET}.10"])
    # A vision board's files before the CA revokes them (a stolen board), and a gateway's before its role is
    # re-issued: the router, started after, trusts neither.
    authority = CertificateAuthority.open(certs)
    now = datetime.datetime.now(datetime.UTC)
    keep_files(root / "stolen-vision", certs, "vision")
    authority.revoke("vision", now)
    authority.issue("vision", now)
    keep_files(root / "superseded-gateway", certs, "gateway")
    authority.issue("gateway", now)
    with NetLab(HOSTS) as net:
        router = start_router(net.exec_prefix("router"), certs, ROUTER, root / "router.log")
        lab = None
        try:
            configs = root / "zenoh"
            lab = SecureLab(net, certs, configs, root, None, None)  # type: ignore[arg-type]
            lab.everything = lab.peer("sim", "recorder", {"subscribe": [f"{LAB}/**"], "watch": [f"{LAB}/alive/**"]})
            lab.gateway = lab.peer(
                "gateway",
                "gateway",
                {
                    "subscribe": [f"{LAB}/apf/cmd/*", f"{LAB}/estop", f"{LAB}/estop/release"],
                    "watch": [f"{LAB}/alive/apf/*"],
                },
            )
            for observer in (lab.everything, lab.gateway):
                assert observer.wait_for(lambda e: "open" in e)["open"] == "ok", observer.events
                observer.wait_for(lambda e: "ready" in e)
            yield lab
        finally:
            for peer in [] if lab is None else lab.peers:
                peer.close()
            stop(router)


def _marker(lab: SecureLab, payload: str) -> None:
    lab.everything.wait_for(lambda e: e.get("payload") == payload)


def test_a_peer_without_a_lab_certificate_delivers_nothing(lab: SecureLab, tmp_path: Path) -> None:
    forbidden = [(f"{LAB}/estop", "intruder"), (f"{LAB}/apf/cmd/d1", "intruder")]
    no_certificate = tmp_path / "no-certificate.json5"
    tls = {"root_ca_certificate": str(lab.certs / "ca.pem"), "enable_mtls": True}
    no_certificate.write_text(json.dumps({"mode": "client", "transport": {"link": {"tls": tls}}}))
    rogue = rogue_certs(tmp_path / "rogue", lab.certs, "apf")
    intruders = [
        lab.peer("desk", None, {"puts": forbidden}, client_env(no_certificate, ROUTER)),
        lab.peer("desk", None, {"puts": forbidden}, client_env(None, f"tcp/{NET}.10:7447")),
        # CN "apf", the most trusted role, signed by a CA that is not the lab's
        lab.peer("desk", None, {"puts": forbidden}, client_env(client_file("apf", rogue, tmp_path), ROUTER)),
    ]
    for intruder in intruders:
        opened = intruder.wait_for(lambda e: "open" in e)
        assert opened["open"] == "failed", f"a peer without a lab certificate opened a session: {intruder.events}"
    operator = lab.peer("desk", "operator", {"puts": [(f"{LAB}/mission/control", "operator-after-intruders")]})
    _marker(lab, "operator-after-intruders")
    operator.close()
    assert "intruder" not in lab.everything.payloads()
    assert "intruder" not in lab.gateway.payloads()


def test_a_revoked_or_superseded_certificate_is_refused_and_its_successor_is_not(lab: SecureLab) -> None:
    forbidden = {"stolen-vision": "vision", "superseded-gateway": "gateway"}
    for folder, role in forbidden.items():
        old = client_file(role, lab.logs / folder, lab.logs / folder / "zenoh")
        peer = lab.peer("desk", None, {"puts": [(f"{LAB}/health/{role}/old", "revoked")]}, client_env(old, ROUTER))
        opened = peer.wait_for(lambda e: "open" in e)
        assert opened["open"] == "failed", f"{folder}'s certificate opened a session: {peer.events}"
    successor = lab.peer("desk", "vision", {"puts": [(f"{LAB}/vision/cam0/observation", "vision-reissued")]})
    assert successor.wait_for(lambda e: "open" in e)["open"] == "ok", successor.events
    _marker(lab, "vision-reissued")
    assert "revoked" not in lab.everything.payloads()
    successor.close()


def test_a_vision_peer_cannot_command_a_drone_estop_or_pose_as_the_guidance(lab: SecureLab) -> None:
    vision = lab.peer(
        "desk",
        "vision",
        {
            "tokens": [f"{LAB}/alive/apf/fake"],
            "puts": [
                (f"{LAB}/apf/cmd/d1", "vision-cmd"),
                (f"{LAB}/estop", "vision-estop"),
                (f"{LAB}/estop/release", "vision-release"),
                (f"{LAB}/mission/control", "vision-control"),
                (f"{LAB}/tello/d1/status", "vision-status"),
                (f"{LAB}/vision/cam0/observation", "vision-observation"),
            ],
        },
    )
    assert vision.wait_for(lambda e: "open" in e)["open"] == "ok", vision.events
    _marker(lab, "vision-observation")  # its own key arrives...
    seen = lab.everything.payloads()
    for dropped in ("vision-cmd", "vision-estop", "vision-release", "vision-control", "vision-status"):
        assert dropped not in seen, f"{dropped} went through the router"
    # ...and, while it still holds its fake guidance token, the apf's real one is seen and the fake never.
    apf = lab.peer("desk", "apf", {"tokens": [f"{LAB}/alive/apf/0"], "puts": [(f"{LAB}/apf/events", "apf-up")]})
    lab.gateway.wait_for(lambda e: e.get("alive") == f"{LAB}/alive/apf/0" and e["put"])
    _marker(lab, "apf-up")
    assert f"{LAB}/alive/apf/fake" not in lab.gateway.tokens() + lab.everything.tokens()
    assert not {"vision-cmd", "vision-estop", "vision-release"} & set(lab.gateway.payloads())
    apf.close()
    vision.close()


def test_an_operator_estop_and_its_release_reach_the_gateway(lab: SecureLab) -> None:
    operator = lab.peer(
        "desk", "operator", {"puts": [(f"{LAB}/estop", "operator-estop"), (f"{LAB}/estop/release", "operator-release")]}
    )
    assert lab.gateway.wait_for(lambda e: e.get("payload") == "operator-estop")["key"] == f"{LAB}/estop"
    assert lab.gateway.wait_for(lambda e: e.get("payload") == "operator-release")["key"] == f"{LAB}/estop/release"
    operator.close()


def test_the_apf_commands_drones_but_cannot_estop_release_or_speak_for_a_drone(lab: SecureLab) -> None:
    """The e-stop is the operator's alone: guidance, which it stops, may neither give nor release it."""
    apf = lab.peer(
        "desk",
        "apf",
        {
            "puts": [
                (f"{LAB}/estop/release", "apf-release"),
                (f"{LAB}/tello/d1/status", "apf-status"),
                (f"{LAB}/estop", "apf-estop"),
                (f"{LAB}/apf/cmd/d1", "apf-cmd"),
            ]
        },
    )
    assert lab.gateway.wait_for(lambda e: e.get("payload") == "apf-cmd")["key"] == f"{LAB}/apf/cmd/d1"
    _marker(lab, "apf-cmd")  # after the forbidden ones, on the same link
    forbidden = {"apf-release", "apf-status", "apf-estop"}
    assert not forbidden & set(lab.everything.payloads())
    assert not forbidden & set(lab.gateway.payloads())
    apf.close()


def test_a_subscriber_that_comes_later_gets_the_apf_commands(lab: SecureLab) -> None:
    # A declared publisher sends once the router tells it a subscriber exists: that notice must pass too.
    apf = lab.peer("desk", "apf", {"puts": [(f"{LAB}/apf/cmd/d2", "apf-stream")], "every_s": 0.2})
    apf.wait_for(lambda e: "done" in e)
    late = lab.peer("gateway", "gateway", {"subscribe": [f"{LAB}/apf/cmd/*"]})
    assert late.wait_for(lambda e: e.get("payload") == "apf-stream")["key"] == f"{LAB}/apf/cmd/d2"
    late.close()
    apf.close()


EXPIRY_NET = "10.77.47"
EXPIRY_LIFE = datetime.timedelta(seconds=30)
"""How long the short-lived certificate has left when it is issued: time to start a router and open a link."""


@pytest.mark.slow
def test_a_link_ends_when_its_certificate_expires(tmp_path: Path) -> None:
    """close_link_on_expiration, as every file of the profile sets it: a link open when its certificate
    expires is closed then, and the expired certificate opens no new one."""
    reason = unavailable()
    if reason is not None:
        pytest.skip(reason)
    certs = make_certs(tmp_path / "certs", [f"{EXPIRY_NET}.10"])
    # Issued as if 90 days ago, less EXPIRY_LIFE: valid from then until EXPIRY_LIFE from now.
    ends = datetime.datetime.now(datetime.UTC) + EXPIRY_LIFE
    CertificateAuthority.open(certs).issue("tracker", ends - CERTIFICATE_VALIDITY)
    expires = x509.load_pem_x509_certificates((certs / "tracker.pem").read_bytes())[0].not_valid_after_utc
    endpoint = f"tls/{EXPIRY_NET}.10:7447"
    hosts = {"router": [f"{EXPIRY_NET}.10"], "desk": [f"{EXPIRY_NET}.40"]}
    with NetLab(hosts) as net:
        router = start_router(net.exec_prefix("router"), certs, endpoint, tmp_path / "router.log")
        peers: list[Peer] = []
        try:

            def peer(role: str, plan: dict[str, Any]) -> Peer:
                config = client_file(role, certs, tmp_path / "zenoh")
                made = Peer(net.exec_prefix("desk"), client_env(config, endpoint), plan, tmp_path / f"{role}.log")
                peers.append(made)
                return made

            watcher = peer("recorder", {"watch": [f"{LAB}/alive/**"]})
            tracker = peer("tracker", {"tokens": [f"{LAB}/alive/tracker_bridge/0"]})
            assert tracker.wait_for(lambda e: "open" in e)["open"] == "ok", tracker.events
            token = f"{LAB}/alive/tracker_bridge/0"
            watcher.wait_for(lambda e: e.get("alive") == token and e["put"])
            assert datetime.datetime.now(datetime.UTC) < expires, "the link opened too late to see it expire"
            left_s = (expires - datetime.datetime.now(datetime.UTC)).total_seconds()
            watcher.wait_for(lambda e: e.get("alive") == token and not e["put"], timeout_s=left_s + 20)
            assert datetime.datetime.now(datetime.UTC) >= expires, "the link ended before its certificate expired"
            late = peer("tracker", {"tokens": [token]})
            assert late.wait_for(lambda e: "open" in e)["open"] == "failed", late.events
        finally:
            for made in peers:
                made.close()
            stop(router)


CAMPAIGN_NET = "10.77.44"
CAMPAIGN_HOSTS = {
    "router": [f"{CAMPAIGN_NET}.10"],
    "sim": [f"{CAMPAIGN_NET}.20", f"{CAMPAIGN_NET}.21", f"{CAMPAIGN_NET}.22", f"{CAMPAIGN_NET}.23"],
    "vision": [f"{CAMPAIGN_NET}.31"],
    "tracker": [f"{CAMPAIGN_NET}.32"],
    "apf": [f"{CAMPAIGN_NET}.33"],
    "gateway": [f"{CAMPAIGN_NET}.34"],
}
SIM_CAMERA = "[[0,-0.371391,0.928477,-3],[1,0,0,0],[0,0.928477,0.371391,-1.2],[0,0,0,1]]"


def _campaign_plan(runs: Path) -> dict[str, tuple[list[str], dict[str, str]]]:
    """host -> (command, settings): each service as its board runs it, the simulated lab in place of the
    hardware on the sim host (drones at .21-.23, Motive at .20)."""
    net = CAMPAIGN_NET
    return {
        "gateway": (
            ["marvin-tello-gateway"],
            {"MARVIN_DRONES": f"d1={net}.21,d2={net}.22,d3={net}.23", "MARVIN_LISTEN_HOST": f"{net}.34"},
        ),
        "tracker": (
            ["marvin-tracker-bridge"],
            {
                "MARVIN_SERVER_ADDRESS": f"{net}.20",
                "MARVIN_LOCAL_ADDRESS": f"{net}.32",
                "MARVIN_MULTICAST": "false",
                "MARVIN_DECIMATION": "2",
                "MARVIN_TRACK_CONFIRM_FRAMES": "600",
                "MARVIN_TRACK_V_MAX_MPS": "1.5",
                "MARVIN_TRACK_MAX_JUMP_M": "0.3",
            },
        ),
        "apf": (["marvin-apf"], {"MARVIN_CHASER_IDS": "d1,d2,d3", "MARVIN_PLOT_DIR": str(runs / "plots")}),
        "vision": (
            ["marvin-vision"],
            {
                "MARVIN_INSTANCE": "cam0",
                "MARVIN_SOURCE": "synthetic",
                "MARVIN_CAMERA_ID": "cam0",
                "MARVIN_EXTRINSICS_MATRIX": SIM_CAMERA,
            },
        ),
        "sim": (
            [
                *("marvin", "campaign", "--external-services", "--tests", "1", "--drone-base", f"{net}.21"),
                *("--natnet-address", f"{net}.20", "--rate", "1", "--quiet", "--out", str(runs)),
            ],
            {"MARVIN_INSTANCE": "lab"},
        ),
    }


@pytest.mark.slow
def test_a_campaign_test_flies_end_to_end_on_the_secure_profile(tmp_path: Path) -> None:
    reason = unavailable()
    if reason is not None:
        pytest.skip(reason)
    certs = make_certs(tmp_path / "certs", [f"{CAMPAIGN_NET}.10"], sim=True)
    router_endpoint = f"tls/{CAMPAIGN_NET}.10:7447"
    shared = {"MARVIN_LAB": "orion", "MARVIN_LOG_FORMAT": "json", "MARVIN_CLOCK": "bus", "MARVIN_INSTANCE": "0"}
    bin_dir = Path(sys.executable).parent
    processes: dict[str, subprocess.Popen[bytes]] = {}
    with NetLab(CAMPAIGN_HOSTS) as net:
        sim_router = DEPLOY / "sim-router.json5"
        router = start_router(net.exec_prefix("router"), certs, router_endpoint, tmp_path / "router.log", sim_router)
        try:
            for host, (command, settings) in _campaign_plan(tmp_path / "runs").items():
                config = client_file(host, certs, tmp_path / "zenoh")
                env = {**shared, **client_env(config, router_endpoint), **settings}
                with open(tmp_path / f"{host}.log", "wb") as log:
                    processes[host] = subprocess.Popen(
                        [*net.exec_prefix(host), str(bin_dir / command[0]), *command[1:]],
                        env={**os.environ, **env, "PYTHONPATH": _pythonpath(), "PYTHONUNBUFFERED": "1"},
                        stdout=log,
                        stderr=subprocess.STDOUT,
                        cwd=ROOT,
                    )
            sim = processes["sim"]
            try:
                sim.wait(timeout=400)
            except subprocess.TimeoutExpired:
                pytest.fail(f"the campaign did not finish; sim log: {(tmp_path / 'sim.log').read_text()[-2000:]}")
            for host, process in processes.items():
                if host != "sim":
                    assert process.poll() is None, f"{host} died: {(tmp_path / f'{host}.log').read_text()[-2000:]}"
        finally:
            for process in processes.values():
                stop(process)
            stop(router)
    summaries = list((tmp_path / "runs").glob("summary.json"))
    assert summaries, f"no summary; sim log: {(tmp_path / 'sim.log').read_text()[-2000:]}"
    test = json.loads(summaries[0].read_text())["tests"][0]
    # The deployment is what is tested: guidance's own word says the mission ran (the truth judges elsewhere).
    assert all(d["guidance_outcome"] in ("docked", "inspection_orbit") for d in test["drones"]), test
    assert test["contacts"] == []


def test_a_gateway_answers_another_gateways_latch_query_and_a_vision_peer_gets_nothing(lab: SecureLab) -> None:
    """The latched e-stop (decision 0015): a starting gateway asks the others' ack keys; the access control
    lets gateways ask and answer there, and nobody else ask."""
    latched = lab.peer("gateway", "gateway", {"queryables": [(f"{LAB}/estop/ack/gw-a", "latched-engaged")]})
    assert latched.wait_for(lambda e: "ready" in e)
    asking = lab.peer("gateway", "gateway", {"gets": [f"{LAB}/estop/ack/*"]})
    assert asking.wait_for(lambda e: "got" in e)["answers"] == ["latched-engaged"]
    vision = lab.peer("sim", "vision", {"gets": [f"{LAB}/estop/ack/*"]})
    assert vision.wait_for(lambda e: "got" in e)["answers"] == []


def test_the_apf_hears_an_operators_estop_and_its_release(lab: SecureLab) -> None:
    """The APF ends its mission on the e-stop and starts none until the release: it must be let read both."""
    apf = lab.peer("sim", "apf", {"subscribe": [f"{LAB}/estop", f"{LAB}/estop/release"]})
    assert apf.wait_for(lambda e: "ready" in e)
    # Repeated, as `marvin mission estop` repeats until acknowledged: a fresh session's very first put can go
    # before the router has told it of the subscriber, which is the client's race, not the access control's.
    puts = [(f"{LAB}/estop", "estop-for-apf"), (f"{LAB}/estop/release", "release-for-apf")]
    lab.peer("desk", "operator", {"puts": puts, "every_s": 0.2})
    assert apf.wait_for(lambda e: e.get("payload") == "estop-for-apf")["key"] == f"{LAB}/estop"
    assert apf.wait_for(lambda e: e.get("payload") == "release-for-apf")["key"] == f"{LAB}/estop/release"
