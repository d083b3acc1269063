"""The campaign records with the lab's recorder (services.recording.record): every bus message of a test to MCAP,
JSON with its JSON Schema, colour frames as foxglove.CompressedImage, and the Foxglove 3-D scene."""

from services.recording.record import McapRecorder

__all__ = ["McapRecorder"]
