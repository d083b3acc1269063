"""OptiTrack NatNet -> ChaserStates bridge.

`natnet` (the wire codec), `client` (the only module with NatNet sockets), `bridge` (the session: versions,
model definitions, frames) and `core` (frames to guarded, filtered chaser states in the APF frame). The
shell is `service` (`marvin-tracker-bridge`, `__main__`), its settings `config`; `pcap` reads the captures
the service can replay instead of a live Motive, and `cli` is `marvin tracker decode` (one captured packet).
"""
