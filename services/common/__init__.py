"""Shared runtime of every service: `config` (settings: defaults < TOML < MARVIN_* environment < flags),
`clock` (one injectable clock), `bus` (typed Zenoh publishers and subscribers), `health` (the counters a
ServiceHealth reports), `logs` (structured logging) and `service` (config -> ServiceContext -> body)."""
