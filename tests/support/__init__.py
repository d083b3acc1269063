"""Helpers the tests share that no shipped code uses."""
