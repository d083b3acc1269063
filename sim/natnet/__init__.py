"""A simulated OptiTrack Motive: the world's rigid bodies as a real NatNet 4.1 stream."""

from sim.natnet.server import NatNetFaults, NatNetServer

__all__ = ["NatNetFaults", "NatNetServer"]
