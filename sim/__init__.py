"""The simulated lab: a pure world plus front-ends that speak the real wire protocols."""
