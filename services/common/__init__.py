"""Shared runtime: configuration, clock, typed Zenoh bus, service lifecycle, logging."""
