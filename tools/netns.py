"""A throw-away Linux network namespace joined to the host by a veth pair, for third-party clients.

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
from dataclasses import dataclass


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
        return "creating a network namespace needs root"
    return None


def _ip(*args: str) -> None:
    subprocess.run(["ip", *args], check=True, capture_output=True, timeout=10)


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
