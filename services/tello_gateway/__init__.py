"""Tello gateway: bus drone commands -> Tello SDK over UDP (one socket per drone), drone status back.

`sdk` (the SDK's text protocol), `link` (one drone's link: one command in flight, timeouts, retries),
`latch` (the latched e-stop kept across restarts) and `core` (every link and the safety supervisor, on
the caller's clock): the pure core. The shell is `service` (sockets and the bus, `marvin-tello-gateway`,
`__main__`), its settings `config`.
"""
