"""The simulated lab: a pure world plus front-ends that speak the real wire protocols.

The world: `world` (the mock-up on its motion platform, the drones), `drone` (the Tello's flight model),
`collision` (contacts and what a touch does). The front-ends: `tello` (the SDK over UDP), `natnet` (a
simulated Motive), `camera` (the RGB-D renderer on the bus), `lab` (all of them on one clock, in one
process), `cli` (`marvin sim ...`). `perception` is the Monte Carlo's measurement model of vision,
`campaign` the Table 2 campaign and the Monte Carlo on top of everything else, and `sample_messages` the
hand-made, noise-free bus messages of the mock-up that the APF tests and `bench/apf.py` drive a core with.
"""
