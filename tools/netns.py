"""Linux network namespaces for multi-host tests and benchmarks: `veth_namespace()`, a throw-away namespace
joined to the host by a veth pair, for third-party clients; `NetLab`, a small lab network of one namespace
per host joined to a bridge in a switch namespace of its own, so nothing touches the machine's own network.

DJITelloPy binds local ports 8889 and 8890 itself, so a simulated drone on the same host must live
in a network namespace of its own. Needs root and iproute2; `unavailable()` says why not otherwise.

    with veth_namespace() as ns:
        subprocess.Popen([*ns.exec_prefix, "python", ...])   # runs inside, reachable at ns.inner_ip
"""

from __future__ import annotations

import os
import shutil
import subprocess
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Namespace:
    name: str
    host_ip: str
    inner_ip: str

    @property
    def exec_prefix(self) -> list[str]:
        return ["ip", "netns", "exec", self.name]


def unavailable() -> str | None:
    """Why a namespace cannot be made here, or None."""
    if shutil.which("ip") is None:
        return "iproute2 `ip` is not installed"
    if os.geteuid() != 0:
        return "network namespaces need root"
    probe = f"mzp{uuid.uuid4().hex[:6]}"
    result = subprocess.run(["ip", "netns", "add", probe], capture_output=True, timeout=10)
    subprocess.run(["ip", "netns", "del", probe], capture_output=True, timeout=10)
    return None if result.returncode == 0 else f"`ip netns add` failed: {result.stderr.decode().strip()}"


def _ip(*args: str) -> None:
    result = subprocess.run(["ip", *args], capture_output=True, timeout=10)
    if result.returncode != 0:
        raise RuntimeError(f"ip {' '.join(args)}: {result.stderr.decode().strip()}")


@contextmanager
def veth_namespace() -> Iterator[Namespace]:
    """A fresh namespace and a /30 link to it; everything is removed on exit, whatever happened."""
    tag = uuid.uuid4().hex[:6]
    subnet = int(tag, 16) % 250 + 2  # 10.231.<subnet>.0/30: unlikely to meet another run's
    ns = Namespace(f"marvin-{tag}", f"10.231.{subnet}.1", f"10.231.{subnet}.2")
    host_end, inner_end = f"mvh{tag}", f"mvn{tag}"
    try:
        _ip("netns", "add", ns.name)
        _ip("link", "add", host_end, "type", "veth", "peer", "name", inner_end)
        _ip("link", "set", inner_end, "netns", ns.name)
        _ip("addr", "add", f"{ns.host_ip}/30", "dev", host_end)
        _ip("link", "set", host_end, "up")
        _ip("-n", ns.name, "addr", "add", f"{ns.inner_ip}/30", "dev", inner_end)
        _ip("-n", ns.name, "link", "set", inner_end, "up")
        _ip("-n", ns.name, "link", "set", "lo", "up")
        yield ns
    finally:
        subprocess.run(["ip", "link", "del", host_end], capture_output=True, timeout=10)
        subprocess.run(["ip", "netns", "del", ns.name], capture_output=True, timeout=10)


@dataclass
class NetLab:
    """hosts: name -> addresses (the first is the host's main address), all in one /24."""

    hosts: dict[str, list[str]]
    tag: str = field(default_factory=lambda: uuid.uuid4().hex[:5])
    _made: list[str] = field(default_factory=list)

    @property
    def switch(self) -> str:
        return f"mz{self.tag}-sw"

    def namespace(self, host: str) -> str:
        return f"mz{self.tag}-{host}"

    def _port(self, index: int) -> str:
        return f"mz{self.tag}p{index}"  # the switch side of a host's link (15 characters at most)

    def __enter__(self) -> NetLab:
        try:
            _ip("netns", "add", self.switch)
            self._made.append(self.switch)
            _ip("-n", self.switch, "link", "add", "br0", "type", "bridge")
            _ip("-n", self.switch, "link", "set", "br0", "up")
            for index, (host, addresses) in enumerate(self.hosts.items()):
                ns = self.namespace(host)
                _ip("netns", "add", ns)
                self._made.append(ns)
                port, inner = self._port(index), f"mz{self.tag}h{index}"
                _ip("link", "add", port, "type", "veth", "peer", "name", inner)
                _ip("link", "set", port, "netns", self.switch)
                _ip("link", "set", inner, "netns", ns)
                _ip("-n", self.switch, "link", "set", port, "master", "br0")
                _ip("-n", self.switch, "link", "set", port, "up")
                _ip("-n", ns, "link", "set", inner, "name", "eth0")
                for address in addresses:
                    _ip("-n", ns, "addr", "add", f"{address}/24", "dev", "eth0")
                _ip("-n", ns, "link", "set", "eth0", "up")
                _ip("-n", ns, "link", "set", "lo", "up")
        except BaseException:
            self.close()
            raise
        return self

    def exec_prefix(self, host: str) -> list[str]:
        return ["ip", "netns", "exec", self.namespace(host)]

    def set_link(self, host: str, up: bool) -> None:
        """Unplug (or plug back) a host's cable at the switch."""
        index = list(self.hosts).index(host)
        _ip("-n", self.switch, "link", "set", self._port(index), "up" if up else "down")

    def close(self) -> None:
        for ns in reversed(self._made):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True, timeout=10)
        self._made.clear()

    def __exit__(self, *_exc: object) -> None:
        self.close()
