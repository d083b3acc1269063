"""The campaign records with the lab's recorder (services.record): every bus message of a test to MCAP,
JSON with its JSON Schema, colour frames as foxglove.CompressedImage, and the Foxglove 3-D scene."""

from services.record import McapRecorder

__all__ = ["McapRecorder"]
