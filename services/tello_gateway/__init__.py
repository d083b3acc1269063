"""Tello gateway: bus drone commands -> Tello SDK over UDP (one socket per drone), drone status back."""
