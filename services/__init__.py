"""MARVIN-Z's shipped code: the four services, their shared runtime and the tools around them.

The services, each a package with its `__main__` (`marvin-<name>`): `vision` (RGB-D frames to target
points), `tracker_bridge` (NatNet mocap to ChaserStates), `apf` (guidance: the potential field, the
mission, the commands) and `tello_gateway` (commands to the Tello SDK, drone status back). Beside them:
`common` (the runtime every service shares: settings, bus, clock, health, logs), `desk` (the operator's
commands: mission and e-stop, router, certificates, health, settings), `recording` (the MCAP recorder,
replay, the live Foxglove viewer and its 3-D scene), `ros2` (the bag export and the live ROS 2 bridge),
and `cli` (`marvin`, the umbrella command: each subcommand imported only when chosen).
"""
