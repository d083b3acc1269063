"""OptiTrack NatNet -> ChaserStates bridge."""
