"""The operator's desk: the `marvin` commands a person runs against a lab, beside the four services.

- `operator`: `marvin mission start|abort|estop|release` (the e-stop waits for every gateway's
  acknowledgement) and `marvin router`, a Zenoh router for hosts without the eclipse/zenoh image.
- `certs`: `marvin certs`, the lab's certificate authority and one mTLS certificate per role for the
  secure bus (the `certs` extra).
- `health_check`: `marvin health SERVICE`, is a service up (a container's healthcheck runs it too).
- `settings`: `marvin settings [SERVICE]`, every setting of a service with its default and environment
  name, or the count per service; `config_class` names each service's config.
"""
