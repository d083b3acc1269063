"""A simulated OptiTrack Motive: the world's rigid bodies as a real NatNet 4.1 stream.

`frames` (the world's bodies -> NatNet rigid bodies, with the injected faults), `realism` (how the lab's
Motive really reports the Tellos), `server` (NatNetServer over UDP), `cli` (`marvin sim natnet`).
"""

from sim.natnet.server import NatNetFaults, NatNetServer

__all__ = ["NatNetFaults", "NatNetServer"]
