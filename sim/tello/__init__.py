"""Simulated Tello drones over the real SDK: the UDP front-end (`simulator`) and its text codec (`sdk`);
`cli` is `marvin sim tello`."""
